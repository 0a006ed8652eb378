"""The batch API of the generated callables: a leading batch dimension, broadcasting, the loop in C (threads),
bit-identical to single calls in double; the validated batch checks every row like a single call."""

from __future__ import annotations

import numpy as np
import pytest
from sympy_reference import random_points

from robofish import generated as G

N = 300


@pytest.fixture(scope="module")
def pts():
    return random_points(N, seed=11)


def _singles(fn, rows):
    """Single .fast calls stacked like the batch's outputs (scalars as (N,))."""
    outs = [[np.array(o, copy=True) for o in fn.fast(*r)] for r in rows]
    stacked = [np.array([o[j] for o in outs]) for j in range(len(outs[0]))]
    return [s.reshape(len(rows)) if s[0].size == 1 else s for s in stacked]


@pytest.mark.parametrize("threads", [1, 3])
def test_batch_is_bit_identical_to_single_calls(pts, threads):
    cases = {
        "backstepping_law": ([pts.x, pts.lam, pts.ref, pts.p, pts.k], [0, 1, 2, 3, 4]),
        "controller_step": ([pts.x, pts.lam, pts.ref, pts.p, pts.k, G.DEFAULT_CFG], [0, 1, 2, 3, 4]),
        "controller_step_integral": ([pts.x, pts.lam, pts.xi, pts.ref, pts.p, pts.k, pts.ki, G.DEFAULT_CFG],
                                     [0, 1, 2, 3, 4, 5, 6]),
        "tail_map_jacobian": ([pts.u], [0]),  # a matrix output
        "averaged_rk4": ([pts.x, pts.u, pts.p, np.full(N, 0.05)], [0, 1, 2, 3]),
    }
    for name, (args, batched) in cases.items():
        fn = getattr(G, name)
        rows = [[a[i] if j in batched else a for j, a in enumerate(args)] for i in range(N)]
        want = _singles(fn, rows)
        got = fn.batch(*args, threads=threads)
        for w, g in zip(want, got):
            assert g.shape == w.shape and g.tobytes() == w.tobytes(), name


def test_resolved_beat_batch_matrix_output():
    x = np.zeros((5, 6))
    x[:, 3] = np.linspace(0.0, 0.04, 5)
    tail = np.array([0.2, 0.4])
    got = G.resolved_beat.batch(x, np.float64(0.0), tail, G.DEFAULT_PARAMS)
    assert got[1].shape == (5, 6, 64)
    for i in range(5):
        one = G.resolved_beat.fast(x[i], np.float64(0.0), tail, G.DEFAULT_PARAMS)
        assert got[1][i].tobytes() == np.ascontiguousarray(one[1]).tobytes()


def test_validated_batch_checks_every_row_and_broadcasts(pts):
    r = G.controller_step(pts.x, pts.lam, pts.ref, G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_CFG)
    assert r.tail.shape == (N, 2) and r.flags.shape == (N, 3)
    one = G.controller_step(pts.x[7], pts.lam[7], pts.ref[7], G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_CFG)
    assert r.tail[7].tobytes() == one.tail.tobytes()
    bad = pts.x.copy()
    bad[42, 2] = np.inf
    with pytest.raises(ValueError, match=r"argument 'x' row 42 element 2 \(psi\)"):
        G.controller_step(bad, pts.lam, pts.ref, G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_CFG)
    p = np.tile(G.DEFAULT_PARAMS, (N, 1))
    p[9, G.PARAM_NAMES.index("m_b")] = 0.0
    with pytest.raises(ValueError, match=r"row 9: parameter 'm_b' must be > 0"):
        G.controller_step(pts.x, pts.lam, pts.ref, p, G.DEFAULT_GAINS, G.DEFAULT_CFG)
    with pytest.raises(ValueError, match="has 3 rows, another batched argument"):
        G.controller_step(pts.x, pts.lam[:3], pts.ref, G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_CFG)
    with pytest.raises(ValueError, match=r"argument 'lam' must have shape \(4,\) or \(N, 4\)"):
        G.controller_step(pts.x, np.zeros((N, 3)), pts.ref, G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_CFG)


def test_float32_batch_matches_float32_single_calls(pts):
    f = G.load("backstepping_law", precision="float32")
    got = f.batch(pts.x, pts.lam, pts.ref, pts.p, pts.k)
    for i in (0, 17, N - 1):
        one = f.fast(pts.x[i], pts.lam[i], pts.ref[i], pts.p[i], pts.k[i])
        assert got[0][i].tobytes() == np.asarray(one[0]).tobytes()
