"""Numerical building blocks of the generated functions (CasADi SX): the tail inversion of eqs. 22-23, the
matrix exponential and the auxiliary system's zero-order hold, one RK4 step, a 3 x 3 inverse."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import casadi as ca

from .. import symbols as S
from ..model import averaged_model
from .guards import EXPM_DEGREE, EXPM_SQUARINGS, NEWTON_ITERATIONS, SAT_TOL, ZETA_DT_MAX
from .translate import Translator


def u_of_tail(alpha0: ca.SX, alpha_a: ca.SX) -> ca.SX:
    """[u1, u2] of eqs. 22-23 (consistent variant, alpha_a^2 form) at the tail parameters."""
    m = averaged_model("consistent")
    tr = Translator({S.alpha0: alpha0, S.alpha_a: alpha_a})
    return ca.vertcat(tr(m.u1_of_tail), tr(m.u2_of_tail))


def tail_inverse(v: ca.SX, cfg: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """Invert eqs. 22-23 (consistent variant), saturate, and map back.

    With A = alpha_a^2 and alpha_0 = v2/A, eq. 22 becomes g(A) = 0.375 A^3 - 3 A^2 + v1 A + 1.5 v2^2 = 0.
    The thrust h(A) = 3A - 0.375A^2 - 1.5 v2^2/A reached at amplitude A is increasing on (0, A_max], so
    the root in (0, A_max] is unique when v1 < h(A_max); otherwise A = A_max. g is concave there and
    decreasing at its root, so Newton from any A0 >= root converges monotonically from above; A0 is the
    root of the quadratic upper bound -a A^2 + v1 A + 1.5 v2^2 (a = 3 - 0.375 A_max), which is >= root.
    Then alpha_0 = v2/A is clipped to [alpha0_min, alpha0_max] (alpha_0 = 0 if A = 0) and
    alpha_a = sqrt(A) (<= alpha_a_max). u is recomputed from the clipped tail parameters.
    """
    v1, v2 = v[0], v[1]
    a0_min, a0_max, aa_max = cfg[1], cfg[2], cfg[3]
    a_max = aa_max * aa_max
    v2sq = v2 * v2
    h_max = 3 * a_max - 0.375 * a_max * a_max - 1.5 * v2sq / ca.fmax(a_max, 1e-30)
    a_coef = 3 - 0.375 * a_max
    disc = ca.sqrt(v1 * v1 + 6 * a_coef * v2sq)
    a_q = ca.if_else(v1 >= 0, (v1 + disc) / (2 * a_coef), 3 * v2sq / ca.fmax(disc - v1, 1e-30), True)
    A = ca.fmin(a_q, a_max)
    for _ in range(NEWTON_ITERATIONS):
        g = ((0.375 * A - 3) * A + v1) * A + 1.5 * v2sq
        gp = (1.125 * A - 6) * A + v1
        step = ca.if_else(gp < 0, g / gp, 0, True)
        A = ca.fmin(ca.fmax(A - step, 0), a_max)
    A = ca.if_else(v1 >= h_max, a_max, A, True)
    alpha0_raw = ca.if_else(A > 0, v2 / ca.fmax(A, 1e-30), 0, True)
    alpha0 = ca.fmin(ca.fmax(alpha0_raw, a0_min), a0_max)
    alpha_a = ca.fmin(ca.sqrt(A), aa_max)
    u = u_of_tail(alpha0, alpha_a)
    saturated = ca.logic_or(ca.fabs(u[0] - v1) > SAT_TOL, ca.fabs(u[1] - v2) > SAT_TOL)
    return ca.vertcat(alpha0, alpha_a), u, saturated


def expm_taylor(m: ca.SX) -> ca.SX:
    """exp(m) by scaling and squaring: Taylor degree EXPM_DEGREE of m / 2^EXPM_SQUARINGS, squared back."""
    n = m.shape[0]
    scaled = m / (2**EXPM_SQUARINGS)
    eye = ca.SX.eye(n)
    e = eye
    for j in range(EXPM_DEGREE, 0, -1):  # Horner: I + M (I + M/2 (I + M/3 (...)))
        e = eye + ca.mtimes(scaled, e) / j
    for _ in range(EXPM_SQUARINGS):
        e = ca.mtimes(e, e)
    return e


def aux_zoh(lam: ca.SX, delta2: ca.SX, delta4: ca.SX, zeta: ca.SX, dt: ca.SX) -> ca.SX:
    """Exact zero-order-hold discretisation of the auxiliary system (eqs. 48-51) over dt, input held.

    Each chain (lambda_1, lambda_2 | input delta_2) and (lambda_3, lambda_4 | delta_4) is advanced by the
    exponential of its 3x3 augmented matrix [[-z_a, 1, 0], [0, -z_b, 1], [0, 0, 0]] * dt (no divided
    differences, so zeta_a = zeta_b, as in the paper's zeta_3 = zeta_4, needs no special case). Exact to
    ~1e-15 for max(zeta) dt <= 1 and ~1e-7 at max(zeta) dt = ZETA_DT_MAX; dt is clamped to that range.
    """
    # dt is clamped to [0, ZETA_DT_MAX / max(zeta)]: the APIs reject max(zeta) dt > ZETA_DT_MAX (and
    # dt > DT_MAX), so the clamp only keeps the raw function finite for inputs outside that domain.
    zeta_max = ca.fmax(ca.fmax(zeta[0], zeta[1]), ca.fmax(zeta[2], zeta[3]))
    dt = ca.fmin(ca.fmax(dt, 0), ZETA_DT_MAX / zeta_max)
    out = []
    for i, d in ((0, delta2), (2, delta4)):
        m = ca.SX(3, 3)
        m[0, 0] = -zeta[i] * dt
        m[0, 1] = dt
        m[1, 1] = -zeta[i + 1] * dt
        m[1, 2] = dt
        e = expm_taylor(m)
        z = ca.mtimes(e, ca.vertcat(lam[i], lam[i + 1], d))
        out += [z[0], z[1]]
    return ca.vertcat(*out)


def rk4(f: Callable[[ca.SX, Any], ca.SX], x: ca.SX, t: ca.SX | float, h: ca.SX) -> ca.SX:
    """One classical RK4 step of x' = f(x, t) from t over h (t: a symbol or a number; f takes either)."""
    return rk4_stages(f, x, h, (t, t + h / 2, t + h))


def rk4_stages(f: Callable[[ca.SX, Any], ca.SX], x: ca.SX, h: ca.SX, at: tuple[Any, Any, Any]) -> ca.SX:
    """The RK4 step of ``rk4`` with f's second argument given for the step's start, middle and end: what f needs
    of the time there (the time itself, or values precomputed from it)."""
    start, middle, end = at
    k1 = f(x, start)
    k2 = f(x + h / 2 * k1, middle)
    k3 = f(x + h / 2 * k2, middle)
    k4 = f(x + h * k3, end)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def inv3(a: ca.SX) -> ca.SX:
    """Inverse of a 3 x 3 matrix by its adjugate (branch-free; the innovation covariance is SPD, det > 0)."""
    c = [
        [
            a[(i + 1) % 3, (j + 1) % 3] * a[(i + 2) % 3, (j + 2) % 3]
            - a[(i + 1) % 3, (j + 2) % 3] * a[(i + 2) % 3, (j + 1) % 3]
            for j in range(3)
        ]
        for i in range(3)
    ]
    det = a[0, 0] * c[0][0] + a[0, 1] * c[0][1] + a[0, 2] * c[0][2]
    return ca.vertcat(*[ca.horzcat(*[c[j][i] / det for j in range(3)]) for i in range(3)])
