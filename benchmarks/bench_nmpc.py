"""``make bench-nmpc``: compute per controller step, backstepping vs PI vs NMPC, measured in one run.

1. Python (this machine): wall time of the controller step in the closed loop (``step_s``, recorded by the
   loop) and of the NMPC's solver call, over the updates of the paper's line and circle (seed 2019, resolved
   plant, 150 s): backstepping, PI, and the NMPC with each solver (rti with hpipm or qrqp, rti through its
   generated C (the solver call is then the compiled C, called through casadi.external), sqp, ipopt, fatrop).
2. Host C (-O2, x86-64): the backstepping ``controller_step`` through the C API (the ``make c-test`` harness,
   ns/step over its golden cases) and the generated NMPC step (``rti`` with qrqp; embedded/run_nmpc.py harness
   over every step of a recorded 150 s circle run, double and float32; pure C, no Python).
3. Cortex-M4F (QEMU): printed from build/nmpc/report_m4f.json and build/embedded/report_m4f.json when
   ``make nmpc-embedded`` / ``make embedded`` wrote them (instructions per step, text, stack, RAM).

    python benchmarks/bench_nmpc.py [--json build/nmpc/bench_nmpc.json] [--reps 3]

Median, p99 and max per step. The machine is shared: absolute times move with its load; the ratios of one run
are what the docs quote.
"""

from __future__ import annotations

import argparse
import json
import sys
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "embedded"))

CONTROLLERS = [("backstepping", "backstepping", {}), ("pi", "pi", {}), ("nmpc rti (hpipm; default)", "nmpc", {}),
               ("nmpc rti (qrqp)", "nmpc", {"qpsol": "qrqp"}),
               ("nmpc rti (qrqp), generated C", "nmpc", {"qpsol": "qrqp", "backend": "c"}),
               ("nmpc sqp (hpipm)", "nmpc", {"solver": "sqp"}), ("nmpc ipopt", "nmpc", {"solver": "ipopt"}),
               ("nmpc fatrop", "nmpc", {"solver": "fatrop"})]


def _stats(v) -> dict:
    a = np.asarray(v, dtype=float)
    a = a[np.isfinite(a)]
    return {"median": float(np.median(a)), "p99": float(np.percentile(a, 99)), "max": float(a.max()), "n": int(a.size)}


def _fmt(s: float) -> str:
    """seconds -> ns / µs / ms"""
    return f"{s * 1e9:.0f} ns" if s < 1e-6 else f"{s * 1e6:.1f} µs" if s < 1e-3 else f"{s * 1e3:.2f} ms"


def python_times() -> dict:
    from robofish.runtime.scenario import Scenario

    out = {}
    for label, kind, gains in CONTROLLERS:
        rs = [Scenario(trajectory=tr, controller=kind, gains=dict(gains), seed=2019, duration=150.0).run()
              for tr in ("line", "circle")]
        d = {"ok": all(r.ok for r in rs), "step": _stats(np.concatenate([r.diagnostics["step_s"] for r in rs]))}
        if kind == "nmpc":
            d["solve"] = _stats(np.concatenate([r.diagnostics["nmpc_solve_s"] for r in rs]))
            d["failed_solves"] = int(sum(np.nansum(r.diagnostics["nmpc_failed"]) for r in rs))
            d["iterations_median"] = float(np.nanmedian(np.concatenate([r.diagnostics["nmpc_iter"] for r in rs])))
        d["final_error_cm"] = [100 * r.metrics()["final_error"] for r in rs]
        out[label] = d
    return out


def backstepping_host_c(build: Path) -> dict:
    import c_test
    from _common import DEFAULT_GEN, VARIANTS, golden, run

    golden(build)
    out = {}
    for v in VARIANTS:
        exe = c_test.build_host(DEFAULT_GEN, build / "host", v, sanitize=False, opt="-O2")
        p = run([str(exe), str(build / "golden.txt"), "--bench", "300"], timeout=300)
        import re

        m = re.search(r"(\d+) steps, ([\d.]+) ns/step", p.stdout)
        out[v.name] = float(m.group(2)) if m else float("nan")
    return out


def nmpc_host_c(build: Path, reps: int) -> dict:
    import run_nmpc
    from robofish.runtime.nmpc_c import NMPCCode

    code = NMPCCode()
    cases = run_nmpc.record_cases(code)
    out = {prec: run_nmpc.host(code, prec, cases, build, reps) for prec in ("double", "float32")}
    for r in out.values():
        r["horizon"] = code.horizon
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", type=Path, default=ROOT / "build" / "nmpc" / "bench_nmpc.json")
    ap.add_argument("--reps", type=int, default=3, help="host C repetitions per recorded NMPC step")
    a = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    build = a.json.parent.resolve()
    build.mkdir(parents=True, exist_ok=True)
    res = {"python": python_times()}
    print("## Python, per controller step in the closed loop (line + circle, 2 x 225 updates)\n")
    print("| controller | step median | step p99 | step max | solver call median | p99 | max | failed solves | "
          "iterations (median) | final error line / circle (cm) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for label, d in res["python"].items():
        s, v = d["step"], d.get("solve")
        sol = " | ".join(_fmt(v[k]) for k in ("median", "p99", "max")) if v else "— | — | —"
        print(f"| {label} | {_fmt(s['median'])} | {_fmt(s['p99'])} | {_fmt(s['max'])} | {sol} | "
              f"{d.get('failed_solves', '—')} | {d.get('iterations_median', '—')} | "
              f"{' / '.join(f'{e:.3f}' for e in d['final_error_cm'])} |")
    res["host_c_backstepping_ns"] = backstepping_host_c(build / "backstepping")
    res["host_c_nmpc"] = nmpc_host_c(build, a.reps)
    print("\n## Host C (-O2, x86-64), per step\n")
    print("| controller | precision | median | p99 | max | agreement with CasADi (max abs, rad) |")
    print("|---|---|---|---|---|---|")
    for prec, ns in res["host_c_backstepping_ns"].items():
        print(f"| backstepping controller_step (C API) | {prec} | {ns:.0f} ns (mean) | | | checked by make c-test |")
    for prec, r in res["host_c_nmpc"].items():
        s = r["ns_per_step"]
        print(f"| nmpc rti N={r.get('horizon', '')} qrqp (generated C) | {prec} | {_fmt(s['median'] * 1e-9)} | "
              f"{_fmt(s['p99'] * 1e-9)} | {_fmt(s['max'] * 1e-9)} | {r.get('NMPC_AGREE', {}).get('max_err_tail')} |")
    ratio = res["host_c_nmpc"]["double"]["ns_per_step"]["median"] / res["host_c_backstepping_ns"]["double"]
    print(f"\nhost C, double: NMPC rti median / backstepping mean = {ratio:.0f}x")
    rep_n, rep_b = build / "report_m4f.json", ROOT / "build" / "embedded" / "report_m4f.json"
    if rep_n.exists():
        print("\n## Cortex-M4F (QEMU -icount shift=0), from make nmpc-embedded"
              + (" and make embedded" if rep_b.exists() else ""))
        import run_nmpc

        rep = json.loads(rep_n.read_text())
        print(run_nmpc.report_text(run_nmpc.C.NMPCCode(**rep["code"]), rep["results"], rep.get("backstepping")))
        res["m4f"] = rep
    else:
        print("\n(no build/nmpc/report_m4f.json: run `make nmpc-embedded` for the Cortex-M4F figures)")
    a.json.write_text(json.dumps(res, indent=1, default=float) + "\n")
    print(f"\nwrote {a.json}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
