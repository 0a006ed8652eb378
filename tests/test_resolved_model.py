"""The tail-beat-resolved model (derivation/resolved_model.py) against the averaged model (eqs. 2-10).

SymPy is allowed here (tests only); runtime/ never imports it.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from robofish.derivation.params import DEFAULT_PARAMS, P, P_VECTOR, derived_constants
from robofish.derivation.resolved_model import (
    VARIANTS,
    _integral_term,
    generalized_system,
    resolved_dynamics,
    solve_staged,
    tail_tip_kinematics,
)
from robofish.derivation.symbols import ALPHA_JET, STATE

# numpy evaluates both branches of the model's regularised Piecewise(V_cx guard): harmless 1/0 warnings.
pytestmark = pytest.mark.filterwarnings("ignore:divide by zero:RuntimeWarning")

PV = np.array(DEFAULT_PARAMS, dtype=float)
WA = PV[list(P).index("omega_a")]
T_BEAT = 2 * np.pi / WA
_SUBS = dict(zip(P_VECTOR, DEFAULT_PARAMS))
K = {name: float(getattr(derived_constants(), name).subs(_SUBS))
     for name in ("m1", "m2", "J3", "c1", "c2", "c4", "c7", "c8", "c9")}


def _u(a0, aa):
    """u1, u2 of eqs. 22-23 with the alpha_a^2 fix (docs/model.md §4(b))."""
    return aa**2 * (3 - 1.5 * a0**2 - 0.375 * aa**2), aa**2 * a0


def _jet(a0, aa, t):
    th = WA * t
    return [a0 + aa * np.sin(th), aa * WA * np.cos(th), -aa * WA**2 * np.sin(th)]


@pytest.mark.parametrize("variant", VARIANTS)
def test_beat_average_at_rest_reproduces_averaged_input_terms(variant):
    """<F_x>/m1, <F_y>/m2, <M>/J3 at zero body velocity and acceleration vs c7 wa^2 u1, c8 wa^2 u2, c9 wa^2 u2."""
    M, b = generalized_system(variant)
    fb = sp.lambdify([STATE, ALPHA_JET, P_VECTOR], list(b), "numpy")
    th = np.linspace(0, 2 * np.pi, 2001)[:-1]
    x0 = np.zeros(6)  # zero body velocity (numerically: SymPy's atan2(0, 0) is nan)
    for a0d, aad in [(0, 5), (5, 5), (10, 20), (20, 30), (30, 20), (-25, 30), (40, 30)]:
        a0, aa = np.deg2rad(a0d), np.deg2rad(aad)
        jet = _jet(a0, aa, th / WA)
        f = [np.broadcast_to(np.asarray(v, float), th.shape).mean() for v in fb(x0, jet, PV)]
        u1, u2 = _u(a0, aa)
        model = np.array([K["c7"] * WA**2 * u1, K["c8"] * WA**2 * u2, K["c9"] * WA**2 * u2])
        got = np.array([f[0] / K["m1"], f[1] / K["m2"], f[2] / K["J3"]])
        # Next term of the polynomial approximation is O(alpha^2) relative to the leading one: the tolerance
        # is relative to each channel's own model term (|model|), with an absolute floor only for a channel
        # whose model term vanishes (alpha_0 = 0: no lateral force or moment, by symmetry).
        tol = 0.25 * (a0**2 + aa**2) + 1e-3
        floor = 1e-9 * np.abs(model).max()
        np.testing.assert_array_less(np.abs(got - model), tol * np.abs(model) + floor,
                                     err_msg=f"{variant} at {(a0d, aad)}")
        if max(abs(a0d), aad) <= 5:
            np.testing.assert_allclose(got, model, rtol=5e-3, atol=floor)


def test_tip_kinematics_zero_velocity():
    kin = tail_tip_kinematics()
    rest = {s: 0 for s in STATE[3:]}
    assert sp.simplify(kin["u"].subs(rest)) == 0
    assert sp.simplify(kin["w"].subs(rest) + P["L"] * ALPHA_JET[1]) == 0


def test_mass_matrix_symmetric_positive():
    M, _ = generalized_system("added_mass")
    assert sp.simplify(M - M.T) == sp.zeros(3, 3)
    Mf = sp.lambdify([ALPHA_JET, P_VECTOR], M, "numpy")
    for a in np.deg2rad([-80, -30, 0, 25, 60]):
        assert np.all(np.linalg.eigvalsh(np.array(Mf([a, 0, 0], PV), float)) > 0)


def _random_points(n, seed=11):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        x = rng.normal(size=6) * [1, 1, 3, 0.3, 0.05, 1.5]
        jet = rng.normal(size=3) * [0.5, 3, 20]
        yield x, jet


def test_factored_added_mass_term_equals_the_expanded_one():
    """generalized_system takes A = d f_int / d acc and f_int(acc = 0) of the unexpanded tail added-mass term;
    the expanded form through linear_eq_to_matrix (f_int = A acc - rest) is the same system."""
    acc = sp.symbols("a_vx a_vy a_wz", real=True)
    f_int = _integral_term(STATE, ALPHA_JET, acc)
    A_exp, rest = sp.linear_eq_to_matrix(list(sp.expand(f_int)), list(acc))
    M, b = generalized_system("added_mass")
    M_ref = sp.diag(*[getattr(derived_constants(), n) for n in ("m1", "m2", "J3")]) - A_exp
    args = [STATE, ALPHA_JET, P_VECTOR]
    f_new = sp.lambdify(args, [M, b], "numpy")
    b_rest = generalized_system("tip")[1]
    f_ref = sp.lambdify(args, [M_ref, b_rest - rest], "numpy")
    for x, jet in _random_points(50):
        (m1, b1), (m2, b2) = f_new(x, jet, PV), f_ref(x, jet, PV)
        np.testing.assert_allclose(np.array(m1, float), np.array(m2, float), rtol=1e-12, atol=1e-15)
        np.testing.assert_allclose(np.array(b1, float).ravel(), np.array(b2, float).ravel(), rtol=1e-11, atol=1e-13)


def test_staged_solve_is_the_lu_solution():
    """solve_staged(M, b) is M^-1 b: M times it gives b, and it equals SymPy's LUsolve of the same system."""
    M, b = generalized_system("added_mass")
    args = [STATE, ALPHA_JET, P_VECTOR]
    f = sp.lambdify(args, [M, b, solve_staged(M, b), M.LUsolve(b)], "numpy")
    for x, jet in _random_points(50):
        m, bv, staged, lu = (np.array(v, float) for v in f(x, jet, PV))
        np.testing.assert_allclose(m @ staged.ravel(), bv.ravel(), rtol=1e-10, atol=1e-12 * np.abs(bv).max())
        np.testing.assert_allclose(staged, lu, rtol=1e-10, atol=1e-14)


