"""Benchmark of the runtime: the full ``reproduce`` study, its speed-up over a straightforward baseline, and
the real-time factor of one resolved-model run.

Baseline (measured in the same run): the same trials with ``scipy.integrate.solve_ivp`` (RK45, rtol 1e-6,
atol 1e-9) on a plain numpy right-hand side of the resolved model from ``sympy.lambdify``, the backstepping
law and auxiliary system through ``sympy.lambdify`` of the derivation, the inversion of eqs. 22-23 by
``numpy.roots``, the same PI logic, estimator (beat means, trapezoid over 65 samples) and hold, with each
scenario's parameters (``params``, ``plant_params``), gains, tail limits and initial condition. It is
much slower, so it runs on a subset (``--baseline-trials`` trials per case and ``--baseline-duration`` s)
and its time is scaled linearly to the full study (trials x duration); the scale factor is printed.

This script may import SymPy and robofish.derivation (for the baseline only); the runtime never does.

    python benchmarks/bench_runtime.py [--baseline-trials 1] [--baseline-duration 20] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import math
import time
import warnings

import numpy as np


def _fast_study():
    from robofish.runtime.experiments import StudyConfig, run_study

    cfg = StudyConfig()
    t0 = time.perf_counter()
    study = run_study(cfg, progress=False)
    return cfg, study, time.perf_counter() - t0


def _realtime_factor(duration: float = 600.0) -> tuple[float, float]:
    from robofish.runtime.scenario import Scenario

    sc = Scenario(trajectory="circle", controller="backstepping", plant="resolved", duration=duration, seed=1)
    sc.run()  # warm-up (C library load)
    t0 = time.perf_counter()
    sc.run()
    wall = time.perf_counter() - t0
    return duration / wall, wall


class _Baseline:
    """solve_ivp + lambdify implementation of one trial (see module docstring)."""

    def __init__(self) -> None:
        import sympy as sp

        from robofish.derivation.functions import NUMPY_FUNCTIONS
        from robofish.derivation.params import K_VECTOR, P_VECTOR
        from robofish.derivation.resolved_model import resolved_dynamics
        from robofish.derivation.symbols import (
            ALPHA_JET, LAM, STATE, U, V, Vcx, Vcy, Vr, Vr1, Xe, Ye, psie, psir, ur, ur1, ur2, wr, wr1, wz,
        )
        from robofish.derivation.tracking import aux_rhs_expressions, derive

        t0 = time.perf_counter()
        mods = [NUMPY_FUNCTIONS, "numpy"]
        self.rhs = sp.lambdify([STATE, ALPHA_JET, P_VECTOR], list(resolved_dynamics()), mods)
        d = derive()
        args = [Xe, Ye, psie, Vcx, Vcy, wz, LAM, psir, Vr, Vr1, wr, wr1, ur, ur1, ur2, P_VECTOR, K_VECTOR]
        self.law = sp.lambdify(args, list(d.v_solution), mods)
        self.aux = sp.lambdify(args + [U, V], aux_rhs_expressions(d), mods)
        self.setup_time = time.perf_counter() - t0

    @staticmethod
    def errors(x, ref):
        X, Y, psi = x[0], x[1], x[2]
        c, s = math.cos(psi), math.sin(psi)
        dx, dy = X - ref[0], Y - ref[4]
        x1, y1, x2, y2, x3, y3 = ref[1], ref[5], ref[2], ref[6], ref[3], ref[7]
        V2 = x1 * x1 + y1 * y1
        Vr = math.sqrt(V2)
        cross = x1 * y2 - y1 * x2
        dot = x1 * x2 + y1 * y2
        wr = cross / V2
        wr1 = ((x1 * y3 - y1 * x3) * V2 - cross * 2 * dot) / V2**2
        psir = math.atan2(y1, x1)
        return [c * dx + s * dy, -s * dx + c * dy, math.atan2(math.sin(psi - psir), math.cos(psi - psir)),
                x[3], x[4], x[5]], [psir, Vr, dot / Vr, wr, wr1]

    @staticmethod
    def inverse(v, cfg):
        from robofish.runtime.actuation import TailCommand

        v1, v2 = float(v[0]), float(v[1])
        amax = cfg[3] ** 2
        if v2 == 0 and v1 <= 0:
            A = 0.0
        else:
            r = np.roots([0.375, -3.0, v1, 1.5 * v2 * v2])
            cand = sorted(z.real for z in r if abs(z.imag) < 1e-12 and 0 < z.real <= amax)
            A = cand[0] if cand else amax
        a0 = float(np.clip(v2 / A, cfg[1], cfg[2])) if A > 0 else 0.0
        aa = math.sqrt(A)
        u = np.array([A * (3 - 1.5 * a0 * a0 - 0.375 * A), A * a0])
        return TailCommand(np.array([a0, aa]), u, bool(np.max(np.abs(u - v)) > 1e-5))

    def run(self, sc) -> dict:
        from scipy.integrate import solve_ivp

        from robofish import generated as G
        from robofish.runtime.actuation import TailLimits
        from robofish.runtime.pi_controller import PIController, PIGains
        from robofish.runtime.scenario import InitialConditionSpec, random_initial_condition

        # the scenario's own parameters, gains, limits and initial-condition spec (as Scenario.run uses them)
        traj = sc.build_trajectory()
        p = G.make_params(**{n: float(v) for n, v in sc.params.items()})
        p_plant = G.make_params(**{n: float(v) for n, v in {**sc.params, **sc.plant_params}.items()})
        wa = p_plant[-1]
        Tb = 2 * math.pi / wa
        lim = TailLimits(**sc.limits)
        if sc.controller == "pi":
            pi = PIController(p, PIGains(**sc.gains), lim, inverse=self.inverse)
        else:
            pi = None
            k = G.make_gains(**{n: float(v) for n, v in sc.gains.items()})
        x = (np.asarray(sc.x0, float) if sc.x0 is not None
             else random_initial_condition(traj, sc.seed, InitialConditionSpec(**sc.initial)))
        x_hat = x.copy()
        lam = np.zeros(4)
        n = int(math.ceil(sc.duration / Tb - 1e-9))
        errs = []
        for kk in range(n):
            t = kk * Tb
            ref = traj.jet(t)
            cfg = lim.cfg(Tb)
            if pi is None:
                e, path = self.errors(x_hat, ref)
                args = [*e, lam, *path, ref[8], ref[9], ref[10], p, k]
                v = np.array(self.law(*args), dtype=float)
                cmd = self.inverse(v, cfg)
                lam = solve_ivp(lambda _t, l: np.array(self.aux(*args[:6], l, *args[7:], cmd.u, v), dtype=float),
                                (0, Tb), lam, rtol=1e-6, atol=1e-9).y[:, -1]
            else:
                cmd = pi.step(t, x_hat, ref, Tb)
            a0, aa = cmd.tail

            def f(tt, xx):
                th = wa * tt
                return np.array(self.rhs(xx, [a0 + aa * math.sin(th), aa * wa * math.cos(th),
                                              -aa * wa * wa * math.sin(th)], p_plant), dtype=float)

            ts = t + Tb * np.arange(65) / 64
            sol = solve_ivp(f, (t, t + Tb), x, t_eval=ts, rtol=1e-6, atol=1e-9)
            ys = sol.y
            x = ys[:, -1]
            x_hat = (ys[:, 1:].sum(axis=1) - ys[:, -1] / 2 + ys[:, 0] / 2) / 64
            pr = traj.positions(ts[1:])
            errs.append(np.hypot(ys[0, 1:] - pr[0], ys[1, 1:] - pr[1]))
            if not np.all(np.isfinite(x)):
                break
        return {"end_error": float(errs[-1][-1])}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline-trials", type=int, default=1)
    ap.add_argument("--baseline-duration", type=float, default=20.0)
    ap.add_argument("--json", help="write the numbers to this JSON file")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")

    # warm-up: load the compiled library once so the study time is the steady-state cost
    from robofish.runtime.scenario import Scenario

    Scenario(duration=2).run()
    cfg, study, wall = _fast_study()
    n_trials = sum(len(r) for _case, res in study.cases() for r in res.values())
    rtf, rt_wall = _realtime_factor()

    base = _Baseline()
    t0 = time.perf_counter()
    n_base = 0
    sim_base = 0.0
    check = []
    for case, tr, ctrl, i, sc in cfg.scenarios():
        # the baseline re-implements the paper's law and the PI only (not the integral variant)
        if i >= args.baseline_trials or case != "paper" or sc.controller not in ("backstepping", "pi"):
            continue
        sc.duration = args.baseline_duration
        r = base.run(sc)
        n_base += 1
        sim_base += sc.duration
        sc_fast = Scenario(**{**sc.to_dict(), "duration": args.baseline_duration})
        check.append((tr, ctrl, r["end_error"], float(sc_fast.run().position_error()[-1])))
    base_wall = time.perf_counter() - t0
    scale = (n_trials * cfg.duration) / sim_base
    base_full = base_wall * scale
    out = {
        "study_trials": n_trials,
        "study_simulated_s_per_trial": cfg.duration,
        "study_wall_s": wall,
        "baseline_subset_trials": n_base,
        "baseline_subset_duration_s": args.baseline_duration,
        "baseline_subset_wall_s": base_wall,
        "baseline_scale_factor": scale,
        "baseline_full_estimate_s": base_full,
        "baseline_lambdify_setup_s": base.setup_time,
        "speedup": base_full / wall,
        "realtime_factor_resolved": rtf,
        "realtime_run_wall_s": rt_wall,
        "baseline_vs_fast_end_error_m": check,
    }
    print(f"full study: {n_trials} trials x {cfg.duration:g} s simulated, wall {wall:.2f} s (target < 30 s)")
    print(f"baseline: {n_base} trials x {args.baseline_duration:g} s in {base_wall:.1f} s -> x{scale:.0f} -> "
          f"{base_full:.0f} s estimated for the full study (+{base.setup_time:.1f} s lambdify setup, not counted)")
    print(f"speed-up: {out['speedup']:.0f}x (target >= 10x)")
    print(f"one resolved-model run: {rtf:.0f}x real time (target >= 1000x)")
    for tr, ctrl, eb, ef in check:
        print(f"  check {tr}/{ctrl}: error at t_end, baseline {eb * 100:.3f} cm vs generated {ef * 100:.3f} cm")
    if args.json:
        from robofish.runtime import atomic

        atomic.write_text(args.json, json.dumps(out, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
