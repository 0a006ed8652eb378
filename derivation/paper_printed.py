"""Every formula printed in Castaño & Tan, "Backstepping Control-based Trajectory Tracking for
Tail-actuated Robotic Fish", typed in ONCE, exactly as printed.

Rule of this module
-------------------
* Each function is the literal transcription of one printed equation (number in its docstring).
* Nothing is corrected: suspected typos, missing factors and sign slips are KEPT as printed.
  Where the print is garbled or ambiguous, the literal reading is chosen and a one-line comment
  marked ``# PRINT:`` says so. Suspected errors are marked ``# SUSPICIOUS:`` (reported, not fixed).
* Quantities that a printed formula takes as given (Xdot_e, Ydot_e, psibar_e_dot, Zdot_e, mu_dot,
  Zbar_e_dot, Xbar_e_dot, f1, f2, f3, Z1, Z2, tau, mu, eta, ...) are arguments, not recomputed:
  the printed formula is the relation between those things.
* Used ONLY by tests, to cross-check the first-principles derivation at random points and pin
  every disagreement. Never used to generate code.

Name map: paper K_{Z1}, K_{z1}, K_1 -> ``K["K_1"]``; K_{Z2}, K_2 -> ``K["K_2"]``;
k_{ze1} (printed K_{Ze1} in Sec. IV) -> ``K["k_ze1"]``; k_{ze2} -> ``K["k_ze2"]``;
omega_alpha -> ``P["omega_a"]``; bold V_r / dot V_r -> ``Vr`` / ``Vr1``;
psibar_r, omegabar_r, d omegabar_r/dt -> ``psir``, ``wr``, ``wr1``.
"""

from __future__ import annotations

import math
from typing import TypeAlias

import sympy as sp

from .params import K, P
from .symbols import (  # noqa: F401  (re-exported for the tests' convenience)
    X,
    Xr,
    Y,
    Yr,
    Vcx,
    Vcy,
    Vr,
    Vr1,
    alpha0,
    alpha_a,
    lam1,
    lam2,
    lam3,
    lam4,
    psi,
    psir,
    u1,
    u2,
    ur,
    ur1,
    ur2,
    v1,
    v2,
    wr,
    wr1,
    wz,
)

Expr: TypeAlias = sp.Expr  # an alias, so the annotations below are types (sympy has no stubs)

# Placeholder symbols for the "given" inputs of the printed relations (convenience only; every
# function takes these as explicit arguments).
t = sp.Symbol("t", real=True)
X_e, Y_e, psibar_e, Z_e = sp.symbols("X_e Y_e psibar_e Z_e", real=True)
Xdot_e, Ydot_e, psibar_e_dot, Zdot_e = sp.symbols("Xdot_e Ydot_e psibar_e_dot Zdot_e", real=True)
Xbar_e, Zbar_e, Xbar_e_dot, Zbar_e_dot = sp.symbols(
    "Xbar_e Zbar_e Xbar_e_dot Zbar_e_dot", real=True
)
Z_1, Z_2, Zbar_1, Zbar_2 = sp.symbols("Z_1 Z_2 Zbar_1 Zbar_2", real=True)
f_1, f_2, f_3 = sp.symbols("f_1 f_2 f_3", real=True)
mu_s, mu_dot, tau_s, eta_s, delta_s = sp.symbols("mu mu_dot tau eta delta", real=True)
F_s, G_s = sp.symbols("F G", real=True)


# =====================================================================================
# Section II: model (eqs. 1-13) and the constants printed below eq. 10
# =====================================================================================


def m1_printed() -> Expr:
    """m1 = m_b - m_{a_x} (below eq. 10)."""
    return P["m_b"] - P["m_ax"]


def m2_printed() -> Expr:
    """m2 = m_b - m_{a_y} (below eq. 10)."""
    return P["m_b"] - P["m_ay"]


def J3_printed() -> Expr:
    """J3 = J_{bz} - J_{a_z} (below eq. 10)."""
    return P["J_bz"] - P["J_az"]


def c1_printed() -> Expr:
    """c1 = (1/2) rho S C_D (below eq. 10)."""
    return sp.Rational(1, 2) * P["rho"] * P["S"] * P["C_D"]


def c2_printed() -> Expr:
    """c2 = (1/2) rho S C_L (below eq. 10)."""
    return sp.Rational(1, 2) * P["rho"] * P["S"] * P["C_L"]


def c4_printed() -> Expr:
    """c4 = K_D / (J3) (below eq. 10)."""
    return P["K_D"] / J3_printed()


def m_printed() -> Expr:
    """m = (pi/4) rho d^2, water mass displaced by the tail per unit length (below eq. 10)."""
    return sp.pi / 4 * P["rho"] * P["d"] ** 2


def c7_printed() -> Expr:
    """c7 = m L^2 / (12 m1) (below eq. 10)."""
    return m_printed() * P["L"] ** 2 / (12 * m1_printed())


def c8_printed() -> Expr:
    """c8 = m L^2 / (4 m2) (below eq. 10)."""
    return m_printed() * P["L"] ** 2 / (4 * m2_printed())


def c9_printed() -> Expr:
    """c9 = -c m L^2 / (4 J3) (below eq. 10)."""
    return -P["c"] * m_printed() * P["L"] ** 2 / (4 * J3_printed())


def constants_printed() -> dict[str, Expr]:
    """All constants printed below eq. 10, keyed m1, m2, J3, c1, c2, c4, m, c7, c8, c9."""
    return {
        "m1": m1_printed(),
        "m2": m2_printed(),
        "J3": J3_printed(),
        "c1": c1_printed(),
        "c2": c2_printed(),
        "c4": c4_printed(),
        "m": m_printed(),
        "c7": c7_printed(),
        "c8": c8_printed(),
        "c9": c9_printed(),
    }


