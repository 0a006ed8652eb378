"""Cross-check of the derivation against every formula printed in the paper (derivation/paper_printed.py).

Where the print agrees with the derivation the test asserts agreement at 400 random points; where it
disagrees the test pins the exact difference and shows that the corrected form matches the derivation.
Each disagreement is listed in docs/errata.md with the name of the test that shows it. Every printed formula is
used here (``test_every_printed_formula_is_cross_checked``); docs/equations.md indexes them by equation.
"""

from __future__ import annotations

import ast
import inspect
import math

import numpy as np
import pytest
import sympy as sp

from robofish import generated as G
from robofish.derivation import paper_printed as pp
from robofish.derivation import symbols as S
from robofish.derivation.chain_rule import TimeDerivative
from robofish.derivation.functions import wrap_angle
from robofish.derivation.lyapunov import gain_conditions
from robofish.derivation.model import averaged_model
from robofish.derivation.params import DEFAULT_GAINS, DEFAULT_PARAMS, GAIN_NAMES, K, P, PARAM_NAMES, derived_constants
from robofish.derivation.reference import path_quantities
from robofish.derivation.resolved_model import VARIANTS as RESOLVED_VARIANTS
from robofish.derivation.resolved_model import resolved_dynamics
from robofish.derivation.tracking import derive, error_definitions
from robofish.runtime import trajectories as T
from robofish.runtime.pi_controller import PIGains

N = 400
POSE = [S.X, S.Y, S.psi, S.Xr, S.Yr, S.Xr1, S.Yr1, S.Xr2, S.Yr2]
BASE = [*S.ERROR, S.Vcx, S.Vcy, S.wz, *S.LAM, *S.PATH, S.ur, S.ur1, S.ur2, *S.U, *S.V, S.alpha0, S.alpha_a, *S.P_VECTOR,
        *S.K_VECTOR, *POSE]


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
    # pose, reference position and the jet's velocity (both signs of X_r': erratum 8) and acceleration
    for s, scale in zip(POSE, (1.0, 1.0, 3.0, 1.0, 1.0, 0.05, 0.05, 0.01, 0.01)):
        cols[s] = rng.uniform(-scale, scale, N)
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


# ---- agreements: the model (eqs. 1-13, constants below eq. 10), error coordinates (eqs. 14-21) -----------
def test_constants_below_eq10_agree():
    derived = derived_constants()
    for name, printed in pp.constants_printed().items():
        value = getattr(derived, "m_tail" if name == "m" else name)
        assert sp.simplify(printed - value) == 0, name


def test_tail_pattern_eq1_drives_the_resolved_plant():
    """One generated RK4 step of the resolved plant equals the step taken here with alpha, alpha', alpha'' of
    eq. 1 (differentiated by SymPy) fed to the generated resolved dynamics."""
    a = pp.alpha_tail_printed()
    jet_of = sp.lambdify([pp.t, S.alpha0, S.alpha_a, P["omega_a"]], [a, sp.diff(a, pp.t), sp.diff(a, pp.t, 2)])
    p = np.array(DEFAULT_PARAMS)
    w = p[PARAM_NAMES.index("omega_a")]
    x, tail, t0, h = np.array([0.1, -0.2, 0.3, 0.03, 0.01, 0.2]), np.array([0.3, 0.4]), 1.7, 0.01

    def rhs(xx, tt):
        return G.resolved_dynamics(xx, np.array(jet_of(tt, *tail, w), dtype=float), p).xdot

    k1 = rhs(x, t0)
    k2 = rhs(x + h / 2 * k1, t0 + h / 2)
    k3 = rhs(x + h / 2 * k2, t0 + h / 2)
    k4 = rhs(x + h * k3, t0 + h)
    expected = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    np.testing.assert_allclose(G.resolved_rk4(x, t0, h, tail, p).x_next, expected, rtol=1e-13, atol=1e-16)


