"""Inversion of eqs. 22-23 with saturation (generated tail_inverse): feasibility always, exactness when feasible."""

from __future__ import annotations

import numpy as np
import pytest

from robofish.generated import DEFAULT_CFG, tail_inverse, tail_map

A0_MAX, AA_MAX = DEFAULT_CFG[2], DEFAULT_CFG[3]


def _feasible(tail: np.ndarray, cfg: np.ndarray = DEFAULT_CFG) -> bool:
    return bool(cfg[1] - 1e-15 <= tail[0] <= cfg[2] + 1e-15 and -1e-15 <= tail[1] <= cfg[3] + 1e-15)


def test_exact_inverse_inside_the_limits():
    rng = np.random.default_rng(5)
    for _ in range(3000):
        tail = np.array([rng.uniform(-A0_MAX, A0_MAX), rng.uniform(1e-3, AA_MAX)])
        v = tail_map(tail).u
        r = tail_inverse(v, DEFAULT_CFG)
        assert not r.saturated
        np.testing.assert_allclose(r.tail, tail, rtol=1e-10, atol=1e-12)
        np.testing.assert_allclose(r.u, v, rtol=1e-12, atol=1e-15)


def test_always_feasible_and_consistent():
    rng = np.random.default_rng(6)
    vs = np.concatenate([rng.normal(0, 1, (4000, 2)) * [1, 0.3], rng.normal(0, 1e6, (500, 2)),
                         np.array([[0, 0], [0, 1e-300], [-1, 0], [1e308, -1e308], [-1e-12, 1e-12]])])
    for v in vs:
        r = tail_inverse(v, DEFAULT_CFG)
        assert np.all(np.isfinite(r.tail)) and _feasible(r.tail), (v, r.tail)
        np.testing.assert_allclose(r.u, tail_map(r.tail).u, rtol=1e-12, atol=1e-15)
        assert r.saturated == bool(np.any(np.abs(r.u - v) > 1e-5))


def test_saturation_rules():
    # more thrust than the tail can give -> full amplitude
    r = tail_inverse(np.array([5.0, 0.0]), DEFAULT_CFG)
    assert r.saturated and r.tail[1] == pytest.approx(AA_MAX) and r.tail[0] == 0
    # braking cannot be produced: straight tail, no input
    r = tail_inverse(np.array([-0.3, 0.0]), DEFAULT_CFG)
    assert r.saturated and np.all(r.tail == 0) and np.all(r.u == 0)
    # strong turn demand: bias clipped at the limit with the sign of v2
    for s in (-1, 1):
        r = tail_inverse(np.array([0.05, s * 0.2]), DEFAULT_CFG)
        assert r.saturated and r.tail[0] == pytest.approx(s * A0_MAX)


def test_user_limits_respected():
    cfg = np.array([0.5, -0.3, 0.2, 0.25])
    rng = np.random.default_rng(8)
    for v in rng.normal(0, 0.5, (2000, 2)):
        r = tail_inverse(v, cfg)
        assert _feasible(r.tail, cfg)


def test_newton_converges_to_machine_precision_on_a_dense_grid():
    """The fixed iteration count suffices everywhere in the feasible set, down to alpha_a = 1e-4 rad."""
    worst = 0.0
    for a0 in np.linspace(DEFAULT_CFG[1], DEFAULT_CFG[2], 61):
        for aa in np.geomspace(1e-4, AA_MAX, 61):
            tail = np.array([a0, aa])
            r = tail_inverse(tail_map(tail).u, DEFAULT_CFG)
            worst = max(worst, float(np.max(np.abs(r.tail - tail) / np.maximum(np.abs(tail), 1e-3))))
    assert worst < 1e-12