def alpha_tail_printed(
    t: Expr = t, alpha0: Expr = alpha0, alpha_a: Expr = alpha_a, omega_a: Expr = P["omega_a"]
) -> Expr:
    """Eq. 1: alpha(t) = alpha_0 + alpha_a sin(omega_alpha t)."""
    return alpha0 + alpha_a * sp.sin(omega_a * t)


def f1_printed(x1: Expr = Vcx, x2: Expr = Vcy, x3: Expr = wz) -> Expr:
    """Eq. 5: f1 = m2/m1 x2 x3 - c1/m1 x1 sqrt(x1^2+x2^2) + c2/m1 x2 sqrt(x1^2+x2^2) arctan(x2/x1)."""
    m1, m2, c1, c2 = m1_printed(), m2_printed(), c1_printed(), c2_printed()
    r = sp.sqrt(x1**2 + x2**2)
    # PRINT: arctan(x2/x1) read literally as atan of the quotient (not atan2).
    return m2 / m1 * x2 * x3 - c1 / m1 * x1 * r + c2 / m1 * x2 * r * sp.atan(x2 / x1)


def f2_printed(x1: Expr = Vcx, x2: Expr = Vcy, x3: Expr = wz) -> Expr:
    """Eq. 6: f2 = -m1/m2 x1 x3 - c1/m2 x2 sqrt(x1^2+x2^2) - c2/m2 x1 sqrt(x1^2+x2^2) arctan(x2/x1)."""
    m1, m2, c1, c2 = m1_printed(), m2_printed(), c1_printed(), c2_printed()
    r = sp.sqrt(x1**2 + x2**2)
    # PRINT: arctan(x2/x1) read literally as atan of the quotient (not atan2).
    return -m1 / m2 * x1 * x3 - c1 / m2 * x2 * r - c2 / m2 * x1 * r * sp.atan(x2 / x1)


def f3_printed(x1: Expr = Vcx, x2: Expr = Vcy, x3: Expr = wz) -> Expr:
    """Eq. 7: f3 = (m1 - m2) x1 x2 - c4 omega_z^2 sgn(omega_z)."""
    m1, m2, c4 = m1_printed(), m2_printed(), c4_printed()
    # PRINT: right side uses omega_z although the arguments are (x1, x2, x3); omega_z = x3.
    # PRINT: omega^2 sgn(omega) written omega*|omega| (identical for real omega).
    # SUSPICIOUS: (m1 - m2) x1 x2 has units kg m^2/s^2, not rad/s^2 (no 1/J3 factor printed).
    return (m1 - m2) * x1 * x2 - c4 * x3 * sp.Abs(x3)


def f4bar_printed(
    alpha0: Expr = alpha0, alpha_a: Expr = alpha_a, omega_a: Expr = P["omega_a"]
) -> Expr:
    """Eq. 8: f4bar = omega_alpha^2 alpha_a (3 - 3/2 alpha_0^2 - 3/8 alpha_a^2)."""
    return omega_a**2 * alpha_a * (3 - sp.Rational(3, 2) * alpha0**2 - sp.Rational(3, 8) * alpha_a**2)


def f5bar_printed(
    alpha0: Expr = alpha0, alpha_a: Expr = alpha_a, omega_a: Expr = P["omega_a"]
) -> Expr:
    """Eq. 9: f5bar = omega_alpha^2 alpha_a^2 alpha_0."""
    return omega_a**2 * alpha_a**2 * alpha0


def f6bar_printed(
    alpha0: Expr = alpha0, alpha_a: Expr = alpha_a, omega_a: Expr = P["omega_a"]
) -> Expr:
    """Eq. 10: f6bar = omega_alpha^2 alpha_a^2 alpha_0 (printed identical to eq. 9)."""
    return omega_a**2 * alpha_a**2 * alpha0


def averaged_dynamics_printed(
    x1: Expr = Vcx,
    x2: Expr = Vcy,
    x3: Expr = wz,
    alpha0: Expr = alpha0,
    alpha_a: Expr = alpha_a,
    omega_a: Expr = P["omega_a"],
) -> list[Expr]:
    """Eqs. 2-4: [x1', x2', x3'] = [f1 + K_f c7 f4bar, f2 + K_f c8 f5bar, f3 + K_m c9 f6bar]."""
    # PRINT: K_m is "a scaling function affine in alpha_0" but taken constant (simplified model).
    return [
        f1_printed(x1, x2, x3) + P["K_f"] * c7_printed() * f4bar_printed(alpha0, alpha_a, omega_a),
        f2_printed(x1, x2, x3) + P["K_f"] * c8_printed() * f5bar_printed(alpha0, alpha_a, omega_a),
        f3_printed(x1, x2, x3) + P["K_m"] * c9_printed() * f6bar_printed(alpha0, alpha_a, omega_a),
    ]


def kinematics_printed(
    Vcx: Expr = Vcx, Vcy: Expr = Vcy, psi: Expr = psi, wz: Expr = wz
) -> list[Expr]:
    """Eqs. 11-13: [X', Y', psi'] = [Vcx cos psi - Vcy sin psi, Vcx sin psi + Vcy cos psi, omega_z]."""
    # PRINT: eq. 13 is printed "psi' = omega_-" (garbled subscript); read as omega_z.
    return [
        Vcx * sp.cos(psi) - Vcy * sp.sin(psi),
        Vcx * sp.sin(psi) + Vcy * sp.cos(psi),
        wz,
    ]


# =====================================================================================
# Section III.A: error coordinates (eqs. 14-23)
# =====================================================================================


