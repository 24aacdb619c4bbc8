"""rlhost from Python: the project's environment plugins as Gymnasium
environments, scenarios run through the host library, results as DataFrames
and learning curves as plots.

    import rlhost
    env = rlhost.make("curling", backend="ode", stones=3)
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
"""

from __future__ import annotations

import os as _os

import numpy as _np

from . import _core, _paths
from ._core import CallOrderError, PluginError, ResetNeeded, ScenarioError
from . import spaces
from .aliases import ALIASES as _ALIASES
from .env import Env, EnvSpec
from .vector import VectorEnv

__all__ = [
    "Env", "EnvSpec", "VectorEnv", "CallOrderError", "PluginError", "ResetNeeded", "ScenarioError", "make", "make_vec",
    "environments", "gymnasium_ids", "run", "load_runs", "spaces", "make_agent", "derive_seed",
]

_here = _os.path.dirname(_os.path.abspath(__file__))
_core.set_plugin_path([_os.path.normpath(_os.path.join(_here, _paths.PLUGIN_DIR_FROM_PACKAGE))])


def environments() -> list:
    """The ids of every environment plugin on the plugin path."""
    return sorted(set(_core.environments()))


def gymnasium_ids() -> list:
    """The Gymnasium ids rlhost.make accepts."""
    return sorted(_ALIASES)


def _resolve(env_id, kwargs, max_episode_steps):
    """(plugin, params, max_episode_steps, action_map, reward_threshold)."""
    if env_id in _ALIASES:
        from .aliases import resolve

        plugin, params, limit, action_map, threshold = resolve(env_id, kwargs)
        if max_episode_steps is not None:
            limit = max_episode_steps
    else:
        plugin, params, limit, action_map, threshold = env_id, dict(kwargs), max_episode_steps, None, None
    # A plugin with its own step limit gets the same one, so that it does not
    # end episodes before the time limit asked for.
    if limit is not None and "max_episode_steps" not in params and "max_episode_steps" in _core.param_names(plugin):
        params["max_episode_steps"] = int(limit)
    return plugin, params, limit, action_map, threshold


def make(env_id: str, *, render_mode=None, max_episode_steps=None, dtype=_np.float64, **kwargs) -> Env:
    """An environment plugin (by id, or a path to its .so) or a Gymnasium id
    ("FrozenLake-v1", "CartPole-v1", ...) as a Gymnasium environment. Keyword
    arguments are the plugin's parameters (checked against its schema as a
    scenario's are) or, for a Gymnasium id, Gymnasium's arguments.
    ``max_episode_steps`` truncates episodes as Gymnasium's TimeLimit does
    (a Gymnasium id has Gymnasium's limit by default); ``dtype=numpy.float32``
    gives observations as Gymnasium's classic-control environments do."""
    plugin, params, limit, action_map, threshold = _resolve(env_id, kwargs, max_episode_steps)
    env = Env(plugin, params, render_mode=render_mode, max_episode_steps=limit, dtype=dtype,
              spec_id=env_id, action_map=action_map, kwargs=kwargs)
    env.spec.reward_threshold = threshold
    return env


def make_vec(env_id: str, num_envs: int = 1, *, max_episode_steps=None, dtype=_np.float64, **kwargs) -> VectorEnv:
    """num_envs instances of an environment stepped together in C++
    (Gymnasium 1.x's VectorEnv contract, next-step autoreset)."""
    plugin, params, limit, action_map, _ = _resolve(env_id, kwargs, max_episode_steps)
    return VectorEnv(plugin, params, num_envs, max_episode_steps=limit, dtype=dtype, spec_id=env_id,
                     action_map=action_map)


def __getattr__(name):
    # The analysis parts import pandas and matplotlib only when used.
    if name in ("run", "load_runs", "RunResult"):
        from . import runs

        return getattr(runs, name)
    if name == "plot":
        import importlib

        return importlib.import_module(".plot", __name__)
    raise AttributeError(f"module 'rlhost' has no attribute {name!r}")


def _register_with_gymnasium():
    """gymnasium.make("rlhost/<plugin>-v0") for every environment plugin,
    when gymnasium is importable."""
    try:
        import gymnasium
    except ImportError:
        return
    register = getattr(gymnasium, "register", None)
    if register is None:
        return
    for plugin in environments():
        env_id = f"rlhost/{plugin}-v0"
        if env_id not in getattr(getattr(gymnasium, "registry", {}), "keys", lambda: [])():
            register(id=env_id, entry_point="rlhost:make", kwargs={"env_id": plugin})


_register_with_gymnasium()


def make_agent(agent_id: str, observation_space, action_space, *, seed: int = 0, **params):
    """An agent plugin for these spaces (Box or Discrete), created with
    ``seed`` and its parameters checked against its schema; see rlhost.Agent."""
    from .agent import Agent

    return Agent(agent_id, observation_space, action_space, seed=seed, **params)


def derive_seed(seed: int, label: str) -> int:
    """The host's seed derivation: derive_seed(s, "agent") is the create seed
    `rlhost run` gives the agent of a run with seed s."""
    return _core.derive_seed(seed, label)
