"""The four-lane batch kernels (generated/c/sim/robofish_batch_lanes.c, derivation/codegen/emit_lanes.py): every
row bit-identical to a single call, for every function that has one, with shared inputs broadcast (hoisted
work evaluated once) or per row (evaluated for every four rows), with rows left over for the scalar loop, over
threads, and on inputs that reach C's special cases (NaN, infinities, signed zeros, equal values)."""

from __future__ import annotations

import numpy as np
import pytest
from sympy_reference import random_points

from robofish import generated as G
from robofish.derivation.codegen.emit_lanes import SHARED_PORTS as SHARED
from robofish.derivation.codegen.emit_lanes import LaneError, lane_kernel
from robofish.generated import _backend

N = 203  # 50 groups of four rows and 3 rows for the scalar loop
LANE_FUNCTIONS = sorted(name for name, spec in G.FUNCTIONS.items() if spec["lane_kernel"])


def _lanes_available() -> bool:
    return _backend._lane_width(_backend.library("double")) == 4


def _arguments(name: str, n: int, seed: int) -> list[np.ndarray]:
    """Per-row arguments of ``name`` in the operating range (defaults for settings), shape (n, size) each."""
    pts = random_points(n, seed=seed)
    rng = np.random.default_rng(seed)
    known = {"x": pts.x, "lam": pts.lam, "ref": pts.ref, "p": pts.p, "k": pts.k, "u": pts.u, "v": pts.v,
             "xi": pts.xi, "ki": pts.ki, "tail": pts.u}
    defaults = {"cfg": G.DEFAULT_CFG, "gov": G.DEFAULT_GOVERNOR}
    args = []
    for port, rows, cols, _doc, _el in G.FUNCTIONS[name]["inputs"]:
        size = rows * cols
        if port in known and known[port].shape[1] == size:
            a = known[port]
        elif port in defaults:
            a = np.asarray(defaults[port], dtype=float) * rng.uniform(0.9, 1.1, (n, size))
        elif port == "h":
            a = rng.uniform(0.01, 0.1, (n, 1))
        elif port == "cov":
            m = rng.normal(0, 0.1, (n, rows, rows))
            a = (m @ np.swapaxes(m, 1, 2) + 0.01 * np.eye(rows)).reshape(n, size)
        elif port == "r":
            a = rng.uniform(1e-4, 1e-2, (n, size))
        else:
            a = rng.normal(0.0, 0.3, (n, size))
        args.append(np.ascontiguousarray(a.reshape(n, size), dtype=np.float64))
    return args


def _call_args(name: str, args: list[np.ndarray], broadcast: bool) -> list[np.ndarray]:
    """Batch arguments: the shared ports as one row (broadcast) or per row; matrix ports in their shape."""
    out = []
    for (port, rows, cols, _d, _e), a in zip(G.FUNCTIONS[name]["inputs"], args):
        b = a[0] if broadcast and port in SHARED else a
        if cols > 1:
            b = b.reshape(*b.shape[:-1], cols, rows).swapaxes(-1, -2)
        out.append(b)
    return out


def _bits(a: np.ndarray) -> bytes:
    """The bytes of ``a`` with every NaN as the one quiet NaN: IEEE 754 leaves the sign and payload of a NaN
    result unspecified, and x86 returns the first operand's NaN when both are NaN, so they follow the operand
    order the compiler picks for a commutative operation (scalar and vector code may pick differently). Every
    other value, signed zeros and infinities included, is compared bit for bit."""
    a = np.array(a, dtype=np.float64, copy=True)
    a[np.isnan(a)] = np.nan
    return a.tobytes()


def _singles(fn, call_args: list[np.ndarray], batched: list[bool], n: int) -> list[bytes]:
    """The bits of each output of n single .fast calls, stacked like the batch's outputs."""
    outs: list[list[np.ndarray]] = []
    for i in range(n):
        res = fn.fast(*[a[i] if b else a for a, b in zip(call_args, batched)])
        outs.append([np.array(o, copy=True) for o in res])
    return [_bits(np.array([o[j] for o in outs])) for j in range(len(outs[0]))]


