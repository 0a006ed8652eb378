"""Measurements behind the reliability choices of issue 8 (docs/runtime.md quotes their output).

    python benchmarks/measure_reliability.py [--seeds 30]

1. Averaged plant step: from a grid of starts over the accepted box (|V| <= 2 m/s, |omega_z| <= 30 rad/s,
   four held inputs u), 5 holds of 0.66 s with the old fixed 8 RK4 steps and with the stability-bound
   sub-stepping (h * rho <= 1); finiteness, steps per hold, and the error against 512 steps per hold.
2. Divergence bounds: over the paper's study set-up (starts behind the reference) and over starts ahead of it,
   the growth of the position error above its initial value and the number of sign changes of eta (eq. 43,
   as the backstepping controllers report it), per plant and controller.
"""

from __future__ import annotations

import argparse
import itertools
import time
import warnings

import numpy as np

import robofish.generated as G
from robofish.runtime import experiments
from robofish.runtime.loop import DivergenceLimits
from robofish.runtime.plants import AveragedPlant
from robofish.runtime.scenario import Scenario

HOLD = 0.66


def averaged_step() -> None:
    lim = DivergenceLimits()
    v = np.linspace(-lim.max_speed, lim.max_speed, 9)
    w = np.linspace(-lim.max_yaw_rate, lim.max_yaw_rate, 7)
    grid = [np.array([0.1, -0.05, 0.3, a, b, c]) for a, b, c in itertools.product(v, v, w)
            if np.hypot(a, b) <= lim.max_speed]
    us = (np.zeros(2), np.array([0.8, 0.0]), np.array([0.3, 0.12]), np.array([0.3, -0.12]))
    plant = AveragedPlant(G.DEFAULT_PARAMS)
    fixed_bad, adaptive_bad, steps, worst, worst_fixed, n_ref = 0, 0, [], 0.0, 0.0, 0
    t0 = time.perf_counter()
    for j, (x0, u) in enumerate(itertools.product(grid, us)):
        xf, xa = x0.copy(), x0.copy()
        with np.errstate(all="ignore"):
            for k in range(5):
                xf = plant._integrate(xf, u, HOLD, 8)[:, -1].copy() if np.all(np.isfinite(xf)) else xf
                seg = plant.advance(xa, k * HOLD, np.zeros(2), u, HOLD)
                steps.append(seg.x_sub.shape[1])
                xa = seg.x_end
        fixed_bad += not np.all(np.isfinite(xf))
        adaptive_bad += not np.all(np.isfinite(xa))
        if j % 11 == 0:
            xr = x0.copy()
            for _ in range(5):
                xr = plant._integrate(xr, u, HOLD, 512)[:, -1].copy()
            worst = max(worst, float(np.max(np.abs(xa - xr))))
            if np.all(np.isfinite(xf)):
                worst_fixed = max(worst_fixed, float(np.max(np.abs(xf - xr))))
            n_ref += 1
    n = len(grid) * len(us)
    print(f"[averaged plant] {n} starts x inputs over the accepted box, 5 holds of {HOLD} s each")
    print(f"  fixed 8 steps/hold:        non-finite after 3.3 s: {fixed_bad} of {n}; worst |x - x_512| of the finite "
          f"ones (subset of {n_ref}): {worst_fixed:.3g}")
    print(f"  stability bound h*rho<=1:  non-finite: {adaptive_bad} of {n}; steps/hold mean {np.mean(steps):.1f}, "
          f"max {max(steps)}; worst |x - x_512| (subset of {n_ref}): {worst:.3g}  [{time.perf_counter() - t0:.1f} s]")


def _eta_sign_changes(r) -> int:
    """Sign changes of eta (eq. 43) as the controller reported it (``info["eta"]``; 0 for controllers without)."""
    etas = np.asarray(r.diagnostics.get("eta", []), dtype=float)
    s = np.sign(etas[np.isfinite(etas) & (etas != 0)])
    return int(np.sum(s[1:] != s[:-1]))


def divergence_bounds(seeds: int) -> None:
    print(f"[divergence bounds] {seeds} seeds per case, 150 s; growth = max(|C - P_r|) - |C - P_r|(0)")
    for plant in ("resolved", "averaged"):
        cfg = experiments.StudyConfig(n_trials=seeds, plant=plant, ahead_trials=0)
        study = experiments.run_study(cfg, progress=False)
        for (tr, ctrl), rs in study.results.items():
            growth = [r.position_error().max() - r.position_error()[0] for r in rs if r.ok]
            eta = [_eta_sign_changes(r) for r in rs if r.ok]
            print(f"  study start (behind), {plant:8s} {tr:6s} {ctrl:12s}: ok {len(growth)}/{len(rs)}, max growth "
                  f"{max(growth):.3f} m, max eta sign changes {max(eta)}")
    ahead = {"along_min": 0.0, "along_max": 0.6}
    for plant in ("resolved", "averaged"):
        for tr in ("line", "circle"):
            rows = []
            for s in range(seeds):
                r = Scenario(trajectory=tr, plant=plant, duration=150, seed=s, initial=ahead).run(
                    divergence=DivergenceLimits(max_error_growth=np.inf, max_eta_sign_changes=10**9))
                e = r.position_error()
                rows.append((r.ok, e.max() - e[0], _eta_sign_changes(r), r.metrics()["final_error"]))
            conv = [x for x in rows if x[0] and x[3] < 0.05]
            print(f"  start ahead (0-0.6 m), {plant:8s} {tr:6s}: converged < 5 cm {len(conv)}/{seeds}; "
                  f"eta sign changes {sorted(x[2] for x in rows)}; max growth {max(x[1] for x in rows):.3f} m")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, default=30)
    a = ap.parse_args()
    warnings.simplefilter("ignore")
    averaged_step()
    divergence_bounds(a.seeds)


if __name__ == "__main__":
    main()
