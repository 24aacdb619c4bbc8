"""Every error path: a Python exception carrying the host's message, never a
crash of the interpreter."""

import os

import numpy as np
import pytest

from conftest import TEST_PLUGIN_DIR


def test_unknown_plugin_names_the_closest(rlhost):
    with pytest.raises(rlhost.ScenarioError, match=r"no environment plugin with id 'cartpol'.*did you mean 'cartpole'"):
        rlhost.make("cartpol")


def test_agent_is_not_an_environment(rlhost):
    with pytest.raises(rlhost.ScenarioError, match="is an agent, but an environment is needed"):
        rlhost.make("q_learning")


def test_bad_parameters(rlhost):
    with pytest.raises(rlhost.ScenarioError, match=r"unknown parameter 'params.stone'.*did you mean 'stones'"):
        rlhost.make("curling", stone=3)
    with pytest.raises(rlhost.ScenarioError, match=r"params.stones = 99 is out of range \[0, 15\]"):
        rlhost.make("curling", stones=99)
    with pytest.raises(rlhost.ScenarioError, match=r"params.backend = \"bullet\".*box2d"):
        rlhost.make("curling", backend="bullet")
    with pytest.raises(rlhost.ScenarioError, match=r"params.stones = \"3\" must be an? integer"):
        rlhost.make("curling", stones="3")
    with pytest.raises(rlhost.ScenarioError, match="has a value of type dict"):
        rlhost.make("curling", stones={"a": 1})
    with pytest.raises(rlhost.ScenarioError, match="does not fit in a 64-bit integer"):
        rlhost.make("curling", stones=2**70)
    # The host's message without "(set on the command line)".
    with pytest.raises(rlhost.ScenarioError) as e:
        rlhost.make("curling", stones=99)
    assert "command line" not in str(e.value) and "rlhost.make('curling')" in str(e.value)
    # A ScenarioError is a ValueError.
    with pytest.raises(ValueError):
        rlhost.make("cartpole", gravity=-1)


def test_plugin_refusing_its_parameters(rlhost):
    # v_min < v_max is checked by the plugin itself, not by the schema.
    with pytest.raises(rlhost.ScenarioError, match="refused its parameters"):
        rlhost.make("curling", v_min=3.0, v_max=2.0)


def test_gymnasium_id_arguments(rlhost):
    with pytest.raises(rlhost.ScenarioError, match=r"unknown argument\(s\) slippery.*is_slippery"):
        rlhost.make("FrozenLake-v1", slippery=False)
    with pytest.raises(rlhost.ScenarioError, match="map_name"):
        rlhost.make("FrozenLake-v1", map_name="5x5")
    with pytest.raises(rlhost.ScenarioError, match="cells are S, F, H, G"):
        rlhost.make("FrozenLake-v1", desc=["SFQ", "FFG"])


@pytest.mark.parametrize(
    "library,message",
    [
        ("librl_broken_env_step.so", r"rl_env_t.step is NULL"),
        ("librl_broken_descriptor_abi.so", r"major versions must match"),
        ("librl_broken_factory_create_env.so", r"create_env is NULL"),
    ],
)
def test_broken_plugins(rlhost, library, message):
    path = os.path.join(TEST_PLUGIN_DIR, library)
    if not os.path.exists(path):
        pytest.skip(f"{path} not built")
    with pytest.raises((rlhost.PluginError, rlhost.ScenarioError), match=message):
        rlhost.make(path)


def test_missing_plugin_file(rlhost):
    with pytest.raises(rlhost.ScenarioError, match="does not exist"):
        rlhost.make("/nonexistent/libx.so")


def test_call_order(rlhost):
    env = rlhost.make("cartpole")
    with pytest.raises(rlhost.ResetNeeded, match=r"step\(\) before reset\(\)"):
        env.step(0)
    with pytest.raises(rlhost.ResetNeeded, match="before reset"):
        rlhost.make("gridworld", render_mode="ansi").render()
    env.reset(seed=0)
    env.close()
    with pytest.raises(rlhost.ResetNeeded, match="closed"):
        env.step(0)
    with pytest.raises(rlhost.ResetNeeded, match="closed"):
        env.reset()
    env.close()  # twice is fine


