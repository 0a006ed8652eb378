"""`make bench`: speed of the generated code against the strongest baselines, every ratio measured in this run.

1. Generated C vs the anchors (one binary, -O2, rounds interleaved, best round; `benchmarks/anchors.py`): the
   same law from the same SymPy expressions through SymPy's C printer (cse + ccode, with and without
   expand_pow) and SymForce (if installed: `pip install -e ".[bench]"`), for backstepping_law and for the
   controller step (anchor law + the generated inversion and auxiliary update). Also instructions per call
   (callgrind, deterministic) when valgrind is installed. Target: ours <= 0.9 x the fastest anchor.
2. One call from Python: the validated call and `.fast` against CasADi Function (numpy and DM arguments),
   `casadi.external` on the same compiled library, `sympy.lambdify` (numpy, and `cse=True` with numpy and math).
3. Batches (N = 10^4, 10^5, 10^6): the validated batch, `.batch` with 1 and 2 threads, a plain C loop over the
   same N states in memory writing N fresh output rows (in the part-1 binary), vectorised `lambdify(cse=True)` (numpy;
   parameters and gains as arrays and as scalars, the faster of the two is the baseline).
   Targets: `.batch` within 1.5x of the plain C loop per state; >= 5x faster than vectorised lambdify at every N.
4. `make generate` wall time from a clean tree (target < 30 s).
"""

from __future__ import annotations

import argparse
import math
import shutil
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "benchmarks"))
GEN_C = ROOT / "generated" / "c" / "kernels"  # the controller functions the bench calls (include by name)


def best_per_call(fn, n: int, repeat: int = 5) -> float:
    """Best-of-``repeat`` seconds per call."""
    return min(timeit.repeat(fn, number=n, repeat=repeat)) / n


def best_in_turn(timed: dict, rounds: int = 3, repeat: int = 3, number: int = 1, reported: dict | None = None) -> dict:
    """Best seconds per call of each callable in ``timed``, and best value of each callable in ``reported`` (which
    measures itself and returns its result), all of them run in turn in each of ``rounds`` rounds (a change of
    the shared machine's load hits every contender, not one)."""
    reported = reported or {}
    best = dict.fromkeys([*reported, *timed], math.inf)
    for _ in range(rounds):
        for key, measure in reported.items():
            best[key] = min(best[key], measure())
        for key, fn in timed.items():
            best[key] = min(best[key], best_per_call(fn, number, repeat))
    return best


def _fmt_ratio(a: float, b: float) -> str:
    return f"{a / b:5.2f}x"


