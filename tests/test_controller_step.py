"""controller_step = law -> tail inversion -> saturation -> auxiliary update, checked piece by piece (the last
stage is also generated alone as aux_update)."""

from __future__ import annotations

import numpy as np
from scipy.linalg import expm
from sympy_reference import random_points

from robofish.generated import DEFAULT_CFG, aux_rhs, aux_update, backstepping_law, controller_step, tail_inverse


def _exact_zoh(lam: np.ndarray, delta: np.ndarray, zeta: np.ndarray, dt: float) -> np.ndarray:
    """Exact discretisation of lambda' = A lambda + [0, d2, 0, d4] with the input held over dt."""
    a = np.zeros((5, 5))
    a[0, 0], a[0, 1], a[1, 1] = -zeta[0], 1.0, -zeta[1]
    a[2, 2], a[2, 3], a[3, 3] = -zeta[2], 1.0, -zeta[3]
    a[:4, 4] = delta
    z = expm(a * dt) @ np.concatenate([lam, [1.0]])
    return z[:4]


def test_step_composes_law_inversion_and_exact_aux_update():
    pts = random_points(300, seed=21)
    worst = 0.0
    for i in range(300):
        x, lam, ref, p, k = pts.row(i)
        s = controller_step(x, lam, ref, p, k, DEFAULT_CFG)
        law = backstepping_law(x, lam, ref, p, k)
        inv = tail_inverse(law.v, DEFAULT_CFG)
        np.testing.assert_array_equal(s.v, law.v)
        np.testing.assert_allclose(s.tail, inv.tail, rtol=1e-13, atol=1e-15)
        np.testing.assert_allclose(s.u, inv.u, rtol=1e-13, atol=1e-15)
        assert s.flags[0] == inv.saturated and s.flags[1] == law.ref_slow and s.flags[2] == law.eta_singular
        delta = aux_rhs(x, np.zeros(4), ref, s.u, s.v, p, k).lam_dot
        exact = _exact_zoh(lam, delta, k[4:8], DEFAULT_CFG[0])
        np.testing.assert_allclose(aux_update(lam, delta[[1, 3]], k, DEFAULT_CFG).lam_next, s.lam_next,
                                   rtol=1e-13, atol=1e-16)
        err = np.max(np.abs(s.lam_next - exact) / (np.abs(exact) + 1e-3 * np.max(np.abs(exact)) + 1e-300))
        worst = max(worst, err)
    assert worst < 1e-10, f"auxiliary update deviates from the exact ZOH discretisation by {worst:.2e}"
