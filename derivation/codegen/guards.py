"""Numerical guards of the generated functions, applied on top of the exact derivation (docs/derivation.md).

- reference speed: if V_r < V_MIN the reference velocity is lifted to V_MIN in its own direction (+X if at
  rest) before the path quantities are formed; flag ``ref_slow`` (``guarded_jet``).
- eta: if |eta| < ETA_FLOOR_REL * omega_a^2 |K_m c9| the law divides by that floor with eta's sign
  (sign(0) := +1); flag ``eta_singular`` (law.py). The auxiliary system keeps the true eta.
- accepted domain of the APIs: 0 < dt <= DT_MAX, max(zeta_i) dt <= ZETA_DT_MAX (domain.py), tail limits within
  +-HALF_PI.
``GUARDS`` is the table exported to the generated Python (``robofish.generated.GUARDS``) and C (robofish_config.h).
"""

from __future__ import annotations

import math

import casadi as ca

V_MIN = 1e-4  # m/s, slowest reference speed the law uses as is
SPEED_TINY = 1e-30  # m/s, below this the lift's scale V_MIN/speed is capped (finite in float32 too)
ETA_FLOOR_REL = 1e-3  # eta floor relative to omega_a^2 |K_m c9| (i.e. mu-equivalent 1e-3)
NEWTON_ITERATIONS = 6  # monotone Newton steps of the tail inversion (numerics.tail_inverse)
GOVERNOR_BISECTIONS = 10  # bisection steps of the desired-surge governor: g resolved to (1 - g_min) / 2^10
EXPM_DEGREE = 8  # Taylor degree of the auxiliary system's matrix exponential
EXPM_SQUARINGS = 5
ZETA_DT_MAX = 16.0  # max zeta_i * dt of the auxiliary update: ||M / 2^5|| <= 0.5 (Taylor-8 error < 1e-7 there)
DT_MAX = 5.0  # s, longest hold period the APIs accept (cfg dt); the paper's is 0.66 s
SAT_TOL = 1e-5  # |u - v| above this (per component) reports "saturated"
N_SUB_BEAT = 64  # RK4 steps per tail beat of the resolved plant (resolved_beat*)
HALF_PI = math.pi / 2  # rad, bound of the tail limits

GUARDS: dict[str, float | int] = {
    "V_MIN": V_MIN,
    "ETA_FLOOR_REL": ETA_FLOOR_REL,
    "NEWTON_ITERATIONS": NEWTON_ITERATIONS,
    "GOVERNOR_BISECTIONS": GOVERNOR_BISECTIONS,
    "EXPM_DEGREE": EXPM_DEGREE,
    "EXPM_SQUARINGS": EXPM_SQUARINGS,
    "ZETA_DT_MAX": ZETA_DT_MAX,
    "DT_MAX": DT_MAX,
    "SAT_TOL": SAT_TOL,
    "N_SUB_BEAT": N_SUB_BEAT,
    "HALF_PI": HALF_PI,
}


def guarded_jet(ref: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The jet with the reference velocity lifted to V_MIN if slower; returns (jet, ref_slow flag).

    (X_r', Y_r') -> (X_r', Y_r') V_MIN / |P_r'| keeps the direction without trigonometry (+X at rest). SX's
    if_else evaluates both branches, so the lifted branch is one division and two products, not atan2/cos/sin.
    """
    xd, yd = ref[1], ref[5]
    speed = ca.sqrt(xd * xd + yd * yd)
    slow = speed < V_MIN
    scale = V_MIN / ca.fmax(speed, SPEED_TINY)
    jet = ca.SX(ref)
    jet[1] = ca.if_else(slow, ca.if_else(speed > 0, xd * scale, V_MIN, True), xd, True)
    jet[5] = ca.if_else(slow, yd * scale, yd, True)
    return jet, slow
