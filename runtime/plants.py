"""Plants of the sampled-data loop: the averaged model (design model) and the tail-beat-resolved model.

Both advance the state over one hold period with the generated explicit classical RK4 steps:

* ``AveragedPlant``: eqs. 2-13 with constant (u1, u2); ``n_sub`` RK4 steps ``averaged_rk4`` per hold period
  (default 8 per 0.66 s, h = 0.0825 s; the averaged model is smooth and slow, time constants >= 0.5 s).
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

import math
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
    """Averaged model (eqs. 2-13), constant u over the hold period, ``n_sub`` generated RK4 steps."""

    name = "averaged"

    def __init__(self, p: np.ndarray, n_sub: int = 8) -> None:
        if int(n_sub) < 1:
            raise ValueError(f"averaged plant n_sub must be >= 1, got {n_sub}")
        self.p = np.ascontiguousarray(p, float)
        self.n_sub = int(n_sub)
        self._rk4 = G.averaged_rk4.fast

    def hold_period(self, t_s: float) -> float:
        """The averaged model has no beat phase: the hold period is t_s itself (s)."""
        return float(t_s)

    def mean_lag(self, period: float) -> float:
        """How far the middle of the segment-mean window lies before the segment's end (s)."""
        return float(period) / 2

    def advance(self, x: np.ndarray, t: float, tail: np.ndarray, u: np.ndarray, period: float) -> Segment:
        h = period / self.n_sub
        xs = np.empty((6, self.n_sub))
        xk = np.ascontiguousarray(x, float)
        u = np.ascontiguousarray(u, float)
        for i in range(self.n_sub):
            (xk,) = self._rk4(xk, u, self.p, h)
            xs[:, i] = xk  # copies out of the generated buffer
            xk = xs[:, i]
        t_sub = t + h * np.arange(1, self.n_sub + 1)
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
        if self.n_sub == N_SUB_BEAT:
            self._beat = getattr(G, self._beat_name).fast
        else:
            self._rk4 = getattr(G, self._rk4_name).fast

    def beats_per_hold(self, t_s: float) -> int:
        return max(1, int(round(t_s / self.t_beat)))

    def hold_period(self, t_s: float) -> float:
        """t_s rounded to a whole number of beats (0.66 s -> one beat, 0.6667 s), s."""
        return self.beats_per_hold(t_s) * self.t_beat

    def mean_lag(self, period: float) -> float:
        """How far the middle of the last beat (the beat mean's time) lies before the segment's end (s)."""
        return self.t_beat / 2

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
        h = self.t_beat / self.n_sub
        t_sub = t + h * np.arange(1, nb * self.n_sub + 1)
        return Segment(xk.copy(), t_sub, x_sub, x_mean, t + (nb - 0.5) * self.t_beat)


def make_plant(name: str, p: np.ndarray, n_sub: int | None = None):
    """Plant by name: ``resolved`` (default study plant), ``resolved_tip`` (no tail added mass) or ``averaged``."""
    if name in ("resolved", "resolved_tip"):
        return ResolvedPlant(p, N_SUB_BEAT if n_sub is None else n_sub, "added_mass" if name == "resolved" else "tip")
    if name == "averaged":
        return AveragedPlant(p, 8 if n_sub is None else n_sub)
    raise ValueError(f"unknown plant {name!r}; expected 'resolved', 'resolved_tip' or 'averaged'")
