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
import numbers
from dataclasses import dataclass, field

import numpy as np

from robofish import generated as G

from . import trajectories as trj
from .actuation import TailLimits
from .control import Controller
from .estimator import StateEstimator, resolve_mode
from .loop import DivergenceLimits, check_budget, simulate
from .perturbations import Perturbation, build_plant
from .pi_controller import PIController, PIGains
from .plants import make_plant
from .result import Result

CONTROLLERS = ("backstepping", "backstepping_integral", "pi", "nmpc")
PLANTS = ("resolved", "resolved_tip", "averaged")

# Named controller set-ups: label -> (a CONTROLLERS kind, default options under the user's gains). Labels are
# accepted wherever a controller is named (Scenario.controller, simulate --controller, the study), as is every
# kind of CONTROLLERS itself. "pi_tail" is a sensitivity check of the PI structure (channels drive the tail
# parameters directly, LOS path guidance), not part of the paper's study; "backstepping_integral" is the derived
# variant (docs/derivation.md); the "_governed"/"_ungoverned" labels switch the desired-surge governor.
CONTROLLER_PRESETS: dict[str, tuple[str, dict]] = {
    "backstepping": ("backstepping", {}),
    "backstepping_integral": ("backstepping_integral", {}),
    "pi": ("pi", {}),
    "pi_tail": ("pi", {"outputs": "tail", "guidance": "path", "lookahead": 0.2}),
    "backstepping_governed": ("backstepping", {"governor": True}),
    "backstepping_integral_ungoverned": ("backstepping_integral", {"governor": False}),
    # NMPC baseline (runtime/nmpc.py, docs/nmpc.md): real-time iteration (default), full solves, generated C
    "nmpc": ("nmpc", {}),
    "nmpc_ipopt": ("nmpc", {"solver": "ipopt"}),
    "nmpc_fatrop": ("nmpc", {"solver": "fatrop"}),
    "nmpc_sqp": ("nmpc", {"solver": "sqp"}),
    "nmpc_no_observer": ("nmpc", {"disturbance_gain": 0.0}),
    "nmpc_c": ("nmpc", {"backend": "c", "qpsol": "qrqp"}),
}


def controller_names() -> tuple[str, ...]:
    """Every name a controller may be given by: the kinds, then the further preset labels."""
    return CONTROLLERS + tuple(n for n in CONTROLLER_PRESETS if n not in CONTROLLERS)


def resolve_controller(name: str) -> tuple[str, dict]:
    """(kind, default options) of a controller name; ValueError listing the names for an unknown one."""
    if name in CONTROLLER_PRESETS:
        kind, options = CONTROLLER_PRESETS[name]
        return kind, dict(options)
    if name in CONTROLLERS:
        return name, {}
    raise ValueError(f"unknown controller {name!r}; expected one of {controller_names()}")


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
            if not _is_number(v) or not math.isfinite(v):
                raise ValueError(f"initial-condition spec {k} must be a finite number, got {v!r}")
        if self.along_min > self.along_max:
            raise ValueError(f"initial-condition spec: need along_min <= along_max, got {self.along_min} > "
                             f"{self.along_max}")
        for k in ("lateral", "heading_deg"):
            if getattr(self, k) < 0:
                raise ValueError(f"initial-condition spec {k} must be >= 0, got {getattr(self, k)!r}")


def _is_number(v) -> bool:
    return isinstance(v, numbers.Real) and not isinstance(v, (bool, np.bool_))


def _options(cls, d, what: str):
    """``cls(**d)`` for a dataclass of options, with ValueErrors naming unknown keys."""
    if not isinstance(d, dict):
        raise ValueError(f"{what} must be a table of options, got {d!r}")
    unknown = sorted(set(d) - {f.name for f in dataclasses.fields(cls)})
    if unknown:
        raise ValueError(f"unknown {what} key(s) {unknown}; valid keys: {[f.name for f in dataclasses.fields(cls)]}")
    return cls(**d)


