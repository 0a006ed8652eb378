"""What the real fish does that the controller's model does not know: sensing, water current, actuation.

A ``Perturbation`` (the ``perturbation`` table of a ``Scenario``) describes everything between the plant and
the controller that the paper's simulations take as perfect. All defaults: none (the loop of the paper).
Model mismatch is not here: it is ``Scenario.plant_params`` (``mismatch_params`` turns relative errors into
them).

* sensing (runtime/sensing.py): pose measurements with Gaussian noise (``position_noise`` m per coordinate,
  ``heading_noise_deg``), taken ``samples_per_hold`` times per hold (0: at every plant sub-step); velocities
  the true beat mean (``velocity = "true"``) or differentiated from the measured poses
  (``"differentiated"``); the controller sees the estimate ``sensor_delay`` holds late;
* water current (``CurrentResolvedPlant``): uniform in space, ``current_speed`` m/s towards
  ``current_heading_deg`` (frame {I}); with ``current_period`` > 0 s its direction turns once per period
  (a slowly varying current of constant speed); it enters the resolved plant's kinematics (generated
  ``resolved_beat_current``, derivation/resolved_model.py ``resolved_dynamics_in_current``);
* actuation (``ActuatedPlant``): the actuator's real tail limits ``alpha_a_max_deg``, ``alpha0_max_deg``
  (tighter than the ``TailLimits`` the controller believes) and ``actuation_delay`` holds of delay (the tail is
  straight before the first delayed command arrives). A tail-beat frequency off is ``plant_params.omega_a``.

Units: SI, angles in degrees where the name says so.
"""

from __future__ import annotations

import dataclasses
import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from robofish import generated as G

from .plants import N_SUB_BEAT, ResolvedPlant, Segment

VELOCITY_SOURCES = ("true", "differentiated")


def _number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


@dataclass(frozen=True)
class Perturbation:
    """Sensing, current and actuation perturbations of one run (defaults: none)."""

    position_noise: float = 0.0  # m, sigma of each measured position coordinate
    heading_noise_deg: float = 0.0  # deg, sigma of the measured heading
    velocity: str = "true"  # "true" (beat mean of the plant's velocities) or "differentiated" (from measured poses)
    sensor_delay: int = 0  # holds of measurement delay
    # pose measurements per hold, evenly spaced, the last at the hold's end (0: every sub-step)
    samples_per_hold: int = 0
    noise_seed: int = -1  # seed of the measurement noise (-1: the scenario's seed)
    current_speed: float = 0.0  # m/s
    current_heading_deg: float = 0.0  # deg, direction the water flows to, in {I}
    current_period: float = 0.0  # s; > 0: the direction turns by 360 deg per period
    alpha_a_max_deg: float = 0.0  # the actuator's real amplitude limit (0: as the controller believes)
    alpha0_max_deg: float = 0.0  # the actuator's real |alpha_0| limit (0: as the controller believes)
    actuation_delay: int = 0  # holds

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if f.name == "velocity":
                if v not in VELOCITY_SOURCES:
                    raise ValueError(f"perturbation velocity must be one of {VELOCITY_SOURCES}, got {v!r}")
            elif f.type == "int":
                if not isinstance(v, int) or isinstance(v, bool):
                    raise ValueError(f"perturbation {f.name} must be an integer, got {v!r}")
            elif not _number(v):
                raise ValueError(f"perturbation {f.name} must be a finite number, got {v!r}")
        for name in ("position_noise", "heading_noise_deg", "current_speed", "current_period", "alpha_a_max_deg",
                     "alpha0_max_deg", "sensor_delay", "samples_per_hold", "actuation_delay"):
            if getattr(self, name) < 0:
                raise ValueError(f"perturbation {name} must be >= 0, got {getattr(self, name)!r}")
        if self.noise_seed < -1:
            raise ValueError("perturbation noise_seed must be >= 0 (or -1: the scenario's seed), "
                             f"got {self.noise_seed}")
        if self.alpha_a_max_deg > 90 or self.alpha0_max_deg > 90:
            raise ValueError("perturbation actuator limits must be <= 90 deg")
        for name in ("sensor_delay", "actuation_delay"):
            if getattr(self, name) > 100:
                raise ValueError(f"perturbation {name} must be <= 100 holds, got {getattr(self, name)}")
        if self.current_speed > 1.0:
            raise ValueError(f"perturbation current_speed must be <= 1 m/s, got {self.current_speed}")

    @property
    def senses(self) -> bool:
        """True if the sensing differs from the paper's (exact beat means, no delay)."""
        return bool(self.position_noise or self.heading_noise_deg or self.velocity != "true" or self.sensor_delay
                    or self.samples_per_hold)

    @property
    def has_current(self) -> bool:
        return self.current_speed > 0

    @property
    def actuates(self) -> bool:
        return bool(self.alpha_a_max_deg or self.alpha0_max_deg or self.actuation_delay)


# --- model mismatch --------------------------------------------------------------------------------------
# Table I's parameters. K_f and K_m are fitted coefficients of the averaged (controller) model that the resolved
# plant does not contain (it computes the tail force from Lighthill's theory): their mismatch is applied to the
# controller's model instead, as K_ctrl = K / (1 + delta), so that the plant's effective coefficient is (1 + delta)
# times the one the controller believes, as for every other parameter.
TABLE_I = ("m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m")
CONTROLLER_SIDE = ("K_f", "K_m")


