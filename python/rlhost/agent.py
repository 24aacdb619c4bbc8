"""rlhost.Agent: an agent plugin driven from Python."""

from __future__ import annotations

import numpy as np

from . import _core, spaces


def to_core(space) -> dict:
    """A Box or Discrete (rlhost's or Gymnasium's) as the binding reads it."""
    if hasattr(space, "n") and not hasattr(space, "nvec"):
        if int(getattr(space, "start", 0)) != 0:
            raise ValueError("a Discrete space must start at 0 for a plugin agent")
        return {"kind": "discrete", "n": int(space.n)}
    if hasattr(space, "low") and hasattr(space, "high"):
        return {"kind": "box", "low": np.asarray(space.low, dtype=np.float64), "high": np.asarray(space.high, dtype=np.float64)}
    raise ValueError(f"make_agent takes Box and Discrete spaces, not {type(space).__name__}")


class Agent:
    """The ABI's agent calls: ``begin_episode(training)``, ``act(obs,
    explore)``, ``observe(action, reward, next_obs, terminated, truncated)``
    (training episodes, after each act), ``end_episode(reason)`` with reason
    "terminated", "truncated", "time_limit" or "aborted"; ``state()`` /
    ``load_state(bytes)`` between episodes, ``metrics()``. Calls out of this
    order raise CallOrderError before the plugin sees them."""

    def __init__(self, agent_id, observation_space, action_space, *, seed=0, **params):
        self.observation_space = observation_space
        self.action_space = action_space
        self._core = _core.Agent(agent_id, to_core(observation_space), to_core(action_space), int(seed), params)

    @property
    def id(self) -> str:
        return self._core.id

    def begin_episode(self, training: bool = True):
        self._core.begin_episode(training)

    def act(self, observation, explore: bool = True):
        return self._core.act(observation, explore)

    def observe(self, action, reward, next_observation, terminated, truncated):
        self._core.observe(action, float(reward), next_observation, bool(terminated), bool(truncated))

    def end_episode(self, reason: str = "terminated"):
        self._core.end_episode(reason)

    def state(self) -> bytes:
        return self._core.state()

    def load_state(self, state: bytes):
        self._core.load_state(state)

    def metrics(self) -> dict:
        return self._core.metrics()

    def __repr__(self):
        return f"<rlhost.Agent {self.id!r}>"


del spaces