def build_anchor_binary(tmp: Path, pts, n_calls: int) -> tuple[Path, list[str]]:
    """Compile the one-binary comparison (part 1); returns the executable and the anchor names."""
    import jinja2

    import anchors
    from robofish import generated as G

    srcs = []
    (tmp / "anchor_sympy.c").write_text(anchors.sympy_c("anchor_sympy", expand_pow=False))
    (tmp / "anchor_sympy_pow.c").write_text(anchors.sympy_c("anchor_sympy_pow", expand_pow=True))
    srcs += [tmp / "anchor_sympy.c", tmp / "anchor_sympy_pow.c"]
    names = ["anchor_sympy", "anchor_sympy_pow"]
    sf = anchors.symforce_cpp("anchor_symforce", tmp)
    objs = []
    if sf is not None:
        (tmp / "anchor_symforce.cc").write_text(sf)
        core = next(q for q in Path(str(__import__("casadi").__file__)).parent.rglob("Eigen/Core") if q.is_file())
        eigen = core.parent.parent  # the directory holding Eigen/ (casadi's wheel ships Eigen's headers)
        subprocess.run(["g++", "-O2", "-std=c++14", f"-I{tmp}", f"-I{eigen}", "-c",
                        str(tmp / "anchor_symforce.cc"), "-o", str(tmp / "anchor_symforce.o")],
                       check=True, capture_output=True)
        objs.append(tmp / "anchor_symforce.o")
        names.append("anchor_symforce")
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(ROOT / "templates")), undefined=jinja2.StrictUndefined,
                             trim_blocks=True, lstrip_blocks=True)
    r = lambda a: [repr(float(v)) for v in a]  # noqa: E731
    out_names = anchors.OUTPUTS
    src = env.get_template("bench/bench_anchors.c.jinja").render(
        anchors=names, n_points=len(pts.x), x=[r(v) for v in pts.x], lam=[r(v) for v in pts.lam],
        ref=[r(v) for v in pts.ref],
        p=r(G.DEFAULT_PARAMS), k=r(G.DEFAULT_GAINS), cfg=r(G.DEFAULT_CFG), n_calls=n_calls, n_count=20000, rounds=7,
        n_out=len(out_names), b00=out_names.index("B00"), b01=out_names.index("B01"), eta=out_names.index("eta"),
    )
    (tmp / "bench.c").write_text(src)
    gen = [GEN_C / f"robofish_{n}.c" for n in ("backstepping_law", "controller_step", "tail_inverse", "aux_update")]
    exe = tmp / "bench"
    c_objs = []
    for s in [tmp / "bench.c", *srcs, *gen]:
        o = tmp / (s.stem + ".o")
        subprocess.run(["gcc", "-O2", "-std=c99", f"-I{GEN_C}", "-c", str(s), "-o", str(o)], check=True,
                       capture_output=True)
        c_objs.append(o)
    link = "g++" if objs else "gcc"
    subprocess.run([link, *map(str, c_objs + objs), "-lm", "-o", str(exe)], check=True, capture_output=True)
    return exe, names


def callgrind_instructions(exe: Path, variant: str, n: int = 20000) -> float | None:
    """Instructions per call of one variant (callgrind, inclusive cost of the timed function / n)."""
    if shutil.which("valgrind") is None:
        return None
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "cg.out"
        subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", str(exe), "count", variant],
                       check=True, capture_output=True)
        total = 0
        for line in out.read_text().splitlines():
            if line.startswith("summary:") or line.startswith("totals:"):
                total = int(line.split()[1])
        base = None
        with tempfile.TemporaryDirectory() as tmp2:  # the same run with 0 calls: process start-up
            out2 = Path(tmp2) / "cg0.out"
            subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out2}", str(exe), "count", "none"],
                           capture_output=True)
            for line in out2.read_text().splitlines():
                if line.startswith("summary:") or line.startswith("totals:"):
                    base = int(line.split()[1])
        return (total - (base or 0)) / n


def plain_loop_ns(exe: Path, states: Path, n: int) -> float:
    """ns per state of the anchor binary's plain C loop over the ``n`` states in ``states`` (rows of x, lam, ref
    as doubles; best of 3 inside the binary)."""
    return float(subprocess.run([str(exe), "loop", str(n), str(states)], check=True, capture_output=True,
                                text=True).stdout)


def part1(pts, tmp: Path) -> dict:
    exe, names = build_anchor_binary(tmp, pts, n_calls=200_000)
    raw = dict(line.split() for line in subprocess.run([str(exe)], check=True, capture_output=True,
                                                       text=True).stdout.splitlines())
    ns = {k: float(v) for k, v in raw.items()}
    instr = {k: callgrind_instructions(exe, k) for k in ns}
    print("== 1. generated C vs the anchors (one binary, -O2; ns/call best of 7 interleaved rounds; instructions/call "
          "by callgrind) ==")
    res: dict[str, Any] = {}
    for what in ("law", "step"):
        ours = ns[f"{what}:ours"]
        rows = [(k.split(":", 1)[1], v) for k, v in ns.items() if k.startswith(what + ":")]
        fastest = min(v for n, v in rows if n != "ours")
        fastest_name = min((v, n) for n, v in rows if n != "ours")[1]
        label = "backstepping_law" if what == "law" else "controller_step"
        for n, v in rows:
            ir = instr.get(f"{what}:{n}")
            print(f"  {label:17s} {n:18s} {v:8.1f} ns  {'' if ir is None else f'{ir:9.0f} instr'}")
        ratio = ours / fastest
        ir_ours, ir_fast = instr.get(f"{what}:ours"), instr.get(f"{what}:{fastest_name}")
        ir_ratio = None if ir_ours is None or ir_fast is None else ir_ours / ir_fast
        print(f"  -> {label}: ours / fastest anchor ({fastest_name}) = {ratio:.2f} in time"
              + ("" if ir_ratio is None else f", {ir_ratio:.2f} in instructions")
              + f"; target <= 0.9: {'met' if ratio <= 0.9 else 'NOT met'}")
        res[label] = {"ns": {n: v for n, v in rows}, "instructions": {n: instr.get(f'{what}:{n}') for n, _ in rows},
                      "ratio_time": ratio, "ratio_instructions": ir_ratio, "fastest_anchor": fastest_name}
    res["exe"] = exe
    if "anchor_symforce" not in names:
        print("  (SymForce not installed: pip install -e '.[bench]' adds it)")
    return res


