"""Test helpers: SymPy evaluation of the derivation in extended precision, and random operating points.

The reference evaluates the SymPy expressions (no guards, no CSE, no CasADi) with numpy longdouble
(64-bit mantissa on x86-64), stepwise: jet -> path quantities -> error coordinates -> law.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from robofish.derivation import symbols as S
from robofish.derivation.functions import NUMPY_FUNCTIONS
from robofish.derivation.params import DEFAULT_GAINS, DEFAULT_INTEGRAL_GAINS, DEFAULT_PARAMS
from robofish.derivation.reference import path_quantities
from robofish.derivation.tracking import derive, error_definitions

LD = np.longdouble


def _lamb(args: list[sp.Symbol], exprs: list[sp.Expr]):
    f = sp.lambdify(args, exprs, modules=[NUMPY_FUNCTIONS, "numpy"], cse=False)
    return lambda *a: [np.broadcast_to(np.asarray(r, dtype=LD), np.shape(a[0])) for r in f(*a)]


@dataclass
class Points:
    """n operating points, one row each."""

    x: np.ndarray
    lam: np.ndarray
    ref: np.ndarray
    p: np.ndarray
    k: np.ndarray
    u: np.ndarray
    v: np.ndarray
    xi: np.ndarray  # integral states (integral law)
    ki: np.ndarray  # integral gains (integral law)

    def row(self, i: int) -> tuple[np.ndarray, ...]:
        return self.x[i], self.lam[i], self.ref[i], self.p[i], self.k[i]

    def row_integral(self, i: int) -> tuple[np.ndarray, ...]:
        """Arguments of backstepping_law_integral: x, lam, xi, ref, p, k, ki."""
        return self.x[i], self.lam[i], self.xi[i], self.ref[i], self.p[i], self.k[i], self.ki[i]


def random_points(n: int, seed: int = 0) -> Points:
    """Random points covering the operating range (positions ~1 m, speeds <= 0.1 m/s, turn rates <= 1 rad/s)."""
    rng = np.random.default_rng(seed)
    x = np.column_stack(
        [rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(-np.pi, np.pi, n), rng.uniform(-0.02, 0.1, n),
         rng.uniform(-0.03, 0.03, n), rng.uniform(-1, 1, n)]
    )
    lam = rng.normal(0, [0.05, 0.01, 0.2, 0.1], (n, 4))
    speed = rng.uniform(0.005, 0.1, n)
    head = rng.uniform(-np.pi, np.pi, n)
    ref = np.column_stack(
        [
            rng.uniform(-1, 1, n), speed * np.cos(head), rng.normal(0, 0.01, n), rng.normal(0, 0.005, n),
            rng.uniform(-1, 1, n), speed * np.sin(head), rng.normal(0, 0.01, n), rng.normal(0, 0.005, n),
            rng.uniform(0.005, 0.05, n), rng.normal(0, 0.005, n), rng.normal(0, 0.002, n),
        ]
    )
    p = np.asarray(DEFAULT_PARAMS) * rng.uniform(0.8, 1.2, (n, len(DEFAULT_PARAMS)))
    k = np.asarray(DEFAULT_GAINS) * rng.uniform(0.5, 2.0, (n, len(DEFAULT_GAINS)))
    u = np.column_stack([rng.uniform(0, 0.8, n), rng.uniform(-0.2, 0.2, n)])
    v = u + rng.normal(0, 0.1, (n, 2))
    xi = rng.normal(0, [0.2, 0.3], (n, 2))
    ki = np.asarray(DEFAULT_INTEGRAL_GAINS) * rng.uniform(0.5, 2.0, (n, len(DEFAULT_INTEGRAL_GAINS)))
    return Points(x, lam, ref, p, k, u, v, xi, ki)


class SympyLaw:
    """Extended-precision evaluation of the derived law, diagnostics and rates."""

    def __init__(self, variant: str = "consistent", law: str = "paper") -> None:
        d = derive(variant, law)
        self.design = d
        self.integral = bool(d.xi_rates)
        pq = path_quantities()
        self._path = _lamb(S.REF, [pq[s] for s in S.PATH])
        errs = [e.subs(S.psir, pq[S.psir]) for e in error_definitions()]
        self._err = _lamb([*S.STATE, *S.REF], errs)
        law_args = [*S.ERROR, S.Vcx, S.Vcy, S.wz, *S.LAM, *S.PATH, S.ur, S.ur1, S.ur2, *S.P_VECTOR, *S.K_VECTOR]
        if self.integral:
            law_args += [*S.XI, *S.KI_VECTOR]
        self._law_args = law_args
        self.names = ["v1", "v2", "Ze", "mu", "tau", "eta", "delta", "Z1", "Z2", "V2"]
        exprs = [*d.v_solution, d.Ze, d.mu, d.tau, d.eta, d.delta, d.Z1, d.Z2, d.V2]
        if self.integral:
            self.names += ["Ex", "xi_dot_x", "xi_dot_y"]
            exprs += [d.Ex, d.xi_rates[S.XI[0]], d.xi_rates[S.XI[1]]]
        self._law = _lamb(law_args, exprs)
        rates = [d.error_rates[S.Xe], d.error_rates[S.Ye], d.error_rates[S.psie], d.Ze_rate, d.dt(d.mu), d.dt(d.tau),
                 d.dt(d.Z1), d.dt(d.Z2), d.dt(d.V2)]
        if self.integral:
            rates.append(d.dt(d.Ex))
        self._rates = _lamb([*law_args, *S.U, *S.V], rates)
        self._aux = _lamb([*law_args, *S.U, *S.V], [d.lam_rates[s] for s in S.LAM])

    def _args(self, pts: Points) -> list[np.ndarray]:
        x, ref = pts.x.astype(LD), pts.ref.astype(LD)
        path = self._path(*ref.T)
        err = self._err(*x.T, *ref.T)
        args = [*err, *x[:, 3:].T, *pts.lam.astype(LD).T, *path, *ref[:, 8:].T, *pts.p.astype(LD).T,
                *pts.k.astype(LD).T]
        if self.integral:
            args += [*pts.xi.astype(LD).T, *pts.ki.astype(LD).T]
        return args

    def law(self, pts: Points) -> dict[str, np.ndarray]:
        """v1, v2 and diagnostics, plus Xe, Ye, psie, at every point."""
        args = self._args(pts)
        out = dict(zip(self.names, self._law(*args)))
        out["Xe"], out["Ye"], out["psie"] = args[0], args[1], args[2]
        return out

    def rates(self, pts: Points) -> np.ndarray:
        """[X_e', Y_e', psi_bar_e', Z_e', mu', tau', Z1', Z2', V2'(, E_x')] (n x 9, or 10 for the integral law)."""
        args = self._args(pts)
        return np.column_stack(self._rates(*args, *pts.u.astype(LD).T, *pts.v.astype(LD).T))

    def aux(self, pts: Points) -> np.ndarray:
        """Auxiliary-system right-hand side (n x 4)."""
        args = self._args(pts)
        return np.column_stack(self._aux(*args, *pts.u.astype(LD).T, *pts.v.astype(LD).T))


@lru_cache(maxsize=4)
def sympy_law(variant: str = "consistent", law: str = "paper") -> SympyLaw:
    """Cached reference evaluator."""
    return SympyLaw(variant, law)


def assert_close(actual: np.ndarray, expected: np.ndarray, rtol: float, what: str) -> None:
    """|a - e| <= rtol * max(|e|, s) elementwise, s = median |e| of the sample (a floor for values near 0)."""
    a = np.asarray(actual, dtype=np.float64)
    e = np.asarray(expected, dtype=np.float64)
    floor = max(float(np.median(np.abs(e))), 1e-300)
    err = np.abs(a - e) / np.maximum(np.abs(e), floor)
    worst = int(np.argmax(err))
    assert err[worst] <= rtol, (f"{what}: relative error {err[worst]:.3e} > {rtol:.1e} at sample {worst} "
                                f"(got {a.flat[worst]!r}, expected {e.flat[worst]!r})")