def rotation_BRI_printed(psi: Expr = psi) -> sp.Matrix:
    """Eq. 15: ^B R_I = [[cos psi, -sin psi, 0], [sin psi, cos psi, 0], [0, 0, 1]]."""
    return sp.Matrix(
        [[sp.cos(psi), -sp.sin(psi), 0], [sp.sin(psi), sp.cos(psi), 0], [0, 0, 1]]
    )


def rotation_IRB_printed(psi: Expr = psi) -> sp.Matrix:
    """^I R_B (text above eq. 15): the rotation from {I} to {B}, i.e. the inverse of ^B R_I."""
    # PRINT: ^I R_B is not printed as a matrix; taken as (^B R_I)^{-1} = (^B R_I)^T.
    return rotation_BRI_printed(psi).T


def tracking_error_printed(
    X: Expr = X, Y: Expr = Y, psi: Expr = psi, Xr: Expr = Xr, Yr: Expr = Yr, psi_r: Expr = psir
) -> sp.Matrix:
    """Eqs. 14, 16: e = [X_e; Y_e; psi_e] = ^I R_B (Cbar - Pbar), Cbar = [X;Y;psi], Pbar = [X_r;Y_r;psi_r]."""
    C = sp.Matrix([X, Y, psi])
    Pb = sp.Matrix([Xr, Yr, psi_r])
    return rotation_IRB_printed(psi) * (C - Pb)


def skew_S_printed(wz: Expr = wz) -> sp.Matrix:
    """Eq. 20: S(omega_z) = [[0, -omega_z, 0], [omega_z, 0, 0], [0, 0, 0]]."""
    return sp.Matrix([[0, -wz, 0], [wz, 0, 0], [0, 0, 0]])


def reference_velocity_printed(psi_r: Expr, u_r: Expr, v_r: Expr, omega_r: Expr) -> sp.Matrix:
    """Eq. 19: dPbar/dt = [X_r'; Y_r'; psi_r'] = R(psi_r) [u_r; v_r; omega_r]."""
    R = sp.Matrix(
        [[sp.cos(psi_r), -sp.sin(psi_r), 0], [sp.sin(psi_r), sp.cos(psi_r), 0], [0, 0, 1]]
    )
    return R * sp.Matrix([u_r, v_r, omega_r])


def error_derivative_printed(
    C_minus_P: sp.Matrix, Cdot: sp.Matrix, Pdot: sp.Matrix, psi: Expr = psi, wz: Expr = wz
) -> sp.Matrix:
    """Eq. 17: de/dt = -S(omega_z) ^I R_B (Cbar - Pbar) + ^I R_B (dCbar/dt - dPbar/dt)."""
    R = rotation_IRB_printed(psi)
    return -skew_S_printed(wz) * R * C_minus_P + R * (Cdot - Pdot)


def Vr_printed(Xr1: Expr, Yr1: Expr) -> Expr:
    """Text above eq. 21: V_r = sqrt(X_r'^2 + Y_r'^2)."""
    return sp.sqrt(Xr1**2 + Yr1**2)


def psibar_r_printed(Xr1: Expr, Yr1: Expr) -> Expr:
    """Text above eq. 21: psibar_r = arctan(Y_r' / X_r')."""
    # PRINT: arctan of the quotient, read literally (not atan2).
    return sp.atan(Yr1 / Xr1)


def psibar_e_printed(psi: Expr = psi, psibar_r: Expr = psir) -> Expr:
    """Text above eq. 21: psibar_e = psi - psibar_r."""
    # PRINT: printed "psibar_e = psi  psibar_r" with the operator lost (line break); read as minus.
    return psi - psibar_r


def omegabar_r_printed(Xr1: Expr, Yr1: Expr, Xr2: Expr, Yr2: Expr) -> Expr:
    """Below eq. 21: omegabar_r = d/dt arctan(Y_r'/X_r'), by the chain rule with X_r'' , Y_r''."""
    a, b = sp.symbols("_a _b", real=True)
    q = sp.atan(b / a)
    return (sp.diff(q, a) * Xr2 + sp.diff(q, b) * Yr2).subs({a: Xr1, b: Yr1}, simultaneous=True)


def error_state_rhs_printed(
    X_e: Expr,
    Y_e: Expr,
    psibar_e: Expr,
    alpha0: Expr = alpha0,
    alpha_a: Expr = alpha_a,
    omega_a: Expr = P["omega_a"],
) -> list[Expr]:
    """Eq. 21: right-hand sides for [X_e', Y_e', psibar_e', Vcx', Vcy', omega_z']."""
    # PRINT: third left-hand entry printed as "Vbar_e dot" (garbled); read as psibar_e dot.
    # PRINT: "f1(V_cx V_cy, omega_z)" missing comma; read as f1(V_cx, V_cy, omega_z).
    return [
        Vcx - Vr * sp.cos(psibar_e) + wz * Y_e,
        Vcy + Vr * sp.sin(psibar_e) - wz * X_e,
        wz - wr,
        f1_printed(Vcx, Vcy, wz) + P["K_f"] * c7_printed() * f4bar_printed(alpha0, alpha_a, omega_a),
        f2_printed(Vcx, Vcy, wz) + P["K_f"] * c8_printed() * f5bar_printed(alpha0, alpha_a, omega_a),
        f3_printed(Vcx, Vcy, wz) + P["K_m"] * c9_printed() * f6bar_printed(alpha0, alpha_a, omega_a),
    ]


def u1_printed(alpha0: Expr = alpha0, alpha_a: Expr = alpha_a) -> Expr:
    """Eq. 22: u1 = alpha_a (3 - 3/2 alpha_0^2 - 3/8 alpha_a^2)."""
    return alpha_a * (3 - sp.Rational(3, 2) * alpha0**2 - sp.Rational(3, 8) * alpha_a**2)