def _check_start(x0: np.ndarray, ref0: np.ndarray, lim: DivergenceLimits, spec: InitialConditionSpec | None) -> None:
    """A start already beyond the divergence limits is a setting error: of ``x0``, or of the initial-condition
    ``spec`` it was drawn from (then its farthest start counts, whatever the seed)."""
    if spec is not None:
        far = math.hypot(max(abs(spec.along_min), abs(spec.along_max)), spec.lateral)
        if not far <= lim.max_position_error:
            raise ValueError(f"initial-condition spec {spec}: starts up to {far:.4g} m from the path start, beyond the "
                             f"divergence limit {lim.max_position_error:g} m")
        return
    err = float(np.hypot(x0[0] - ref0[0], x0[1] - ref0[4]))
    for value, bound, what in ((err, lim.max_position_error, "m from the reference point"),
                               (float(np.hypot(x0[3], x0[4])), lim.max_speed, "m/s speed"),
                               (abs(float(x0[5])), lim.max_yaw_rate, "rad/s yaw rate")):
        if not value <= bound:
            raise ValueError(f"x0: the start {x0.tolist()} has {value:.4g} {what}, beyond the divergence limit "
                             f"{bound:g}")


def random_initial_condition(trajectory: trj.Trajectory, seed: int,
                             spec: InitialConditionSpec = InitialConditionSpec()) -> np.ndarray:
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
    for k, v in overrides.items():
        if not _is_number(v):
            raise ValueError(f"invalid {what}: '{k}' must be a number, got {v!r}")
    try:
        return np.asarray(maker(**{k: float(v) for k, v in overrides.items()}), dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"invalid {what}: {exc}") from exc