def test_averaged_model_eqs_2_to_10_printed_variant_agrees(values):
    """Eqs. 2-4 with 8-10 and 22 are the ``printed`` variant; the ``consistent`` one differs only by errata 1-2."""
    printed, cons = averaged_model("printed"), averaged_model("consistent")
    on_tail = {S.u1: printed.u1_of_tail, S.u2: printed.u2_of_tail}
    for rate, eq in zip((printed.velocity_rates[s] for s in (S.Vcx, S.Vcy, S.wz)), pp.averaged_dynamics_printed()):
        assert_same(rate.subs(on_tail), eq, values, "eqs. 2-4 (printed variant)")
    k = pp.constants_printed()
    f4, f5, f6 = pp.f4bar_printed(), pp.f5bar_printed(), pp.f6bar_printed()
    assert_same(printed.b1 * printed.u1_of_tail, P["K_f"] * k["c7"] * f4, values,
                "K_f c7 f4bar, eq. 8 (printed variant)")
    assert_differs(cons.b1 * cons.u1_of_tail, P["K_f"] * k["c7"] * f4, values, "K_f c7 f4bar, eq. 8")
    assert_same(cons.b1 * cons.u1_of_tail, S.alpha_a * P["K_f"] * k["c7"] * f4, values,
                "eq. 8 times alpha_a (erratum 2)")
    for m in (printed, cons):
        assert_same(m.b2 * m.u2_of_tail, P["K_f"] * k["c8"] * f5, values, f"K_f c8 f5bar, eq. 9 ({m.variant})")
        assert_same(m.b3 * m.u2_of_tail, P["K_m"] * k["c9"] * f6, values, f"K_m c9 f6bar, eq. 10 ({m.variant})")
    # eq. 21, rows 4-6, is eqs. 2-4 again
    for i, eq in enumerate(pp.error_state_rhs_printed(S.Xe, S.Ye, S.psie)[3:]):
        assert_same(eq, pp.averaged_dynamics_printed()[i], values, f"eq. 21 row {i + 4}")


def test_kinematics_eqs_11_13_agree():
    printed = pp.kinematics_printed()
    for variant in ("consistent", "printed"):
        assert list(averaged_model(variant).kinematics()) == printed
    for variant in RESOLVED_VARIANTS:
        assert list(resolved_dynamics(variant)[:3]) == printed, variant


def test_error_coordinates_eqs_14_16_agree():
    """e = ^I R_B (C - P), ^I R_B = (^B R_I)^T; the derivation's psi_bar_e is psi - psi_bar_r wrapped."""
    R = pp.rotation_BRI_printed()
    assert sp.simplify(R * R.T) == sp.eye(3)
    printed = pp.tracking_error_printed(S.X, S.Y, S.psi, S.Xr, S.Yr, S.psir)
    xe, ye, pe = error_definitions()
    assert sp.expand(printed[0] - xe) == 0 and sp.expand(printed[1] - ye) == 0
    assert isinstance(pe, wrap_angle) and pe.args[0] == printed[2] == pp.psibar_e_printed(S.psi, S.psir)


def test_error_rate_eq17_is_the_chain_rule_of_eq16():
    """Eq. 17 (with S of eq. 20) equals d/dt of the derivation's e along any C', P' (psi' = omega_z, eq. 13)."""
    Xd, Yd, psird = sp.symbols("Xdot Ydot psibar_r_dot", real=True)
    dt = TimeDerivative({S.X: Xd, S.Y: Yd, S.psi: S.wz, S.Xr: S.Xr1, S.Yr: S.Yr1, S.psir: psird}, constants=())
    derived = [dt(e) for e in error_definitions()]
    C_minus_P = sp.Matrix([S.X - S.Xr, S.Y - S.Yr, S.psi - S.psir])
    printed = pp.error_derivative_printed(C_minus_P, sp.Matrix([Xd, Yd, S.wz]), sp.Matrix([S.Xr1, S.Yr1, psird]))
    for i in range(3):
        assert sp.simplify(printed[i] - derived[i]) == 0, f"eq. 17 row {i + 1}"
    assert pp.skew_S_printed(S.wz).T == -pp.skew_S_printed(S.wz)


def test_reference_quantities_eq19_and_around_eq21(values):
    """V_r and omega_bar_r agree; eq. 19 with u_r = V_r, v_r = 0, omega_r = omega_bar_r gives back the jet's
    velocity (the reference kinematics of the derivation); psi_bar_r = arctan(Y_r'/X_r') is off by pi where
    X_r' < 0 (erratum 8: the derivation uses atan2)."""
    pq = path_quantities()
    assert_same(pq[S.Vr], pp.Vr_printed(S.Xr1, S.Yr1), values, "V_r (above eq. 21)")
    assert_same(pq[S.wr], pp.omegabar_r_printed(S.Xr1, S.Yr1, S.Xr2, S.Yr2), values, "omega_bar_r (below eq. 21)")
    vel = pp.reference_velocity_printed(pq[S.psir], pq[S.Vr], 0, pq[S.wr])
    assert_same(vel[0], S.Xr1, values, "X_r', eq. 19")
    assert_same(vel[1], S.Yr1, values, "Y_r', eq. 19")
    gap = ev(pq[S.psir], values) - ev(pp.psibar_r_printed(S.Xr1, S.Yr1), values)
    ahead = values[S.Xr1] > 0
    assert 0.2 < ahead.mean() < 0.8, "the sample must hold both signs of X_r'"
    np.testing.assert_allclose(gap[ahead], 0, atol=1e-12)
    np.testing.assert_allclose(np.abs(gap[~ahead]), math.pi, rtol=1e-12)


