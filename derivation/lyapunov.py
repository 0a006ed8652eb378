"""Gain conditions derived from the Lyapunov analysis (eqs. 44-45, 55-57, 60) and the auxiliary system.

Along the closed loop the compensated errors w = (Xbar_e, Zbar_e, Zbar_1, Zbar_2) obey
Xbar_e' = Zbar_1 - K_Xe Xbar_e, Zbar_e' = Zbar_2 - K_Ze Zbar_e (first stage, by construction of alpha_d) and
Zbar_i' = -K_i Zbar_i (second stage, by the law). ``closed_loop_V2_rate`` forms V2' = sum_i w_i w_i' from
those derived rates; V2' = -w^T Q w, and the conditions are Sylvester's criterion for Q > 0, block by block.
The auxiliary system must be Hurwitz when u = v (its eigenvalues are -zeta_i), and eq. 25 asks k_ze1,
k_ze2 > 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .params import K
from .tracking import BacksteppingDesign, derive


@dataclass(frozen=True)
class GainCondition:
    """``expr > 0`` must hold; ``why`` says which property fails otherwise."""

    expr: sp.Expr
    why: str


W = sp.symbols("Xbar_e Zbar_e Zbar_1 Zbar_2", real=True)


def closed_loop_V2_rate() -> sp.Expr:
    """V2' as a quadratic form in w (eq. 60; eq. 44 at lambda = 0)."""
    xb, zb, z1, z2 = W
    rates = (z1 - K["K_Xe"] * xb, z2 - K["K_Ze"] * zb, -K["K_1"] * z1, -K["K_2"] * z2)
    return sp.expand(sum(wi * ri for wi, ri in zip(W, rates)))


def first_stage_identities(design: BacksteppingDesign) -> tuple[sp.Expr, sp.Expr]:
    """Xbar_e' - (Zbar_1 - K_Xe Xbar_e) and Zbar_e' - (Zbar_2 - K_Ze Zbar_e), simplified (both must be 0)."""
    d = design.dt
    return (
        sp.simplify(d(design.Xe_bar) - (design.Z1 - K["K_Xe"] * design.Xe_bar)),
        sp.simplify(d(design.Ze_bar) - (design.Z2 - K["K_Ze"] * design.Ze_bar)),
    )


def gain_conditions() -> list[GainCondition]:
    """All conditions on the gain vector k; each entry must be > 0."""
    v2dot = closed_loop_V2_rate()
    q = -sp.hessian(v2dot, W) / 2
    out: list[GainCondition] = []
    for (i, j), name in (((0, 2), "X_e/Z_1"), ((1, 3), "Z_e/Z_2")):
        block = sp.Matrix([[q[i, i], q[i, j]], [q[j, i], q[j, j]]])
        out.append(GainCondition(sp.simplify(block[0, 0]), f"V2' < 0 needs the {name} block of Q positive (eq. 45/60)"))
        out.append(GainCondition(sp.expand(block.det()),
                                 f"V2' < 0 needs det of the {name} block of Q positive (eq. 45/60)"))
    design = derive()
    lam = list(design.lam_rates)
    jac = sp.Matrix([design.lam_rates[s] for s in lam]).jacobian(lam)
    for ev in sorted(jac.eigenvals(), key=str):
        out.append(GainCondition(-ev, "auxiliary system (lambda) must be Hurwitz when u = v"))
    out.append(GainCondition(K["k_ze1"], "eq. 25 takes k_ze1 > 0"))
    out.append(GainCondition(K["k_ze2"], "eq. 25 takes k_ze2 > 0"))
    return out


def integral_zero_dynamics() -> dict[str, sp.Matrix]:
    """Linearised dynamics of the integral law's errors on the manifold its design stabilises (law "integral").

    With E_x = X_e + k_ix xi_x = 0, Z_e = psi_bar_e + phi + k_iy xi_y = 0 and lambda = 0 (the compensated errors
    decayed), on a straight reference at rest in sway and yaw (V_cy = omega_z = 0, omega_bar_r = 0, u_r = V_r > 0,
    u_r' = 0), what remains are (X_e, xi_x) with X_e = -k_ix xi_x and (Y_e, xi_y) with psi_bar_e = -phi - k_iy xi_y.
    Returns the Jacobians at the origin of xi_x' (in xi_x) and of (Y_e', xi_y') (in (Y_e, xi_y)), from the
    derived error rates and integrands (nothing typed in). This is a reduced analysis: the sway and yaw
    dynamics are held at rest; the sampled-data map (robofish.runtime.sampled_data) checks the full loop.
    """
    from .symbols import Vcy, Vr, Xe, Ye, psie, ur, ur1, wr, wz, xi_x, xi_y

    d = derive("consistent", "integral")
    straight = {Vcy: 0, wz: 0, wr: 0, ur1: 0}
    xe_on = sp.solve(sp.Eq(d.Ex, 0), Xe)[0]
    psie_on = sp.solve(sp.Eq(d.Ze, 0), psie)[0]
    xi_x_rate = d.xi_rates[xi_x].subs(Xe, xe_on)
    ye_rate = d.error_rates[Ye].subs(straight).subs({psie: psie_on, Xe: 0}).subs(ur, Vr)
    xi_y_rate = d.xi_rates[xi_y]
    at0 = {xi_x: 0, xi_y: 0, Ye: 0}
    jx = sp.Matrix([[sp.diff(xi_x_rate, xi_x)]]).subs(at0)
    jy = sp.Matrix([ye_rate.subs(ur, Vr), xi_y_rate]).jacobian([Ye, xi_y]).subs(at0)
    return {"along": sp.simplify(jx), "lateral": sp.simplify(jy)}


def integral_gain_conditions() -> list[GainCondition]:
    """Routh-Hurwitz conditions of ``integral_zero_dynamics`` (each expression > 0), for V_r > 0."""
    from .symbols import Vr

    zd = integral_zero_dynamics()
    pos = sp.Symbol("V_r_pos", positive=True)
    out = [GainCondition(sp.simplify(-zd["along"][0, 0]), "along-track integral (X_e, xi_x) decays on E_x = 0")]
    jy = zd["lateral"].subs(Vr, pos)
    out.append(GainCondition(sp.simplify(-jy.trace() / pos**2),
                             "lateral (Y_e, xi_y) on Z_e = 0: trace < 0 (per unit V_r^2)"))
    out.append(GainCondition(sp.simplify(jy.det() / pos), "lateral (Y_e, xi_y) on Z_e = 0: det > 0 (per unit V_r)"))
    return out