@dataclass
class Scenario:
    """One closed-loop run. Units: SI, angles of ``x0`` in rad; tail limits in degrees."""

    trajectory: str | trj.Trajectory = "line"
    trajectory_options: dict = field(default_factory=dict)
    controller: str = "backstepping"  # a name of controller_names(): a CONTROLLERS kind or a CONTROLLER_PRESETS label
    plant: str = "resolved"
    # backstepping*: backstepping.build_backstepping options; pi: PIGains fields; nmpc: NMPCOptions fields
    gains: dict = field(default_factory=dict)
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
    perturbation: dict = field(default_factory=dict)  # perturbations.Perturbation fields: sensing, current, actuation

    def build_trajectory(self) -> trj.Trajectory:
        if isinstance(self.trajectory, trj.Trajectory):
            return self.trajectory
        if not isinstance(self.trajectory, str):
            raise ValueError(f"trajectory must be a name or a Trajectory, got {type(self.trajectory).__name__}")
        return trj.make(self.trajectory, **self.trajectory_options)

    def validate(self) -> None:
        """Raise ValueError naming the first invalid field."""
        if not isinstance(self.controller, str):
            raise ValueError(f"controller must be a name, one of {controller_names()}, got {self.controller!r}")
        kind, preset = resolve_controller(self.controller)
        if self.plant not in PLANTS:
            raise ValueError(f"unknown plant {self.plant!r}; expected one of {PLANTS}")
        for name in ("duration", "t_s"):
            val = getattr(self, name)
            if not _is_number(val) or not math.isfinite(val) or val <= 0:
                raise ValueError(f"{name} must be a positive number of seconds, got {val!r}")
        for name in ("gains", "params", "plant_params", "trajectory_options", "limits", "initial", "perturbation"):
            val = getattr(self, name)
            if not isinstance(val, dict) or not all(isinstance(k, str) for k in val):
                raise ValueError(f"{name} must be a table of NAME = value, got {val!r}")
        if not isinstance(self.seed, int) or isinstance(self.seed, bool) or self.seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {self.seed!r}")
        resolve_mode(self.estimator, self.plant)
        if self.n_sub is not None and (not isinstance(self.n_sub, int) or isinstance(self.n_sub, bool)
                                       or self.n_sub < 1):
            raise ValueError(f"n_sub must be a positive integer (RK4 steps), got {self.n_sub!r}")
        if self.x0 is not None:
            x0 = np.asarray(self.x0, dtype=float)
            if x0.shape != (6,) or not np.all(np.isfinite(x0)):
                raise ValueError(f"x0 must be 6 finite numbers [X, Y, psi, V_cx, V_cy, omega_z], got {self.x0!r}")
        _options(TailLimits, self.limits, "tail limits")
        _options(InitialConditionSpec, self.initial, "initial-condition")
        _options(Perturbation, self.perturbation, "perturbation")
        if kind == "pi":
            _options(PIGains, {**preset, **self.gains}, "PI gain")
        if kind == "nmpc":
            from .nmpc import NMPCOptions

            NMPCOptions.from_dict({**preset, **self.gains})

    def to_dict(self) -> dict:
        d = dataclasses.asdict(self)
        if isinstance(self.trajectory, trj.Trajectory):
            d["trajectory"] = self.trajectory.name
            d["trajectory_options"] = dict(self.trajectory.params)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> Scenario:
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

        ``make_controller(p, k, limits, law=..., ki=..., ref_at_estimate_time=..., governor=...)`` (the backstepping
        controllers; the signature of ``BacksteppingController``) replaces the host ``BacksteppingController``, e.g.
        by a processor-in-the-loop controller (runtime/pil.py ``CApiController``) fed with the same parameters,
        gains, limits, law, integral gains and governor settings as the scenario's controller.
        """
        plant, ctrl, traj, x0, est, config = self.build(make_controller)
        return simulate(plant, ctrl, traj, x0, self.duration, self.t_s, est, divergence, progress=progress,
                        config=config)

    def build(self, make_controller=None) -> tuple:
        """(plant, controller, trajectory, x0, estimator, config) of ``run``, nothing simulated: raises
        ValueError naming the first invalid setting (incl. a hold period the controller rejects and a start
        outside the default divergence limits), or stating the estimate of a run over the budget."""
        self.validate()
        kind, preset = resolve_controller(self.controller)
        options = {**preset, **self.gains}
        if make_controller is not None and not kind.startswith("backstepping"):
            raise ValueError(f"make_controller replaces a backstepping controller, not {self.controller!r}")
        traj = self.build_trajectory()
        traj.check(self.duration)
        p = _vector(G.make_params, G.PARAM_NAMES, self.params, "model parameter(s)")
        limits = TailLimits(**self.limits)
        p_plant = (_vector(G.make_params, G.PARAM_NAMES, {**self.params, **self.plant_params},
                           "plant parameter(s)") if self.plant_params else p)
        pert = Perturbation(**self.perturbation)
        plant = build_plant(make_plant(self.plant, p_plant, self.n_sub), pert, p_plant, self.plant, self.n_sub)
        mode = resolve_mode(self.estimator, self.plant)
        if mode == "ekf" or pert.senses:
            from .sensing import make_estimator

            est = make_estimator(mode, pert, self.seed, p)
        else:
            est = StateEstimator(mode)
        ctrl: Controller
        if kind == "nmpc":
            from .nmpc import build_nmpc

            lag = est.lag(plant, plant.hold_period(self.t_s))  # how old the estimate is at an update (s)
            ctrl, gains_rec = build_nmpc(p, traj, options, limits, lag)
        elif kind.startswith("backstepping"):
            from .backstepping import build_backstepping

            bs, gains_rec = build_backstepping(kind, p, options, limits)
            ctrl = bs if make_controller is None else make_controller(
                p, bs.k, limits, law=bs.law, ki=bs.ki, ref_at_estimate_time=bs.ref_at_estimate_time,
                governor=bs.governor)
        else:
            g = PIGains(**options)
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
            perturbation_used=dataclasses.asdict(pert),
            title=self.title or f"{self.controller} / {traj.name} / {self.plant}",
        )
        configure = getattr(ctrl, "configure", None)  # controllers that validate their hold period
        if configure is not None:
            try:
                configure(config["hold_period"])
            except ValueError as exc:
                detail = getattr(plant, "work_detail", None)
                why = f" = {detail(self.t_s)}" if detail is not None else ""
                raise ValueError(f"t_s = {self.t_s:g} s (hold period {config['hold_period']:.4g} s{why}): "
                                 f"{exc}") from None
        _check_start(x0, traj.jet(0.0), DivergenceLimits(),
                     None if self.x0 is not None else InitialConditionSpec(**self.initial))
        check_budget(plant, self.duration, self.t_s)
        return plant, ctrl, traj, x0, est, config
