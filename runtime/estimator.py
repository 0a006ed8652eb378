"""How the controller sees the plant state (docs/model.md §8).

On the resolved model the body velocities, above all the yaw rate, oscillate at the tail-beat frequency.
The controller samples once per beat, always at the same beat phase, so a raw sample turns that
oscillation into a steady bias (aliasing) that the law, designed on the averaged model, reads as a real
velocity. The estimator therefore reports (mode ``beat_mean``) the mean over the last tail beat of the whole
state (trapezoid rule over the beat, from the generated ``resolved_beat``):

* velocities V_cx, V_cy, omega_z: the beat mean is what the averaged (design) model describes; raw samples
  made the law diverge (docs/model.md §8; ``latest`` below: on the line the run wanders, 23.5 cm final
  error for seed 1 and up to 1 m; docs/runtime.md);
* pose X, Y, psi: also the beat mean, not the latest sample. Measured (docs/runtime.md): with the latest
  pose the intra-beat sway, which depends on the alpha_0 just applied, feeds back into the next update and
  the line run settles into a period-2 oscillation of alpha_0 (|delta alpha_0| ~ 20-30 deg per beat); the
  beat mean removes it. Its cost is a lag of half a beat (0.33 s, ~7 mm at 0.02 m/s); a half-beat
  kinematic extrapolation brought the oscillation back, so none is applied. Instead the estimate carries its
  time (``estimate_time``: the middle of the beat) and a controller may ask for the reference at that time
  (``ref_at_estimate_time``, docs/runtime.md), which removes the lag from the comparison without feeding
  the intra-beat sway back.

Mode ``latest`` passes the raw sample (exact on the averaged plant; aliased on the resolved one).
Mode ``auto`` picks ``beat_mean`` for the resolved plant and ``latest`` for the averaged one.
"""

from __future__ import annotations

import numpy as np

from .plants import Segment

MODES = ("auto", "beat_mean", "latest", "ekf")  # "ekf": runtime/ekf.py (built by sensing.make_estimator)


def resolve_mode(mode: str, plant_name: str) -> str:
    """Concrete mode for ``plant_name`` (raises ValueError for an unknown mode)."""
    if mode not in MODES:
        raise ValueError(f"unknown estimator {mode!r}; expected one of {MODES}")
    if mode == "auto":
        return "beat_mean" if plant_name.startswith("resolved") else "latest"
    return mode


class StateEstimator:
    """State seen by the controller at each update."""

    def __init__(self, mode: str = "beat_mean") -> None:
        if mode not in ("beat_mean", "latest"):
            raise ValueError(f"estimator mode must be 'beat_mean' or 'latest', got {mode!r}")
        self.mode = mode
        self._x_hat: np.ndarray | None = None
        self._t_hat = 0.0

    def reset(self, x0: np.ndarray, t0: float = 0.0) -> None:
        """Before the first beat the initial state is known exactly (at t0, s)."""
        self._x_hat = np.array(x0, dtype=float)
        self._t_hat = float(t0)

    def update(self, seg: Segment) -> None:
        """Take in the plant output of the last hold period."""
        if self.mode == "beat_mean":
            self._x_hat, self._t_hat = np.array(seg.x_mean_last_beat, dtype=float), seg.mean_time()
        else:
            self._x_hat, self._t_hat = np.array(seg.x_end, dtype=float), float(seg.t_sub[-1])

    def lag(self, plant, period: float) -> float:
        """How far the estimate's time lies before the update time once the first segment is in (s)."""
        return plant.mean_lag(period) if self.mode == "beat_mean" else 0.0

    def estimate_time(self) -> float:
        """The time (s) the current estimate describes: the beat's middle (beat_mean) or its end (latest)."""
        return self._t_hat

    def estimate(self) -> np.ndarray:
        if self._x_hat is None:
            raise RuntimeError("StateEstimator.reset(x0) must be called before estimate()")
        return self._x_hat.copy()
