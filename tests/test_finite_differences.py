"""Generated Jacobians and every time derivative the law relies on, against central finite differences."""

from __future__ import annotations

import numpy as np
import pytest
from trajectory_helpers import diagnostics, integrate, open_loop_rhs, wavy_reference

from robofish.generated import (
    DEFAULT_GAINS,
    DEFAULT_PARAMS,
    averaged_dynamics,
    averaged_dynamics_jacobian,
    law_rates,
    tail_map,
    tail_map_jacobian,
)


def _central(f, z: np.ndarray, h: np.ndarray) -> np.ndarray:
    cols = []
    for i in range(z.size):
        e = np.zeros_like(z)
        e[i] = h[i]
        cols.append((f(z + e) - f(z - e)) / (2 * h[i]))
    return np.column_stack(cols)


def test_averaged_jacobian_matches_fd():
    rng = np.random.default_rng(11)
    p = DEFAULT_PARAMS
    for _ in range(200):
        x = np.array([rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3), rng.uniform(0.005, 0.1),
                      rng.uniform(-0.03, 0.03), rng.uniform(-1, 1)])
        u = np.array([rng.uniform(0, 0.8), rng.uniform(-0.2, 0.2)])
        jac = averaged_dynamics_jacobian(x, u, p)
        # (B023: _central calls each lambda at once, on this iteration's x and u)
        fa = _central(lambda z: averaged_dynamics(z, u, p).xdot, x, 1e-6 * np.maximum(np.abs(x), 1e-2))  # noqa: B023
        fb = _central(lambda w: averaged_dynamics(x, w, p).xdot, u, np.full(2, 1e-6))  # noqa: B023
        np.testing.assert_allclose(jac.A, fa, rtol=1e-6, atol=1e-7 * np.max(np.abs(fa)))
        np.testing.assert_allclose(jac.B, fb, rtol=1e-6, atol=1e-9)


def test_averaged_jacobian_finite_at_rest():
    jac = averaged_dynamics_jacobian(np.zeros(6), np.zeros(2), DEFAULT_PARAMS)
    assert np.all(np.isfinite(jac.A)) and np.all(np.isfinite(jac.B))


def test_tail_map_jacobian_matches_fd():
    rng = np.random.default_rng(12)
    for _ in range(200):
        tail = np.array([rng.uniform(-0.87, 0.87), rng.uniform(0.01, 0.52)])
        fd = _central(lambda z: tail_map(z).u, tail, np.full(2, 1e-6))
        np.testing.assert_allclose(tail_map_jacobian(tail).J, fd, rtol=1e-7, atol=1e-10)


RATE_NAMES = ["Xe", "Ye", "psie", "Ze", "mu", "tau", "Z1", "Z2", "V2"]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_law_time_derivatives_match_fd_along_trajectories(seed):
    """X_e', Y_e', psi_bar_e', Z_e', mu', tau', Zbar_1', Zbar_2', Vbar_2' (chain rule) vs central differences of
    the generated quantities along 30 s of the averaged model with smooth u(t) != v(t) (auxiliary system active)."""
    rng = np.random.default_rng(seed)
    p, k = DEFAULT_PARAMS, DEFAULT_GAINS
    a = rng.uniform(0.1, 0.5, 4)
    u_of_t = lambda t: np.array([0.3 + a[0] * np.sin(0.5 * t), 0.05 * np.sin(a[1] * t)])  # noqa: E731
    v_of_t = lambda t: u_of_t(t) + np.array([0.1 * np.cos(a[2] * t), 0.03 * np.sin(a[3] * t)])  # noqa: E731
    x0 = np.array([-0.05, 0.04, 0.3, 0.02, 0.0, 0.05])
    lam0 = np.array([0.01, 0.0, -0.02, 0.0])
    sol = integrate(open_loop_rhs(p, k, u_of_t, v_of_t, wavy_reference), np.concatenate([x0, lam0]), 30.0)
    h = 1e-3
    for t in np.linspace(1.0, 29.0, 15):
        def q(tt: float) -> np.ndarray:
            z = sol.sol(tt)
            dg = diagnostics(z[:6], z[6:], wavy_reference(tt), p, k)
            return np.array([dg[n] for n in RATE_NAMES])

        fd = (q(t + h) - q(t - h)) / (2 * h)
        z = sol.sol(t)
        rates = law_rates(z[:6], z[6:], wavy_reference(t), u_of_t(t), v_of_t(t), p, k).rates
        for name, r, f in zip(RATE_NAMES, rates, fd):
            scale = max(abs(r), 1e-4)
            assert abs(r - f) <= 2e-5 * scale, f"{name}' at t={t:.2f}: chain rule {r:.9g} vs finite difference {f:.9g}"
