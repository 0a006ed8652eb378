"""Cross-check of the derivation against every formula printed in the paper (derivation/paper_printed.py).

Where the print agrees with the derivation the test asserts agreement at 400 random points; where it
disagrees the test pins the exact difference and shows that the corrected form matches the derivation.
Each disagreement is listed in docs/errata.md with the name of the test that shows it.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from robofish.derivation import paper_printed as pp
from robofish.derivation import symbols as S
from robofish.derivation.lyapunov import gain_conditions
from robofish.derivation.model import averaged_model
from robofish.derivation.params import DEFAULT_GAINS, DEFAULT_PARAMS, GAIN_NAMES, K, P
from robofish.derivation.tracking import derive

N = 400
BASE = [*S.ERROR, S.Vcx, S.Vcy, S.wz, *S.LAM, *S.PATH, S.ur, S.ur1, S.ur2, *S.U, *S.V, S.alpha0, S.alpha_a, *S.P_VECTOR,
        *S.K_VECTOR]


@pytest.fixture(scope="module")
def d():
    return derive()


@pytest.fixture(scope="module")
def values():
    rng = np.random.default_rng(7)
    cols = {
        S.Xe: rng.uniform(-0.5, 0.5, N), S.Ye: rng.uniform(-0.3, 0.3, N), S.psie: rng.uniform(-3, 3, N),
        S.Vcx: rng.uniform(-0.02, 0.1, N), S.Vcy: rng.uniform(-0.03, 0.03, N), S.wz: rng.uniform(-1, 1, N),
        S.lam1: rng.normal(0, 0.05, N), S.lam2: rng.normal(0, 0.01, N), S.lam3: rng.normal(0, 0.2, N),
        S.lam4: rng.normal(0, 0.1, N),
        S.psir: rng.uniform(-3, 3, N), S.Vr: rng.uniform(0.005, 0.1, N), S.Vr1: rng.normal(0, 0.01, N),
        S.wr: rng.normal(0, 0.1, N), S.wr1: rng.normal(0, 0.05, N),
        S.ur: rng.uniform(0.005, 0.05, N), S.ur1: rng.normal(0, 0.005, N), S.ur2: rng.normal(0, 0.002, N),
        S.u1: rng.uniform(0, 0.8, N), S.u2: rng.uniform(-0.2, 0.2, N), S.v1: rng.uniform(-0.5, 1, N),
        S.v2: rng.uniform(-0.3, 0.3, N),
        S.alpha0: rng.uniform(-0.87, 0.87, N), S.alpha_a: rng.uniform(0, 0.52, N),
    }
    for s, val in zip(S.P_VECTOR, DEFAULT_PARAMS):
        cols[s] = val * rng.uniform(0.8, 1.2, N)
    for s, val in zip(S.K_VECTOR, DEFAULT_GAINS):
        cols[s] = val * rng.uniform(0.5, 2.0, N)
    return cols


def ev(expr, values):
    expr = sp.sympify(expr)
    f = sp.lambdify(BASE, expr, modules="numpy")
    return np.broadcast_to(np.asarray(f(*[values[s] for s in BASE]), dtype=float), (N,))


def same(a, b, values, rtol=1e-10):
    x, y = ev(a, values), ev(b, values)
    scale = np.maximum(np.abs(y), np.median(np.abs(y)) + 1e-300)
    err = np.max(np.abs(x - y) / scale)
    return err <= rtol, err


def assert_same(a, b, values, what):
    ok, err = same(a, b, values)
    assert ok, f"{what}: derivation and print differ (max rel {err:.2e})"


def assert_differs(a, b, values, what):
    ok, err = same(a, b, values)
    assert not ok, f"{what}: expected the printed form to differ from the derivation, but it agrees"


def _given(d):
    """Quantities the printed relations take as inputs, from the derivation."""
    m = d.model
    r = d.error_rates
    return {
        "f1": m.f1, "f2": m.f2, "f3": m.f3,
        "Xdot": r[S.Xe], "Ydot": r[S.Ye], "psidot": r[S.psie],
        "Zdot": d.Ze_rate, "mudot": d.dt(d.mu),
        "Xbar_dot": d.dt(d.Xe_bar), "Zbar_dot": d.dt(d.Ze_bar),
    }


W2 = P["omega_a"] ** 2


# ---- agreements -------------------------------------------------------------------------------------
def test_error_model_eq21_agrees(d, values):
    printed = pp.error_state_rhs_printed(S.Xe, S.Ye, S.psie)
    for i, s in enumerate((S.Xe, S.Ye, S.psie)):
        assert sp.simplify(printed[i] - d.error_rates[s]) == 0, f"eq. 21 row {i + 1}"


def test_tau_mu_phi_Ze_agree(d, values):
    assert_same(d.tau, pp.tau_printed(S.Ye, S.psie), values, "tau, eq. 30")
    assert_same(d.mu, pp.mu_printed(S.Xe, S.Ye), values, "mu, eq. 31")
    assert_same(d.phi, pp.phi_printed(S.Ye), values, "phi, eq. 25")
    assert_same(d.Ze, pp.Ze_printed(S.psie, pp.phi_printed(S.Ye)), values, "Z_e, eq. 24")


def test_eq29_V1dot_agrees(d, values):
    g = _given(d)
    lam0 = {s: 0 for s in S.LAM}
    derived = d.dt(d.V1).subs(lam0)
    assert_same(derived, pp.V1dot_eq29_line1_printed(S.Xe, g["Xdot"], d.Ze, g["Zdot"]), values, "eq. 29 line 1")
    assert_same(derived, pp.V1dot_eq29_line2_printed(S.Xe, S.Ye, d.Ze, S.psie, d.mu, d.tau), values, "eq. 29 line 2")


def test_desired_virtual_inputs_agree(d, values):
    lam0 = {s: 0 for s in S.LAM}
    assert_same(d.alpha_d1.subs(lam0), pp.alpha_d1_printed(S.Xe, S.Ye, S.psie), values, "alpha_d1, eq. 33")
    assert_same(d.alpha_d2.subs(lam0), pp.alpha_d2_printed(d.Ze, d.tau), values, "alpha_d2, eq. 34")
    assert_same(d.alpha_d1, pp.alpha_d1_bar_printed(S.Ye, S.psie, d.Xe_bar), values, "alpha_d1, eq. 53")
    assert_same(d.alpha_d2, pp.alpha_d2_bar_printed(d.tau, d.Ze_bar), values, "alpha_d2, eq. 54")


def test_F_agrees(d, values):
    g = _given(d)
    assert_same(d.F, pp.F_printed(S.Ye, g["Ydot"], S.psie, g["psidot"], g["f2"]), values, "F, eq. 41")


def test_Gamma_right_hand_sides_agree(d, values):
    """Eqs. 38-39 (lambda = 0) and 58-59: the printed right-hand sides, fed the derived delta."""
    g = _given(d)
    lam0 = {s: 0 for s in S.LAM}
    Z1_0, Z2_0 = d.Z1.subs(lam0), d.Z2.subs(lam0)
    assert_same(d.Gamma[0].subs(lam0),
                pp.Gamma1_printed(g["f1"], g["f3"], S.psie, g["psidot"], S.Ye, g["Ydot"], g["Xdot"], Z1_0), values,
                "Gamma_1, eq. 38")
    assert_same(d.Gamma[1].subs(lam0), pp.Gamma2_printed(g["f3"], d.mu, g["mudot"], d.delta, g["Zdot"], Z2_0), values,
                "Gamma_2, eq. 39")
    assert_same(d.Gamma[0],
                pp.Gamma1bar_printed(g["f1"], g["f3"], S.psie, g["psidot"], S.Ye, g["Ydot"], g["Xbar_dot"], d.Z1),
                values, "Gamma_1, eq. 58")
    assert_same(d.Gamma[1], pp.Gamma2bar_printed(g["f3"], d.mu, g["mudot"], d.delta, g["Zbar_dot"], d.Z2), values,
                "Gamma_2, eq. 59")


def test_aux_lambda_1_3_agree(d, values):
    printed = pp.auxiliary_system_printed(S.Ye, pp.eta_printed(S.Ye, d.mu))
    assert_same(d.lam_rates[S.lam1], printed[0], values, "lambda_1'")
    assert_same(d.lam_rates[S.lam3], printed[2], values, "lambda_3'")


def _closed_loop_V2_rate(d, lam_zero: bool):
    """dV2/dt from the chain rule with v = the derived law (u free), optionally lambda = 0 and u = v."""
    sub = {S.v1: d.v_solution[0], S.v2: d.v_solution[1]}
    rate = d.dt(d.V2)
    if lam_zero:
        lam0 = {s: 0 for s in S.LAM}
        return rate.subs({S.u1: S.v1, S.u2: S.v2}).subs(lam0).subs({k: v.subs(lam0) for k, v in sub.items()})
    return rate.subs(sub)


def test_lyapunov_rates_eq44_45_55_60_agree(d, values):
    lam0 = {s: 0 for s in S.LAM}
    Z1_0, Z2_0, Ze = d.Z1.subs(lam0), d.Z2.subs(lam0), d.Ze
    assert sp.simplify(pp.V2dot_eq44_printed(S.Xe, Ze, S.v1, S.v2) - pp.V2dot_eq45_printed(S.Xe, Ze, S.v1, S.v2)) == 0
    rate0 = _closed_loop_V2_rate(d, lam_zero=True)
    assert_same(rate0, pp.V2dot_eq44_printed(S.Xe, Ze, Z1_0, Z2_0), values, "V2', eq. 44")
    assert_same(d.dt(d.V1), pp.V1bar_dot_eq55_printed(d.Xe_bar, d.Ze_bar, d.Z1, d.Z2), values, "Vbar_1', eq. 55")
    rate = _closed_loop_V2_rate(d, lam_zero=False)
    assert_same(rate, pp.V2bar_dot_eq60_printed(d.Xe_bar, d.Ze_bar, d.Z1, d.Z2), values, "Vbar_2', eq. 60")


def test_stability_conditions_equivalent():
    """Printed conditions (below eqs. 45, 60) hold exactly when the derived Q > 0 conditions hold."""
    rng = np.random.default_rng(3)
    gains = np.asarray(DEFAULT_GAINS) * rng.uniform(0.1, 3, (4000, len(GAIN_NAMES)))
    syms = [K[n] for n in GAIN_NAMES]
    derived = [sp.lambdify(syms, c.expr, "numpy") for c in gain_conditions()[:4]]
    ok_derived = np.all([f(*gains.T) > 0 for f in derived], axis=0)
    assert 0.1 < ok_derived.mean() < 0.9, "the sample must contain both outcomes"
    for printed in (pp.stability_conditions_printed(False), pp.stability_conditions_printed(True)):
        fs = [sp.lambdify(syms, c, "numpy") for c in printed]
        ok_printed = np.all([np.broadcast_to(f(*gains.T), (len(gains),)) for f in fs], axis=0)
        np.testing.assert_array_equal(ok_printed, ok_derived)


# ---- disagreements (pinned) ---------------------------------------------------------------------------
def test_erratum_paper_gains_violate_K2_condition():
    vals = {K[n]: v for n, v in zip(GAIN_NAMES, DEFAULT_GAINS)}
    printed = pp.stability_conditions_printed(False)
    truth = [bool(c.subs(vals)) for c in printed]
    assert truth.count(False) == 1
    failing = printed[truth.index(False)]
    assert K["K_2"] in failing.free_symbols and K["K_Ze"] in failing.free_symbols
    assert float(1 / (4 * vals[K["K_Ze"]])) == pytest.approx(0.357142857, rel=1e-8)


def test_erratum_omega_a_squared_missing_from_input_coefficients(d, values):
    """Eqs. 38, 43, 46, 58: the printed input coefficients lack omega_a^2; with it they equal B."""
    c1, c2 = pp.Gamma1_lhs_coefficients_printed(S.Ye)
    eta_p = pp.eta_printed(S.Ye, d.mu)
    for derived, printed, name in ((d.B[0, 0], c1, "K_f c7"), (d.B[0, 1], c2, "K_m c9 Y_e"), (d.eta, eta_p, "eta")):
        assert_differs(derived, printed, values, name)
        assert_same(derived, W2 * printed, values, f"{name} * omega_a^2")
    M = pp.eq46_matrix_printed(S.Ye, eta_p)
    assert_same(d.B[1, 0], M[1, 0], values, "B[1,0] = 0")
    # consequence: the printed eq. 46 gives omega_a^2 times the derived inputs
    u_p = pp.u_eq46_printed(S.Ye, eta_p, d.Gamma[0], d.Gamma[1])
    assert_same(u_p[1], W2 * d.v_solution[1], values, "eq. 46 u2 = omega_a^2 v2")
    assert_same(u_p[0], W2 * d.v_solution[0], values, "eq. 46 u1 = omega_a^2 v1")


def test_erratum_G_missing_factor_k_ze2(d, values):
    g = _given(d)
    G_p = pp.G_printed(S.Ye, g["Ydot"], S.psie)
    assert_differs(d.G, G_p, values, "G, eq. 42")
    assert_same(d.G, K["k_ze2"] * G_p, values, "G = k_ze2 * G_printed")
    F_p = pp.F_printed(S.Ye, g["Ydot"], S.psie, g["psidot"], g["f2"])
    assert_differs(d.delta, pp.delta_printed(F_p, G_p, S.Ye), values, "delta, eq. 40 with printed G")
    assert_same(d.delta, pp.delta_printed(F_p, K["k_ze2"] * G_p, S.Ye), values, "delta, eq. 40 with corrected G")


def test_erratum_aux_lambda4_sign_and_lambda2_omega_a(d, values):
    eta_p = pp.eta_printed(S.Ye, d.mu)
    printed = pp.auxiliary_system_printed(S.Ye, eta_p)
    z2l2, z4l4 = -K["zeta_2"] * S.lam2, -K["zeta_4"] * S.lam4
    in2_d, in4_d = d.lam_rates[S.lam2] - z2l2, d.lam_rates[S.lam4] - z4l4
    in2_p, in4_p = printed[1] - z2l2, printed[3] - z4l4
    assert_differs(d.lam_rates[S.lam2], printed[1], values, "lambda_2'")
    assert_same(in2_d, W2 * in2_p, values, "lambda_2' input term = omega_a^2 * printed")
    assert_differs(d.lam_rates[S.lam4], printed[3], values, "lambda_4'")
    assert_same(in4_d, -W2 * in4_p, values, "lambda_4' input term = -omega_a^2 * printed (sign)")
    # with the printed sign (and omega_a^2 restored) u does not cancel from Zbar_2'
    wrong = d.dt.with_rates({S.lam4: z4l4 + W2 * in4_p})
    assert sp.expand(sp.diff(wrong(d.Z2), S.u2)) != 0
    assert sp.expand(sp.diff(d.dt(d.Z2) + K["K_2"] * d.Z2, S.u2)) == 0


def test_erratum_model_f3_and_u1(values):
    cons, printed = averaged_model("consistent"), averaged_model("printed")
    k = pp.constants_printed()
    f3p = pp.f3_printed()
    assert_same(printed.f3, f3p, values, "printed variant f3 = eq. 7")
    munk = (k["m1"] - k["m2"]) * S.Vcx * S.Vcy
    assert_differs(cons.f3, f3p, values, "f3")
    assert_same(cons.f3, f3p - munk + munk / k["J3"], values, "f3 with the Munk term divided by J3")
    assert_same(printed.u1_of_tail, pp.u1_printed(), values, "printed variant u1 = eq. 22")
    assert_same(cons.u1_of_tail, S.alpha_a * pp.u1_printed(), values, "u1 = alpha_a * printed eq. 22")
    assert_same(cons.u2_of_tail, pp.u2_printed(), values, "u2, eq. 23")
    assert_same(cons.f1, pp.f1_printed(), values, "f1, eq. 5")
    assert_same(cons.f2, pp.f2_printed(), values, "f2, eq. 6")
