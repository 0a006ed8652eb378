"""The controller interface of the sampled-data loop (one call per hold period)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np


@dataclass(frozen=True)
class ControlOutput:
    """One controller update.

    tail: (alpha_0, alpha_a) rad, held until the next update; u: implementable (u1, u2) of eqs. 22-23;
    v: nominal (pre-saturation) command (the controller's own channel outputs); saturated: the limits were active;
    info: scalar diagnostics.
    """

    tail: np.ndarray
    u: np.ndarray
    v: np.ndarray
    saturated: bool
    info: dict[str, float] = field(default_factory=dict)


class Controller(Protocol):
    """A sampled-data controller: ``step`` sees the estimated state and the reference at t_k."""

    name: str

    def reset(self) -> None:
        """Clear the internal state (auxiliary system or integrators)."""

    def step(self, t: float, x_hat: np.ndarray, ref: np.ndarray, dt: float) -> ControlOutput:
        """Command for [t, t + dt) from the estimate ``x_hat`` (6) and reference ``ref`` (11) at ``t``."""

    def internal_state(self) -> np.ndarray:
        """Internal state after the last step (for recording)."""