def test_bad_variant():
    with pytest.raises(ValueError, match="variant"):
        resolved_dynamics("nope")


def _averaged_rhs(x, u1, u2, K_f=0.7, K_m=0.45):
    """Averaged model of docs/model.md §2 (eqs. 2-7 with the /J3 fix), vectorised over columns."""
    vx, vy, wz = x
    sp_ = np.hypot(vx, vy)
    beta = np.arctan2(vy, vx)
    f1 = (K["m2"] * vy * wz - K["c1"] * vx * sp_ + K["c2"] * vy * sp_ * beta) / K["m1"]
    f2 = (-K["m1"] * vx * wz - K["c1"] * vy * sp_ - K["c2"] * vx * sp_ * beta) / K["m2"]
    f3 = (K["m1"] - K["m2"]) / K["J3"] * vx * vy - K["c4"] * wz * np.abs(wz)
    return np.array([f1 + K_f * K["c7"] * WA**2 * u1, f2 + K_f * K["c8"] * WA**2 * u2, f3 + K_m * K["c9"] * WA**2 * u2])


CASES = np.deg2rad(np.array([[0, 30], [0, 20], [10, 30], [20, 30], [30, 30], [40, 30]], float))


def _steady_resolved(variant, beats=40, last=10, n=64):
    f = sp.lambdify([STATE, ALPHA_JET, P_VECTOR], list(resolved_dynamics(variant)), "numpy", cse=True)
    a0, aa = CASES[:, 0], CASES[:, 1]

    def rhs(x, t):
        return np.array([np.broadcast_to(np.asarray(r, float), a0.shape) for r in f(x, _jet(a0, aa, t), PV)])

    x = np.zeros((6, len(CASES)))
    h = T_BEAT / n
    acc = []
    for b in range(beats):
        for i in range(n):
            t = (b * n + i) * h
            k1 = rhs(x, t)
            k2 = rhs(x + h / 2 * k1, t + h / 2)
            k3 = rhs(x + h / 2 * k2, t + h / 2)
            k4 = rhs(x + h * k3, t + h)
            x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
            if b >= beats - last:
                acc.append(x)
    return np.mean(acc, axis=0)


