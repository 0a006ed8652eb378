"""Plants of the sampled-data loop: the averaged model (design model) and the tail-beat-resolved model.

Both advance the state over one hold period with the generated explicit classical RK4 steps:

* ``AveragedPlant``: eqs. 2-13 with constant (u1, u2); at least ``n_sub`` RK4 steps ``averaged_rk4`` per hold
  period (default 8 per 0.66 s, h = 0.0825 s, at the study's speeds), more where the state is stiff (fast
  speeds or yaw rates: sub-stepping from a stability bound, see the class).
  Its ``x_mean_last_beat`` is the trapezoid mean over the hold period (x(t_k) and the n_sub sub-steps), the
  same rule as the resolved plant's beat mean.
* ``ResolvedPlant``: the tail-beat-resolved model (derivation/resolved_model.py, default variant
  ``added_mass``) driven by alpha(t) = alpha_0 + alpha_a sin(omega_a t) (eq. 1, t absolute). A hold period is
  a whole number of tail beats T_b = 2 pi / omega_a (0.6667 s at 1.5 Hz), so new tail parameters take effect
  at a beat boundary, where alpha = alpha_0 (the phase restarts at 0). Default: the generated
  ``resolved_beat`` (64 RK4 steps per beat, h = T_b/64 = 10.4 ms); ``n_sub != 64`` uses ``resolved_rk4``
  with h = T_b / n_sub (for the convergence check). ``variant="tip"`` (plant name ``resolved_tip``) drops the
  tail added-mass term (Lighthill tip force only); see docs/runtime.md for why ``added_mass`` is the default.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from robofish import generated as G

N_SUB_BEAT = 64  # RK4 steps per beat inside the generated resolved_beat


@dataclass(frozen=True)
class Segment:
    """Plant output over one hold period: end state, sub-step times (n,) and states (6, n), beat mean.

    ``t_mean`` is the time the beat mean describes: the middle of the averaging window (s); None means the
    window is the whole segment, whose middle is (t_start + t_sub[-1]) / 2 with t_start = t_sub[0] - step.
    """

    x_end: np.ndarray
    t_sub: np.ndarray
    x_sub: np.ndarray
    x_mean_last_beat: np.ndarray
    t_mean: float | None = None

    def mean_time(self) -> float:
        """Time at the middle of the beat-mean window (s)."""
        if self.t_mean is not None:
            return float(self.t_mean)
        h = self.t_sub[1] - self.t_sub[0] if self.t_sub.size > 1 else 0.0
        return float((self.t_sub[0] - h + self.t_sub[-1]) / 2)


def trapezoid_mean(x0: np.ndarray, xs: np.ndarray) -> np.ndarray:
    """Trapezoid-rule mean over equally spaced samples x0 = x(t_0) and xs[:, i] = x(t_0 + (i + 1) h)."""
    return (xs.sum(axis=1) - xs[:, -1] / 2 + x0 / 2) / xs.shape[1]


class AveragedPlant:
    """Averaged model (eqs. 2-13), constant u over the hold period, at least ``n_sub`` generated RK4 steps.

    Sub-stepping from a stability bound: a hold uses n = max(n_sub, ceil(period * rho / STIFFNESS_STEP))
    steps, rho the spectral radius of the velocity block of the generated ``averaged_dynamics_jacobian``
    (eqs. 2-4; the kinematic rows only add zero eigenvalues) at the start of the hold, and again with rho at
    its end if that is larger. Quadratic drag makes rho grow with the speed and yaw rate (1 /s at 2 cm/s,
    up to 220 /s at 2 m/s), so the fixed 8 steps (h = 82.5 ms) left RK4's stability region at accepted
    starts (docs/runtime.md, "Averaged plant step"). At the study's speeds n stays n_sub (results unchanged).
    """

    name = "averaged"
    STIFFNESS_STEP = 1.0  # max h * rho per RK4 step (stability region of RK4: |h lambda| < 2.78 on the real axis)
    MAX_STEPS_PER_HOLD = 4096  # beyond this the state is far outside any accepted limit: the hold is refused

    def __init__(self, p: np.ndarray, n_sub: int = 8) -> None:
        if int(n_sub) < 1:
            raise ValueError(f"averaged plant n_sub must be >= 1, got {n_sub}")
        self.p = np.ascontiguousarray(p, float)
        self.n_sub = int(n_sub)
        self._rk4 = G.averaged_rk4.clone().fast  # own buffers: plants may run in parallel threads
        self._jac = G.averaged_dynamics_jacobian.clone().fast

    def hold_period(self, t_s: float) -> float:
        """The averaged model has no beat phase: the hold period is t_s itself (s)."""
        return float(t_s)

    def mean_lag(self, period: float) -> float:
        """How far the middle of the segment-mean window lies before the segment's end (s)."""
        return float(period) / 2

    def steps_per_hold(self, t_s: float) -> int:
        """RK4 steps of one hold at the study's speeds (more where the state is stiff)."""
        return self.n_sub

    def steps_for(self, x: np.ndarray, u: np.ndarray, period: float) -> int:
        """RK4 steps for a hold of ``period`` s from ``x`` with ``u`` held: h * rho(x) <= STIFFNESS_STEP."""
        a, _ = self._jac(x, u, self.p)
        with np.errstate(all="ignore"):
            rho = float(np.max(np.abs(np.linalg.eigvals(a[3:, 3:])))) if np.all(np.isfinite(a)) else math.inf
        need = period * rho / self.STIFFNESS_STEP
        if not need <= self.MAX_STEPS_PER_HOLD:
            raise ValueError(f"averaged plant: the state (V = ({x[3]:.3g}, {x[4]:.3g}) m/s, "
                             f"omega_z = {x[5]:.3g} rad/s) "
                             f"needs {need:.3g} RK4 steps per hold (limit {self.MAX_STEPS_PER_HOLD})")
        return max(self.n_sub, int(math.ceil(need)))

    def _integrate(self, x: np.ndarray, u: np.ndarray, period: float, n: int) -> np.ndarray:
        h = period / n
        xs = np.empty((6, n))
        xk = x
        for i in range(n):
            (xk,) = self._rk4(xk, u, self.p, h)
            xs[:, i] = xk  # copies out of the generated buffer
            xk = xs[:, i]
        return xs

    def advance(self, x: np.ndarray, t: float, tail: np.ndarray, u: np.ndarray, period: float) -> Segment:
        xk = np.ascontiguousarray(x, float)
        u = np.ascontiguousarray(u, float)
        n = self.steps_for(xk, u, period)
        xs = self._integrate(xk, u, period, n)
        if np.all(np.isfinite(xs[:, -1])):
            n_end = self.steps_for(np.ascontiguousarray(xs[:, -1]), u, period)
            if n_end > n:  # stiffer at the end of the hold: redo it with the step the end needs
                n = n_end
                xs = self._integrate(xk, u, period, n)
        t_sub = t + (period / n) * np.arange(1, n + 1)
        return Segment(xs[:, -1].copy(), t_sub, xs, trapezoid_mean(np.asarray(x, float), xs))


