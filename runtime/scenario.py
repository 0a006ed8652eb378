"""Notebook API: describe a closed-loop run as a ``Scenario``, ``run()`` it, get a ``Result``.

>>> from robofish.runtime.scenario import Scenario
>>> res = Scenario(trajectory="circle", controller="backstepping", plant="resolved", duration=60).run()
>>> res.metrics(), res.plot()

Initial condition: ``x0`` (6 numbers) or, if ``None``, drawn from ``seed`` by ``random_initial_condition``
(the distribution of the paper-study trials, documented there and in docs/runtime.md).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np

from robofish import generated as G

from . import trajectories as trj
from .actuation import TailLimits
from .estimator import StateEstimator, resolve_mode
from .loop import DivergenceLimits, simulate
from .pi_controller import PIController, PIGains
from .plants import make_plant
from .result import Result

CONTROLLERS = ("backstepping", "backstepping_integral", "pi", "nmpc")
PLANTS = ("resolved", "resolved_tip", "averaged")


@dataclass(frozen=True)
class InitialConditionSpec:
    """Random start relative to the path start P_r(0) and path heading psi_bar_r(0); fish at rest.

    along ~ U[along_min, along_max] m (negative = behind the path start), lateral ~ U[-lateral, lateral] m,
    heading offset ~ U[-heading_deg, heading_deg] deg; V_cx = V_cy = omega_z = 0.
    """

    along_min: float = -0.15
    along_max: float = 0.0
    lateral: float = 0.15
    heading_deg: float = 60.0

    def __post_init__(self) -> None:
        for k, v in dataclasses.asdict(self).items():
            if not math.isfinite(v):
                raise ValueError(f"initial-condition spec {k} must be finite, got {v!r}")
        if self.along_min > self.along_max or self.lateral < 0 or self.heading_deg < 0:
            raise ValueError("initial-condition spec: need along_min <= along_max, lateral >= 0, heading_deg >= 0")


def random_initial_condition(trajectory: trj.Trajectory, seed: int, spec: InitialConditionSpec = InitialConditionSpec()) -> np.ndarray:
    """x0 drawn from ``spec`` with ``numpy.random.default_rng(seed)``."""
    rng = np.random.default_rng(seed)
    ref = trajectory.jet(0.0)
    h = math.atan2(ref[5], ref[1])
    a = rng.uniform(spec.along_min, spec.along_max)
    b = rng.uniform(-spec.lateral, spec.lateral)
    dpsi = math.radians(rng.uniform(-spec.heading_deg, spec.heading_deg))
    X = ref[0] + a * math.cos(h) - b * math.sin(h)
    Y = ref[4] + a * math.sin(h) + b * math.cos(h)
    return np.array([X, Y, h + dpsi, 0.0, 0.0, 0.0])


def _vector(maker, names, overrides: dict, what: str) -> np.ndarray:
    unknown = sorted(set(overrides) - set(names))
    if unknown:
        raise ValueError(f"unknown {what} {unknown}; valid names: {list(names)}")
    try:
        return np.asarray(maker(**{k: float(v) for k, v in overrides.items()}), dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"invalid {what}: {exc}") from exc


@dataclass
class Scenario:
    """One closed-loop run. Units: SI, angles of ``x0`` in rad; tail limits in degrees."""

    trajectory: str | trj.Trajectory = "line"
    trajectory_options: dict = field(default_factory=dict)
    controller: str = "backstepping"
    plant: str = "resolved"
    gains: dict = field(default_factory=dict)  # backstepping*: backstepping.build_backstepping options; pi: PIGains fields; nmpc: NMPCOptions fields
    params: dict = field(default_factory=dict)  # PARAM_NAMES overrides (plant and controller model)
    plant_params: dict = field(default_factory=dict)  # further overrides for the plant only (model mismatch)
    x0: list | None = None
    seed: int = 0
    duration: float = 120.0
    t_s: float = 0.66
    estimator: str = "auto"
    limits: dict = field(default_factory=dict)  # TailLimits fields (deg)
    initial: dict = field(default_factory=dict)  # InitialConditionSpec fields
    n_sub: int | None = None  # plant integration steps (None: plant default)
    title: str = ""

    def build_trajectory(self) -> trj.Trajectory:
        if isinstance(self.trajectory, trj.Trajectory):
            return self.trajectory
        if not isinstance(self.trajectory, str):
            raise ValueError(f"trajectory must be a name or a Trajectory, got {type(self.trajectory).__name__}")
        return trj.make(self.trajectory, **self.trajectory_options)

    def validate(self) -> None:
        """Raise ValueError naming the first invalid field."""
        if self.controller not in CONTROLLERS:
            raise ValueError(f"unknown controller {self.controller!r}; expected one of {CONTROLLERS}")
        if self.plant not in PLANTS:
            raise ValueError(f"unknown plant {self.plant!r}; expected one of {PLANTS}")
        for name in ("duration", "t_s"):
            val = getattr(self, name)
            if not isinstance(val, (int, float)) or not math.isfinite(val) or val <= 0:
                raise ValueError(f"{name} must be a positive number of seconds, got {val!r}")
        if not isinstance(self.seed, int) or isinstance(self.seed, bool) or self.seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {self.seed!r}")
        resolve_mode(self.estimator, self.plant)
        if self.n_sub is not None and (not isinstance(self.n_sub, int) or isinstance(self.n_sub, bool) or self.n_sub < 1):
            raise ValueError(f"n_sub must be a positive integer (RK4 steps), got {self.n_sub!r}")
        if self.x0 is not None:
            x0 = np.asarray(self.x0, dtype=float)
            if x0.shape != (6,) or not np.all(np.isfinite(x0)):
                raise ValueError(f"x0 must be 6 finite numbers [X, Y, psi, V_cx, V_cy, omega_z], got {self.x0!r}")
        try:
            TailLimits(**self.limits)
            InitialConditionSpec(**self.initial)
            if self.controller == "pi":
                PIGains(**self.gains)
            if self.controller == "nmpc":
                from .nmpc import NMPCOptions

                NMPCOptions.from_dict(self.gains)
        except TypeError as exc:
            raise ValueError(f"unknown option: {exc}") from exc

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        if isinstance(self.trajectory, trj.Trajectory):
            d["trajectory"] = self.trajectory.name
            d["trajectory_options"] = dict(self.trajectory.params)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "Scenario":
        valid = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - valid)
        if unknown:
            raise ValueError(f"unknown scenario key(s) {unknown}; valid keys: {sorted(valid)}")
        s = cls(**d)
        s.validate()
        return s

    def run(self, progress: bool = False, divergence: DivergenceLimits = DivergenceLimits(),
            make_controller=None) -> Result:
        """Build plant, controller, trajectory and estimator and run the loop.

        ``make_controller(p, k, limits)`` (backstepping only) replaces the host ``BacksteppingController``, e.g. by
        a processor-in-the-loop controller (runtime/pil.py) fed with the same parameters, gains and limits.
        """
        self.validate()
        if make_controller is not None and self.controller != "backstepping":
            raise ValueError(f"make_controller replaces the backstepping controller, not {self.controller!r}")
        traj = self.build_trajectory()
        traj.check(self.duration)
        p = _vector(G.make_params, G.PARAM_NAMES, self.params, "model parameter(s)")
        limits = TailLimits(**self.limits)
        p_plant = (_vector(G.make_params, G.PARAM_NAMES, {**self.params, **self.plant_params},
                           "plant parameter(s)") if self.plant_params else p)
        plant = make_plant(self.plant, p_plant, self.n_sub)
        est = StateEstimator(resolve_mode(self.estimator, self.plant))
        if self.controller == "nmpc":
            from .nmpc import build_nmpc

            lag = est.lag(plant, plant.hold_period(self.t_s))  # how old the estimate is at an update (s)
            ctrl, gains_rec = build_nmpc(p, traj, dict(self.gains), limits, lag)
        elif self.controller.startswith("backstepping"):
            from .backstepping import build_backstepping

            ctrl, gains_rec = build_backstepping(self.controller, p, dict(self.gains), limits)
            if make_controller is not None:
                if ctrl.governor is not None or ctrl.ref_at_estimate_time:
                    raise ValueError("make_controller (e.g. PIL) runs the C API's law: the governor and "
                                     "ref_at_estimate_time options are not available there")
                ctrl = make_controller(p, ctrl.k, limits)
        else:
            g = PIGains(**self.gains)
            ctrl = PIController(p, g, limits)
            gains_rec = dataclasses.asdict(g)
        x0 = (np.asarray(self.x0, float) if self.x0 is not None
              else random_initial_condition(traj, self.seed, InitialConditionSpec(**self.initial)))
        config = self.to_dict()
        config.update(
            params_used=dict(zip(G.PARAM_NAMES, p.tolist())),
            plant_params_used=dict(zip(G.PARAM_NAMES, p_plant.tolist())),
            gains_used=gains_rec,
            x0_used=x0.tolist(),
            hold_period=plant.hold_period(self.t_s),
            estimator_used=est.mode,
            title=self.title or f"{self.controller} / {traj.name} / {self.plant}",
        )
        return simulate(plant, ctrl, traj, x0, self.duration, self.t_s, est, divergence, progress=progress,
                        config=config)
