"""Model parameters and controller gains: names, order, units, Table I defaults, and validity rules.

This module is the single source of the parameter and gain vectors ``p`` and ``k`` used by every
generated function. Their order is part of the generated API (see ``docs/interfaces.md``); append,
never reorder.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp


@dataclass(frozen=True)
class Entry:
    """One scalar of a parameter or gain vector."""

    name: str
    default: float
    unit: str
    doc: str
    rule: str  # "positive", "negative_or_zero", "any", "nonnegative"


# Table I of the paper (added masses are negative in this convention), plus the tail-beat frequency.
PARAMS: tuple[Entry, ...] = (
    Entry("m_b", 0.725, "kg", "body mass", "positive"),
    Entry("m_ax", -0.217, "kg", "added mass along x (negative by convention)", "any"),
    Entry("m_ay", -0.7888, "kg", "added mass along y (negative by convention)", "any"),
    Entry("J_bz", 2.66e-3, "kg m^2", "body yaw inertia", "positive"),
    Entry("J_az", -7.93e-4, "kg m^2", "added yaw inertia (negative by convention)", "any"),
    Entry("rho", 1000.0, "kg/m^3", "water density", "positive"),
    Entry("S", 0.03, "m^2", "body reference area", "positive"),
    Entry("C_D", 0.97, "1", "drag coefficient", "nonnegative"),
    Entry("C_L", 3.9047, "1", "lift coefficient", "nonnegative"),
    Entry("K_D", 4.5e-3, "kg m^2", "drag moment coefficient", "nonnegative"),
    Entry("L", 0.071, "m", "tail length", "positive"),
    Entry("d", 0.04, "m", "tail depth", "positive"),
    Entry("c", 0.105, "m", "distance body centre -> tail pivot", "positive"),
    Entry("K_f", 0.7, "1", "force scaling constant", "positive"),
    Entry("K_m", 0.45, "1", "moment scaling (averaged over alpha_0)", "positive"),
    Entry("omega_a", 3.0 * math.pi, "rad/s", "tail-beat frequency (1.5 Hz)", "positive"),
)

# Section IV of the paper. K_1, K_2 are printed K_{Z_1}, K_{Z_2}.
GAINS: tuple[Entry, ...] = (
    Entry("K_Xe", 0.6, "1/s", "X_e gain (eqs. 33, 53)", "positive"),
    Entry("K_Ze", 0.7, "1/s", "Z_e gain (eqs. 34, 54)", "positive"),
    Entry("K_1", 0.46, "1/s", "Z_1 decay rate (eq. 38, printed K_Z1)", "positive"),
    Entry("K_2", 0.2, "1/s", "Z_2 decay rate (eq. 39, printed K_Z2)", "positive"),
    Entry("zeta_1", 0.4, "1/s", "auxiliary pole of lambda_1", "positive"),
    Entry("zeta_2", 0.8, "1/s", "auxiliary pole of lambda_2", "positive"),
    Entry("zeta_3", 0.9, "1/s", "auxiliary pole of lambda_3", "positive"),
    Entry("zeta_4", 0.9, "1/s", "auxiliary pole of lambda_4", "positive"),
    Entry("k_ze1", 5.0, "1", "correction-angle weight (eq. 25)", "positive"),
    Entry("k_ze2", 63.3, "s/m^2", "correction-angle slope (eq. 25)", "positive"),
)

# Gains of the "integral" law variant (derivation/tracking.py, docs/derivation.md): the integral weights of
# the augmented errors E_x = X_e + k_ix xi_x, Z_e = psi_bar_e + phi + k_iy xi_y, and the integration bands b of
# the integrands g(e; b) = e / (1 + (e/b)^2) (~ e near the path, -> 0 far from it: no wind-up far away).
INTEGRAL_GAINS: tuple[Entry, ...] = (
    Entry("k_ix", 0.09, "1/s", "along-track integral weight (E_x = X_e + k_ix xi_x)", "positive"),
    Entry("k_iy", 0.23, "rad/(m s)", "lateral integral weight (Z_e = psi_bar_e + phi + k_iy xi_y)", "positive"),
    Entry("band_x", 0.05, "m", "along-track integration band (xi_x' = g(X_e; band_x))", "positive"),
    Entry("band_y", 0.05, "m", "lateral integration band (xi_y' = g(Y_e; band_y))", "positive"),
    Entry("angle_max", 0.5, "rad", "bound of the integral heading correction |k_iy xi_y| (and |k_ix xi_x| <= band_x)",
          "positive"),
)

# Desired-surge governor (derivation/codegen/functions.py ``reference_governor``, docs/derivation.md): u_r (and
# its derivatives) of the reference jet are scaled by the largest g in [g_min, 1] for which
# rho(g) = eta(X_e, Y_e, g u_r) / eta|_{u_r = 0} >= rho_min, keeping eta (eq. 43) away from its zero.
GOVERNOR: tuple[Entry, ...] = (
    Entry("rho_min", 0.4, "1", "least admitted eta / eta(u_r = 0) (eta = 0 at rho = 0)", "positive"),
    Entry("g_min", 0.05, "1", "least scale of the desired surge u_r", "positive"),
)

# Named gain sets (k). "paper": Sec. IV. "sampled_data": the integral law's default, chosen on the sampled-data
# map (docs/derivation.md, studies/tune_integral_gains.py): spectral radius of the one-hold map < 0.99 on the
# line at 0.015-0.03 m/s and on the paper's circle (resolved plant, beat-mean estimate, t_s = one beat), then the
# best tracking; it meets K_2 K_Ze > 1/4 but not K_1 K_Xe > 1/4 (no searched set met both and the sampled check).
GAIN_PRESETS: dict[str, dict[str, float]] = {
    "paper": {},
    "sampled_data": {"K_Xe": 0.37, "K_1": 0.15, "K_Ze": 0.56, "K_2": 0.46, "k_ze1": 4.2, "k_ze2": 100.0},
}
# One line per preset for messages and --help (which conditions fail is computed, not written here).
GAIN_PRESET_NOTES: dict[str, str] = {
    "paper": "the paper's gains (Sec. IV), as published (docs/errata.md)",
    "sampled_data": "chosen on the sampled-data map, the check that binds for the sampled loop (docs/derivation.md)",
}

PARAM_NAMES: tuple[str, ...] = tuple(e.name for e in PARAMS)
GAIN_NAMES: tuple[str, ...] = tuple(e.name for e in GAINS)
GOVERNOR_NAMES: tuple[str, ...] = tuple(e.name for e in GOVERNOR)
DEFAULT_GOVERNOR: tuple[float, ...] = tuple(e.default for e in GOVERNOR)
INTEGRAL_GAIN_NAMES: tuple[str, ...] = tuple(e.name for e in INTEGRAL_GAINS)
DEFAULT_INTEGRAL_GAINS: tuple[float, ...] = tuple(e.default for e in INTEGRAL_GAINS)
DEFAULT_PARAMS: tuple[float, ...] = tuple(e.default for e in PARAMS)
DEFAULT_GAINS: tuple[float, ...] = tuple(e.default for e in GAINS)

# Combinations that must hold for the model to be physical (rigid body + added mass).
PARAM_COMBINATION_RULES: tuple[tuple[str, str], ...] = (
    ("m_b - m_ax > 0", "m1 = m_b - m_ax must be positive"),
    ("m_b - m_ay > 0", "m2 = m_b - m_ay must be positive"),
    ("J_bz - J_az > 0", "J3 = J_bz - J_az must be positive"),
)


def _symbols(entries: tuple[Entry, ...]) -> dict[str, sp.Symbol]:
    return {e.name: sp.Symbol(e.name, real=True) for e in entries}


P: dict[str, sp.Symbol] = _symbols(PARAMS)
K: dict[str, sp.Symbol] = _symbols(GAINS)
P_VECTOR: list[sp.Symbol] = [P[n] for n in PARAM_NAMES]
K_VECTOR: list[sp.Symbol] = [K[n] for n in GAIN_NAMES]
KI: dict[str, sp.Symbol] = _symbols(INTEGRAL_GAINS)
KI_VECTOR: list[sp.Symbol] = [KI[n] for n in INTEGRAL_GAIN_NAMES]


@dataclass(frozen=True)
class DerivedConstants:
    """Constants of the averaged model (below eq. 10), as SymPy expressions of ``P``."""

    m1: sp.Expr
    m2: sp.Expr
    J3: sp.Expr
    c1: sp.Expr
    c2: sp.Expr
    c4: sp.Expr
    m_tail: sp.Expr
    c7: sp.Expr
    c8: sp.Expr
    c9: sp.Expr


def derived_constants() -> DerivedConstants:
    """m1, m2, J3, c1, c2, c4, m = (pi/4) rho d^2, c7, c8, c9 as defined below eq. 10."""
    m1 = P["m_b"] - P["m_ax"]
    m2 = P["m_b"] - P["m_ay"]
    J3 = P["J_bz"] - P["J_az"]
    m_tail = sp.pi / 4 * P["rho"] * P["d"] ** 2
    L = P["L"]
    return DerivedConstants(
        m1=m1,
        m2=m2,
        J3=J3,
        c1=P["rho"] * P["S"] * P["C_D"] / 2,
        c2=P["rho"] * P["S"] * P["C_L"] / 2,
        c4=P["K_D"] / J3,
        m_tail=m_tail,
        c7=m_tail * L**2 / (12 * m1),
        c8=m_tail * L**2 / (4 * m2),
        c9=-P["c"] * m_tail * L**2 / (4 * J3),
    )
