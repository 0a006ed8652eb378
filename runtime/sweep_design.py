"""Sweep designs: which trials a sweep runs, described in TOML (a grid, a seeded random design, or both).

```toml
[base]                     # Scenario keys (as for `robofish simulate --config`); controller: any registry label
trajectory = "line"
controller = "backstepping"
duration = 150.0

[grid]                     # every combination of these values
"gains.K_2" = [0.1, 0.2, 0.4]
"gains.K_Ze" = [0.3, 0.7]

[random]                   # n points drawn with numpy default_rng(seed); crossed with the grid
n = 100
seed = 1
"start.along" = { uniform = [0.0, 0.5] }
"start.heading_deg" = { uniform = [-180.0, 180.0] }
trajectory = { choice = ["line", "circle"] }

seeds = 1                  # trials per design point: seed = base seed + j (noise, random starts)
```

Axis keys: the Scenario fields ``trajectory``, ``controller``, ``plant``, ``duration``, ``t_s``, ``estimator``,
``seed``; dotted keys into its tables ``gains.NAME``, ``params.NAME``, ``plant_params.NAME``, ``limits.NAME``,
``perturbation.NAME``, ``trajectory_options.NAME``, ``initial.NAME``; ``mismatch.NAME`` (relative error of the
plant's parameter NAME, ``perturbations.mismatch_params``); and the explicit start ``start.along``,
``start.lateral`` (m) and ``start.heading_deg`` (relative to the path start and heading, the fish at rest; the
quantities of ``scenario.random_initial_condition``). Trial order: grid points (last key fastest), then random
points, then seeds.
"""

from __future__ import annotations

import copy
import dataclasses
import hashlib
import itertools
import json
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .scenario import resolve_controller
from .perturbations import mismatch_params
from .scenario import Scenario

SCENARIO_AXES = ("trajectory", "controller", "plant", "duration", "t_s", "estimator", "seed", "n_sub")
TABLE_AXES = ("gains", "params", "plant_params", "limits", "perturbation", "trajectory_options", "initial")
START_AXES = ("along", "lateral", "heading_deg")
DISTRIBUTIONS = ("uniform", "log_uniform", "choice", "int")
MAX_TRIALS = 10_000_000


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def check_axis(key: str) -> None:
    """ValueError unless ``key`` names a sweep axis."""
    if not isinstance(key, str):
        raise ValueError(f"sweep axis must be a name, got {key!r}")
    if key in SCENARIO_AXES:
        return
    head, _, tail = key.partition(".")
    if not tail:
        raise ValueError(f"unknown sweep axis {key!r}; expected one of {list(SCENARIO_AXES)} or TABLE.NAME "
                         f"with TABLE in {list(TABLE_AXES) + ['mismatch', 'start']}")
    if head == "start":
        if tail not in START_AXES:
            raise ValueError(f"unknown sweep axis {key!r}; start axes: {['start.' + a for a in START_AXES]}")
    elif head not in TABLE_AXES + ("mismatch",):
        raise ValueError(f"unknown sweep axis {key!r}: {head!r} is not one of "
                         f"{list(TABLE_AXES) + ['mismatch', 'start']}")


