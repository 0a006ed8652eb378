"""Actuation: tail-beat limits, the ``cfg`` vector, inversion of eqs. 22-23 with saturation, tail angle.

The inversion itself is the generated ``tail_inverse(v, cfg)`` (the same code ``controller_step`` runs):
nominal (v1, v2) -> (alpha_0, alpha_a) solving eqs. 22-23 -> saturation to [alpha0_min, alpha0_max] x
[0, alpha_a_max] -> (u1, u2) recomputed from the saturated parameters (paper Sec. III-A.3). Its root choice
(several roots, no root, alpha_a -> 0, u1 < 0) is documented in docs/runtime.md from the generated docstring.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from . import backend


@dataclass(frozen=True)
class TailLimits:
    """Physical limits of the tail beat (paper Sec. IV), degrees."""

    alpha0_min_deg: float = -50.0
    alpha0_max_deg: float = 50.0
    alpha_a_max_deg: float = 30.0

    def __post_init__(self) -> None:
        for name, val in asdict(self).items():
            if not math.isfinite(val):
                raise ValueError(f"tail limit {name} must be finite, got {val!r}")
        if not self.alpha0_min_deg < self.alpha0_max_deg:
            raise ValueError(
                f"tail limits: alpha0_min_deg ({self.alpha0_min_deg}) must be < alpha0_max_deg ({self.alpha0_max_deg})"
            )
        if not 0.0 < self.alpha_a_max_deg <= 90.0:
            raise ValueError(f"tail limit alpha_a_max_deg must be in (0, 90], got {self.alpha_a_max_deg}")
        if max(abs(self.alpha0_min_deg), abs(self.alpha0_max_deg)) > 90.0:
            raise ValueError("tail limits: |alpha0| limits must be <= 90 deg")

    def cfg(self, dt: float) -> np.ndarray:
        """The generated functions' ``cfg`` = [dt (s), alpha0_min, alpha0_max, alpha_a_max (rad)]."""
        if not (math.isfinite(dt) and dt > 0):
            raise ValueError(f"hold period dt must be positive, got {dt!r}")
        return np.array(
            [dt, math.radians(self.alpha0_min_deg), math.radians(self.alpha0_max_deg), math.radians(self.alpha_a_max_deg)]
        )


@dataclass(frozen=True)
class TailCommand:
    """Implementable command: tail (alpha_0, alpha_a) in rad, u = (u1, u2) of eqs. 22-23, saturated flag."""

    tail: np.ndarray
    u: np.ndarray
    saturated: bool


def tail_inverse(v: np.ndarray, cfg: np.ndarray) -> TailCommand:
    """Map nominal v = (v1, v2) to feasible tail parameters via the generated ``tail_inverse``."""
    tail, u, sat = backend.unpack("tail_inverse", backend.fast("tail_inverse")(np.asarray(v, float), cfg))
    return TailCommand(np.array(tail, dtype=float).ravel(), np.array(u, dtype=float).ravel(),
                       bool(np.any(np.asarray(sat) > 0.5)))


def tail_angle(tail: np.ndarray, omega_a: float, t) -> np.ndarray:
    """alpha(t) = alpha_0 + alpha_a sin(omega_a t) (eq. 1), rad."""
    return tail[0] + tail[1] * np.sin(omega_a * np.asarray(t, float))
