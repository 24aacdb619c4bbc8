"""Gymnasium's ids for the environments this project has: each maps
Gymnasium's parameter names, action numbering and time limit onto a plugin."""

from __future__ import annotations

import dataclasses
from typing import Callable

from ._core import ScenarioError

# Gymnasium's FrozenLake numbers its moves 0 left, 1 down, 2 right, 3 up; the
# gridworld plugin 0 up, 1 right, 2 down, 3 left: Gymnasium's k is our [3, 2, 1, 0][k].
FROZENLAKE_ACTIONS = [3, 2, 1, 0]


@dataclasses.dataclass
class Alias:
    plugin: str
    max_episode_steps: int | None
    # Gymnasium's keyword arguments -> (plugin parameters); raises ScenarioError.
    params: Callable[[dict], dict]
    accepted: tuple
    action_map: list | None = None
    reward_threshold: float | None = None


# The rules of the grid world's frozenlake presets (plugins/gridworld/presets.cpp).
_FROZENLAKE_RULES = {
    "actions": 4,
    "reward_boundary": 0.0,
    "reward_target": 1.0,
    "reward_trap": 0.0,
    "reward_step": 0.0,
    "slip": 2.0 / 3.0,
    "target_terminal": True,
    "trap": "terminal",
}


def _frozenlake(default_map: str):
    def params(kw: dict) -> dict:
        desc = kw.get("desc")
        map_name = kw.get("map_name", default_map)
        if map_name not in ("4x4", "8x8"):
            raise ScenarioError(f"FrozenLake: map_name = {map_name!r}; allowed are '4x4', '8x8'")
        p = {"preset": "frozenlake8x8" if map_name == "8x8" else "frozenlake4x4"}
        if desc is not None:  # a map of its own: the preset's rules, spelled out
            p = dict(_FROZENLAKE_RULES)
            rows = ["".join(r) if not isinstance(r, str) else r for r in desc]
            trans = str.maketrans({"F": ".", "H": "X"})
            bad = {c for r in rows for c in r if c not in "SFHG"}
            if bad:
                raise ScenarioError(f"FrozenLake: desc holds {sorted(bad)}; allowed cells are S, F, H, G")
            p["layout"] = [r.translate(trans) for r in rows]
        if not kw.get("is_slippery", True):
            p["slip"] = 0.0
        return p

    return params


def _cliffwalking(kw: dict) -> dict:
    return {"preset": "cliffwalking"}


def _rename(names: dict):
    """Gymnasium's argument names as the plugin's (the same value)."""

    def params(kw: dict) -> dict:
        return {names[k]: v for k, v in kw.items()}

    return params


# Gymnasium's registrations (gymnasium/envs/__init__.py): the TimeLimit each
# id gets, and its keyword arguments.
ALIASES = {
    "FrozenLake-v1": Alias("gridworld", 100, _frozenlake("4x4"), ("map_name", "is_slippery", "desc"),
                           FROZENLAKE_ACTIONS, 0.70),
    "FrozenLake8x8-v1": Alias("gridworld", 200, _frozenlake("8x8"), ("map_name", "is_slippery", "desc"),
                              FROZENLAKE_ACTIONS, 0.85),
    # CliffWalking numbers its moves 0 up, 1 right, 2 down, 3 left, as the gridworld does.
    "CliffWalking-v0": Alias("gridworld", None, _cliffwalking, ()),
    # Taxi numbers its actions (0 south, 1 north, 2 east, 3 west, 4 pickup, 5 drop-off) as the plugin does.
    "Taxi-v3": Alias("taxi", 200, _rename({}), (), None, 8.0),
    "CartPole-v1": Alias("cartpole", 500, _rename({}), (), None, 475.0),
    "Pendulum-v1": Alias("pendulum", 200, _rename({"g": "g"}), ("g",)),
    "MountainCar-v0": Alias("mountain_car", 200, _rename({"goal_velocity": "goal_velocity"}),
                            ("goal_velocity",), None, -110.0),
}


def resolve(env_id: str, kwargs: dict):
    """(plugin, params, max_episode_steps, action_map, reward_threshold) for a
    Gymnasium id; raises ScenarioError for an argument it does not take."""
    a = ALIASES[env_id]
    unknown = sorted(set(kwargs) - set(a.accepted))
    if unknown:
        raise ScenarioError(
            f"rlhost.make({env_id!r}): unknown argument(s) {', '.join(unknown)}; "
            + (f"it takes: {', '.join(a.accepted)}" if a.accepted else "it takes none")
            + f" (or use the plugin '{a.plugin}' and its parameters)"
        )
    return a.plugin, a.params(kwargs), a.max_episode_steps, a.action_map, a.reward_threshold