def u2_printed(alpha0: Expr = alpha0, alpha_a: Expr = alpha_a) -> Expr:
    """Eq. 23: u2 = alpha_a^2 alpha_0."""
    return alpha_a**2 * alpha0


# =====================================================================================
# Section III.A.2: unconstrained backstepping law (eqs. 24-46)
# =====================================================================================


def phi_printed(Y_e: Expr) -> Expr:
    """Eq. 25: phi = k_ze1 arctan(k_ze2 u_r Y_e)."""
    return K["k_ze1"] * sp.atan(K["k_ze2"] * ur * Y_e)


def Ze_printed(psibar_e: Expr, phi: Expr) -> Expr:
    """Eq. 24: Z_e = psibar_e + phi."""
    return psibar_e + phi


def V1_printed(X_e: Expr, Z_e: Expr) -> Expr:
    """Eq. 26: V1 = 1/2 X_e^2 + 1/2 Z_e^2."""
    return sp.Rational(1, 2) * X_e**2 + sp.Rational(1, 2) * Z_e**2


def Z1_printed(alpha1: Expr, alpha_d1: Expr) -> Expr:
    """Eq. 27: Z1 = alpha_1 - alpha_d1."""
    return alpha1 - alpha_d1


def Z2_printed(alpha2: Expr, alpha_d2: Expr) -> Expr:
    """Eq. 28: Z2 = alpha_2 - alpha_d2."""
    return alpha2 - alpha_d2


def alpha1_printed() -> Expr:
    """Below eq. 31: alpha_1 = V_cx."""
    return Vcx


def alpha2_printed(mu: Expr) -> Expr:
    """Below eq. 31: alpha_2 = mu omega_z."""
    return mu * wz


def V1dot_eq29_line1_printed(X_e: Expr, Xdot_e: Expr, Z_e: Expr, Zdot_e: Expr) -> Expr:
    """Eq. 29, first line: V1' = X_e X_e' + Z_e Z_e'."""
    return X_e * Xdot_e + Z_e * Zdot_e


def V1dot_eq29_line2_printed(
    X_e: Expr, Y_e: Expr, Z_e: Expr, psibar_e: Expr, mu: Expr, tau: Expr
) -> Expr:
    """Eq. 29, second line: X_e (V_cx - V_r cos psibar_e + omega_z Y_e) + Z_e (mu omega_z - omegabar_r + tau)."""
    return X_e * (Vcx - Vr * sp.cos(psibar_e) + wz * Y_e) + Z_e * (mu * wz - wr + tau)


def _D(Y_e: Expr) -> Expr:
    """The printed denominator (k_ze2 u_r Y_e)^2 + 1 of eqs. 30, 31, 40, 43."""
    return (K["k_ze2"] * ur * Y_e) ** 2 + 1


def tau_printed(Y_e: Expr, psibar_e: Expr) -> Expr:
    """Eq. 30: tau = k_ze1 k_ze2 (u_r (V_r sin psibar_e + V_cy) + u_r' Y_e) / ((k_ze2 u_r Y_e)^2 + 1)."""
    return (
        K["k_ze1"] * K["k_ze2"] * (ur * (Vr * sp.sin(psibar_e) + Vcy) + ur1 * Y_e) / _D(Y_e)
    )


def mu_printed(X_e: Expr, Y_e: Expr) -> Expr:
    """Eq. 31: mu = 1 - k_ze1 k_ze2 u_r X_e / ((k_ze2 u_r Y_e)^2 + 1)."""
    return 1 - K["k_ze1"] * K["k_ze2"] * ur * X_e / _D(Y_e)


def V1dot_eq32_printed(
    X_e: Expr,
    Y_e: Expr,
    Z_e: Expr,
    psibar_e: Expr,
    Z1: Expr,
    Z2: Expr,
    alpha_d1: Expr,
    alpha_d2: Expr,
    tau: Expr,
) -> Expr:
    """Eq. 32: X_e (Z1 + alpha_d1 - V_r cos psibar_e + omega_z Y_e) + Z_e (Z2 + alpha_d2 - omegabar_r + tau)."""
    return X_e * (Z1 + alpha_d1 - Vr * sp.cos(psibar_e) + wz * Y_e) + Z_e * (
        Z2 + alpha_d2 - wr + tau
    )


def alpha_d1_printed(X_e: Expr, Y_e: Expr, psibar_e: Expr) -> Expr:
    """Eq. 33: alpha_d1 = V_r cos psibar_e - omega_z Y_e - K_Xe X_e."""
    return Vr * sp.cos(psibar_e) - wz * Y_e - K["K_Xe"] * X_e


def alpha_d2_printed(Z_e: Expr, tau: Expr) -> Expr:
    """Eq. 34: alpha_d2 = omegabar_r - tau - K_Ze Z_e."""
    return wr - tau - K["K_Ze"] * Z_e


def V1dot_eq35_printed(X_e: Expr, Z_e: Expr, Z1: Expr, Z2: Expr) -> Expr:
    """Eq. 35: V1' = X_e (Z1 - K_Xe X_e) + Z_e (Z2 - K_Ze Z_e)."""
    return X_e * (Z1 - K["K_Xe"] * X_e) + Z_e * (Z2 - K["K_Ze"] * Z_e)


def V2_printed(V1: Expr, Z1: Expr, Z2: Expr) -> Expr:
    """Eq. 36: V2 = V1 + 1/2 Z1^2 + 1/2 Z2^2."""
    return V1 + sp.Rational(1, 2) * Z1**2 + sp.Rational(1, 2) * Z2**2


def V2dot_eq37_printed(V1dot: Expr, Z1: Expr, Z1dot: Expr, Z2: Expr, Z2dot: Expr) -> Expr:
    """Eq. 37: V2' = V1' + Z1' Z1 + Z2' Z2."""
    return V1dot + Z1dot * Z1 + Z2dot * Z2


