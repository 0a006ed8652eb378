"""PI baseline (paper Sec. IV: K_P1 = 3.5, K_P2 = 0.85, K_I1 = 0.021, K_I2 = 0.023; structure not given).

Structure chosen here (docs/runtime.md, "PI baseline"):

* surge channel -> u1 (thrust, eq. 22): along-track error e1 = body-x component of (P_r - C), i.e. -X_e of
  eq. 16 (m); ``u1 = u1_ff + K_P1 e1 + K_I1 int e1``, with the feed-forward u1_ff = the steady thrust that
  holds the surge u_r on the averaged model (c1 u_r^2 = m1 K_f c7 w_a^2 u1, from the generated
  ``averaged_dynamics``; ``feedforward=False`` drops it);
* heading channel -> u2 (turning, eq. 23): line-of-sight heading error e2 = wrap(psi_d - psi) (rad), with
  psi_d the direction from the fish to the reference point moved ``lookahead`` metres ahead along the path
  tangent (so lateral errors are steered out and psi_d = psi_bar_r on the path);
  ``u2 = -(K_P2 e2 + K_I2 int e2)``: c9 < 0, so a positive u2 turns clockwise.

The command goes through the same generated inversion/saturation (``tail_inverse``) and zero-order hold as
the backstepping law. Anti-windup: conditional integration (a channel's integrator is frozen while the
saturated output differs from the command in the direction its error pushes) plus a clamp of each integral
term to the achievable range of its input.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Callable

import numpy as np

from . import backend
from .actuation import TailCommand, TailLimits, tail_inverse
from .control import ControlOutput


@dataclass(frozen=True)
class PIGains:
    """PI gains (paper Sec. IV) and the two structural choices of this implementation."""

    K_P1: float = 3.5  # 1/m      (u1 per m of along-track error)
    K_P2: float = 0.85  # 1/rad   (u2 per rad of heading error)
    K_I1: float = 0.021  # 1/(m s)
    K_I2: float = 0.023  # 1/(rad s)
    lookahead: float = 0.1  # m, line-of-sight look-ahead along the path tangent
    feedforward: bool = True  # add the steady thrust for u_r to u1

    def __post_init__(self) -> None:
        for name, val in asdict(self).items():
            if name == "feedforward":
                continue
            if not (isinstance(val, (int, float)) and math.isfinite(val) and val >= 0):
                raise ValueError(f"PI gain {name} must be a finite number >= 0, got {val!r}")
        if self.lookahead <= 0:
            raise ValueError(f"PI gain lookahead must be > 0 m, got {self.lookahead!r}")


def _wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


def thrust_feedforward_gain(p: np.ndarray) -> float:
    """k_ff such that u1 = k_ff u_r^2 holds the surge u_r steady on the averaged model (generated code)."""
    f = backend.fast("averaged_dynamics")
    x = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0])
    (d0,) = backend.unpack("averaged_dynamics", f(x, np.zeros(2), p))
    (d1,) = backend.unpack("averaged_dynamics", f(x, np.array([1.0, 0.0]), p))
    d0, d1 = np.asarray(d0, float).ravel(), np.asarray(d1, float).ravel()
    b1 = d1[3] - d0[3]  # K_f c7 w_a^2
    if not b1 > 0:
        raise ValueError("averaged model has no positive thrust gain K_f c7 w_a^2; check the parameters")
    return float(-d0[3] / b1)


class PIController:
    """PI baseline; internal state: the integrals (int e1 in m s, int e2 in rad s)."""

    name = "pi"

    def __init__(
        self,
        p: np.ndarray,
        gains: PIGains = PIGains(),
        limits: TailLimits = TailLimits(),
        inverse: Callable[[np.ndarray, np.ndarray], TailCommand] | None = None,
        thrust_ff: float | None = None,
    ) -> None:
        self.g = gains
        self.limits = limits
        self._inverse = inverse or tail_inverse
        self.k_ff = (thrust_feedforward_gain(p) if thrust_ff is None else float(thrust_ff)) if gains.feedforward else 0.0
        a2 = math.radians(limits.alpha_a_max_deg) ** 2
        a0 = max(abs(math.radians(limits.alpha0_min_deg)), abs(math.radians(limits.alpha0_max_deg)))
        self.u_max = np.array([a2 * (3 - 0.375 * a2), a2 * a0])  # achievable |u1|, |u2| (eqs. 22-23)
        self.integral = np.zeros(2)

    def reset(self) -> None:
        self.integral = np.zeros(2)

    def internal_state(self) -> np.ndarray:
        return self.integral.copy()

    def errors(self, x_hat: np.ndarray, ref: np.ndarray) -> tuple[float, float]:
        """(e1 along-track m, e2 line-of-sight heading error rad)."""
        X, Y, psi = x_hat[0], x_hat[1], x_hat[2]
        dx, dy = ref[0] - X, ref[4] - Y
        c, s = math.cos(psi), math.sin(psi)
        e1 = c * dx + s * dy
        vr = math.hypot(ref[1], ref[5])
        tx, ty = (ref[1] / vr, ref[5] / vr) if vr > 0 else (c, s)
        psi_d = math.atan2(dy + self.g.lookahead * ty, dx + self.g.lookahead * tx)
        return e1, _wrap(psi_d - psi)

    def step(self, t: float, x_hat: np.ndarray, ref: np.ndarray, dt: float) -> ControlOutput:
        g = self.g
        e1, e2 = self.errors(x_hat, ref)
        u1_ff = self.k_ff * max(ref[8], 0.0) ** 2
        v = np.array([u1_ff + g.K_P1 * e1 + g.K_I1 * self.integral[0], -(g.K_P2 * e2 + g.K_I2 * self.integral[1])])
        cmd = self._inverse(v, self.limits.cfg(dt))
        # Conditional integration: freeze a channel whose output is limited in the direction its error pushes.
        push = np.array([np.sign(e1), -np.sign(e2)])  # sign of each error's effect on v
        excess = v - cmd.u
        limited = (np.abs(excess) > 1e-9 * (1 + np.abs(v))) & (np.sign(excess) == push)
        e = np.array([e1, e2])
        ki = np.array([g.K_I1, g.K_I2])
        new = np.where(limited, self.integral, self.integral + e * dt)
        # Clamp each integral term to the achievable input range.
        with np.errstate(divide="ignore"):
            bound = np.where(ki > 0, self.u_max / np.where(ki > 0, ki, 1.0), 0.0)
        self.integral = np.clip(new, -bound, bound)
        return ControlOutput(
            tail=cmd.tail,
            u=cmd.u,
            v=v,
            saturated=cmd.saturated,
            info={"e1": e1, "e2": e2, "u1_ff": u1_ff, "windup_hold": float(limited.any())},
        )