class ResolvedPlant:
    """Tail-beat-resolved model; the hold period is rounded to whole beats (>= 1)."""

    VARIANTS = {"added_mass": "", "tip": "_tip"}  # variant -> suffix of the generated functions

    def __init__(self, p: np.ndarray, n_sub: int = N_SUB_BEAT, variant: str = "added_mass") -> None:
        if int(n_sub) < 4:
            raise ValueError(f"resolved plant n_sub (RK4 steps per beat) must be >= 4, got {n_sub}")
        if variant not in self.VARIANTS:
            raise ValueError(f"resolved plant variant must be one of {tuple(self.VARIANTS)}, got {variant!r}")
        self.variant = variant
        self.name = "resolved" if variant == "added_mass" else "resolved_tip"
        suffix = self.VARIANTS[variant]
        self._beat_name, self._rk4_name = f"resolved_beat{suffix}", f"resolved_rk4{suffix}"
        self.p = np.ascontiguousarray(p, float)
        self.n_sub = int(n_sub)
        self.omega_a = float(self.p[-1])
        self.t_beat = 2 * math.pi / self.omega_a

    # own buffers (clones, made on first use: the C loop never calls them): plants may run in parallel threads
    @functools.cached_property
    def _beat(self) -> Callable[..., tuple[np.ndarray, ...]]:
        return getattr(G, self._beat_name).clone().fast

    @functools.cached_property
    def _rk4(self) -> Callable[..., tuple[np.ndarray, ...]]:
        return getattr(G, self._rk4_name).clone().fast

    def beats_per_hold(self, t_s: float) -> int:
        return max(1, int(round(t_s / self.t_beat)))

    def hold_period(self, t_s: float) -> float:
        """t_s rounded to a whole number of beats (0.66 s -> one beat, 0.6667 s), s."""
        return self.beats_per_hold(t_s) * self.t_beat

    def steps_per_hold(self, t_s: float) -> int:
        """RK4 steps of one hold: beats per hold x steps per beat."""
        return self.beats_per_hold(t_s) * self.n_sub

    def work_detail(self, t_s: float) -> str:
        """Where the steps per hold come from (for the run-budget message)."""
        return (f"{self.beats_per_hold(t_s):.3g} tail beats of 2 pi/omega_a = {self.t_beat:.3g} s "
                f"(omega_a = {self.omega_a:.4g} rad/s) x {self.n_sub} RK4 steps per hold")

    def mean_lag(self, period: float) -> float:
        """How far the middle of the last beat (the beat mean's time) lies before the segment's end (s)."""
        return self.t_beat / 2

    def sub_step_offsets(self, period: float) -> np.ndarray:
        """The sub-step times of a hold from t, minus t (s): ``advance``'s t_sub = t + this (a fixed grid)."""
        nb = max(1, int(round(period / self.t_beat)))
        return self.t_beat / self.n_sub * np.arange(1, nb * self.n_sub + 1)

    def _one_beat(self, x: np.ndarray, t0: float, tail: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """States after each RK4 step (6, n_sub) and the beat mean (trapezoid over x(t0), x_sub)."""
        if self.n_sub == N_SUB_BEAT:
            _, x_sub, x_mean = self._beat(x, np.float64(t0), tail, self.p)
            return x_sub.copy(), x_mean.copy()  # copies: .fast returns its internal buffers
        h = self.t_beat / self.n_sub
        xs = np.empty((6, self.n_sub))
        xk = x
        for i in range(self.n_sub):
            (xk,) = self._rk4(xk, np.float64(t0 + i * h), np.float64(h), tail, self.p)
            xs[:, i] = xk
            xk = xs[:, i]
        return xs, trapezoid_mean(np.asarray(x, float), xs)

    def advance(self, x: np.ndarray, t: float, tail: np.ndarray, u: np.ndarray, period: float) -> Segment:
        nb = max(1, int(round(period / self.t_beat)))
        tail = np.ascontiguousarray(tail, float)
        xk = np.ascontiguousarray(x, float)
        chunks = []
        x_mean = xk
        for b in range(nb):
            xs, x_mean = self._one_beat(xk, t + b * self.t_beat, tail)
            chunks.append(xs)
            xk = np.ascontiguousarray(xs[:, -1])
        x_sub = chunks[0] if nb == 1 else np.concatenate(chunks, axis=1)
        t_sub = t + self.sub_step_offsets(period)
        return Segment(xk.copy(), t_sub, x_sub, x_mean, t + (nb - 0.5) * self.t_beat)


def make_plant(name: str, p: np.ndarray, n_sub: int | None = None):
    """Plant by name: ``resolved`` (default study plant), ``resolved_tip`` (no tail added mass) or ``averaged``."""
    if name in ("resolved", "resolved_tip"):
        return ResolvedPlant(p, N_SUB_BEAT if n_sub is None else n_sub, "added_mass" if name == "resolved" else "tip")
    if name == "averaged":
        return AveragedPlant(p, 8 if n_sub is None else n_sub)
    raise ValueError(f"unknown plant {name!r}; expected 'resolved', 'resolved_tip' or 'averaged'")