def Gamma1_lhs_coefficients_printed(Y_e: Expr) -> tuple[Expr, Expr]:
    """Eq. 38 left side K_f c7 u1 + K_m c9 Y_e u2: the coefficients (K_f c7, K_m c9 Y_e)."""
    # SUSPICIOUS: eqs. 2-4, 8-10, 22-23 give K_f c7 omega_alpha^2 u1 etc.; omega_alpha^2 is absent here.
    return (P["K_f"] * c7_printed(), P["K_m"] * c9_printed() * Y_e)


def Gamma1_lhs_printed(Y_e: Expr, u1: Expr = u1, u2: Expr = u2) -> Expr:
    """Eq. 38 left side: K_f c7 u1 + K_m c9 Y_e u2."""
    a, b = Gamma1_lhs_coefficients_printed(Y_e)
    return a * u1 + b * u2


def Gamma1_printed(
    f1: Expr,
    f3: Expr,
    psibar_e: Expr,
    psibar_e_dot: Expr,
    Y_e: Expr,
    Ydot_e: Expr,
    Xdot_e: Expr,
    Z1: Expr,
) -> Expr:
    """Eq. 38 right side Gamma_1 = -f1 + V_r' cos psibar_e - V_r sin(psibar_e) psibar_e' - f3 Y_e
    - omega_z Y_e' - K_Xe X_e' - K_{z1} Z1."""
    # PRINT: K_{z_1} (lower-case z here, K_{Z_1} in Sec. IV, K_1 in eq. 45) -> K["K_1"].
    return (
        -f1
        + Vr1 * sp.cos(psibar_e)
        - Vr * sp.sin(psibar_e) * psibar_e_dot
        - f3 * Y_e
        - wz * Ydot_e
        - K["K_Xe"] * Xdot_e
        - K["K_1"] * Z1
    )


def eta_printed(Y_e: Expr, mu: Expr) -> Expr:
    """Eq. 43: eta = k_ze1 k_ze2 u_r K_f c8 / ((k_ze2 u_r Y_e)^2 + 1) + K_m c9 mu."""
    # SUSPICIOUS: omega_alpha^2 (present in eqs. 9-10 via u2 of eq. 23) is absent.
    return (
        K["k_ze1"] * K["k_ze2"] * ur * P["K_f"] * c8_printed() / _D(Y_e)
        + P["K_m"] * c9_printed() * mu
    )


def Gamma2_lhs_printed(eta: Expr, u2: Expr = u2) -> Expr:
    """Eq. 39 left side: eta u2 (coefficient eta of eq. 43)."""
    return eta * u2


def Gamma2_printed(
    f3: Expr, mu: Expr, mu_dot: Expr, delta: Expr, Zdot_e: Expr, Z2: Expr
) -> Expr:
    """Eq. 39 right side Gamma_2 = -f3 mu - mu' omega_z + omegabar_r' - delta - K_Ze Z_e' - K_{Z2} Z2."""
    return -f3 * mu - mu_dot * wz + wr1 - delta - K["K_Ze"] * Zdot_e - K["K_2"] * Z2


def F_printed(Y_e: Expr, Ydot_e: Expr, psibar_e: Expr, psibar_e_dot: Expr, f2: Expr) -> Expr:
    """Eq. 41: F = u_r'' Y_e + u_r' Y_e' + u_r' (V_r sin psibar_e + V_cy)
    + u_r (V_r' sin psibar_e + V_r cos(psibar_e) psibar_e' + f2)."""
    return (
        ur2 * Y_e
        + ur1 * Ydot_e
        + ur1 * (Vr * sp.sin(psibar_e) + Vcy)
        + ur * (Vr1 * sp.sin(psibar_e) + Vr * sp.cos(psibar_e) * psibar_e_dot + f2)
    )


def G_printed(Y_e: Expr, Ydot_e: Expr, psibar_e: Expr) -> Expr:
    """Eq. 42: G = 2 k_ze2 Y_e u_r (u_r Y_e' + Y_e u_r') (u_r (V_r sin psibar_e + V_cy) + Y_e u_r')."""
    # SUSPICIOUS: d/dt[(k_ze2 u_r Y_e)^2 + 1] carries k_ze2^2; the print has k_ze2 once
    # (k_ze1 k_ze2 G / D^2 then has units m^2/s^3, not 1/s^2).
    return (
        2
        * K["k_ze2"]
        * Y_e
        * ur
        * (ur * Ydot_e + Y_e * ur1)
        * (ur * (Vr * sp.sin(psibar_e) + Vcy) + Y_e * ur1)
    )


def delta_printed(F: Expr, G: Expr, Y_e: Expr) -> Expr:
    """Eq. 40: delta = k_ze1 k_ze2 F / ((k_ze2 u_r Y_e)^2 + 1) - k_ze1 k_ze2 G / ((k_ze2 u_r Y_e)^2 + 1)^2."""
    D = _D(Y_e)
    return K["k_ze1"] * K["k_ze2"] * F / D - K["k_ze1"] * K["k_ze2"] * G / D**2


def V2dot_eq44_printed(X_e: Expr, Z_e: Expr, Z1: Expr, Z2: Expr) -> Expr:
    """Eq. 44: V2' = -K_Xe X_e^2 - K_Ze Z_e^2 + X_e Z1 + Z_e Z2 - K_1 Z1^2 - K_2 Z2^2."""
    return (
        -K["K_Xe"] * X_e**2
        - K["K_Ze"] * Z_e**2
        + X_e * Z1
        + Z_e * Z2
        - K["K_1"] * Z1**2
        - K["K_2"] * Z2**2
    )


