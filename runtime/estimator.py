"""How the controller sees the plant state (model-notes Sec. 5).

On the resolved model the body velocities, above all the yaw rate, oscillate at the tail-beat frequency.
The controller samples once per beat, always at the same beat phase, so a raw sample turns that
oscillation into a steady bias (aliasing) that the law, designed on the averaged model, reads as a real
velocity. The estimator therefore reports (mode ``beat_mean``):

* velocities V_cx, V_cy, omega_z: the mean over the last tail beat (what the averaged model describes);
* pose X, Y, psi: the latest sample, at the beat boundary (no lag; its phase-locked offset from the beat
  mean is small: the heading oscillation is ~0.01 rad and the lateral sway ~1 mm at the paper's speeds,
  against an up to half-beat (0.33 s) lag of a beat-mean pose).

Mode ``latest`` passes the raw sample (exact on the averaged plant; aliased on the resolved one).
Mode ``auto`` picks ``beat_mean`` for the resolved plant and ``latest`` for the averaged one.
"""

from __future__ import annotations

import numpy as np

from .plants import Segment

MODES = ("auto", "beat_mean", "latest")


def resolve_mode(mode: str, plant_name: str) -> str:
    """Concrete mode for ``plant_name`` (raises ValueError for an unknown mode)."""
    if mode not in MODES:
        raise ValueError(f"unknown estimator {mode!r}; expected one of {MODES}")
    if mode == "auto":
        return "beat_mean" if plant_name == "resolved" else "latest"
    return mode


class StateEstimator:
    """State seen by the controller at each update."""

    def __init__(self, mode: str = "beat_mean") -> None:
        if mode not in MODES[1:]:
            raise ValueError(f"estimator mode must be 'beat_mean' or 'latest', got {mode!r}")
        self.mode = mode
        self._x_hat: np.ndarray | None = None

    def reset(self, x0: np.ndarray) -> None:
        """Before the first beat the initial state is known exactly."""
        self._x_hat = np.array(x0, dtype=float)

    def update(self, seg: Segment) -> None:
        """Take in the plant output of the last hold period."""
        x_hat = np.array(seg.x_end, dtype=float)
        if self.mode == "beat_mean":
            x_hat[3:6] = seg.x_mean_last_beat[3:6]
        self._x_hat = x_hat

    def estimate(self) -> np.ndarray:
        if self._x_hat is None:
            raise RuntimeError("StateEstimator.reset(x0) must be called before estimate()")
        return self._x_hat.copy()