def mismatch_params(errors: dict[str, float], plant: str = "resolved") -> tuple[dict[str, float], dict[str, float]]:
    """(params, plant_params) overrides for relative errors ``errors`` (name -> delta, plant = (1 + delta) x model).

    On a plant without K_f/K_m (the resolved ones) their error goes to the controller's ``params`` (K / (1 + delta));
    the averaged plant takes every error itself."""
    base = dict(zip(G.PARAM_NAMES, G.DEFAULT_PARAMS))
    params, plant_params = {}, {}
    for name, delta in errors.items():
        if name not in base:
            raise ValueError(f"mismatch: unknown parameter {name!r}; valid names: {list(G.PARAM_NAMES)}")
        if not _number(delta) or not -0.9 <= delta <= 10:
            raise ValueError(f"mismatch of {name} must be a fraction in [-0.9, 10], got {delta!r}")
        if name in CONTROLLER_SIDE and plant.startswith("resolved"):
            params[name] = base[name] / (1 + delta)
        else:
            plant_params[name] = base[name] * (1 + delta)
    return params, plant_params


# --- water current ---------------------------------------------------------------------------------------
@dataclass(frozen=True)
class UniformCurrent:
    """w(t) = speed (cos theta(t), sin theta(t)), theta(t) = heading + 2 pi t / period (period 0: constant), m/s."""

    speed: float
    heading: float  # rad
    period: float = 0.0  # s

    def velocity(self, t: float) -> np.ndarray:
        th = self.heading + (2 * math.pi * t / self.period if self.period > 0 else 0.0)
        return self.speed * np.array([math.cos(th), math.sin(th)])


class CurrentResolvedPlant(ResolvedPlant):
    """The default resolved plant (``added_mass``) in a uniform water current (generated ``resolved_beat_current``).

    Over each beat the current is the linear interpolation of w(t) between the beat's ends: exact for a constant
    current; for the turning one the chord is short of the arc, by at most (2 pi T_b / period)^2 / 8 of the
    speed (0.06 % at the study's 100 s period, 0.14 % at 40 s; tests/test_robustness_perturbations.py)."""

    def __init__(self, p: np.ndarray, current: UniformCurrent) -> None:
        super().__init__(p)
        self.current = current
        self._beat_w = G.resolved_beat_current.clone().fast
        self._cur = np.zeros(4)

    def _one_beat(self, x: np.ndarray, t0: float, tail: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        w0, w1 = self.current.velocity(t0), self.current.velocity(t0 + self.t_beat)
        self._cur[:2], self._cur[2:] = w0, (w1 - w0) / self.t_beat
        _, x_sub, x_mean = self._beat_w(x, np.float64(t0), tail, self.p, self._cur)
        return x_sub.copy(), x_mean.copy()


# --- actuation -------------------------------------------------------------------------------------------
class ActuatedPlant:
    """A plant behind an actuator the controller does not know: real tail limits and a delay of whole holds.

    ``advance`` applies the command of ``delay`` holds ago (a straight tail before the first one), clipped to the
    actuator's limits; u is recomputed from the clipped tail by eqs. 22-23 (generated ``tail_map``). Every other
    attribute is the wrapped plant's."""

    def __init__(self, plant, alpha_a_max: float | None, alpha0_max: float | None, delay: int = 0) -> None:
        self.plant = plant
        self.alpha_a_max = alpha_a_max  # rad
        self.alpha0_max = alpha0_max  # rad
        self.delay = int(delay)
        self._queue: deque = deque()
        self._map = G.tail_map.clone().fast
        self._t_last = math.inf

    def __getattr__(self, name: str):
        return getattr(self.plant, name)

    def applied(self, tail: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The tail the actuator realises for the command ``tail`` (clipped) and its u (eqs. 22-23)."""
        a0, aa = float(tail[0]), float(tail[1])
        if self.alpha_a_max is not None:
            aa = min(aa, self.alpha_a_max)
        if self.alpha0_max is not None:
            a0 = min(max(a0, -self.alpha0_max), self.alpha0_max)
        real = np.array([a0, aa])
        return real, self._map(real)[0].copy()

    def advance(self, x: np.ndarray, t: float, tail: np.ndarray, u: np.ndarray, period: float) -> Segment:
        if t < self._t_last:  # a new run (the loop starts at t = 0): empty the delay line
            self._queue.clear()
        self._t_last = t
        self._queue.append(np.array(tail, dtype=float))
        cmd = self._queue.popleft() if len(self._queue) > self.delay else np.zeros(2)
        real, u_real = self.applied(cmd)
        return self.plant.advance(x, t, real, u_real, period)


def build_plant(plant, pert: Perturbation, p_plant: np.ndarray, plant_name: str, n_sub: int | None):
    """``plant`` with the current and the actuator of ``pert`` (ValueError where a plant cannot take them)."""
    if pert.has_current:
        if plant_name != "resolved" or (n_sub not in (None, N_SUB_BEAT)):
            raise ValueError(f"a water current is modelled on the resolved plant with {N_SUB_BEAT} RK4 steps per beat "
                             f"(generated resolved_beat_current), not on plant {plant_name!r} (n_sub {n_sub})")
        plant = CurrentResolvedPlant(p_plant, UniformCurrent(pert.current_speed, math.radians(pert.current_heading_deg),
                                                             pert.current_period))
    if pert.actuates:
        plant = ActuatedPlant(plant, math.radians(pert.alpha_a_max_deg) if pert.alpha_a_max_deg else None,
                              math.radians(pert.alpha0_max_deg) if pert.alpha0_max_deg else None, pert.actuation_delay)
    return plant
