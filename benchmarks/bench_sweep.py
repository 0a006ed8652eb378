"""`make bench-sweep`: trials per second of the Dask sweep engine on 1 and 2 LocalCluster workers, the scheduling
overhead share, and the time of a 10^4-trial sweep of 150 s trials.

The trials are the paper's: 150 s on the resolved plant, the paper's law and the integral variant on the line and
the circle, random starts. Baselines: the same trials in a plain serial loop in this process (what a user without
a cluster would write), and the same chunks on a plain ``multiprocessing`` pool of 1 and 2 processes (the
strongest a user could pick on one machine, and the ceiling of the cores' scaling at the moment of the run).
All numbers come from one run, so the ratios share the machine's load (printed: the 1-minute load average
before and after; the machine is shared).

    python benchmarks/bench_sweep.py [--trials 160] [--repeat 2] [--full] [--json FILE]

``--full`` runs the 10^4-trial sweep on 2 workers (minutes); without it its time is extrapolated from the
2-worker rate measured here, and said so.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
import warnings
from typing import Any
from pathlib import Path

from robofish.runtime import sweep_design as sd
from robofish.runtime import sweep_engine as se


def design(n_points: int) -> sd.SweepDesign:
    return sd.SweepDesign.from_dict({
        "base": {"duration": 150.0, "plant": "resolved", "seed": 2019},
        "grid": {"controller": ["backstepping", "backstepping_integral"], "trajectory": ["line", "circle"]},
        "random": {"n": max(1, n_points // 4), "seed": 11, "start.lateral": {"uniform": [-0.15, 0.15]},
                   "start.along": {"uniform": [-0.15, 0.0]}, "start.heading_deg": {"uniform": [-60.0, 60.0]}},
    })


def run(d: sd.SweepDesign, workers: int, chunk: int | None = None) -> se.SweepRun:
    with tempfile.TemporaryDirectory() as tmp:
        return se.run_sweep(sd.scenario_for, d.base, d.trials(), Path(tmp) / "rows.parquet",
                            {"digest": d.digest(), "design": d.to_dict()}, chunk=chunk, workers=workers,
                            progress=False, duration=150.0)


def serial(d: sd.SweepDesign, n: int) -> float:
    """Trials per second of a plain loop in this process (first trial not timed: library load)."""
    trials = d.trials()[: n + 1]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        se.run_trial(sd.scenario_for, d.base, trials[0])
        t0 = time.perf_counter()
        for t in trials[1:]:
            se.run_trial(sd.scenario_for, d.base, t)
    return n / (time.perf_counter() - t0)


def pool(d: sd.SweepDesign, processes: int, chunk: int) -> float:
    """Trials per second of the same chunks on a plain multiprocessing pool (no Dask): what this machine's cores
    give right now, the ceiling for any scheduler."""
    import multiprocessing as mp

    trials = d.trials()
    chunks = [(sd.scenario_for, d.base, [(i, trials[i]) for i in range(k, min(len(trials), k + chunk))])
              for k in range(0, len(trials), chunk)]
    with mp.get_context("spawn").Pool(processes) as p:
        p.starmap(se.run_chunk, chunks[:processes])  # warm: imports and the generated library
        t0 = time.perf_counter()
        p.starmap(se.run_chunk, chunks, chunksize=1)
        return len(trials) / (time.perf_counter() - t0)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--trials", type=int, default=160, help="trials per measured sweep (default 160)")
    ap.add_argument("--full", action="store_true", help="also run the 10^4-trial sweep on 2 workers")
    ap.add_argument("--repeat", type=int, default=2, help="(1 worker, 2 workers) pairs measured (default 2)")
    ap.add_argument("--json", type=Path, help="write the numbers to this JSON file")
    args = ap.parse_args()
    load0 = os.getloadavg()[0]
    d = design(args.trials)
    n = d.n_trials()
    rate_serial = serial(d, min(n, 40))
    pairs = []
    for _ in range(args.repeat):  # alternate 1 and 2 workers, so that each ratio's runs share the load
        a, b = run(d, 1), run(d, 2)
        pairs.append((a, b, pool(d, 1, b.chunk), pool(d, 2, b.chunk)))
    ratios = [b.rate / a.rate for a, b, _p1, _p2 in pairs]
    r1, r2, p1, p2 = pairs[sorted(range(len(ratios)), key=lambda i: ratios[i])[len(ratios) // 2]]  # the median pair
    out: dict[str, Any] = {
        "cores": os.cpu_count(), "trials": n,
        "trial": "150 s, resolved plant, paper's law / integral variant, line / circle",
        "serial_trials_per_s": rate_serial,
        "w1_trials_per_s": r1.rate, "w1_overhead": r1.overhead, "w1_chunk": r1.chunk,
        "w2_trials_per_s": r2.rate, "w2_overhead": r2.overhead, "w2_chunk": r2.chunk,
        "speedup_2_vs_1": r2.rate / r1.rate, "speedup_2_vs_serial": r2.rate / rate_serial,
        "speedups_2_vs_1_all": ratios,
        "pool1_trials_per_s": p1, "pool2_trials_per_s": p2, "pool_speedup_2_vs_1": p2 / p1,
        "pool_speedups_all": [q2 / q1 for _a, _b, q1, q2 in pairs],
        "w1_compute_ms_per_trial": 1000 * r1.compute / r1.n_run,
        "w2_compute_ms_per_trial": 1000 * r2.compute / r2.n_run,
        "w1_client_cpu_share": r1.client_cpu / r1.wall, "w2_client_cpu_share": r2.client_cpu / r2.wall,
    }
    full = sd.SweepDesign.from_dict({**d.to_dict(), "random": {**d.random, "n": 2500}})
    if args.full:
        rf = run(full, 2)
        out.update(full_trials=rf.n_run, full_seconds=rf.wall, full_overhead=rf.overhead, full_measured=True)
    else:
        out.update(full_trials=full.n_trials(), full_seconds=full.n_trials() / r2.rate, full_measured=False)
    out["load_before"], out["load_after"] = load0, os.getloadavg()[0]
    print(f"sweep benchmark on {out['cores']} cores, {n} trials of {out['trial']}")
    print(f"  serial loop (no Dask):  {rate_serial:6.2f} trials/s")
    print(f"  LocalCluster 1 worker:  {r1.rate:6.2f} trials/s, scheduling overhead {100 * r1.overhead:4.1f} % "
          f"(chunk {r1.chunk})")
    print(f"  LocalCluster 2 workers: {r2.rate:6.2f} trials/s, scheduling overhead {100 * r2.overhead:4.1f} % "
          f"(chunk {r2.chunk})")
    print(f"  2 workers / 1 worker:   {out['speedup_2_vs_1']:.2f}x (target >= 1.7x; median of "
          f"{', '.join(f'{r:.2f}' for r in ratios)}); 2 workers / serial loop: {out['speedup_2_vs_serial']:.2f}x")
    print(f"  plain multiprocessing pool, same chunks: {p1:.2f} trials/s (1 process), {p2:.2f} (2): "
          f"{p2 / p1:.2f}x (of {', '.join(f'{q2 / q1:.2f}' for _a, _b, q1, q2 in pairs)}): what the cores give now; "
          f"Dask 2 workers / pool 2 processes: {r2.rate / p2:.2f}")
    print(f"  compute per trial inside the tasks: {out['w1_compute_ms_per_trial']:.1f} ms (1 worker), "
          f"{out['w2_compute_ms_per_trial']:.1f} ms (2 workers); the client process (with the LocalCluster's "
          f"scheduler) used {100 * out['w2_client_cpu_share']:.1f} % of one core during the 2-worker run")
    what = "measured" if out["full_measured"] else "extrapolated from the 2-worker rate"
    print(f"  10^4 trials of 150 s on 2 workers: {out['full_seconds']:.0f} s = {out['full_seconds'] / 60:.1f} min "
          f"({what})")
    print(f"  load average (1 min) before / after: {load0:.2f} / {out['load_after']:.2f} "
          "(machine shared with other jobs)")
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(out, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
