"""The integral law variant (derivation/tracking.py law="integral"): derivation structure, generated code vs
SymPy and vs finite differences, exact decay of the compensated errors on the averaged model, the generated
controller step's integral update, and the targets of the study (docs/derivation.md, "Law variant")."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from sympy_reference import assert_close, random_points, sympy_law
from trajectory_helpers import integrate, wavy_reference

from robofish import generated as G
from robofish.derivation import symbols as S
from robofish.derivation.lyapunov import closed_loop_V2_rate, first_stage_identities, integral_gain_conditions
from robofish.derivation.tracking import LAWS, derive

P = G.DEFAULT_PARAMS
K = G.GAIN_PRESETS["sampled_data"]
KI = G.DEFAULT_INTEGRAL_GAINS
N = 600


# ---- derivation ---------------------------------------------------------------------------------------
@pytest.mark.parametrize("law", LAWS)
def test_every_law_has_the_papers_input_matrix(law):
    """B (hence eta and the auxiliary system's input terms) does not depend on the integral states."""
    d, ref = derive("consistent", law), derive("consistent", "paper")
    assert all(sp.simplify(d.B[i, j] - ref.B[i, j]) == 0 for i in range(2) for j in range(2))
    assert sp.simplify(d.eta - ref.eta) == 0


def test_integral_law_first_stage_and_V2_rate():
    d = derive("consistent", "integral")
    assert first_stage_identities(d) == (0, 0)
    # with the law applied (u = v, any saturation compensated), V2' is the paper's quadratic form (eq. 60)
    xb, zb, z1, z2 = sp.symbols("Xbar_e Zbar_e Zbar_1 Zbar_2", real=True)
    rates = {S.u1: S.v1, S.u2: S.v2}
    v1, v2 = d.v_solution
    v2dot = d.dt(d.V2).subs(rates).subs({S.v1: v1, S.v2: v2})
    form = closed_loop_V2_rate().subs({xb: d.Xe_bar, zb: d.Ze_bar, z1: d.Z1, z2: d.Z2})
    pts = random_points(5, seed=3)
    sub_syms = [*S.ERROR, S.Vcx, S.Vcy, S.wz, *S.LAM, *S.PATH, S.ur, S.ur1, S.ur2, *S.P_VECTOR, *S.K_VECTOR, *S.XI,
                *S.KI_VECTOR]
    f = sp.lambdify(sub_syms, [v2dot, form], "mpmath")
    law = sympy_law("consistent", "integral")
    for i in range(5):
        args = [a[i] for a in law._args(pts)]
        a, b = f(*[float(x) for x in args])
        assert abs(float(a) - float(b)) <= 1e-9 * max(1.0, abs(float(b))), (a, b)


def test_integral_zero_dynamics_conditions_are_derived():
    conds = {str(c.expr) for c in integral_gain_conditions()}
    assert conds == {"k_ix", "k_iy", "k_ze1*k_ze2"}
    mine = ("k_ix > 0", "k_iy > 0", "k_ze1*k_ze2 > 0")
    assert not [m for m in G.check_gains(K, KI) if m.startswith(mine)]
    bad = G.check_gains(K, np.array([0.09, -0.1, 0.05, 0.05, 0.5]))
    assert any("k_iy > 0 violated" in m for m in bad)


# ---- generated vs SymPy -------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def reference():
    pts = random_points(N, seed=5)
    ref = sympy_law("consistent", "integral").law(pts)
    eta = np.abs(np.asarray(ref["eta"], dtype=float))
    keep = eta > 10 * 1e-3 * pts.p[:, 15] ** 2 * np.abs(pts.p[:, 14] * pts.p[:, 12] * np.pi / 4 * pts.p[:, 5]
                                                        * pts.p[:, 11] ** 2 * pts.p[:, 10] ** 2
                                                        / (4 * (pts.p[:, 3] - pts.p[:, 4])))
    assert keep.sum() >= 500
    return pts, ref, keep


@pytest.mark.parametrize("precision,rtol", [("double", 1e-12), ("float32", 1e-4)])
def test_integral_law_matches_sympy(reference, precision, rtol):
    pts, ref, keep = reference
    fn = (G.backstepping_law_integral if precision == "double"
          else G.load("backstepping_law_integral", precision="float32"))
    rows = [fn(*pts.row_integral(i)) for i in np.flatnonzero(keep)]
    got = {n: np.array([getattr(r, n) for r in rows]) for n in ("Ze", "mu", "tau", "eta", "Z1", "Z2", "V2", "Ex")}
    v = np.array([r.v for r in rows])
    xi_dot = np.array([r.xi_dot for r in rows])
    assert_close(v[:, 0], ref["v1"][keep], rtol, "v1")
    assert_close(v[:, 1], ref["v2"][keep], rtol, "v2")
    for name, arr in got.items():
        assert_close(arr, ref[name][keep], rtol, name)
    assert_close(xi_dot[:, 0], ref["xi_dot_x"][keep], rtol, "xi_x'")
    assert_close(xi_dot[:, 1], ref["xi_dot_y"][keep], rtol, "xi_y'")


def test_integral_law_rates_match_sympy():
    pts = random_points(N, seed=6)
    ref = sympy_law("consistent", "integral").rates(pts)
    got = np.array([G.law_rates_integral(pts.x[i], pts.lam[i], pts.xi[i], pts.ref[i], pts.u[i], pts.v[i], pts.p[i],
                                         pts.k[i], pts.ki[i]).rates
                    for i in range(N)])
    for j, name in enumerate(["Xe'", "Ye'", "psie'", "Ze'", "mu'", "tau'", "Z1'", "Z2'", "V2'", "Ex'"]):
        assert_close(got[:, j], ref[:, j], 1e-12, name)


# ---- finite differences and exact decay on the averaged model --------------------------------------------
def _closed_loop_rhs(k, ki, ref_of_t, saturate: bool):
    """[x (6), lam (4), xi (2)] under the continuous-time integral law (xi' = g(e) as derived)."""
    law, dyn, aux, inv = G.backstepping_law_integral.fast, G.averaged_dynamics.fast, G.aux_rhs.fast, G.tail_inverse.fast
    idx_v, idx_xi = 0, [o[0] for o in G.FUNCTIONS["backstepping_law_integral"]["outputs"]].index("xi_dot")

    def rhs(t: float, z: np.ndarray) -> np.ndarray:
        x, lam, xi, ref = z[:6], z[6:10], z[10:], ref_of_t(t)
        out = law(x, lam, xi, ref, P, k, ki)
        v, xi_dot = out[idx_v].copy(), out[idx_xi].copy()
        u = inv(v, G.DEFAULT_CFG)[1].copy() if saturate else v
        lam_dot = aux(x, lam, ref, u, v, P, k)[0] if saturate else np.zeros(4)
        return np.concatenate([dyn(x, u, P)[0], lam_dot, xi_dot])

    return rhs


def _line(t: float) -> np.ndarray:
    return np.array([0.02 * t, 0.02, 0, 0, 0, 0, 0, 0, 0.02, 0, 0])


@pytest.mark.parametrize("ref_of_t,saturate", [(_line, False), (wavy_reference, False), (_line, True)],
                         ids=["line", "wavy", "line-saturated"])
def test_compensated_errors_decay_exactly(ref_of_t, saturate):
    """Zbar_1(t) = Zbar_1(0) e^{-K_1 t}, Zbar_2(t) = Zbar_2(0) e^{-K_2 t} with the integral states running."""
    x0 = np.array([-0.3, 0.25, 1.2, 0.0, 0.0, 0.0]) if saturate else np.array([-0.03, 0.02, 0.2, 0.01, 0.0, 0.0])
    z0 = np.concatenate([x0, np.zeros(4), [0.05, -0.1]])
    T = 30.0 if saturate else 20.0
    sol = integrate(_closed_loop_rhs(K, KI, ref_of_t, saturate), z0, T, rtol=1e-11, atol=1e-13)
    ts = np.linspace(0, T, 81)
    outs = [G.backstepping_law_integral(sol.sol(t)[:6], sol.sol(t)[6:10], sol.sol(t)[10:], ref_of_t(t), P, K, KI)
            for t in ts]
    if saturate:
        assert sum(G.tail_inverse(o.v, G.DEFAULT_CFG).saturated for o in outs) >= 10, (
            "the test must exercise saturation")
    k1, k2 = K[G.GAIN_NAMES.index("K_1")], K[G.GAIN_NAMES.index("K_2")]
    z1_0, z2_0 = outs[0].Z1, outs[0].Z2
    assert abs(z1_0) > 1e-3 and abs(z2_0) > 1e-3
    xi = np.array([sol.sol(t)[10:] for t in ts])
    assert np.ptp(xi[:, 1]) > 1e-3, "the integral state must move"
    for t, o in zip(ts, outs):
        assert abs(o.Z1 - z1_0 * np.exp(-k1 * t)) <= 1e-6 * abs(z1_0), f"Zbar1 at t={t}"
        assert abs(o.Z2 - z2_0 * np.exp(-k2 * t)) <= 1e-6 * abs(z2_0), f"Zbar2 at t={t}"


def test_integral_law_rates_match_fd_along_a_trajectory():
    """Z_e', mu', tau', Zbar_1', Zbar_2', Vbar_2', E_x' (chain rule through xi) vs central differences."""
    rhs = _closed_loop_rhs(K, KI, wavy_reference, saturate=False)
    sol = integrate(rhs, np.concatenate([[-0.05, 0.04, 0.3, 0.02, 0.0, 0.05], np.zeros(4), [0.1, -0.2]]), 25.0)
    names = ["Ze", "mu", "tau", "Z1", "Z2", "V2", "Ex"]
    cols = [3, 4, 5, 6, 7, 8, 9]
    h = 1e-3

    def q(t: float) -> np.ndarray:
        z = sol.sol(t)
        o = G.backstepping_law_integral(z[:6], z[6:10], z[10:], wavy_reference(t), P, K, KI)
        return np.array([getattr(o, n) for n in names])

    for t in np.linspace(1.0, 24.0, 12):
        z = sol.sol(t)
        v = G.backstepping_law_integral(z[:6], z[6:10], z[10:], wavy_reference(t), P, K, KI).v
        rates = G.law_rates_integral(z[:6], z[6:10], z[10:], wavy_reference(t), v, v, P, K, KI).rates
        fd = (q(t + h) - q(t - h)) / (2 * h)
        for name, c, f in zip(names, cols, fd):
            assert abs(rates[c] - f) <= 2e-5 * max(abs(rates[c]), 1e-4), f"{name}' at t={t:.1f}: {rates[c]} vs {f}"


# ---- the generated controller step -----------------------------------------------------------------------
def test_controller_step_integral_composes_law_inverse_and_updates():
    rng = np.random.default_rng(7)
    cfg = G.DEFAULT_CFG
    names = G.INTEGRAL_GAIN_NAMES
    k_ix, k_iy, band_x, angle_max = (KI[names.index(n)] for n in ("k_ix", "k_iy", "band_x", "angle_max"))
    n_sat = 0
    for _ in range(200):
        x = np.array([rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-1, 1), rng.uniform(0, 0.05),
                      rng.uniform(-0.01, 0.01), rng.uniform(-0.3, 0.3)])
        lam, xi = rng.normal(0, 0.01, 4), rng.normal(0, 0.2, 2)
        ref = _line(rng.uniform(0, 100))
        law = G.backstepping_law_integral(x, lam, xi, ref, P, K, KI)
        step = G.controller_step_integral(x, lam, xi, ref, P, K, KI, cfg)
        inv = G.tail_inverse(law.v, cfg)
        np.testing.assert_allclose(step.v, law.v, rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(step.tail, inv.tail, rtol=1e-13, atol=1e-15)
        assert step.eta == pytest.approx(law.eta, rel=1e-13)
        run = 0.0 if inv.saturated else 1.0
        n_sat += inv.saturated
        want = xi + cfg[0] * run * law.xi_dot
        want = np.clip(want, [-band_x / k_ix, -angle_max / k_iy], [band_x / k_ix, angle_max / k_iy])
        np.testing.assert_allclose(step.xi_next, want, rtol=1e-13, atol=1e-15)
        # the same lambda update as the paper's law (same input matrix)
        paper = G.controller_step(x, lam, ref, P, K, cfg)
        if np.allclose(paper.v, step.v):
            np.testing.assert_allclose(paper.lam_next, step.lam_next, rtol=1e-12, atol=1e-15)
    assert 20 <= n_sat <= 180, "both saturated and unsaturated steps must be exercised"


def test_controller_step_integral_float32_matches_double():
    rng = np.random.default_rng(8)
    f32 = G.load("controller_step_integral", precision="float32")
    for _ in range(100):
        x = np.array([rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.5, 0.5), 0.02, 0.0,
                      rng.uniform(-0.1, 0.1)])
        args = (x, np.zeros(4), rng.normal(0, 0.1, 2), _line(10.0), P, K, KI, G.DEFAULT_CFG)
        a, b = G.controller_step_integral(*args), f32(*args)
        np.testing.assert_allclose(b.tail, a.tail, atol=2e-4)
        np.testing.assert_allclose(b.xi_next, a.xi_next, rtol=1e-4, atol=1e-5)
