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
        out.append(GainCondition(sp.expand(block.det()), f"V2' < 0 needs det of the {name} block of Q positive (eq. 45/60)"))
    design = derive()
    lam = list(design.lam_rates)
    jac = sp.Matrix([design.lam_rates[s] for s in lam]).jacobian(lam)
    for ev in sorted(jac.eigenvals(), key=str):
        out.append(GainCondition(-ev, "auxiliary system (lambda) must be Hurwitz when u = v"))
    out.append(GainCondition(K["k_ze1"], "eq. 25 takes k_ze1 > 0"))
    out.append(GainCondition(K["k_ze2"], "eq. 25 takes k_ze2 > 0"))
    return out
