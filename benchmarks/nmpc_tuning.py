"""NMPC design scans behind the defaults of ``NMPCOptions`` (docs/nmpc.md): horizon, solver, weights, delay
compensation and the disturbance observer, each on the paper's study (line and circle, the study's seeded
starts, resolved plant, 150 s, hold one tail beat).

    python benchmarks/nmpc_tuning.py --group horizon [--trials 10] [--json out.json]

Groups: horizon, solver, weights, delay, disturbance, precision (the generated C in the loop, double vs
float32), ahead (the study's starts ahead at any heading: the cold guess), all; and ``rk4``: the prediction
error of n_rk4 = 1, 2, 4 RK4 steps per hold against 64, over 20 holds of random tail commands (why one step per
hold is enough). Prints one markdown table per group: per option set and path, final and RMS error (mean over
the trials), convergence within 5 cm (trials, mean time), failed trials, failed solves, saturated share and
the solver-call time per step (median, p99, max; this machine, shared: the times move with its load, the
ratios within one table are what the docs use).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
import warnings

import numpy as np

from robofish.runtime.experiments import StudyConfig, compute_metrics
from robofish.runtime.scenario import Scenario

GROUPS: dict[str, list[dict]] = {
    "horizon": [{"horizon": n} for n in (5, 10, 15, 20, 30, 40)],
    "solver": [{"solver": "rti"}, {"solver": "rti", "qpsol": "qrqp"}, {"solver": "sqp"}, {"solver": "ipopt"},
               {"solver": "fatrop"}],
    "weights": [{}, {"q_psi": 0.0}, {"q_psi": 16.0}, {"r_rate": 5.0}, {"r_rate": 100.0}, {"terminal": 1.0},
                {"terminal": 20.0}],
    "delay": [{"delay_compensation": True}, {"delay_compensation": False}],
    "disturbance": [{"disturbance_gain": 0.0}, {}, {"disturbance_gain": 0.1}, {"disturbance_gain": 0.2},
                    {"disturbance_states": "velocity"}, {"disturbance_states": "velocity", "disturbance_gain": 0.1}],
    # the generated C in the loop: double (what the M4F build runs in software double) and float32
    "precision": [{"qpsol": "qrqp", "backend": "c"}, {"qpsol": "qrqp", "backend": "c_f32"}],
    # the study's starts ahead of the reference at any heading (StudyConfig.ahead_initial)
    "ahead": [{}, {"cold_guess": "straight"}],
}


def scan(options: dict, trials: int, trajectories=("line", "circle"), ahead: bool = False) -> list[dict]:
    cfg = StudyConfig()
    rows = []
    for tr in trajectories:
        rs, t0 = [], time.perf_counter()
        for i in range(trials):
            sc = Scenario(trajectory=tr, controller="nmpc", plant=cfg.plant, gains=dict(options), seed=cfg.seed + i,
                          duration=cfg.duration, t_s=cfg.t_s,
                          initial=dict(cfg.ahead_initial if ahead else cfg.initial))
            rs.append(sc.run())
        ok = [r for r in rs if r.ok]
        ms = [r.metrics(band=cfg.band) for r in ok]
        tc = np.array([m["t_converge"] for m in ms], dtype=float)
        conv = tc[np.isfinite(tc)]
        row = {"options": options, "trajectory": tr, "trials": trials, "failed_trials": trials - len(ok),
               "final_cm": 100 * float(np.mean([m["final_error"] for m in ms])) if ms else float("nan"),
               "rms_cm": 100 * float(np.mean([m["rms_error"] for m in ms])) if ms else float("nan"),
               "converged": int(conv.size), "t_converge_s": float(np.mean(conv)) if conv.size else float("nan"),
               "wall_s": time.perf_counter() - t0, **compute_metrics(ok)}
        row["failed_solves"] = compute_metrics(rs)["failed_solves"]
        rows.append(row)
    return rows


def table(rows: list[dict]) -> str:
    lines = ["| options | path | final (cm) | RMS (cm) | converged 5 cm | t conv. (s) | failed trials | "
             "failed solves | saturated | solve median | p99 | max |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        opt = ", ".join(f"{k}={v}" for k, v in r["options"].items()) or "defaults"
        lines.append(f"| {opt} | {r['trajectory']} | {r['final_cm']:.3f} | {r['rms_cm']:.2f} | "
                     f"{r['converged']}/{r['trials']} | "
                     f"{r['t_converge_s']:.1f} | {r['failed_trials']} | {r['failed_solves']:.0f} | "
                     f"{100 * r['saturated_share']:.1f} % | {r['solve_ms_median']:.2f} ms | "
                     f"{r['solve_ms_p99']:.2f} ms | {r['solve_ms_max']:.2f} ms |")
    return "\n".join(lines)


def rk4_accuracy(n_sequences: int = 5, holds: int = 20) -> str:
    """Max |X, Y| (m), psi (rad) and velocity errors of the NMPC's prediction (n_rk4 generated RK4 steps per
    hold) against 64 steps per hold, random tail commands in the box, from rest."""
    from robofish import generated as G

    f, tail_map = G.averaged_rk4.fast, G.tail_map
    p = G.DEFAULT_PARAMS
    dt = 2 * np.pi / p[-1]
    rng = np.random.default_rng(0)
    err = {n: np.zeros(3) for n in (1, 2, 4)}
    for _ in range(n_sequences):
        us = [tail_map(np.array([rng.uniform(-0.87, 0.87), rng.uniform(0.05, 0.52)])).u for _ in range(holds)]
        traj = {}
        for n in (1, 2, 4, 64):
            x, xs = np.array([0.0, 0.0, 0.3, 0.0, 0.0, 0.0]), []
            for u in us:
                for _ in range(n):
                    (x,) = f(x, u, p, dt / n)
                    x = x.copy()
                xs.append(x)
            traj[n] = np.array(xs)
        for n in (1, 2, 4):
            e = np.abs(traj[n] - traj[64])
            err[n] = np.maximum(err[n], [e[:, :2].max(), e[:, 2].max(), e[:, 3:].max()])
    lines = ["| RK4 steps per hold | max position error (m) | max heading error (rad) | max velocity error |",
             "|---|---|---|---|"]
    lines += [f"| {n} | {e[0]:.2g} | {e[1]:.2g} | {e[2]:.2g} |" for n, e in err.items()]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--group", default="all", choices=(*GROUPS, "rk4", "all"))
    ap.add_argument("--trials", type=int, default=10)
    ap.add_argument("--json", help="also write the rows as JSON")
    a = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    out = {}
    if a.group in ("rk4", "all"):
        print(f"## rk4 (prediction over {20} holds of {2 * np.pi / (3 * np.pi):.4f} s)\n\n{rk4_accuracy()}\n",
              flush=True)
    for g in (GROUPS if a.group == "all" else [] if a.group == "rk4" else [a.group]):
        rows = [row for opts in GROUPS[g] for row in scan(opts, a.trials, ahead=g == "ahead")]
        out[g] = rows
        print(f"## {g}\n\n{table(rows)}\n", flush=True)
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(out, fh, indent=1, default=float)
    return 0


if __name__ == "__main__":
    sys.exit(main())