# ---- agreements: Lyapunov functions and virtual errors (eqs. 26-37, 48-57) ------------------------------
def test_virtual_errors_and_lyapunov_functions_eqs_26_to_37_agree(d, values):
    """The unconstrained design (lambda = 0): V1, alpha, Z, V1' (eqs. 32, 35), V2 and V2' (eq. 37)."""
    lam0 = {s: 0 for s in S.LAM}
    at0 = {name: getattr(d, name).subs(lam0) for name in ("V1", "V2", "Z1", "Z2", "alpha_d1", "alpha_d2")}
    assert_same(at0["V1"], pp.V1_printed(S.Xe, d.Ze), values, "V1, eq. 26")
    assert d.alpha1 == pp.alpha1_printed() and sp.expand(d.alpha2 - pp.alpha2_printed(d.mu)) == 0
    assert sp.expand(at0["Z1"] - pp.Z1_printed(d.alpha1, at0["alpha_d1"])) == 0
    assert sp.expand(at0["Z2"] - pp.Z2_printed(d.alpha2, at0["alpha_d2"])) == 0
    V1dot = d.dt(d.V1).subs(lam0)
    assert_same(V1dot, pp.V1dot_eq32_printed(S.Xe, S.Ye, d.Ze, S.psie, at0["Z1"], at0["Z2"], at0["alpha_d1"],
                                             at0["alpha_d2"], d.tau), values, "V1', eq. 32")
    assert_same(V1dot, pp.V1dot_eq35_printed(S.Xe, d.Ze, at0["Z1"], at0["Z2"]), values, "V1', eq. 35")
    assert_same(at0["V2"], pp.V2_printed(at0["V1"], at0["Z1"], at0["Z2"]), values, "V2, eq. 36")
    Z1dot, Z2dot = d.dt(d.Z1).subs(lam0), d.dt(d.Z2).subs(lam0)
    assert_same(d.dt(d.V2).subs(lam0), pp.V2dot_eq37_printed(V1dot, at0["Z1"], Z1dot, at0["Z2"], Z2dot), values,
                "V2', eq. 37")


def test_compensated_errors_eqs_48_to_57_agree(d, values):
    assert sp.expand(d.Xe_bar - pp.Xbar_e_printed(S.Xe)) == 0
    assert sp.expand(d.Ze_bar - pp.Zbar_e_printed(d.Ze)) == 0
    assert sp.expand(d.Z1 - pp.Zbar1_printed(d.alpha1, d.alpha_d1)) == 0
    assert sp.expand(d.Z2 - pp.Zbar2_printed(d.alpha2, d.alpha_d2)) == 0
    assert sp.expand(d.V1 - pp.V1bar_printed(d.Xe_bar, d.Ze_bar)) == 0
    assert sp.expand(d.V2 - pp.V2bar_printed(d.V1, d.Z1, d.Z2)) == 0
    eq57 = pp.V2bar_dot_eq57_printed(d.dt(d.V1), d.Z1, d.dt(d.Z1), d.Z2, d.dt(d.Z2))
    assert_same(d.dt(d.V2), eq57, values, "Vbar_2', eq. 57")


# ---- agreements: Sec. IV (Table I, gains, limits, eq. 61) ------------------------------------------------
def test_table_I_and_the_sec_IV_values_are_the_defaults():
    params = dict(zip(PARAM_NAMES, DEFAULT_PARAMS))
    assert params.pop("omega_a") == pp.GAINS_PRINTED["omega_alpha"]
    assert params == pp.TABLE_I_PRINTED
    assert dict(zip(GAIN_NAMES, DEFAULT_GAINS)) == pp.GAINS_PRINTED_BY_PARAM_NAME
    cfg = dict(zip(G.CFG_NAMES, G.DEFAULT_CFG))
    g = pp.GAINS_PRINTED
    assert cfg["dt"] == g["t_s"]
    assert (cfg["alpha0_min"], cfg["alpha0_max"], cfg["alpha_a_max"]) == pytest.approx(
        np.radians([g["alpha0_min_deg"], g["alpha0_max_deg"], g["alpha_a_max_deg"]]), rel=1e-15)
    pi = PIGains()
    assert (pi.K_P1, pi.K_P2, pi.K_I1, pi.K_I2) == (g["K_P1"], g["K_P2"], g["K_I1"], g["K_I2"])


