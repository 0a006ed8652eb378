"""Bad input: clear ValueErrors for the Python callables and parameter builders; defined, flagged outputs
at the law's singularities (no silent inf/NaN)."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from robofish.generated import (
    DEFAULT_CFG,
    DEFAULT_GAINS,
    DEFAULT_PARAMS,
    GainConditionWarning,
    backstepping_law,
    check_gains,
    controller_step,
    make_cfg,
    make_gains,
    make_params,
    validate_params,
)

X = np.array([0.0, 0.01, 0.0, 0.02, 0.0, 0.0])
LAM = np.zeros(4)
REF = np.array([0, 0.02, 0, 0, 0, 0, 0, 0, 0.02, 0, 0])


def test_wrong_shape_names_argument():
    with pytest.raises(ValueError, match=r"argument 'x' must have shape \(6,\)"):
        backstepping_law(X[:5], LAM, REF, DEFAULT_PARAMS, DEFAULT_GAINS)
    with pytest.raises(ValueError, match=r"argument 'ref' must have shape \(11,\)"):
        backstepping_law(X, LAM, REF[:-1], DEFAULT_PARAMS, DEFAULT_GAINS)
    with pytest.raises(ValueError, match="argument 'lam'"):
        backstepping_law(X, np.zeros((2, 2)), REF, DEFAULT_PARAMS, DEFAULT_GAINS)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_names_argument_and_element(bad):
    x = X.copy()
    x[3] = bad
    with pytest.raises(ValueError, match=r"argument 'x' element 3 \(V_cx\) is"):
        backstepping_law(x, LAM, REF, DEFAULT_PARAMS, DEFAULT_GAINS)
    ref = REF.copy()
    ref[9] = bad
    with pytest.raises(ValueError, match=r"argument 'ref' element 9 \(u_r'\)"):
        controller_step(X, LAM, ref, DEFAULT_PARAMS, DEFAULT_GAINS, DEFAULT_CFG)


def test_non_numeric_and_missing_arguments():
    with pytest.raises(ValueError, match="argument 'p' must be numeric"):
        backstepping_law(X, LAM, REF, "abc", DEFAULT_GAINS)
    with pytest.raises(TypeError, match="missing arguments"):
        backstepping_law(X, LAM, REF)


@pytest.mark.parametrize("name,value",
                         [("m_b", 0.0), ("J_bz", -1.0), ("d", 0.0), ("L", -0.1), ("S", 0.0), ("rho", -1.0),
                          ("omega_a", 0.0), ("C_D", -0.1)])
def test_non_physical_parameters_rejected(name, value):
    with pytest.raises(ValueError, match=name):
        make_params(**{name: value})


def test_added_mass_combinations_rejected():
    with pytest.raises(ValueError, match="m1"):
        make_params(m_ax=1.0)  # m_b - m_ax <= 0
    with pytest.raises(ValueError, match="J3"):
        make_params(J_az=0.01)
    with pytest.raises(ValueError, match="unknown parameter"):
        make_params(mass=1.0)
    with pytest.raises(ValueError, match="shape"):
        validate_params(np.ones(3))


def test_gains_checked_and_warned():
    assert len(check_gains(DEFAULT_GAINS)) == 1 and "K_2*K_Ze - 1/4" in check_gains(DEFAULT_GAINS)[0]
    with pytest.warns(GainConditionWarning, match="K_2"):
        make_gains()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        make_gains(K_2=0.5)
    with pytest.raises(ValueError, match="zeta_1"):
        make_gains(zeta_1=0.0)
    with pytest.raises(ValueError, match="must be finite"):
        make_gains(K_1=np.nan)


def test_cfg_rejected():
    with pytest.raises(ValueError, match="dt"):
        make_cfg(dt=0.0)
    with pytest.raises(ValueError, match="alpha_a_max"):
        make_cfg(alpha_a_max=-0.1)


def test_reference_at_rest_is_flagged_and_finite():
    ref = np.zeros(11)
    r = backstepping_law(X, LAM, ref, DEFAULT_PARAMS, DEFAULT_GAINS)
    assert r.ref_slow and np.all(np.isfinite(r.v))
    s = controller_step(X, LAM, ref, DEFAULT_PARAMS, DEFAULT_GAINS, DEFAULT_CFG)
    assert s.flags[1] == 1 and np.all(np.isfinite(s.tail)) and np.all(np.isfinite(s.lam_next))


def test_eta_singular_is_flagged_and_finite():
    """eta = 0 at mu ~ 0.21 on the line (X_e ~ +0.124 m ahead of the reference): find it and step there."""
    from scipy.optimize import brentq

    def eta(xa: float) -> float:
        return backstepping_law(np.array([xa, 0, 0, 0.02, 0, 0]), LAM, REF, DEFAULT_PARAMS, DEFAULT_GAINS).eta

    xs = brentq(eta, 0.0, 0.5, xtol=1e-15)
    assert 0.1 < xs < 0.15
    r = backstepping_law(np.array([xs, 0, 0, 0.02, 0, 0]), LAM, REF, DEFAULT_PARAMS, DEFAULT_GAINS)
    assert r.eta_singular and np.all(np.isfinite(r.v))
    s = controller_step(np.array([xs, 0, 0, 0.02, 0, 0]), LAM, REF, DEFAULT_PARAMS, DEFAULT_GAINS, DEFAULT_CFG)
    assert s.flags[2] == 1 and np.all(np.isfinite(s.tail)) and abs(s.tail[0]) <= DEFAULT_CFG[2] + 1e-15


def test_extreme_finite_inputs_give_finite_feasible_steps():
    rng = np.random.default_rng(9)
    for _ in range(3000):
        scale = 10.0 ** rng.uniform(-8, 8)
        x = rng.normal(0, 1, 6) * scale
        ref = rng.normal(0, 1, 11) * scale
        lam = rng.normal(0, 1, 4) * scale
        s = controller_step(x, lam, ref, DEFAULT_PARAMS, DEFAULT_GAINS, DEFAULT_CFG)
        assert np.all(np.isfinite(s.tail)), (x, ref, lam)
        assert DEFAULT_CFG[1] <= s.tail[0] <= DEFAULT_CFG[2] and 0 <= s.tail[1] <= DEFAULT_CFG[3]


def test_hold_period_limits():
    """dt and max(zeta) dt outside the accepted domain are rejected by the validated call (like the C API);
    the raw generated function still bounds the auxiliary update (dt clamped to ZETA_DT_MAX / max(zeta))."""
    with pytest.raises(ValueError, match="dt"):
        make_cfg(dt=6.0)
    lam = np.array([0.01, 0.02, 0.1, 0.1])
    for dt in (6.0, 100.0):
        cfg = DEFAULT_CFG.copy()
        cfg[0] = dt
        with pytest.raises(ValueError, match="'dt' must be in"):
            controller_step(X, lam, REF, DEFAULT_PARAMS, DEFAULT_GAINS, cfg)
    with pytest.raises(ValueError, match=r"max\(zeta_i\) \* dt"):
        controller_step(X, lam, REF, DEFAULT_PARAMS, make_gains(warn=False, zeta_4=30.0), DEFAULT_CFG)
    with pytest.raises(ValueError, match="alpha0_min < alpha0_max"):
        controller_step(X, lam, REF, DEFAULT_PARAMS, DEFAULT_GAINS, np.array([0.66, 0.3, 0.3, 0.5]))
    fast = controller_step.fast
    ref_lam = None
    for dt in (100.0, 1e6, 1e300):
        cfg = DEFAULT_CFG.copy()
        cfg[0] = dt
        lam_next = fast(X, lam, REF, DEFAULT_PARAMS, DEFAULT_GAINS, cfg)[3].copy()
        assert np.all(np.isfinite(lam_next)) and np.max(np.abs(lam_next)) < 10
        ref_lam = lam_next if ref_lam is None else ref_lam
        np.testing.assert_array_equal(lam_next, ref_lam)
