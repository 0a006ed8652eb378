"""Every SymPy symbol of the derivation, with the order of the vectors of the generated API.

All symbols are real. Units: m, rad, s. Vector orders here are the orders of the generated
functions' inputs (``docs/interfaces.md``).
"""

from __future__ import annotations

import sympy as sp

from .params import K, K_VECTOR, KI, KI_VECTOR, P, P_VECTOR  # noqa: F401  (re-exported)


def _real(names: str) -> tuple[sp.Symbol, ...]:
    return sp.symbols(names, real=True)


# Plant state x = [X, Y, psi, V_cx, V_cy, omega_z]  (m, m, rad, m/s, m/s, rad/s), eqs. 2-4, 11-13.
X, Y, psi, Vcx, Vcy, wz = _real("X Y psi V_cx V_cy omega_z")
STATE = [X, Y, psi, Vcx, Vcy, wz]

# Auxiliary system state lam = [lambda_1 .. lambda_4], eqs. 48-51 (units of X_e, V_cx, Z_e, mu*omega_z).
lam1, lam2, lam3, lam4 = _real("lambda_1 lambda_2 lambda_3 lambda_4")
LAM = [lam1, lam2, lam3, lam4]

# Reference jet ref = [X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''].
Xr, Xr1, Xr2, Xr3 = _real("X_r X_r1 X_r2 X_r3")
Yr, Yr1, Yr2, Yr3 = _real("Y_r Y_r1 Y_r2 Y_r3")
ur, ur1, ur2 = _real("u_r u_r1 u_r2")
REF = [Xr, Xr1, Xr2, Xr3, Yr, Yr1, Yr2, Yr3, ur, ur1, ur2]

# Path quantities derived from the jet (eq. 21 and below): psi_bar_r = atan2(Y_r', X_r'), V_r = |P'|,
# their derivatives, omega_bar_r = d/dt psi_bar_r and its derivative.
psir, Vr, Vr1, wr, wr1 = _real("psibar_r V_r V_r1 omegabar_r omegabar_r1")
PATH = [psir, Vr, Vr1, wr, wr1]

# Control inputs of eqs. 22-23 (implementable u, nominal v) and tail-beat parameters (rad).
u1, u2 = _real("u_1 u_2")
v1, v2 = _real("v_1 v_2")
U = [u1, u2]
V = [v1, v2]
alpha0, alpha_a = _real("alpha_0 alpha_a")
TAIL = [alpha0, alpha_a]

# Instantaneous tail angle jet for the tail-beat-resolved model: [alpha, alpha', alpha''].
alpha, alpha_d, alpha_dd = _real("alpha alpha_dot alpha_ddot")
ALPHA_JET = [alpha, alpha_d, alpha_dd]

# Uniform water current in the inertial frame {I}: w = [w_x, w_y] (m/s). The body velocities of STATE are then
# relative to the water (derivation/resolved_model.py ``resolved_dynamics_in_current``).
w_x, w_y = _real("w_x w_y")
CURRENT = [w_x, w_y]

# Integral states of the "integral" law variant (derivation/tracking.py): xi = [xi_x, xi_y] (m s) with
# xi_x' = g(X_e; band_x), xi_y' = g(Y_e; band_y), g(e; b) = e / (1 + (e/b)^2).
xi_x, xi_y = _real("xi_x xi_y")
XI = [xi_x, xi_y]

# Error coordinates (eq. 16 with psi_bar_e = psi - psi_bar_r): the law is derived in these, and the
# generated code computes them from x and ref by eq. 16.
Xe, Ye, psie = _real("X_e Y_e psibar_e")
ERROR = [Xe, Ye, psie]