def _check(name: str, args: list[np.ndarray], broadcast: bool, threads: int) -> None:
    fn = getattr(G, name)
    call = _call_args(name, args, broadcast)
    batched = [not (broadcast and p[0] in SHARED) for p in G.FUNCTIONS[name]["inputs"]]
    flat = [a if b else a[0] for a, b in zip(args, batched)]  # .fast takes matrix ports column-major flat
    want = _singles(fn, flat, batched, N)
    got = fn.batch(*call, threads=threads)
    rows = fn.batch(*call, threads=threads, lanes=False)
    for j, (w, g, r) in enumerate(zip(want, got, rows)):
        assert _bits(g) == w, f"{name}: output {j} of the lane kernel differs from single calls"
        assert _bits(r) == w, f"{name}: output {j} of the row loop differs from single calls"


def test_lane_kernels_are_compiled_and_used():
    if not _lanes_available():
        pytest.skip("this CPU or compiler has no AVX2 lane kernels: batches run row by row")
    assert len(LANE_FUNCTIONS) >= 20
    for name in LANE_FUNCTIONS:
        assert getattr(G, name).lane_kernel, name
    assert not G.resolved_beat.lane_kernel  # the beats run row by row (emit_lanes.LANE_MAX_OPS)
    assert not G.load("backstepping_law", precision="float32").lane_kernel


@pytest.mark.parametrize("broadcast", [True, False], ids=["shared-broadcast", "all-per-row"])
@pytest.mark.parametrize("name", LANE_FUNCTIONS)
def test_lane_kernel_rows_are_bit_identical_to_single_calls(name, broadcast):
    _check(name, _arguments(name, N, seed=21), broadcast, threads=1)


def test_lane_kernels_over_threads():
    for name in ("backstepping_law", "controller_step_integral", "averaged_rk4"):
        for threads in (2, 3):
            _check(name, _arguments(name, N, seed=5), broadcast=True, threads=threads)


@pytest.mark.parametrize("name", LANE_FUNCTIONS)
def test_lane_kernels_keep_c_semantics_on_special_values(name):
    """3 % of the inputs replaced by 0, -0, 1, NaN, +-inf or a copy of another input of the row: selects,
    comparisons, fmin/fmax, sign, fabs and libm meet NaN, signed zeros and ties; each row still equals its
    single call bit for bit."""
    rng = np.random.default_rng(3)
    args = _arguments(name, N, seed=8)
    specials = np.array([0.0, -0.0, 1.0, np.nan, np.inf, -np.inf])
    for a in args:
        hit = rng.random(a.shape) < 0.03
        a[hit] = specials[rng.integers(0, len(specials), hit.sum())]
        tie = rng.random(a.shape) < 0.05
        if a.shape[1] > 1:
            a[tie] = np.roll(a, 1, axis=1)[tie]
    with np.errstate(all="ignore"):
        _check(name, args, broadcast=False, threads=1)


@pytest.mark.parametrize("name", LANE_FUNCTIONS)
def test_lane_kernels_keep_signed_zeros_on_ties(name):
    """A sixth of the inputs replaced by +0 or -0 (integrator states at 0, zero bands, still water): clamps by
    fmax/fmin meet +0/-0 ties, whose result C99 leaves open; the generated helpers fix it (y), the kernels
    follow, and each row equals its single call bit for bit, zeros' signs included."""
    rng = np.random.default_rng(4)
    args = _arguments(name, N, seed=9)
    for a in args:
        hit = rng.random(a.shape) < 1 / 6
        a[hit] = np.where(rng.random(hit.sum()) < 0.5, 0.0, -0.0)
    with np.errstate(all="ignore"):
        _check(name, args, broadcast=False, threads=1)


