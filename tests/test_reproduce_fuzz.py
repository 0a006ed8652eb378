"""Fuzz of the study config of ``robofish reproduce``: random typos and values over every key (top level,
``initial``, every parameter, every backstepping gain, every PI option).

Each case must end in one of two ways: exit 2 with one line naming the key at fault, before anything runs; or
a successful run (exit 0) whose trials all ran (no trial failed before its loop: "time unknown", the symptom
of a setting that should have been refused). Never a traceback, never another exit code. A trial that runs
and diverges (e.g. with a huge gain) is a result, reported with its time and cause."""

from __future__ import annotations

import csv
import dataclasses
import random
import re
from collections.abc import Sequence
from typing import Any

import pytest

import robofish.generated as G
from robofish.runtime.cli import main
from robofish.runtime.pi_controller import PIGains
from robofish.runtime.scenario import InitialConditionSpec
from toml_helpers import dumps

pytestmark = pytest.mark.usefixtures("quiet_warnings")

BASE: dict[str, Any] = {
    "trajectories": ["line"], "controllers": ["backstepping", "pi"], "n_trials": 1, "seed": 3, "duration": 1.0,
    "plant": "resolved", "t_s": 0.66, "band": 0.05, "band2": 0.07,
    "initial": dataclasses.asdict(InitialConditionSpec()), "params": {},
    "gains": {"backstepping": {}, "pi": {}, "backstepping_integral": {}},
    "ahead_controllers": ["backstepping_integral"], "ahead_trials": 1,
    "ahead_initial": {"along_min": 0.0, "along_max": 0.4, "lateral": 0.15, "heading_deg": 180.0},
}
BACKSTEPPING_OPTIONS = (*G.GAIN_NAMES, *G.GOVERNOR_NAMES, "preset", "governor", "ref_at_estimate_time")
PATHS: Sequence[tuple[str, ...]] = (
    [(k,) for k in BASE] + [("initial", k) for k in BASE["initial"]]
    + [("ahead_initial", k) for k in BASE["ahead_initial"]]
    + [("params", n) for n in G.PARAM_NAMES] + [("gains", "backstepping", n) for n in BACKSTEPPING_OPTIONS]
    + [("gains", "backstepping_integral", n) for n in (*BACKSTEPPING_OPTIONS, *G.INTEGRAL_GAIN_NAMES)]
    + [("gains", "pi", f.name) for f in dataclasses.fields(PIGains)]
)
VALUES: tuple[Any, ...] = (
    -5, -1, 0, 1e-9, 0.3, 2, 7, 1e7, 1e12, float("nan"), float("inf"), float("-inf"), "1", "abc", "", True,
    [1, 2], [], {"a": 1}, ["line"], ["line", "line"], ["lin"], ["circle"], ["pi_tail"], "averaged", "sampled_data",
    ["backstepping_governed"],
)
N_CASES = 160


def _default(path):
    if path[0] == "params":
        return float(G.DEFAULT_PARAMS[G.PARAM_NAMES.index(path[1])])
    if path[0] == "gains" and path[1].startswith("backstepping"):
        name = path[2]
        for names, values in ((G.GAIN_NAMES, G.DEFAULT_GAINS), (G.GOVERNOR_NAMES, G.DEFAULT_GOVERNOR),
                              (G.INTEGRAL_GAIN_NAMES, G.DEFAULT_INTEGRAL_GAINS)):
            if name in names:
                return float(values[names.index(name)])
        return {"preset": "paper", "governor": True, "ref_at_estimate_time": True}[name]
    if path[:2] == ("gains", "pi"):
        return getattr(PIGains(), path[2])
    return BASE[path[0]] if len(path) == 1 else BASE[path[0]][path[1]]


def _typo(rng: random.Random, name: str, taken: set[str]) -> str:
    while True:
        i = rng.randrange(len(name))
        op = rng.choice(("drop", "double", "swap", "replace"))
        if op == "drop" and len(name) > 1:
            t = name[:i] + name[i + 1:]
        elif op == "double":
            t = name[:i] + name[i] + name[i:]
        elif op == "swap" and i + 1 < len(name):
            t = name[:i] + name[i + 1] + name[i] + name[i + 2:]
        else:
            t = name[:i] + rng.choice("abcdefghijklmnopqrstuvwxyz_") + name[i + 1:]
        if t not in taken and t:
            return t


def _mutate(rng: random.Random) -> tuple[dict, set[str]]:
    """A mutated copy of BASE and the keys a refusal may name (the key, or a key of a table put in its place)."""
    cfg = {k: (dict(v) if isinstance(v, dict) else v) for k, v in BASE.items()}
    cfg["gains"] = {c: dict(g) for c, g in BASE["gains"].items()}
    path = rng.choice(PATHS)
    parent = cfg
    for p in path[:-1]:
        parent = parent[p]
    key = path[-1]
    if rng.random() < 0.4:
        level = {p[-1] for p in PATHS if len(p) == len(path) and p[:-1] == path[:-1]}
        value = parent.pop(key) if key in parent else _default(path)
        named = _typo(rng, key, level)
        parent[named] = value
        return cfg, {named}
    parent[key] = rng.choice(VALUES)
    return cfg, {key, *(parent[key] if isinstance(parent[key], dict) else ())}


def test_reproduce_config_fuzz(tmp_path, capsys):
    rng = random.Random(2024)
    outcomes = {"refused": 0, "ran": 0}
    for n in range(N_CASES):
        cfg, keys = _mutate(rng)
        path = tmp_path / f"case{n}.toml"
        path.write_text(dumps(cfg))
        out = tmp_path / f"out{n}"
        code = main(["reproduce", "--config", str(path), "--out", str(out), "--no-progress", "--no-figures"])
        err = capsys.readouterr().err
        where = f"case {n}: {cfg} (keys {keys}) -> exit {code}: {err}"
        assert code in (0, 2), where
        if code == 2:
            lines = err.strip().splitlines()
            assert len(lines) == 1 and lines[0].startswith("robofish reproduce: error: "), where
            assert any(re.search(rf"(?<![A-Za-z0-9_]){re.escape(k)}(?![A-Za-z0-9_])", lines[0]) for k in keys), where
            assert not out.exists(), where
            outcomes["refused"] += 1
        else:
            rows = list(csv.DictReader(open(out / "trials.csv")))
            assert rows and all(r["status"] == "ok" or r["fail_time_s"] for r in rows), where
            outcomes["ran"] += 1
    assert outcomes["refused"] > 60 and outcomes["ran"] > 10, outcomes