@dataclass
class SweepDesign:
    """A sweep: the base scenario, the grid and random axes, and the seeds per point."""

    base: dict = field(default_factory=dict)
    grid: dict = field(default_factory=dict)
    random: dict = field(default_factory=dict)
    seeds: int = 1

    @classmethod
    def from_dict(cls, d: dict) -> SweepDesign:
        if not isinstance(d, dict):
            raise ValueError(f"a sweep design is a table, got {d!r}")
        unknown = sorted(set(d) - {f.name for f in dataclasses.fields(cls)})
        if unknown:
            raise ValueError(f"unknown sweep key(s) {unknown}; valid keys: base, grid, random, seeds")
        design = cls(**{k: copy.deepcopy(v) for k, v in d.items()})
        design.validate_shape()
        return design

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    def digest(self) -> str:
        """SHA-256 of the design (canonical JSON): a resumed sweep must have the same."""
        # key order matters: it is the trial order
        return hashlib.sha256(json.dumps(self.to_dict(), default=repr).encode()).hexdigest()

    # ---- checks --------------------------------------------------------------------------------------------
    def validate_shape(self) -> None:
        """Types and names of every key (ValueError naming the first bad one); no scenario is built."""
        if not isinstance(self.base, dict):
            raise ValueError(f"sweep base must be a table of Scenario keys, got {self.base!r}")
        if not isinstance(self.seeds, int) or isinstance(self.seeds, bool) or self.seeds < 1:
            raise ValueError(f"sweep seeds must be a positive integer, got {self.seeds!r}")
        if not isinstance(self.grid, dict):
            raise ValueError(f"sweep grid must be a table of axis = [values], got {self.grid!r}")
        for key, vals in self.grid.items():
            check_axis(key)
            if not isinstance(vals, list) or not vals:
                raise ValueError(f"grid axis {key!r} needs a non-empty list of values, got {vals!r}")
            for v in vals:
                self._check_value(key, v)
        if not isinstance(self.random, dict):
            raise ValueError(f"sweep random must be a table, got {self.random!r}")
        if self.random:
            n, seed = self.random.get("n"), self.random.get("seed", 0)
            if not isinstance(n, int) or isinstance(n, bool) or n < 1:
                raise ValueError(f"random design needs n = a positive integer, got {n!r}")
            if not isinstance(seed, int) or isinstance(seed, bool) or seed < 0:
                raise ValueError(f"random design seed must be a non-negative integer, got {seed!r}")
            axes = {k: v for k, v in self.random.items() if k not in ("n", "seed")}
            if not axes:
                raise ValueError("random design has no axis")
            for key, dist in axes.items():
                check_axis(key)
                if key in self.grid:
                    raise ValueError(f"axis {key!r} is both in the grid and in the random design")
                self._check_distribution(key, dist)
        if self.n_trials() > MAX_TRIALS:
            raise ValueError(f"sweep has {self.n_trials()} trials, more than {MAX_TRIALS}")

    @staticmethod
    def _check_value(key: str, v) -> None:
        if isinstance(v, float) and not math.isfinite(v):
            raise ValueError(f"axis {key!r}: value {v!r} is not finite")
        if not isinstance(v, (int, float, str, bool)):
            raise ValueError(f"axis {key!r}: values must be numbers, strings or booleans, got {v!r}")

    def _check_distribution(self, key: str, dist) -> None:
        if not isinstance(dist, dict) or len(dist) != 1 or next(iter(dist)) not in DISTRIBUTIONS:
            raise ValueError(f"random axis {key!r} needs one of {{uniform = [lo, hi]}}, {{log_uniform = [lo, hi]}}, "
                             f"{{int = [lo, hi]}} or {{choice = [values]}}, got {dist!r}")
        kind, arg = next(iter(dist.items()))
        if kind == "choice":
            if not isinstance(arg, list) or not arg:
                raise ValueError(f"random axis {key!r}: choice needs a non-empty list, got {arg!r}")
            for v in arg:
                self._check_value(key, v)
            return
        if not (isinstance(arg, list) and len(arg) == 2 and all(_is_number(a) for a in arg) and arg[0] <= arg[1]):
            raise ValueError(f"random axis {key!r}: {kind} needs [lo, hi] with lo <= hi, got {arg!r}")
        if kind == "log_uniform" and arg[0] <= 0:
            raise ValueError(f"random axis {key!r}: log_uniform needs lo > 0, got {arg!r}")
        if kind == "int" and not all(isinstance(a, int) for a in arg):
            raise ValueError(f"random axis {key!r}: int needs integer bounds, got {arg!r}")

    # ---- trials --------------------------------------------------------------------------------------------
    def axes(self) -> list[str]:
        """The varied keys, in row order: grid, random, then ``seed`` if several seeds."""
        keys = list(self.grid) + [k for k in self.random if k not in ("n", "seed")]
        return keys + (["seed"] if self.seeds > 1 and "seed" not in keys else [])

    def n_points(self) -> int:
        g = math.prod(len(v) for v in self.grid.values()) if self.grid else 1
        return g * (int(self.random.get("n", 1)) if self.random else 1)

    def n_trials(self) -> int:
        return self.n_points() * self.seeds

    def _random_points(self) -> list[dict]:
        if not self.random:
            return [{}]
        rng = np.random.default_rng(int(self.random.get("seed", 0)))
        n = int(self.random["n"])
        cols = {}
        for key, dist in self.random.items():
            if key in ("n", "seed"):
                continue
            kind, arg = next(iter(dist.items()))
            if kind == "uniform":
                cols[key] = [float(v) for v in rng.uniform(arg[0], arg[1], n)]
            elif kind == "log_uniform":
                cols[key] = [float(v) for v in np.exp(rng.uniform(math.log(arg[0]), math.log(arg[1]), n))]
            elif kind == "int":
                cols[key] = [int(v) for v in rng.integers(arg[0], arg[1] + 1, n)]
            else:
                cols[key] = [arg[int(i)] for i in rng.integers(0, len(arg), n)]
        return [{k: cols[k][i] for k in cols} for i in range(n)]

    def trials(self) -> list[dict]:
        """Every trial's inputs (axis -> value), in trial order; ``seed`` is set when there are several seeds."""
        grid = [dict(zip(self.grid, combo)) for combo in itertools.product(*self.grid.values())] if self.grid else [{}]
        base_seed = int(self.base.get("seed", 0)) if isinstance(self.base.get("seed", 0), int) else 0
        out = []
        for g in grid:
            for r in self._random_points():
                for j in range(self.seeds):
                    inputs = {**g, **r}
                    if self.seeds > 1:
                        inputs["seed"] = int(inputs.get("seed", base_seed)) + j
                    out.append(inputs)
        return out

    def check_scenarios(self, trials: list[dict] | None = None, limit: int = 64) -> None:
        """Build (``Scenario.build``, nothing simulated) the first trial and the trials at each axis' extremes
        and values: ValueError naming the trial and the setting at fault."""
        trials = self.trials() if trials is None else trials
        picks = {0}
        for key in self.axes():
            vals: list[Any] = [t.get(key) for t in trials]
            nums = [i for i, v in enumerate(vals) if _is_number(v)]
            if nums:
                picks.add(min(nums, key=lambda i: vals[i]))
                picks.add(max(nums, key=lambda i: vals[i]))
            firsts: dict = {}
            for i, v in enumerate(vals):
                if not _is_number(v):
                    firsts.setdefault(repr(v), i)
            picks.update(firsts.values())
        for i in sorted(picks)[:limit]:
            try:
                scenario_for(self.base, trials[i]).build()
            except ValueError as exc:
                raise ValueError(f"sweep trial {i} {trials[i]}: {exc}") from None