def part2(pts) -> dict:
    import casadi
    import sympy as sp

    from robofish.derivation import symbols as S
    from robofish.derivation.codegen.functions import composed_law_outputs
    from robofish.derivation.functions import NUMPY_FUNCTIONS
    from robofish.derivation.tracking import derive
    from robofish.generated import backstepping_law, casadi_function

    args = [pts.row(i) for i in range(len(pts.x))]
    it = iter(range(10**9))
    nxt = lambda: args[next(it) % len(args)]  # noqa: E731
    fast = backstepping_law.fast
    t = {"fast": best_per_call(lambda: fast(*nxt()), 20000),
         "validated": best_per_call(lambda: backstepping_law(*nxt()), 5000)}
    f_ca = casadi_function("backstepping_law")
    t["casadi_numpy"] = best_per_call(lambda: f_ca(*nxt()), 2000)
    dm_args = [[casadi.DM(a) for a in row] for row in args]
    it2 = iter(range(10**9))
    t["casadi_dm"] = best_per_call(lambda: f_ca(*dm_args[next(it2) % len(dm_args)]), 2000)
    # CasADi's own codegen (default options) + casadi.external, as a user would
    with tempfile.TemporaryDirectory() as tmp:
        cg = casadi.CodeGenerator("law_external.c")
        cg.add(f_ca)
        cg.generate(tmp + "/")
        so = Path(tmp) / "law_external.so"
        subprocess.run(["gcc", "-O2", "-fPIC", "-shared", str(Path(tmp) / "law_external.c"), "-o", str(so), "-lm"],
                       check=True)
        ext = casadi.external(f_ca.name(), str(so))
        t["casadi_external_dm"] = best_per_call(lambda: ext(*dm_args[next(it2) % len(dm_args)]), 2000)
    exprs = composed_law_outputs(derive())
    sig = [S.STATE, S.LAM, S.REF, S.P_VECTOR, S.K_VECTOR]
    lam_np = sp.lambdify(sig, exprs, modules=[NUMPY_FUNCTIONS, "numpy"])
    lam_cse = sp.lambdify(sig, exprs, modules=[NUMPY_FUNCTIONS, "numpy"], cse=True)
    lam_math = sp.lambdify(
        sig, exprs,
        modules=[{"wrap_angle": lambda a: __import__("math").atan2(__import__("math").sin(a),
                                                                   __import__("math").cos(a))},
                 "math"], cse=True)
    t["lambdify_numpy"] = best_per_call(lambda: lam_np(*nxt()), 300)
    t["lambdify_cse_numpy"] = best_per_call(lambda: lam_cse(*nxt()), 1000)
    t["lambdify_cse_math"] = best_per_call(lambda: lam_math(*[list(map(float, a)) for a in nxt()]), 1000)
    print("== 2. one backstepping_law call from Python (us/call) ==")
    for k, v in t.items():
        print(f"  {k:22s} {v * 1e6:9.2f} us   .fast is {v / t['fast']:6.1f}x faster")
    strongest = min((v, k) for k, v in t.items() if k not in ("fast", "validated"))
    print(f"  -> strongest baseline: {strongest[1]} ({strongest[0] * 1e6:.1f} us); .fast is "
          f"{strongest[0] / t['fast']:.1f}x faster, "
          f"the validated call {strongest[0] / t['validated']:.1f}x")
    return {k: v * 1e6 for k, v in t.items()}