def V2dot_eq45_printed(X_e: Expr, Z_e: Expr, Z1: Expr, Z2: Expr) -> Expr:
    """Eq. 45: V2' = -K_Xe (X_e - Z1/(2K_Xe))^2 - K_Ze (Z_e - Z2/(2K_Ze))^2
    - Z1^2 (K_1 - 1/(4K_Xe)) - Z2^2 (K_2 - 1/(4K_Ze))."""
    KX, KZ = K["K_Xe"], K["K_Ze"]
    return (
        -KX * (X_e - Z1 / (2 * KX)) ** 2
        - KZ * (Z_e - Z2 / (2 * KZ)) ** 2
        - Z1**2 * (K["K_1"] - 1 / (4 * KX))
        - Z2**2 * (K["K_2"] - 1 / (4 * KZ))
    )


def eq46_matrix_printed(Y_e: Expr, eta: Expr) -> sp.Matrix:
    """Eq. 46: M = [[K_f c7, K_m c9 Y_e], [0, eta]]."""
    return sp.Matrix([[P["K_f"] * c7_printed(), P["K_m"] * c9_printed() * Y_e], [0, eta]])


def u_eq46_printed(Y_e: Expr, eta: Expr, Gamma1: Expr, Gamma2: Expr) -> sp.Matrix:
    """Eq. 46: [u1; u2] = M^{-1} [Gamma_1; Gamma_2]."""
    return eq46_matrix_printed(Y_e, eta).inv() * sp.Matrix([Gamma1, Gamma2])


# =====================================================================================
# Section III.A.3: law with input constraints (auxiliary system, eqs. 48-60)
# =====================================================================================


def auxiliary_system_printed(
    Y_e: Expr,
    eta: Expr,
    u1: Expr = u1,
    u2: Expr = u2,
    v1: Expr = v1,
    v2: Expr = v2,
    lam1: Expr = lam1,
    lam2: Expr = lam2,
    lam3: Expr = lam3,
    lam4: Expr = lam4,
) -> list[Expr]:
    """Auxiliary system (printed garbled, labelled (38) a second time): [lambda_1' .. lambda_4']."""
    # PRINT: the cases-block is printed fused with a fragment of eq. 38 and labelled "(38)";
    # untangled as the four lambda-dot equations below, signs as printed.
    z1, z2, z3, z4 = K["zeta_1"], K["zeta_2"], K["zeta_3"], K["zeta_4"]
    return [
        -z1 * lam1 + lam2,
        -z2 * lam2 + P["K_f"] * c7_printed() * (u1 - v1) + Y_e * P["K_m"] * c9_printed() * (u2 - v2),
        -z3 * lam3 + lam4,
        # SUSPICIOUS: "-eta(u2 - v2)": with Zbar_2 = alpha_2 - alpha_d2 - lambda_4 (eq. 51) the
        # u2 terms of Zbar_2' do not cancel (2 eta u2 - eta v2); lambda_2' uses "+".
        -z4 * lam4 - eta * (u2 - v2),
    ]


def Xbar_e_printed(X_e: Expr, lam1: Expr = lam1) -> Expr:
    """Eq. 48: Xbar_e = X_e - lambda_1."""
    return X_e - lam1


def Zbar_e_printed(Z_e: Expr, lam3: Expr = lam3) -> Expr:
    """Eq. 49: Zbar_e = Z_e - lambda_3."""
    return Z_e - lam3


def Zbar1_printed(alpha1: Expr, alpha_d1: Expr, lam2: Expr = lam2) -> Expr:
    """Eq. 50: Zbar_1 = alpha_1 - alpha_d1 - lambda_2."""
    return alpha1 - alpha_d1 - lam2


def Zbar2_printed(alpha2: Expr, alpha_d2: Expr, lam4: Expr = lam4) -> Expr:
    """Eq. 51: Zbar_2 = alpha_2 - alpha_d2 - lambda_4."""
    return alpha2 - alpha_d2 - lam4


def V1bar_printed(Xbar_e: Expr, Zbar_e: Expr) -> Expr:
    """Eq. 52: Vbar_1 = 1/2 Xbar_e^2 + 1/2 Zbar_e^2."""
    return sp.Rational(1, 2) * Xbar_e**2 + sp.Rational(1, 2) * Zbar_e**2


def alpha_d1_bar_printed(Y_e: Expr, psibar_e: Expr, Xbar_e: Expr, lam1: Expr = lam1) -> Expr:
    """Eq. 53: alpha_d1 = V_r cos psibar_e - omega_z Y_e - K_Xe Xbar_e - zeta_1 lambda_1."""
    return Vr * sp.cos(psibar_e) - wz * Y_e - K["K_Xe"] * Xbar_e - K["zeta_1"] * lam1


def alpha_d2_bar_printed(tau: Expr, Zbar_e: Expr, lam3: Expr = lam3) -> Expr:
    """Eq. 54: alpha_d2 = omegabar_r - tau - K_Ze Zbar_e - zeta_3 lambda_3."""
    return wr - tau - K["K_Ze"] * Zbar_e - K["zeta_3"] * lam3


def V1bar_dot_eq55_printed(Xbar_e: Expr, Zbar_e: Expr, Zbar1: Expr, Zbar2: Expr) -> Expr:
    """Eq. 55: Vbar_1' = Xbar_e (Zbar_1 - K_Xe Xbar_e) + Zbar_e (Zbar_2 - K_Ze Zbar_e)."""
    return Xbar_e * (Zbar1 - K["K_Xe"] * Xbar_e) + Zbar_e * (Zbar2 - K["K_Ze"] * Zbar_e)


