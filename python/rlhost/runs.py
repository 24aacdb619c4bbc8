"""rlhost.run and rlhost.load_runs: scenarios run through the host library,
and results folders read back, as pandas DataFrames."""

from __future__ import annotations

import json
import math
import os
import re
from typing import Iterable

import pandas as pd

from . import _core


def _toml(value) -> str:
    """A Python value as TOML value text, for --set's KEY=VALUE."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ValueError(f"set: {value!r} is not a finite number")
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml(v) for v in value) + "]"
    if hasattr(value, "tolist"):
        return _toml(value.tolist())
    raise ValueError(f"set: cannot write a value of type {type(value).__name__} as TOML")


class RunResult:
    """One scenario's run over one or more seeds.

    ``summary``: dict with the scenario, ``passed``, the expectations and,
    per seed, every figure an expectation may name; ``episodes``: DataFrame
    with one row per episode (seed, phase, episode, steps, return, the env's
    metrics, and ``total_steps``, the steps of that phase so far);
    ``passed``: whether every expectation held."""

    def __init__(self, raw: dict, out: str | None):
        self.raw = raw
        self.out = out
        self.passed = bool(raw["passed"])
        frames = []
        for r in raw["runs"]:
            df = pd.DataFrame(r["episodes"])
            df.insert(0, "seed", r["seed"])
            frames.append(df)
        self.episodes = _with_totals(pd.concat(frames, ignore_index=True)) if frames else pd.DataFrame()
        self.summary = {
            "scenario": raw["scenario"],
            "file": raw["file"],
            "passed": self.passed,
            "seeds": [r["seed"] for r in raw["runs"]],
            "expectations": raw["expectations"],
            "figures": {r["seed"]: r["figures"] for r in raw["runs"]},
            "agent_metrics": {r["seed"]: r["agent_metrics"] for r in raw["runs"]},
        }

    @property
    def evals(self) -> pd.DataFrame:
        """The evaluation episodes."""
        return self.episodes[self.episodes["phase"] == "eval"].reset_index(drop=True)

    def __repr__(self):
        return f"<RunResult {self.summary['scenario']!r} seeds={self.summary['seeds']} passed={self.passed}>"


def _with_totals(df: pd.DataFrame) -> pd.DataFrame:
    keys = [k for k in ("run", "seed", "phase") if k in df.columns]
    df["total_steps"] = df.groupby(keys, sort=False)["steps"].cumsum()
    return df


def run(scenario: str, *, seeds=None, set: dict | None = None, out: str | None = None) -> RunResult:
    """Runs a scenario file as ``rlhost run`` does. ``seeds``: an int n (seeds
    1..n, as --seeds n) or a list of seeds; None: the scenario's own.
    ``set``: {"train.steps": 10000, ...} as --set KEY=VALUE. ``out``: a folder
    to write the results into as the CLI writes them (None: nothing written).
    Raises ScenarioError or PluginError with the host's message."""
    if seeds is None:
        seed_list = []
    elif isinstance(seeds, bool) or not isinstance(seeds, (int, list, tuple)):
        raise ValueError(f"seeds must be an int or a list of ints, not {seeds!r}")
    elif isinstance(seeds, int):
        if seeds < 1:
            raise ValueError(f"seeds must be at least 1, not {seeds}")
        seed_list = list(range(1, seeds + 1))
    else:
        seed_list = [int(s) for s in seeds]
        if not seed_list or any(s < 0 for s in seed_list):
            raise ValueError(f"seeds must be non-negative and at least one, not {seeds!r}")
    overrides = [(str(k), _toml(v)) for k, v in (set or {}).items()]
    raw = _core.run(os.fspath(scenario), overrides, seed_list, os.fspath(out) if out else "")
    return RunResult(raw, out)


_SEED_DIR = re.compile(r"^seed-(\d+)$")


def _run_folders(path: str) -> list:
    """Every folder under `path` (itself included) that holds episodes.csv."""
    found = []
    for root, dirs, files in os.walk(path):
        dirs.sort()
        if "episodes.csv" in files:
            found.append(root)
    return found


def load_runs(paths) -> pd.DataFrame:
    """Any run, multi-seed, sweep or grade folder (or several) as one tidy
    DataFrame: one row per episode of every episodes.csv below the paths,
    with ``run`` (the folder relative to the path given, or the path),
    ``seed`` (from summary.json, or the seed-<s> folder name), ``phase``,
    ``episode``, ``steps``, ``return``, the env's metrics and ``total_steps``."""
    if isinstance(paths, (str, os.PathLike)):
        paths = [paths]
    frames = []
    for p in paths:
        p = os.fspath(p)
        if not os.path.exists(p):
            raise FileNotFoundError(f"load_runs: '{p}' does not exist")
        folders = _run_folders(p)
        if not folders:
            raise ValueError(f"load_runs: no episodes.csv in or below '{p}'")
        for folder in folders:
            df = pd.read_csv(os.path.join(folder, "episodes.csv"))
            seed = None
            summary = os.path.join(folder, "summary.json")
            if os.path.exists(summary):
                with open(summary) as f:
                    seed = json.load(f).get("seed")
            m = _SEED_DIR.match(os.path.basename(folder))
            if seed is None and m:
                seed = int(m.group(1))
            rel = os.path.relpath(folder, p)
            run_name = p if rel == "." else os.path.join(p, rel)
            # A multi-seed folder's runs are one run: seed-<s> names the seed.
            if m and rel != ".":
                run_name = os.path.dirname(run_name)
            df.insert(0, "seed", seed)
            df.insert(0, "run", run_name)
            frames.append(df)
    return _with_totals(pd.concat(frames, ignore_index=True))
