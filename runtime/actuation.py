"""Actuation: tail-beat limits, the ``cfg`` vector, inversion of eqs. 22-23 with saturation.

The inversion itself is the generated ``tail_inverse(v, cfg)`` (the same code ``controller_step`` runs):
nominal (v1, v2) -> (alpha_0, alpha_a) solving eqs. 22-23 -> saturation to [alpha0_min, alpha0_max] x
[0, alpha_a_max] -> (u1, u2) recomputed from the saturated parameters (paper Sec. III-A.3). Its root choice
(several roots, no root, alpha_a -> 0, u1 < 0) is documented in docs/runtime.md from the generated docstring.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np

from robofish import generated as G


@dataclass(frozen=True)
class TailLimits:
    """Physical limits of the tail beat (paper Sec. IV), degrees."""

    alpha0_min_deg: float = -50.0
    alpha0_max_deg: float = 50.0
    alpha_a_max_deg: float = 30.0

    def __post_init__(self) -> None:
        for name, val in asdict(self).items():
            if not isinstance(val, (int, float)) or isinstance(val, bool) or not math.isfinite(val):
                raise ValueError(f"tail limit {name} must be a finite number (deg), got {val!r}")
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
            [dt, math.radians(self.alpha0_min_deg), math.radians(self.alpha0_max_deg),
             math.radians(self.alpha_a_max_deg)]
        )


@dataclass(frozen=True)
class TailCommand:
    """Implementable command: tail (alpha_0, alpha_a) in rad, u = (u1, u2) of eqs. 22-23, saturated flag."""

    tail: np.ndarray
    u: np.ndarray
    saturated: bool


def tail_inverse(v: np.ndarray, cfg: np.ndarray) -> TailCommand:
    """Map nominal v = (v1, v2) to feasible tail parameters via the generated ``tail_inverse``."""
    tail, u, sat = G.tail_inverse.for_thread().fast(np.asarray(v, float), cfg)  # thread-safe: per-thread buffers
    return TailCommand(tail.copy(), u.copy(), bool(np.any(sat > 0.5)))  # copies: .fast returns its buffers
