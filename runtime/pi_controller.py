"""PI baseline (paper Sec. IV: K_P1 = 3.5, K_P2 = 0.85, K_I1 = 0.021, K_I2 = 0.023; structure not given).

Structure chosen here (docs/runtime.md, "PI baseline"):

Errors are taken in the path frame at the current reference point P_r(t) (tangent angle
psi_bar_r = atan2(Y_r', X_r')):

* surge channel -> u1 (thrust, eq. 22): along-track error e1 = tangent component of (P_r - C) (m, > 0 when
  the fish lags); ``u1 = u1_ff + K_P1 e1 + K_I1 int e1``, with the feed-forward u1_ff = the steady thrust
  that holds the surge u_r on the averaged model (c1 u_r^2 = m1 K_f c7 w_a^2 u1, from the generated
  ``averaged_dynamics``; ``feedforward=False`` drops it);
* heading channel -> u2 (turning, eq. 23): line-of-sight heading error e2 = wrap(psi_d - psi) (rad).
  Default ``guidance="point"``: psi_d points from the fish to the reference point moved ``lookahead`` ahead
  along the path tangent, psi_d = atan2(Y_r - Y + l sin psi_bar_r, X_r - X + l cos psi_bar_r) with
  l = ``lookahead``, so both the lateral and the along-track offset steer the fish toward P_r(t).
  Option ``guidance="path"``: classic LOS path guidance, psi_d = psi_bar_r - atan(y_c / lookahead) with y_c
  the cross-track offset of the fish from the tangent (lateral errors are steered out, psi_d = psi_bar_r on
  the path, and a fish that overtook the reference point does not turn back: along-track errors are left
  to the surge channel);
  ``u2 = -(K_P2 e2 + K_I2 int e2)``: c9 < 0, so a positive u2 turns clockwise.

The command goes through the same generated inversion/saturation (``tail_inverse``) and zero-order hold as
the backstepping law. Anti-windup: conditional integration (a channel's integrator is frozen while the
saturated output differs from the command in the direction its error pushes) plus a clamp of each integral
term to the achievable range of its input.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass

import numpy as np

from robofish import generated as G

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
    feedforward: bool = True  # add the steady thrust for u_r to the surge channel
    outputs: str = "u"  # "u": channels give (u1, u2) -> generated inversion; "tail": (alpha_a, alpha_0) rad
    guidance: str = "point"  # "point": aim at the look-ahead reference point; "path": LOS on cross-track error

    def __post_init__(self) -> None:
        for name, val in asdict(self).items():
            if name == "feedforward":
                if not isinstance(val, bool):
                    raise ValueError(f"PI option feedforward must be true or false, got {val!r}")
                continue
            if name in ("outputs", "guidance"):
                allowed = ("tail", "u") if name == "outputs" else ("path", "point")
                if val not in allowed:
                    raise ValueError(f"PI option {name} must be one of {allowed}, got {val!r}")
                continue
            if not (isinstance(val, (int, float)) and not isinstance(val, bool) and math.isfinite(val) and val >= 0):
                raise ValueError(f"PI gain {name} must be a finite number >= 0, got {val!r}")
        if self.lookahead <= 0:
            raise ValueError(f"PI gain lookahead must be > 0 m, got {self.lookahead!r}")


def _wrap(a: float) -> float:
    return math.atan2(math.sin(a), math.cos(a))


def thrust_feedforward_gain(p: np.ndarray) -> float:
    """k_ff such that u1 = k_ff u_r^2 holds the surge u_r steady on the averaged model (generated code)."""
    f = G.averaged_dynamics
    x = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0])
    p = np.asarray(p, dtype=float)
    d0 = f(x, np.zeros(2), p).xdot
    d1 = f(x, np.array([1.0, 0.0]), p).xdot
    b1 = d1[3] - d0[3]  # K_f c7 w_a^2
    if not b1 > 0:
        used = ", ".join(f"{n} = {p[G.PARAM_NAMES.index(n)]:g}"
                         for n in ("K_f", "rho", "d", "L", "m_b", "m_ax", "omega_a"))
        raise ValueError("averaged model has no positive thrust gain K_f c7 omega_a^2, c7 = (pi/4) rho d^2 L^2 / "
                         f"(12 (m_b - m_ax)), for {used}: the PI feed-forward needs one")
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
        self.k_ff = ((thrust_feedforward_gain(p) if thrust_ff is None else float(thrust_ff))
                     if gains.feedforward else 0.0)
        a2 = math.radians(limits.alpha_a_max_deg) ** 2
        a0 = max(abs(math.radians(limits.alpha0_min_deg)), abs(math.radians(limits.alpha0_max_deg)))
        if gains.outputs == "u":
            self.y_max = np.array([a2 * (3 - 0.375 * a2), a2 * a0])  # achievable |u1|, |u2| (eqs. 22-23)
        else:
            self.y_max = np.array([math.sqrt(a2), a0])  # achievable alpha_a, |alpha_0| (rad)
        self.integral = np.zeros(2)
        self._cfg_dt: float | None = None
        self._cfg: np.ndarray | None = None

    def reset(self) -> None:
        self.integral = np.zeros(2)

    def internal_state(self) -> np.ndarray:
        return self.integral.copy()

    def errors(self, x_hat: np.ndarray, ref: np.ndarray) -> tuple[float, float]:
        """(e1 along-track m, e2 line-of-sight heading error rad), in the path frame at P_r(t)."""
        X, Y, psi = x_hat[0], x_hat[1], x_hat[2]
        dx, dy = ref[0] - X, ref[4] - Y
        psi_r = math.atan2(ref[5], ref[1])
        c, s = math.cos(psi_r), math.sin(psi_r)
        e1 = c * dx + s * dy  # > 0: the reference is ahead of the fish along the path
        cross = s * dx - c * dy  # lateral offset of the fish from the path tangent (m, left positive)
        if self.g.guidance == "path":
            psi_d = psi_r - math.atan2(cross, self.g.lookahead)
        else:  # aim at the reference point moved `lookahead` ahead along the tangent
            psi_d = math.atan2(dy + self.g.lookahead * s, dx + self.g.lookahead * c)
        return e1, _wrap(psi_d - psi)

    def _saturate(self, y: np.ndarray, cfg: np.ndarray) -> tuple[TailCommand, np.ndarray]:
        """Feasible command for the channel outputs y; returns it and the achieved y."""
        if self.g.outputs == "u":
            cmd = self._inverse(y, cfg)
            return cmd, cmd.u
        # outputs == "tail": y = (alpha_a, alpha_0) in rad, clipped to the limits, u from eqs. 22-23.
        aa = float(np.clip(y[0], 0.0, cfg[3]))
        a0 = float(np.clip(y[1], cfg[1], cfg[2])) if aa > 0 else 0.0
        a2 = aa * aa
        u = np.array([a2 * (3 - 1.5 * a0 * a0 - 0.375 * a2), a2 * a0])
        sat = bool(abs(aa - y[0]) > 1e-12 or abs(a0 - y[1]) > 1e-12)
        return TailCommand(np.array([a0, aa]), u, sat), np.array([aa, a0])

    def step(self, t: float, x_hat: np.ndarray, ref: np.ndarray, dt: float) -> ControlOutput:
        g = self.g
        e1, e2 = self.errors(x_hat, ref)
        cfg = self._cfg
        if cfg is None or dt != self._cfg_dt:
            cfg = self._cfg = self.limits.cfg(dt)
            self._cfg_dt = dt
        ff = self.k_ff * max(ref[8], 0.0) ** 2  # u1 for steady surge u_r
        if g.outputs == "tail" and ff > 0:
            ff = float(self._inverse(np.array([ff, 0.0]), cfg).tail[1])  # the alpha_a giving it
        y = np.array([ff + g.K_P1 * e1 + g.K_I1 * self.integral[0], -(g.K_P2 * e2 + g.K_I2 * self.integral[1])])
        cmd, y_sat = self._saturate(y, cfg)
        # Conditional integration: freeze a channel whose output is limited in the direction its error pushes.
        push = np.array([np.sign(e1), -np.sign(e2)])  # sign of each error's effect on y
        excess = y - y_sat
        limited = (np.abs(excess) > 1e-9 * (1 + np.abs(y))) & (np.sign(excess) == push)
        e = np.array([e1, e2])
        ki = np.array([g.K_I1, g.K_I2])
        new = np.where(limited, self.integral, self.integral + e * dt)
        # Clamp each integral term to the achievable output range.
        bound = np.where(ki > 0, self.y_max / np.where(ki > 0, ki, 1.0), 0.0)
        self.integral = np.clip(new, -bound, bound)
        # v: the nominal (pre-saturation) channel outputs, i.e. (u1, u2) for outputs="u" and
        # (alpha_a, alpha_0) in rad for outputs="tail" (docs/runtime.md).
        return ControlOutput(
            tail=cmd.tail,
            u=cmd.u,
            v=y,
            saturated=cmd.saturated,
            info={"e1": e1, "e2": e2, "ff": ff, "windup_hold": float(limited.any())},
        )