def part3(exe: Path) -> dict:
    import sympy as sp
    from sympy_reference import random_points

    from robofish.derivation import symbols as S
    from robofish.derivation.codegen.functions import composed_law_outputs
    from robofish.derivation.functions import NUMPY_FUNCTIONS
    from robofish.derivation.tracking import derive
    from robofish.generated import DEFAULT_GAINS, DEFAULT_PARAMS, backstepping_law

    exprs = composed_law_outputs(derive())
    lam_vec = sp.lambdify([*S.STATE, *S.LAM, *S.REF, *S.P_VECTOR, *S.K_VECTOR], exprs,
                          modules=[NUMPY_FUNCTIONS, "numpy"], cse=True)
    print("== 3. batches of backstepping_law (ns per state) ==")
    out = {}
    for n in (10_000, 100_000, 1_000_000):
        pts = random_points(min(n, 100_000), seed=5)
        rep = n // len(pts.x)
        x, lam, ref = (np.tile(a, (rep, 1)) for a in (pts.x, pts.lam, pts.ref))
        cols = [*x.T, *lam.T, *ref.T, *[np.full(n, v) for v in DEFAULT_PARAMS], *[np.full(n, v) for v in DEFAULT_GAINS]]
        # parameters and gains as scalars (numpy broadcasts them): their sub-expressions are scalar work, the
        # stronger way to call lambdify
        cols_s = [*x.T, *lam.T, *ref.T, *map(float, DEFAULT_PARAMS), *map(float, DEFAULT_GAINS)]
        states = exe.parent / "states.bin"  # the batch's own states for the plain loop (same inputs, same order)
        states.write_bytes(np.hstack([x, lam, ref]).astype(np.float64).tobytes())
        # every contender once per round, 3 rounds, best of each: a change of the machine's load (it is shared)
        # hits all of them, not one (B023: each timed lambda runs within this iteration, on its arrays)
        timed = {
            "batch": lambda: backstepping_law.batch(x, lam, ref, DEFAULT_PARAMS, DEFAULT_GAINS),  # noqa: B023
            "rows": lambda: backstepping_law.batch(x, lam, ref, DEFAULT_PARAMS, DEFAULT_GAINS,  # noqa: B023
                                                   lanes=False),
            "threads2": lambda: backstepping_law.batch(x, lam, ref, DEFAULT_PARAMS, DEFAULT_GAINS,  # noqa: B023
                                                       threads=2),
            "validated": lambda: backstepping_law(x, lam, ref, DEFAULT_PARAMS, DEFAULT_GAINS),  # noqa: B023
            "lambdify_arrays": lambda: lam_vec(*cols),  # noqa: B023
            "lambdify_scalars": lambda: lam_vec(*cols_s),  # noqa: B023
        }
        best = best_in_turn(timed, repeat=3 if n <= 100_000 else 2,
                            reported={"c_loop_ns": lambda: plain_loop_ns(exe, states, n)})  # noqa: B023
        t_b1, t_rows, t_b2, t_val = (best[key] / n for key in ("batch", "rows", "threads2", "validated"))
        t_lam_arr = best["lambdify_arrays"] / n
        t_lam = min(t_lam_arr, best["lambdify_scalars"] / n)
        c_loop_ns = best["c_loop_ns"]
        print(f"  N = {n:>9,}: .batch {t_b1 * 1e9:7.1f} ns ({t_b1 * 1e9 / c_loop_ns:4.2f}x the plain C loop's "
              f"{c_loop_ns:.0f} ns; lane kernel {'on' if backstepping_law.lane_kernel else 'not available'}, "
              f"rows one by one {t_rows * 1e9:.1f} ns), "
              f"2 threads {t_b2 * 1e9:7.1f} ns, validated batch {t_val * 1e9:7.1f} ns, "
              f"lambdify(cse=True) numpy {t_lam_arr * 1e9:7.1f} ns (all arrays), {t_lam * 1e9:7.1f} ns (the faster "
              f"of arrays / scalar parameters) -> .batch {t_lam / t_b1:5.1f}x faster, 2 threads {t_lam / t_b2:5.1f}x")
        out[n] = {"batch_ns": t_b1 * 1e9, "batch_rows_ns": t_rows * 1e9, "batch_2threads_ns": t_b2 * 1e9,
                  "validated_ns": t_val * 1e9,
                  "lambdify_cse_ns": t_lam * 1e9, "lambdify_cse_arrays_ns": t_lam_arr * 1e9,
                  "ratio_to_c_loop": t_b1 * 1e9 / c_loop_ns, "speedup_vs_lambdify": t_lam / t_b1}
    # small batches (solve_ivp(vectorized=True) evaluates a few columns at a time): the batch's fixed cost per call
    # against a loop over .fast and against lambdify, each timed in turn, best of 3 rounds
    small = []
    for n in (1, 4, 16, 64, 256):
        pts = random_points(n, seed=5)
        cols_s = [*pts.x.T, *pts.lam.T, *pts.ref.T, *map(float, DEFAULT_PARAMS), *map(float, DEFAULT_GAINS)]
        p, k = np.asarray(DEFAULT_PARAMS), np.asarray(DEFAULT_GAINS)
        timed = {
            "batch": lambda: backstepping_law.batch(pts.x, pts.lam, pts.ref, p, k),  # noqa: B023
            "fast_loop": lambda: [backstepping_law.fast(pts.x[i], pts.lam[i], pts.ref[i], p, k)  # noqa: B023
                                  for i in range(n)],  # noqa: B023
            "lambdify": lambda: lam_vec(*cols_s),  # noqa: B023
        }
        best = best_in_turn(timed, number=20)
        small.append(f"N = {n}: .batch {best['batch'] * 1e6:.1f} us, loop over .fast {best['fast_loop'] * 1e6:.1f} us, "
                     f"lambdify(cse=True) {best['lambdify'] * 1e6:.1f} us")
    print("  small batches (per call): " + "; ".join(small))
    worst_c = max(v["ratio_to_c_loop"] for v in out.values())
    worst_l = min(v["speedup_vs_lambdify"] for v in out.values())
    print(f"  -> targets: within 1.5x of the plain C loop: {'met' if worst_c <= 1.5 else 'NOT met'} "
          f"(worst {worst_c:.2f}x); >= 5x faster than lambdify(cse=True), one thread each: "
          f"{'met' if worst_l >= 5 else 'NOT met'} (worst {worst_l:.1f}x)")
    return out


def main(argv: list[str] | None = None) -> None:
    import warnings

    from sympy_reference import random_points

    from robofish.generated import FUNCTIONS

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--skip-batch", action="store_true")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    spec = FUNCTIONS["backstepping_law"]
    print(f"backstepping_law: {spec['n_instructions']} CasADi instructions; un-shared SymPy expressions: "
          f"{spec['sympy_size']} ops")
    pts = random_points(200, seed=3)
    with tempfile.TemporaryDirectory() as tmp_bin:
        r1 = part1(pts, Path(tmp_bin))
        r2 = part2(pts)
        if not args.skip_batch:
            part3(r1["exe"])
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "robofish.derivation.codegen.generate", "--out",
                        str(Path(tmp) / "generated")], check=True, capture_output=True)
        t_gen = time.perf_counter() - t0
    print(f"== 4. make generate from a clean tree: {t_gen:.1f} s (target < 30 s) ==")
    del r2


if __name__ == "__main__":
    main()
