"""make_agent: a plugin agent trained from Python on a Python-side
environment sees exactly the episodes `rlhost run` plays (same scenario, same
seed); its state, metrics and call-order errors."""

import os

import numpy as np
import pytest

from conftest import SOURCE_DIR

SCENARIO = os.path.join(SOURCE_DIR, "scenarios", "tabular", "frozenlake4x4-q-learning.toml")
Q_PARAMS = dict(gamma=0.99, alpha=0.05, epsilon=1.0, epsilon_schedule="exponential", epsilon_decay=0.9995,
                epsilon_min=0.01)  # the scenario's [agent.params]
EPISODES, MAX_STEPS = 400, 100


def train(rlhost, env, agent, seed, episodes, max_steps):
    """The host's training loop (rl/host/episodes.hpp) written in Python."""
    records = []
    for k in range(episodes):
        obs, _ = env.reset(seed=seed) if k == 0 else env.reset()
        agent.begin_episode(training=True)
        steps, ret = 0, 0.0
        while steps < max_steps:
            a = agent.act(obs, explore=True)
            obs, r, terminated, truncated, _ = env.step(a)
            steps += 1
            ret += r
            agent.observe(a, r, obs, terminated, truncated or steps >= max_steps)
            if terminated or truncated:
                break
        agent.end_episode("terminated" if terminated else "truncated" if truncated else "time_limit")
        records.append((steps, ret, env.episode_metrics()["success"]))
    return records


def test_q_learning_from_python_plays_the_host_runs_episodes(rlhost):
    seed = 1
    result = rlhost.run(SCENARIO, set={"train.episodes": EPISODES, "eval.episodes": 10})
    env = rlhost.make("gridworld", preset="frozenlake4x4")
    agent = rlhost.make_agent("q_learning", env.observation_space, env.action_space,
                              seed=rlhost.derive_seed(seed, "agent"), **Q_PARAMS)
    mine = train(rlhost, env, agent, seed, EPISODES, MAX_STEPS)
    host = result.episodes[result.episodes["phase"] == "train"]
    assert len(host) == EPISODES
    assert [m[0] for m in mine] == host["steps"].tolist()
    assert [m[1] for m in mine] == host["return"].tolist()
    assert [m[2] for m in mine] == host["success"].tolist()
    assert sum(m[2] for m in mine) > 0  # it reached the goal now and then
    assert agent.metrics() == pytest.approx(result.summary["agent_metrics"][seed])


def test_state_round_trip_and_greedy_policy(rlhost):
    env = rlhost.make("FrozenLake-v1", is_slippery=False)
    agent = rlhost.make_agent("q_learning", env.observation_space, env.action_space, seed=3, **Q_PARAMS)
    train(rlhost, env, agent, 3, 200, 100)
    saved = agent.state()
    assert isinstance(saved, bytes) and saved
    copy = rlhost.make_agent("q_learning", env.observation_space, env.action_space, seed=3, **Q_PARAMS)
    copy.load_state(saved)
    for a in (agent, copy):
        a.begin_episode(training=False)
    assert [agent.act(s, explore=False) for s in range(16)] == [copy.act(s, explore=False) for s in range(16)]
    for a in (agent, copy):
        a.end_episode("aborted")
    assert copy.state() == saved
    broken = rlhost.make_agent("q_learning", env.observation_space, env.action_space, seed=3, **Q_PARAMS)
    with pytest.raises(rlhost.PluginError):
        broken.load_state(b"not a state")
    with pytest.raises(rlhost.CallOrderError, match="unusable"):
        broken.begin_episode()


def test_td3_on_boxes(rlhost):
    env = rlhost.make("Pendulum-v1")
    agent = rlhost.make_agent("td3", env.observation_space, env.action_space, seed=1, hidden=[16, 16])
    obs, _ = env.reset(seed=0)
    agent.begin_episode(training=True)
    for _ in range(50):
        a = agent.act(obs)
        assert isinstance(a, np.ndarray) and a.shape == (1,) and env.action_space.contains(a)
        nxt, r, terminated, truncated, _ = env.step(a)
        agent.observe(a, r, nxt, terminated, truncated)
        obs = nxt
    agent.end_episode("aborted")
    assert all(np.isfinite(v) for v in agent.metrics().values())


def test_agent_errors(rlhost):
    obs_space, act_space = rlhost.spaces.Discrete(16), rlhost.spaces.Discrete(4)
    with pytest.raises(rlhost.ScenarioError, match="is an environment, but an agent is needed"):
        rlhost.make_agent("gridworld", obs_space, act_space)
    with pytest.raises(rlhost.ScenarioError, match=r"unknown parameter 'params.alhpa'.*did you mean 'alpha'"):
        rlhost.make_agent("q_learning", obs_space, act_space, alhpa=0.1)
    with pytest.raises(rlhost.ScenarioError, match="refused"):
        rlhost.make_agent("q_learning", rlhost.spaces.Box(-1.0, 1.0, (2,)), act_space)
    agent = rlhost.make_agent("q_learning", obs_space, act_space, seed=0)
    with pytest.raises(rlhost.CallOrderError, match="outside an episode"):
        agent.act(0)
    with pytest.raises(rlhost.CallOrderError, match="outside an episode"):
        agent.end_episode("terminated")
    agent.begin_episode(training=True)
    with pytest.raises(rlhost.CallOrderError, match="inside an episode"):
        agent.begin_episode()
    with pytest.raises(rlhost.CallOrderError, match="without an act"):
        agent.observe(0, 0.0, 1, False, False)
    with pytest.raises(ValueError, match="observation 16 is outside the observation space"):
        agent.act(16)
    a = agent.act(0)
    with pytest.raises(rlhost.CallOrderError, match="act\\(\\) twice"):
        agent.act(0)
    with pytest.raises(ValueError, match="must report the action act\\(\\) returned"):
        agent.observe((a + 1) % 4, 0.0, 1, False, False)
    with pytest.raises(ValueError, match="reward must be finite"):
        agent.observe(a, float("nan"), 1, False, False)
    with pytest.raises(rlhost.CallOrderError, match="inside an episode"):
        agent.state()
    agent.observe(a, 0.0, 1, False, False)
    with pytest.raises(ValueError, match="allowed are terminated"):
        agent.end_episode("done")
    agent.end_episode("terminated")
    agent.begin_episode(training=False)
    agent.act(3, explore=False)
    with pytest.raises(rlhost.CallOrderError, match="outside a training episode"):
        agent.observe(0, 0.0, 1, False, False)
