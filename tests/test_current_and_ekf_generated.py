"""Generated functions of issue 11: the resolved model in a water current and the EKF on the averaged model.

Each is checked against an independent computation: SymPy (the derivation, extended precision), the existing
generated still-water beat, exact kinematics (a uniform current shifts the path by its integral), central finite
differences, and the textbook Kalman formulas in numpy.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from robofish import generated as G
from robofish.derivation.functions import NUMPY_FUNCTIONS
from robofish.derivation.resolved_model import resolved_dynamics_in_current
from robofish.derivation.symbols import ALPHA_JET, CURRENT, P_VECTOR, STATE

pytestmark = pytest.mark.filterwarnings("ignore:divide by zero:RuntimeWarning")
P = np.array(G.DEFAULT_PARAMS)
T_BEAT = 2 * np.pi / P[-1]


def test_resolved_dynamics_current_matches_the_derivation():
    f = sp.lambdify([STATE, ALPHA_JET, P_VECTOR, CURRENT], list(resolved_dynamics_in_current()),
                    modules=[NUMPY_FUNCTIONS, "numpy"], cse=False)
    rng = np.random.default_rng(11)
    for _ in range(40):
        x = np.concatenate([rng.uniform(-1, 1, 2), rng.uniform(-np.pi, np.pi, 1), rng.uniform(0.001, 0.08, 1),
                            rng.uniform(-0.03, 0.03, 1), rng.uniform(-1, 1, 1)])
        jet, w = rng.uniform(-1, 1, 3), rng.uniform(-0.05, 0.05, 2)
        ref = np.array(f(x, jet, P, w), dtype=float)
        got = G.resolved_dynamics_current(x, jet, P, w).xdot
        assert np.allclose(got, ref, rtol=1e-10, atol=1e-13)
        still = G.resolved_dynamics(x, jet, P).xdot  # the current enters the kinematics only
        assert np.allclose(got - still, np.concatenate([w, np.zeros(4)]), rtol=0, atol=1e-15)


def test_beat_in_a_current_is_the_still_water_beat_shifted_by_the_current():
    x = np.array([0.1, -0.2, 0.4, 0.03, 0.002, 0.1])
    tail = np.array([0.25, 0.45])
    still = [a.copy() for a in G.resolved_beat.fast(x, np.float64(2.0), tail, P)]
    zero = [a.copy() for a in G.resolved_beat_current.fast(x, np.float64(2.0), tail, P, np.zeros(4))]
    for a, b in zip(still, zero):
        assert np.array_equal(a, b)
    cur = np.array([0.012, -0.007, 3e-4, 2e-4])  # w(t) = w0 + w' (t - t0): RK4 integrates it exactly
    moved = [a.copy() for a in G.resolved_beat_current.fast(x, np.float64(2.0), tail, P, cur)]
    h = T_BEAT / 64
    ts = h * np.arange(1, 65)
    shift = cur[:2, None] * ts + cur[2:, None] * ts**2 / 2
    assert np.allclose(moved[1][:2] - still[1][:2], shift, rtol=0, atol=1e-14)
    assert np.array_equal(moved[1][2:], still[1][2:])  # body dynamics unaffected (velocities relative to water)


def _rand_spd(rng, n=6):
    a = rng.normal(0, 1, (n, n)) * np.array([1e-2, 1e-2, 1e-1, 1e-2, 1e-2, 1e-1])
    return a @ a.T + 1e-6 * np.eye(n)


def test_ekf_predict_is_the_rk4_step_and_its_exact_jacobian():
    rng = np.random.default_rng(5)
    for _ in range(20):
        x = np.concatenate([rng.uniform(-1, 1, 3), rng.uniform(0.01, 0.08, 1), rng.uniform(-0.02, 0.02, 1),
                            rng.uniform(-0.5, 0.5, 1)])  # V_cx away from 0, where beta = atan(V_cy/V_cx) jumps
        u, h = rng.uniform([0, -0.2], [0.6, 0.2]), 0.083
        cov, q = _rand_spd(rng), rng.uniform(1e-8, 1e-3, 6)
        r = G.ekf_predict(x, cov, u, P, h, q)
        assert np.array_equal(r.x_next, G.averaged_rk4(x, u, P, h).x_next)
        F = np.empty((6, 6))
        for j in range(6):
            d = np.zeros(6)
            d[j] = 1e-6 * max(1.0, abs(x[j]))
            F[:, j] = (G.averaged_rk4(x + d, u, P, h).x_next - G.averaged_rk4(x - d, u, P, h).x_next) / (2 * d[j])
        assert np.allclose(r.F, F, rtol=1e-6, atol=1e-8)
        assert np.allclose(r.cov_next, r.F @ cov @ r.F.T + np.diag(q) * h, rtol=1e-12, atol=1e-18)
        assert np.array_equal(r.cov_next, r.cov_next.T)


def test_ekf_update_is_the_kalman_update_with_a_wrapped_heading():
    rng = np.random.default_rng(6)
    H = np.hstack([np.eye(3), np.zeros((3, 3))])
    for i in range(20):
        x = rng.normal(0, 1, 6)
        cov, rv = _rand_spd(rng), rng.uniform(1e-6, 1e-2, 3)
        z = x[:3] + rng.normal(0, 0.05, 3) + np.array([0, 0, 2 * np.pi * (i % 3 - 1)])  # headings a turn apart
        y = z - x[:3]
        y[2] = np.arctan2(np.sin(y[2]), np.cos(y[2]))
        S = H @ cov @ H.T + np.diag(rv)
        K = cov @ H.T @ np.linalg.inv(S)
        r = G.ekf_update(x, cov, z, rv)
        assert np.allclose(r.innovation, y, rtol=0, atol=1e-12)
        assert np.allclose(r.x_upd, x + K @ y, rtol=1e-10, atol=1e-12)
        assert np.allclose(r.cov_upd, (np.eye(6) - K @ H) @ cov, rtol=1e-8, atol=1e-14)
        assert r.nis == pytest.approx(float(y @ np.linalg.solve(S, y)), rel=1e-10)
        assert np.all(np.linalg.eigvalsh(r.cov_upd) > -1e-15)