def test_discrete_actions(rlhost):
    env = rlhost.make("cartpole")
    env.reset(seed=0)
    for good in (0, 1, np.int64(1), np.uint8(0), np.array(1), np.array([0])):
        env.step(good)
    env.reset(seed=0)
    for bad, message in [
        (2, "outside the action space discrete"),
        (-1, "outside the action space"),
        (2**80, "outside the action space"),
        (np.int32(5), "outside the action space"),
        (0.0, "dtype float64"),
        (1.5, "dtype float64"),
        (True, "is a bool"),
        (np.array([0, 1]), r"shape \(2,\)"),
        (np.zeros((1, 1), dtype=int), r"shape \(1, 1\)"),
        ("left", "dtype <U4"),
        (None, "type NoneType"),
        (object(), "type object"),
        ([0, 1], r"shape \(2,\)"),
    ]:
        with pytest.raises(ValueError, match=message):
            env.step(bad)
    # A refused action does not end the episode.
    env.step(1)


def test_box_actions(rlhost):
    env = rlhost.make("Pendulum-v1")
    env.reset(seed=0)
    for good in (np.array([0.5]), np.array([2.0], dtype=np.float32), [1.0], (-2.0,), np.array([1])):
        env.step(good)
    for bad, message in [
        (np.array([2.5]), r"action \[2.5\] is outside the action space box\[1\] in \[-2, 2\]"),
        (np.array([np.nan]), "outside the action space"),
        (np.array([np.inf]), "outside the action space"),
        (0.5, r"shape \(\), the action space box\[1\] in \[-2, 2\] needs shape \(1,\)"),
        (np.zeros(2), r"shape \(2,\)"),
        (np.zeros((1, 1)), r"shape \(1, 1\)"),
        (np.array([1 + 1j]), "dtype complex128"),
        (np.array([True]), "dtype bool"),
        (["a"], "dtype <U1"),
        ({"u": 1}, "type dict"),
    ]:
        with pytest.raises(ValueError, match=message):
            env.step(bad)


def test_seeds(rlhost):
    env = rlhost.make("cartpole")
    for bad in (-1, 2**64, 1.5, "1"):
        with pytest.raises((ValueError, TypeError)):
            env.reset(seed=bad)
    env.reset(seed=2**64 - 1)
    with pytest.raises(ValueError, match="takes no options"):
        env.reset(options={"low": -0.1})
    env.reset(options={})


def test_make_arguments(rlhost):
    with pytest.raises(ValueError, match="max_episode_steps"):
        rlhost.make("cartpole", max_episode_steps=0)
    with pytest.raises(ValueError, match="dtype"):
        rlhost.make("cartpole", dtype=np.int32)
    with pytest.raises(ValueError, match="num_envs"):
        rlhost.make_vec("cartpole", num_envs=0)


def test_plugin_failing_at_step_and_a_conforming_third_party_plugin(rlhost):
    path = os.path.join(TEST_PLUGIN_DIR, "librl_broken_step_status.so")
    if not os.path.exists(path):
        pytest.skip(f"{path} not built")
    env = rlhost.make(path)
    env.reset(seed=0)
    with pytest.raises(rlhost.PluginError, match=r"step failed.*status 42 is not an rl_status_t"):
        env.step(0)
    with pytest.raises(rlhost.ResetNeeded, match="after a call that failed"):
        env.step(0)
    env.reset()  # the env may be reset after a failure
    good = rlhost.make(os.path.join(TEST_PLUGIN_DIR, "librl_broken_good.so"))
    assert good.reset(seed=0) == (0, {})
    obs, reward, terminated, truncated, info = good.step(0)
    assert good.observation_space.contains(obs) and reward in (0.0, 1.0)


def test_no_input_crashes(rlhost):
    junk = [None, "", b"\x00", [], {}, (), set(), 1e308, -1e308, float("nan"), float("inf"), 2**200, -(2**200),
            np.empty(0), np.empty((0, 3)), np.full(3, np.nan), np.zeros(10**5), np.array([[[1.0]]]),
            [[0.0, 1.0], [2.0]], [None], ["1"], np.array([object()]), np.float16(0.5), np.complex64(1),
            np.datetime64("2020-01-01"), np.array([1, 2], dtype=np.uint64), slice(1), Ellipsis, object()]
    for plugin, params in [("cartpole", {}), ("pendulum", {}), ("gridworld", {}), ("curling", {"stones": 1})]:
        env = rlhost.make(plugin, **params)
        env.reset(seed=0)
        vec = rlhost.make_vec(plugin, num_envs=2, **params)
        vec.reset(seed=0)
        for x in junk:
            for call in (env.step, vec.step):
                try:
                    call(x)
                except (ValueError, rlhost.ResetNeeded):
                    pass
            for bad_seed in (x,):
                try:
                    env.reset(seed=bad_seed)
                except (ValueError, TypeError):
                    pass
            try:
                rlhost.make(plugin, **{**params, "layout" if plugin == "gridworld" else "x": x})
            except rlhost.ScenarioError:
                pass
