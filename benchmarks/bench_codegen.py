"""`make bench`: speed of the generated code, all ratios measured in this one run.

Prints: pure-C ns per backstepping_law call; op count vs un-shared SymPy size; the fast Python callable
(µs per call) vs a CasADi Function call with numpy arguments vs sympy.lambdify of the same expressions;
`make generate` wall time from a clean tree. Targets (issue 2): fast Python >= 20x faster than CasADi
Function and within 15x of pure C; generation < 30 s.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))


def best_per_call(fn, n: int, repeat: int = 5) -> float:
    """Best-of-``repeat`` seconds per call."""
    return min(timeit.repeat(fn, number=n, repeat=repeat)) / n


def pure_c_ns(name: str, rows: np.ndarray) -> float:
    import jinja2

    from robofish.generated import FUNCTIONS

    spec = FUNCTIONS[name]
    sizes_in = [p[1] * p[2] for p in spec["inputs"]]
    sizes_out = [p[1] * p[2] for p in spec["outputs"]]
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(ROOT / "templates")), undefined=jinja2.StrictUndefined)
    src = env.get_template("bench/bench_c.c.jinja").render(
        c_name=spec["c_name"], n_points=len(rows), n_flat=rows.shape[1], rows=[[repr(float(v)) for v in r] for r in rows],
        sz_arg=spec["sz_arg"], sz_res=spec["sz_res"], sz_iw=spec["sz_iw"], sz_w=spec["sz_w"], n_out_flat=sum(sizes_out),
        in_offsets=list(np.cumsum([0, *sizes_in[:-1]])), out_offsets=list(np.cumsum([0, *sizes_out[:-1]])), n_calls=2_000_000, repeats=5,
    )
    with tempfile.TemporaryDirectory() as tmp:
        Path(tmp, "bench.c").write_text(src)
        exe = Path(tmp, "bench")
        subprocess.run(["cc", "-O2", "-std=c99", f"-I{ROOT / 'generated' / 'c'}", str(Path(tmp, "bench.c")), str(ROOT / "generated" / "c" / f"{spec['c_name']}.c"), "-lm", "-o", str(exe)], check=True)
        return float(subprocess.run([str(exe)], check=True, capture_output=True, text=True).stdout.split()[0])


def main() -> None:
    import sympy as sp
    from sympy_reference import random_points

    from robofish.derivation import symbols as S
    from robofish.derivation.codegen.functions import composed_law_outputs
    from robofish.derivation.functions import NUMPY_FUNCTIONS
    from robofish.derivation.tracking import derive
    from robofish.generated import FUNCTIONS, backstepping_law, casadi_function

    pts = random_points(200, seed=3)
    rows = np.hstack([pts.x, pts.lam, pts.ref, pts.p, pts.k])
    spec = FUNCTIONS["backstepping_law"]
    print("== backstepping_law ==")
    print(f"op count: {spec['n_instructions']} CasADi instructions; un-shared SymPy expressions: {spec['sympy_size']} ops "
          f"({spec['sympy_size'] / spec['n_instructions']:.1f}x larger)")
    c_ns = pure_c_ns("backstepping_law", rows)
    print(f"pure C (-O2):                 {c_ns:9.1f} ns/call")

    args = [pts.row(i) for i in range(len(rows))]
    it = iter(range(10**9))
    fast = backstepping_law.fast
    t_fast = best_per_call(lambda: fast(*args[next(it) % 200]), 20000)
    t_valid = best_per_call(lambda: backstepping_law(*args[next(it) % 200]), 20000)
    f_ca = casadi_function("backstepping_law")
    t_ca = best_per_call(lambda: f_ca(*args[next(it) % 200]), 2000)
    # sympy.lambdify of the same expressions (the SymPy law composed from the jet like the generated one)
    exprs = composed_law_outputs(derive())
    lam_fn = sp.lambdify([S.STATE, S.LAM, S.REF, S.P_VECTOR, S.K_VECTOR], exprs, modules=[NUMPY_FUNCTIONS, "numpy"])
    t_lam = best_per_call(lambda: lam_fn(*args[next(it) % 200]), 500)
    print(f"fast Python (.fast, ctypes):  {t_fast * 1e6:9.2f} us/call   = {t_fast * 1e9 / c_ns:5.1f}x pure C")
    print(f"validated Python call:        {t_valid * 1e6:9.2f} us/call   = {t_valid * 1e9 / c_ns:5.1f}x pure C")
    print(f"CasADi Function (numpy args): {t_ca * 1e6:9.2f} us/call   -> fast path is {t_ca / t_fast:5.1f}x faster")
    print(f"sympy.lambdify (numpy):       {t_lam * 1e6:9.2f} us/call   -> fast path is {t_lam / t_fast:5.1f}x faster")
    print(f"targets: >= 20x faster than CasADi Function: {'met' if t_ca / t_fast >= 20 else 'NOT met'}; "
          f"within 15x of pure C: {'met' if t_fast * 1e9 / c_ns <= 15 else 'NOT met'}")

    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "robofish.derivation.codegen.generate", "--out", str(Path(tmp) / "generated")], check=True, capture_output=True)
        t_gen = time.perf_counter() - t0
    print(f"make generate from a clean tree: {t_gen:.1f} s (target < 30 s)")


if __name__ == "__main__":
    main()