def V2bar_printed(V1bar: Expr, Zbar1: Expr, Zbar2: Expr) -> Expr:
    """Eq. 56: Vbar_2 = Vbar_1 + 1/2 Zbar_1^2 + 1/2 Zbar_2^2."""
    return V1bar + sp.Rational(1, 2) * Zbar1**2 + sp.Rational(1, 2) * Zbar2**2


def V2bar_dot_eq57_printed(
    V1bar_dot: Expr, Zbar1: Expr, Zbar1_dot: Expr, Zbar2: Expr, Zbar2_dot: Expr
) -> Expr:
    """Eq. 57: Vbar_2' = Vbar_1' + Zbar_1' Zbar_1 + Zbar_2' Zbar_2."""
    return V1bar_dot + Zbar1_dot * Zbar1 + Zbar2_dot * Zbar2


def Gamma1bar_lhs_coefficients_printed(Y_e: Expr) -> tuple[Expr, Expr]:
    """Eq. 58 left side K_f c7 v1 + K_m c9 Y_e v2: the coefficients (K_f c7, K_m c9 Y_e)."""
    # SUSPICIOUS: omega_alpha^2 absent, as in eq. 38.
    return (P["K_f"] * c7_printed(), P["K_m"] * c9_printed() * Y_e)


def Gamma1bar_lhs_printed(Y_e: Expr, v1: Expr = v1, v2: Expr = v2) -> Expr:
    """Eq. 58 left side: K_f c7 v1 + K_m c9 Y_e v2."""
    a, b = Gamma1bar_lhs_coefficients_printed(Y_e)
    return a * v1 + b * v2


def Gamma1bar_printed(
    f1: Expr,
    f3: Expr,
    psibar_e: Expr,
    psibar_e_dot: Expr,
    Y_e: Expr,
    Ydot_e: Expr,
    Xbar_e_dot: Expr,
    Zbar1: Expr,
    lam1: Expr = lam1,
    lam2: Expr = lam2,
) -> Expr:
    """Eq. 58 right side: -f1 + V_r' cos psibar_e - V_r sin(psibar_e) psibar_e' - f3 Y_e - omega_z Y_e'
    - K_Xe Xbar_e' + zeta_1^2 lambda_1 - (zeta_1 + zeta_2) lambda_2 - K_{z1} Zbar_1."""
    # PRINT: uses Xbar_e dot (not X_e dot as in eq. 38); K_{z_1} -> K["K_1"].
    z1, z2 = K["zeta_1"], K["zeta_2"]
    return (
        -f1
        + Vr1 * sp.cos(psibar_e)
        - Vr * sp.sin(psibar_e) * psibar_e_dot
        - f3 * Y_e
        - wz * Ydot_e
        - K["K_Xe"] * Xbar_e_dot
        + z1**2 * lam1
        - (z1 + z2) * lam2
        - K["K_1"] * Zbar1
    )


def Gamma2bar_lhs_printed(eta: Expr, v2: Expr = v2) -> Expr:
    """Eq. 59 left side: eta v2 (coefficient eta of eq. 43)."""
    return eta * v2


def Gamma2bar_printed(
    f3: Expr,
    mu: Expr,
    mu_dot: Expr,
    delta: Expr,
    Zbar_e_dot: Expr,
    Zbar2: Expr,
    lam3: Expr = lam3,
    lam4: Expr = lam4,
) -> Expr:
    """Eq. 59 right side: -f3 mu - mu' omega_z + omegabar_r' - delta - K_Ze Zbar_e' + zeta_3^2 lambda_3
    - (zeta_3 + zeta_4) lambda_4 - K_{Z2} Zbar_2."""
    z3, z4 = K["zeta_3"], K["zeta_4"]
    return (
        -f3 * mu
        - mu_dot * wz
        + wr1
        - delta
        - K["K_Ze"] * Zbar_e_dot
        + z3**2 * lam3
        - (z3 + z4) * lam4
        - K["K_2"] * Zbar2
    )


def V2bar_dot_eq60_printed(Xbar_e: Expr, Zbar_e: Expr, Zbar1: Expr, Zbar2: Expr) -> Expr:
    """Eq. 60: Vbar_2' = -K_Xe (Xbar_e - Zbar_1/(2K_Xe))^2 - K_Ze (Zbar_e - Zbar_2/(2K_Ze))^2
    - Zbar_1^2 (K_1 - 1/(4K_Xe)) - Zbar_2^2 (K_2 - 1/(4K_Ze))."""
    KX, KZ = K["K_Xe"], K["K_Ze"]
    return (
        -KX * (Xbar_e - Zbar1 / (2 * KX)) ** 2
        - KZ * (Zbar_e - Zbar2 / (2 * KZ)) ** 2
        - Zbar1**2 * (K["K_1"] - 1 / (4 * KX))
        - Zbar2**2 * (K["K_2"] - 1 / (4 * KZ))
    )


# =====================================================================================
# Stability conditions (below eqs. 45 and 60)
# =====================================================================================


def stability_conditions_printed(constrained: bool = False) -> list[sp.core.relational.Relational]:
    """Below eq. 45 (constrained=False) and below eq. 60 (constrained=True), printed identically:
    K_Xe > 0, K_Ze > 0, K_1 > 1/(4 K_Xe), K_2 > 1/(4 K_Ze)."""
    # PRINT: below eq. 60 the conclusion reads "Vbar_2 < 0" (dot missing); only the gain
    # conditions are returned here.
    # SUSPICIOUS: the Sec. IV gains violate the last one: K_2 = 0.2 < 1/(4*0.7) = 0.357.
    KX, KZ = K["K_Xe"], K["K_Ze"]
    return [
        sp.StrictGreaterThan(KX, 0),
        sp.StrictGreaterThan(KZ, 0),
        sp.StrictGreaterThan(K["K_1"], 1 / (4 * KX)),
        sp.StrictGreaterThan(K["K_2"], 1 / (4 * KZ)),
    ]