def scenario_for(base: dict, inputs: dict) -> Scenario:
    """The Scenario of one trial: ``base`` with the axis values ``inputs`` applied (ValueError for bad ones)."""
    d = copy.deepcopy(base)
    for t in TABLE_AXES:
        d.setdefault(t, {})
    mismatch, start = {}, {}
    for key, value in inputs.items():
        check_axis(key)
        head, _, tail = key.partition(".")
        if not tail:
            d[key] = value
        elif head == "mismatch":
            mismatch[tail] = value
        elif head == "start":
            start[tail] = value
        else:
            d[head] = {**d.get(head, {}), tail: value}
    label = d.get("controller", "backstepping")
    if not isinstance(label, str):
        raise ValueError(f"controller must be a name, got {label!r}")
    kind, preset = resolve_controller(label)
    d["controller"] = kind
    d["gains"] = {**preset, **d["gains"]}
    if mismatch:
        params, plant_params = mismatch_params(mismatch, str(d.get("plant", "resolved")))
        d["params"] = {**d["params"], **params}
        d["plant_params"] = {**d["plant_params"], **plant_params}
    d.setdefault("title", f"{label} / {d.get('trajectory', 'line')}")
    sc = Scenario.from_dict(d)
    if start:
        sc.x0 = start_state(sc, start)
    return sc


def start_state(sc: Scenario, start: dict) -> list[float]:
    """x0 at ``start`` = {along, lateral (m), heading_deg} relative to the path start and path heading, at rest."""
    for k, v in start.items():
        if not _is_number(v):
            raise ValueError(f"start.{k} must be a finite number, got {v!r}")
    ref = sc.build_trajectory().jet(0.0)
    h = math.atan2(ref[5], ref[1])
    a, b = float(start.get("along", 0.0)), float(start.get("lateral", 0.0))
    dpsi = math.radians(float(start.get("heading_deg", 0.0)))
    return [ref[0] + a * math.cos(h) - b * math.sin(h), ref[4] + a * math.sin(h) + b * math.cos(h), h + dpsi,
            0.0, 0.0, 0.0]
