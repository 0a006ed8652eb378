"""Generated code (compiled C through the Python callable, float32 C, and the CasADi VM) against a SymPy
evaluation of the derivation at 1200 random operating points."""

from __future__ import annotations

import numpy as np
import pytest
from sympy_reference import assert_close, random_points, sympy_law

from robofish.generated import backstepping_law, law_rates, aux_rhs, load

N = 1200
OUTPUTS = ["Xe", "Ye", "psie", "Ze", "mu", "tau", "eta", "delta", "Z1", "Z2", "V2"]


@pytest.fixture(scope="module")
def reference():
    pts = random_points(N, seed=1)
    ref = sympy_law().law(pts)
    # keep points away from the documented guard bands (eta floor, slow reference)
    eta_floor = 1e-3 * pts.p[:, 15] ** 2 * np.abs(pts.p[:, 14] * (-pts.p[:, 12] * np.pi / 4 * pts.p[:, 5]
                                                                  * pts.p[:, 11] ** 2 * pts.p[:, 10] ** 2
                                                                  / (4 * (pts.p[:, 3] - pts.p[:, 4]))))
    keep = np.abs(np.asarray(ref["eta"], dtype=float)) > 10 * eta_floor
    assert keep.sum() >= 1000
    return pts, ref, keep


def _run(fn, pts, keep):
    rows = [fn(*pts.row(i)) for i in np.flatnonzero(keep)]
    out = {name: np.array([getattr(r, name) for r in rows]) for name in OUTPUTS}
    out["v"] = np.array([r.v for r in rows])
    return out


@pytest.mark.parametrize("backend", ["c", "vm"])
def test_law_double_matches_sympy(reference, backend):
    pts, ref, keep = reference
    fn = backstepping_law if backend == "c" else load("backstepping_law", backend="vm")
    assert fn.backend == backend
    got = _run(fn, pts, keep)
    assert_close(got["v"][:, 0], ref["v1"][keep], 1e-12, f"v1 [{backend}]")
    assert_close(got["v"][:, 1], ref["v2"][keep], 1e-12, f"v2 [{backend}]")
    for name in OUTPUTS:
        assert_close(got[name], ref[name][keep], 1e-12, f"{name} [{backend}]")


def test_law_float32_matches_sympy(reference):
    pts, ref, keep = reference
    fn = load("backstepping_law", precision="float32")
    got = _run(fn, pts, keep)
    assert_close(got["v"][:, 0], ref["v1"][keep], 1e-4, "v1 [float32]")
    assert_close(got["v"][:, 1], ref["v2"][keep], 1e-4, "v2 [float32]")
    for name in ("Xe", "Ye", "Ze", "mu", "tau", "eta", "Z1", "Z2", "V2"):
        assert_close(got[name], ref[name][keep], 1e-4, f"{name} [float32]")


def test_law_rates_and_aux_match_sympy():
    pts = random_points(N, seed=2)
    ref_rates = sympy_law().rates(pts)
    ref_aux = sympy_law().aux(pts)
    got = np.array([law_rates(*pts.row(i)[:3], pts.u[i], pts.v[i], pts.p[i], pts.k[i]).rates for i in range(N)])
    got_aux = np.array([aux_rhs(*pts.row(i)[:3], pts.u[i], pts.v[i], pts.p[i], pts.k[i]).lam_dot for i in range(N)])
    names = ["Xe'", "Ye'", "psie'", "Ze'", "mu'", "tau'", "Z1'", "Z2'", "V2'"]
    for j, name in enumerate(names):
        assert_close(got[:, j], ref_rates[:, j], 1e-12, name)
    for j in range(4):
        assert_close(got_aux[:, j], ref_aux[:, j], 1e-12, f"lambda_{j + 1}'")