def _steady_averaged(t_end=40.0, h=0.01):
    u1, u2 = _u(CASES[:, 0], CASES[:, 1])
    x = np.zeros((3, len(CASES)))
    for _ in range(int(t_end / h)):
        k1 = _averaged_rhs(x, u1, u2)
        k2 = _averaged_rhs(x + h / 2 * k1, u1, u2)
        k3 = _averaged_rhs(x + h / 2 * k2, u1, u2)
        k4 = _averaged_rhs(x + h * k3, u1, u2)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return x


def test_mean_steady_speeds_close_to_averaged_model():
    """Default variant: beat-mean steady surge within 10 % of the averaged model (K_f = 0.7); yaw rate of
    the same sign, within 40 % for |alpha_0| >= 20 deg (K_m is affine in alpha_0, docs/model.md §5);
    the tip-only variant is > 15 % too fast (why it is not the default)."""
    avg = _steady_averaged()
    res = _steady_resolved("added_mass")
    np.testing.assert_allclose(res[3], avg[0], rtol=0.10)
    turning = CASES[:, 0] != 0
    assert np.all(np.sign(res[5][turning]) == np.sign(avg[2][turning]))
    big = np.abs(CASES[:, 0]) >= np.deg2rad(20)
    np.testing.assert_allclose(res[5][big], avg[2][big], rtol=0.40)
    tip = _steady_resolved("tip", beats=30)
    assert np.all(tip[3] > 1.15 * avg[0])


def test_tip_thrust_small_amplitude_limit_is_lighthills():
    """Swimming straight at V_cx = U: to second order in the tail angle the tip force's thrust is
    (1/2) m (L^2 alpha'^2 - U^2 alpha^2) (Lighthill's small-amplitude thrust; the body's speed lowers it) and its
    lateral force -m U w_tip, w_tip = -(U alpha + L alpha') (docs/model.md §6)."""
    from robofish.derivation.resolved_model import tip_force

    U, eps = sp.Symbol("U", positive=True), sp.Symbol("epsilon", positive=True)
    a, ad, add = ALPHA_JET
    small = {a: eps * a, ad: eps * ad}
    straight = dict(zip(STATE[3:], (U, 0, 0)))
    F = tip_force().subs(straight).subs(small, simultaneous=True)
    m, L = derived_constants().m_tail, P["L"]
    thrust = sp.series(F[0], eps, 0, 3).removeO()
    assert sp.simplify(thrust - eps**2 * m * (L**2 * ad**2 - U**2 * a**2) / 2) == 0
    lateral = sp.series(F[1], eps, 0, 2).removeO()
    assert sp.simplify(lateral - eps * m * U * (U * a + L * ad)) == 0
