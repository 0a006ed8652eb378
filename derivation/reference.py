"""Path quantities of the reference, derived from its jet (text below eq. 20 and eq. 21).

psi_bar_r = atan2(Y_r', X_r'),  V_r = sqrt(X_r'^2 + Y_r'^2),  omega_bar_r = d/dt psi_bar_r, and the time
derivatives the law needs (V_r', omega_bar_r'), all by the chain-rule operator over the jet
X_r -> X_r' -> X_r'' -> X_r''' (same for Y_r). Nothing here is typed in from the paper.
"""

from __future__ import annotations

import sympy as sp

from .chain_rule import TimeDerivative
from .symbols import Vr, Vr1, Xr1, Xr2, Xr3, Yr1, Yr2, Yr3, psir, wr, wr1

# d/dt over the planar jet: the third derivatives have no known rate, so fourth-order terms are an error.
JET_DT = TimeDerivative({Xr1: Xr2, Xr2: Xr3, Yr1: Yr2, Yr2: Yr3}, constants=())


def _collapse_speed(expr: sp.Expr) -> sp.Expr:
    """Rewrite X_r'^2 + Y_r'^2 as V_r^2 where SymPy can see it (keeps generated expressions small)."""
    q = sp.Symbol("_q", positive=True)
    return sp.simplify(expr.subs(Xr1**2 + Yr1**2, q)).subs(q, Xr1**2 + Yr1**2)


def path_quantities() -> dict[sp.Symbol, sp.Expr]:
    """psi_bar_r, V_r, V_r', omega_bar_r, omega_bar_r' as expressions of the jet (eq. 21 and below)."""
    heading = sp.atan2(Yr1, Xr1)
    speed = sp.sqrt(Xr1**2 + Yr1**2)
    speed_rate = _collapse_speed(JET_DT(speed))
    turn_rate = _collapse_speed(JET_DT(heading))
    turn_accel = _collapse_speed(JET_DT(turn_rate))
    return {psir: heading, Vr: speed, Vr1: speed_rate, wr: turn_rate, wr1: turn_accel}


def path_speed_jet() -> list[sp.Expr]:
    """[V_r, V_r', V_r''] of the jet: the default desired surge u_r and its derivatives (issue 3)."""
    q = path_quantities()
    return [q[Vr], q[Vr1], _collapse_speed(JET_DT(q[Vr1]))]


def reference_rates() -> dict[sp.Symbol, sp.Expr]:
    """Rates of the path quantities as symbols, for the law's chain rule (V_r'' is not needed)."""
    return {psir: wr, Vr: Vr1, wr: wr1}