def test_integral_step_at_a_zero_integrator_and_band_keeps_the_sign_of_zero():
    """The case a review found: xi_x = 0 with band_x = 0 clamps -0 against +0 in controller_step_integral;
    before the helpers were written out, the batch returned +0 where single calls returned -0."""
    name = "controller_step_integral"
    args = _arguments(name, 64, seed=7)
    names = [p[0] for p in G.FUNCTIONS[name]["inputs"]]
    args[names.index("xi")][:, 0] = 0.0
    args[names.index("ki")][:, 2] = 0.0
    fn = getattr(G, name)
    got = fn.batch(*_call_args(name, args, False))
    want = _singles(fn, args, [True] * len(args), 64)
    assert [_bits(g) for g in got] == want


def test_batch_outputs_are_separate_contiguous_arrays():
    pts = random_points(9, seed=1)
    out = G.backstepping_law.batch(pts.x, pts.lam, pts.ref, G.DEFAULT_PARAMS, G.DEFAULT_GAINS)
    assert all(o.flags.c_contiguous for o in out)
    assert out[0].shape == (9, 2) and out[1].shape == (9,)
    before = out[1].copy()
    out[0][:] = np.nan
    assert out[1].tobytes() == before.tobytes()


_BODY = """static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1;
%s
  return 0;
}
"""


def test_translator_refuses_what_it_does_not_know():
    ok = "  a0=arg[0]? arg[0][0] : 0;\n  a1=arg[1]? arg[1][0] : 0;\n  a0=(a0*a1);\n  if (res[0]!=0) res[0][0]=a0;"
    assert "a0=(a0*a1);" in lane_kernel("f", _BODY % ok, 2, 1, frozenset({1}))
    for stmt in ("  a0=casadi_mystery(a1);", "  a0=hypot(a0,a1);", "  a0=(a0%a1);", "  w[0]=a0;"):
        with pytest.raises(LaneError):
            lane_kernel("f", _BODY % (ok + "\n" + stmt), 2, 1)
    with pytest.raises(LaneError, match="argument 2"):
        lane_kernel("f", _BODY % "  a0=arg[2]? arg[2][0] : 0;", 2, 1)
    with pytest.raises(LaneError, match="exactly one"):
        lane_kernel("f", _BODY % ok + "\n" + (_BODY % ok).replace("casadi_f0", "casadi_f1"), 2, 1)


def test_translator_hoists_only_shared_work_and_keeps_reused_temporaries():
    """a0 first holds a shared value (p*p), is then overwritten with a per-row one and later reused for a
    shared value again: the row part must read each shared value from its own slot."""
    body = "\n".join([
        "  a0=arg[1]? arg[1][0] : 0;",   # p (shared)
        "  a0=(a0*a0);",                  # p^2 (shared), read below by a row statement
        "  a1=arg[0]? arg[0][0] : 0;",   # x (per row)
        "  a1=(a1*a0);",                  # x p^2
        "  a0=arg[1]? arg[1][1] : 0;",   # p' (shared)
        "  a0=(1./a0);",                  # 1/p' (shared), read below
        "  a1=(a1+a0);",
        "  if (res[0]!=0) res[0][0]=a1;",
    ])
    src = lane_kernel("f", _BODY % body, 2, 1, frozenset({1}))
    pre, row = src.split("if (i == begin || !shared) {")[1].split("\n    }\n", 1)
    assert "a0=(a0*a0);" in pre and "a0=(RF_V(1.)/a0);" in pre
    assert "pre[0]=a0;" in pre and "pre[1]=a0;" in pre
    assert row.index("a0=pre[0];") < row.index("a1=(a1*a0);") < row.index("a0=pre[1];") < row.index("a1=(a1+a0);")
    assert "a0*a0" not in row and "1./" not in row
    assert "const int shared = in_stride[1] == 0;" in src