# =====================================================================================
# Section IV: Table I, printed gains, trajectories of eq. 61
# =====================================================================================

# Table I, keyed by the names of derivation.params (SI units as printed).
TABLE_I_PRINTED: dict[str, float] = {
    "m_b": 0.725,
    "m_ax": -0.217,
    "m_ay": -0.7888,
    "c": 0.105,
    "J_az": -7.93e-4,
    "L": 0.071,
    "J_bz": 2.66e-3,
    "d": 0.04,
    "rho": 1000.0,
    "S": 0.03,
    "C_D": 0.97,
    "C_L": 3.9047,
    "K_D": 4.5e-3,  # printed unit kg m^2
    "K_f": 0.7,
    "K_m": 0.45,  # "K_m (averaged)"
}

# Sec. IV controller / PI / limit values, keyed by the printed names.
GAINS_PRINTED: dict[str, float] = {
    "K_Xe": 0.6,
    "K_Ze": 0.7,
    "K_Z1": 0.46,
    "K_Z2": 0.2,
    "zeta_1": 0.4,
    "zeta_2": 0.8,
    "zeta_3": 0.9,
    "zeta_4": 0.9,
    "K_Ze1": 5.0,  # PRINT: printed K_{Ze_1}; it is k_{z_e1} of eq. 25
    "K_Ze2": 63.3,  # PRINT: printed K_{Ze_2}; it is k_{z_e2} of eq. 25
    "K_P1": 3.5,
    "K_P2": 0.85,
    "K_I1": 0.021,
    "K_I2": 0.023,
    "alpha0_min_deg": -50.0,
    "alpha0_max_deg": 50.0,
    "alpha_a_max_deg": 30.0,  # PRINT: alpha_a_min is named in the text but no value is printed
    "t_s": 0.66,  # s
    "omega_alpha": 3.0 * math.pi,  # PRINT: printed "omega_Omega = 3 pi"; read as omega_alpha
}

# The same backstepping gains keyed by derivation.params gain names (K["..."]).
GAINS_PRINTED_BY_PARAM_NAME: dict[str, float] = {
    "K_Xe": GAINS_PRINTED["K_Xe"],
    "K_Ze": GAINS_PRINTED["K_Ze"],
    "K_1": GAINS_PRINTED["K_Z1"],
    "K_2": GAINS_PRINTED["K_Z2"],
    "zeta_1": GAINS_PRINTED["zeta_1"],
    "zeta_2": GAINS_PRINTED["zeta_2"],
    "zeta_3": GAINS_PRINTED["zeta_3"],
    "zeta_4": GAINS_PRINTED["zeta_4"],
    "k_ze1": GAINS_PRINTED["K_Ze1"],
    "k_ze2": GAINS_PRINTED["K_Ze2"],
}


def line_trajectory_printed(t: Expr = t) -> dict[str, Expr]:
    """Eq. 61 (line): X_r' = u_r, Y_r' = 0, psi_r' = omega_r; u_r = 0.02 m/s, v_r = 0, omega_r = 0.

    Keys: X_r, X_r1, X_r2, X_r3, Y_r, Y_r1, Y_r2, Y_r3, u_r, u_r1, u_r2, v_r, omega_r, psi_r_dot.
    """
    # ASSUMPTION (not printed): X_r(0) = 0, Y_r(0) = 0.
    u_r = sp.Float(0.02)
    Xr1_ = u_r + 0 * t
    Yr1_ = sp.Integer(0) + 0 * t
    return {
        "X_r": u_r * t,
        "X_r1": Xr1_,
        "X_r2": sp.diff(Xr1_, t),
        "X_r3": sp.diff(Xr1_, t, 2),
        "Y_r": sp.Integer(0),
        "Y_r1": Yr1_,
        "Y_r2": sp.diff(Yr1_, t),
        "Y_r3": sp.diff(Yr1_, t, 2),
        "u_r": u_r,
        "u_r1": sp.Integer(0),
        "u_r2": sp.Integer(0),
        "v_r": sp.Integer(0),
        "omega_r": sp.Integer(0),
        "psi_r_dot": sp.Integer(0),
    }


def circle_trajectory_printed(t: Expr = t) -> dict[str, Expr]:
    """Eq. 61 (circle): X_r' = R1 omega_r cos(omega_r t), Y_r' = -R1 omega_r sin(omega_r t),
    psi_r' = omega_r; R1 = 0.2 m, omega_r = 0.09 rad/s.

    Keys: X_r, X_r1, X_r2, X_r3, Y_r, Y_r1, Y_r2, Y_r3, R1, omega_r, psi_r_dot.
    u_r (needed by eqs. 25, 30, 31) is not printed for the circle, so it is not given here.
    """
    # ASSUMPTION (not printed): X_r = R1 sin(omega_r t), Y_r = R1 cos(omega_r t).
    # SUSPICIOUS: these velocities turn clockwise (atan(Y_r'/X_r') = -omega_r t), while the
    # print states psi_r' = +omega_r.
    R1 = sp.Float(0.2)
    w = sp.Float(0.09)
    Xr1_ = R1 * w * sp.cos(w * t)
    Yr1_ = -R1 * w * sp.sin(w * t)
    return {
        "X_r": R1 * sp.sin(w * t),
        "X_r1": Xr1_,
        "X_r2": sp.diff(Xr1_, t),
        "X_r3": sp.diff(Xr1_, t, 2),
        "Y_r": R1 * sp.cos(w * t),
        "Y_r1": Yr1_,
        "Y_r2": sp.diff(Yr1_, t),
        "Y_r3": sp.diff(Yr1_, t, 2),
        "R1": R1,
        "omega_r": w,
        "psi_r_dot": w,
    }