def test_eq61_paths_are_the_runtime_paths_and_the_circle_turns_clockwise():
    """The runtime's line and circle are eq. 61 (positions as assumed in paper_printed); the derivation's
    omega_bar_r on the printed circle is -omega_r although the print says psi_r' = +omega_r (erratum 7)."""
    t = np.linspace(0.0, 30.0, 7)
    keys = ("X_r", "X_r1", "X_r2", "X_r3", "Y_r", "Y_r1", "Y_r2", "Y_r3")
    pq = path_quantities()
    for printed, runtime in ((pp.line_trajectory_printed(), T.line()), (pp.circle_trajectory_printed(), T.circle())):
        jets = runtime.jets(t)
        for i, key in enumerate(keys):
            np.testing.assert_allclose(jets[i], [float(sp.sympify(printed[key]).subs(pp.t, ti)) for ti in t],
                                       rtol=1e-12, atol=1e-15, err_msg=key)
        on_path = {S.Xr1: printed["X_r1"], S.Yr1: printed["Y_r1"], S.Xr2: printed["X_r2"], S.Yr2: printed["Y_r2"]}
        turn = [float(pq[S.wr].subs(on_path).subs(pp.t, ti)) for ti in t]
        speed = [float(pq[S.Vr].subs(on_path).subs(pp.t, ti)) for ti in t]
        if "u_r" in printed:  # the line
            np.testing.assert_allclose(turn, 0.0, atol=1e-15)
            np.testing.assert_allclose(speed, float(printed["u_r"]), rtol=1e-15)
            np.testing.assert_allclose(jets[8], float(printed["u_r"]), rtol=1e-15)
        else:
            np.testing.assert_allclose(turn, -float(printed["omega_r"]), rtol=1e-12)
            assert printed["psi_r_dot"] == printed["omega_r"] > 0
            np.testing.assert_allclose(speed, float(printed["R1"] * printed["omega_r"]), rtol=1e-12)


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
    # the left-hand sides of eqs. 38-39 (in u) and 58-59 (in v): B times the input, over omega_a^2
    assert pp.Gamma1bar_lhs_coefficients_printed(S.Ye) == (c1, c2)
    Bu, Bv = d.B * sp.Matrix(S.U), d.B * sp.Matrix(S.V)
    for derived, printed, name in ((Bu[0], pp.Gamma1_lhs_printed(S.Ye), "eq. 38"),
                                   (Bu[1], pp.Gamma2_lhs_printed(eta_p), "eq. 39"),
                                   (Bv[0], pp.Gamma1bar_lhs_printed(S.Ye), "eq. 58"),
                                   (Bv[1], pp.Gamma2bar_lhs_printed(eta_p), "eq. 59")):
        assert_differs(derived, printed, values, f"{name} left side")
        assert_same(derived, W2 * printed, values, f"{name} left side * omega_a^2")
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


# ---- coverage ------------------------------------------------------------------------------------------
def _printed_formulas() -> dict[str, set[str]]:
    """Each formula (function or table) defined in paper_printed -> the other formulas its body uses."""
    tree = ast.parse(inspect.getsource(pp))
    defs: dict[str, ast.FunctionDef | ast.AnnAssign] = {
        n.name: n for n in tree.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
    defs.update({t.id: n for n in tree.body if isinstance(n, ast.AnnAssign) and isinstance((t := n.target), ast.Name)
                 and ast.unparse(n.annotation) != "TypeAlias"})  # tables, not type aliases (Expr)
    return {name: {x.id for x in ast.walk(node) if isinstance(x, ast.Name) and x.id in defs and x.id != name}
            for name, node in defs.items()}


def test_every_printed_formula_is_cross_checked():
    """Every formula of paper_printed is used by a test of this file, directly or through another formula."""
    formulas = _printed_formulas()
    assert len(formulas) > 60
    used = {n.attr for n in ast.walk(ast.parse(inspect.getsource(inspect.getmodule(_printed_formulas))))
            if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name) and n.value.id == "pp"}
    reached, todo = set(), [n for n in used if n in formulas]
    while todo:
        name = todo.pop()
        if name not in reached:
            reached.add(name)
            todo.extend(formulas[name])
    assert set(formulas) - reached == set(), "printed formulas no test compares with the derivation"
