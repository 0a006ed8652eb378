"""`make bench-runtime`: the runtime's speed, every ratio measured in this run.

1. One trial per simulated second, Python loop vs the C loop (``loop.simulate(engine=...)``), for the
   study's controllers, and the same backstepping trial against the code of the day the issue was filed
   (commit ``PRE_ISSUE``, exported from git history into a temporary folder and run in its own processes,
   interleaved with the current code's). Target: a backstepping trial >= 3x faster than then.
2. The study (``run_study``, the default engines) and ``write_outputs`` split into tables and figures.
3. ``robofish reproduce`` end to end: process start to the last file written (a subprocess, wall clock).
4. The baseline a user could write: ``scipy.integrate.solve_ivp`` (RK45, rtol 1e-6, atol 1e-9) on the resolved
   model from ``sympy.lambdify(cse=True)``, the laws (the paper's and the integral variant, with the governor's
   bisection on a lambdified eta) and the auxiliary system through ``lambdify(cse=True)``, the inversion of
   eqs. 22-23 by ``numpy.roots``, the runtime's PI logic, the same estimator and hold: run on the FULL study
   (every trial of ``make reproduce``; minutes), with its end errors checked against the generated path.
   ``--baseline subset`` runs the first trial of each case only (and says so); ``--baseline none`` skips it.
5. The real-time factor of one resolved-model run.

This script may import SymPy and robofish.derivation (for the baseline only); the runtime never does.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import warnings
from typing import Any
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def _trial_speed() -> dict:
    from robofish.runtime import loop
    from robofish.runtime.scenario import Scenario

    print("== 1. one 150 s trial (circle, resolved plant): Python loop vs C loop, same run (CPU time, best of 7) ==")
    out: dict[str, Any] = {}  # per controller, and the comparison with the pre-issue code
    for ctrl in ("backstepping", "backstepping_integral", "pi"):
        sc = Scenario(trajectory="circle", controller=ctrl, duration=150.0, seed=3)
        times = {}
        for engine in ("python", "c"):
            if ctrl == "pi" and engine == "c":
                continue
            orig = loop.simulate

            def sim(*a, _e=engine, _orig=orig, **k):
                k["engine"] = _e
                return _orig(*a, **k)

            import robofish.runtime.scenario as scm

            scm.simulate = sim
            try:
                sc.run()
                best = math.inf
                for _ in range(7):  # best of 7, CPU time of this process (the machine may be shared)
                    t0 = time.process_time()
                    sc.run()
                    best = min(best, time.process_time() - t0)
                times[engine] = best
            finally:
                scm.simulate = orig
        line = ", ".join(f"{e} {t * 1e3:6.1f} ms ({150.0 / t:7.0f}x real time)" for e, t in times.items())
        ratio = times["python"] / times["c"] if "c" in times else None
        print(f"  {ctrl:22s} {line}" + ("" if ratio is None else f"  -> C loop {ratio:.1f}x faster"))
        out[ctrl] = {**{f"{e}_s": t for e, t in times.items()}, "speedup": ratio}
    print(f"  -> the C loop alone (same plant and controller code): {out['backstepping']['speedup']:.1f}x")
    out["against_pre_issue"] = _trial_against_pre_issue()
    return out


PRE_ISSUE = "a641d73"  # main when issue 9 was filed (its text: "a backstepping trial costs 101 us ... per beat")
_TRIAL_SNIPPET = """
import math, sys, time, warnings
root = sys.argv[1]
if root != "-":  # import robofish from ``root``, not from the editable install of the current tree
    sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in type(f).__name__.lower()]
    sys.path.insert(0, root)
warnings.simplefilter("ignore")
import robofish.runtime.scenario as S
assert root == "-" or S.__file__.startswith(root), S.__file__
import numpy as np
import robofish.generated as G
sc = S.Scenario(trajectory="circle", controller="backstepping", duration=150.0, seed=3)
sc.run()
best = math.inf
for _ in range(7):
    t0 = time.process_time()
    sc.run()
    best = min(best, time.process_time() - t0)
beat, p = G.resolved_beat.fast, np.asarray(G.DEFAULT_PARAMS, float)
x, tail = np.array([0.1, -0.2, 0.4, 0.05, 0.002, 0.1]), np.array([0.2, 0.4])
best_beat = math.inf
for _ in range(7):
    t0 = time.process_time()
    for i in range(200):
        beat(x, np.float64(0.6 * i), tail, p)
    best_beat = min(best_beat, (time.process_time() - t0) / 200)
print(best, best_beat)
"""


def _export_pre_issue(tmp: Path) -> Path | None:
    """The PRE_ISSUE tree as an importable ``robofish`` package under ``tmp`` (its package-dir layout), or None
    without git history."""
    src = tmp / "src"
    src.mkdir()
    try:
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", PRE_ISSUE], check=True, capture_output=True).stdout
        subprocess.run(["tar", "-x", "-C", str(src)], input=archive, check=True, capture_output=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    pkg = tmp / "root" / "robofish"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_bytes((src / "robofish" / "__init__.py").read_bytes())
    for sub in ("derivation", "generated", "runtime"):
        (pkg / sub).symlink_to(src / sub)
    return tmp / "root"


def _trial_against_pre_issue() -> dict | None:
    """Best CPU time of the circle backstepping trial, current code vs PRE_ISSUE, each in its own processes,
    three interleaved rounds (best of each side)."""
    with tempfile.TemporaryDirectory() as tmp:
        root = _export_pre_issue(Path(tmp))
        if root is None:
            print(f"  (the code of {PRE_ISSUE} is not available: no git history; comparison skipped)")
            return None
        env = {**os.environ, "ROBOFISH_CACHE": str(Path(tmp) / "cache")}  # the old tree's own compiled library

        def trial(where: str) -> tuple[float, float]:
            """(best trial CPU time, best CPU time of one resolved_beat call) in a fresh process (s)."""
            out = subprocess.run([sys.executable, "-c", _TRIAL_SNIPPET, where], check=True, capture_output=True,
                                 text=True, env=env if where != "-" else None, cwd=tmp)
            t_trial, t_beat = map(float, out.stdout.split()[-2:])
            return t_trial, t_beat

        trial(str(root))  # compiles the old tree's library once
        old, new = (math.inf, math.inf), (math.inf, math.inf)
        for _ in range(3):
            o, n = trial(str(root)), trial("-")
            old, new = (min(old[0], o[0]), min(old[1], o[1])), (min(new[0], n[0]), min(new[1], n[1]))
    r = old[0] / new[0]
    print(f"  backstepping trial, code of {PRE_ISSUE} (issue filed) {old[0] * 1e3:.1f} ms vs now {new[0] * 1e3:.1f} ms "
          f"(separate processes, best of 3 x 7) -> {r:.2f}x faster; target >= 3x: {'met' if r >= 3 else 'NOT met'}")
    print(f"  of which the plant: resolved_beat (.fast, one beat of 64 RK4 steps) {old[1] * 1e6:.1f} us then, "
          f"{new[1] * 1e6:.1f} us now ({old[1] / new[1]:.2f}x); 225 beats per trial")
    return {"pre_issue_commit": PRE_ISSUE, "pre_issue_s": old[0], "now_s": new[0], "speedup": r,
            "beat_pre_issue_s": old[1], "beat_now_s": new[1]}


def _study() -> tuple[dict, object, object]:
    from robofish.runtime.experiments import StudyConfig, run_study, write_outputs

    cfg = StudyConfig()
    t0 = time.perf_counter()
    study = run_study(cfg, progress=False)
    t_run = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        write_outputs(study, Path(tmp) / "tables", figures=False)
        t_tables = time.perf_counter() - t0
        t0 = time.perf_counter()
        write_outputs(study, Path(tmp) / "all", figures=True)
        t_all = time.perf_counter() - t0
    n = sum(len(r) for _c, res in study.cases() for r in res.values())
    print(f"== 2. the study: {n} trials x {cfg.duration:g} s: run_study {t_run:.2f} s; "
          f"write_outputs tables {t_tables:.2f} s, figures {t_all - t_tables:.2f} s ==")
    out = {"trials": n, "run_s": t_run, "tables_s": t_tables, "figures_s": t_all - t_tables}
    out.update(_figure_cost(study))
    return out, cfg, study


def _figure_cost(study) -> dict:
    """CPU and wall time of the study's figures as drawn now and as drawn before issue 9's figure work (a frozen
    copy of that code, benchmarks/figures_before_issue9.py: tight_layout, legends at "best", default tick
    locators, one marker artist per trial start, Pillow's default PNG compression), same study, same run, best of
    5 each (interleaved, so that load from other sessions hits both alike); then the cost of each file now."""
    from robofish.runtime import atomic
    from robofish.runtime import experiments as E

    sys.path.insert(0, str(ROOT / "benchmarks"))
    import figures_before_issue9 as before_code

    def once(draw, tmp: Path) -> tuple[float, float, int]:
        t0, w0 = time.process_time(), time.perf_counter()
        paths = draw(study, tmp)
        return time.process_time() - t0, time.perf_counter() - w0, len(paths)

    best = {"now": [math.inf, math.inf], "before": [math.inf, math.inf]}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(5):
            for key, draw in (("now", E._figures), ("before", before_code.figures)):
                cpu, wall, n_files = once(draw, Path(tmp))
                best[key] = [min(best[key][0], cpu), min(best[key][1], wall)]
        per_file: dict[str, float] = {}
        for _ in range(3):  # each file as _figures writes it: build, draw, encode
            for name, build, dpi in E._figure_specs(study):
                t0 = time.process_time()
                atomic.write_png(Path(tmp) / name, atomic.render_png(build(), dpi))
                per_file[name] = min(per_file.get(name, math.inf), time.process_time() - t0)
    (now_cpu, now_wall), (before_cpu, before_wall) = best["now"], best["before"]
    r, rw = before_cpu / now_cpu, before_wall / now_wall
    print(f"  figures ({n_files} files, best of 5, drawn one after the other): CPU {now_cpu:.2f} s now vs "
          f"{before_cpu:.2f} s with the code before issue 9's figure work (benchmarks/figures_before_issue9.py) "
          f"-> {r:.2f}x cheaper; target >= 2x: {'met' if r >= 2 else 'NOT met'}")
    print(f"  figures, wall clock: {now_wall:.2f} s now vs {before_wall:.2f} s before -> {rw:.2f}x")
    print("  figures now, CPU per file (build + draw + PNG, best of 3): "
          + ", ".join(f"{k} {v:.3f} s" for k, v in per_file.items()))
    png = _png_encoders(study)
    return {**png, "figures_cpu_s": now_cpu, "figures_cpu_before_s": before_cpu, "figures_ratio": r,
            "figures_wall_s": now_wall, "figures_wall_before_s": before_wall, "figures_wall_ratio": rw,
            "figures_cpu_per_file_s": per_file}


def _png_encoders(study) -> dict:
    """Encoding the pixels of the largest study figure: Pillow at zlib level 1 (it chooses a PNG filter per row)
    against atomic.png_bytes (filter 0 on every row, level 1); CPU, best of 5, and the file sizes."""
    import io

    from PIL import Image

    from robofish.runtime import atomic
    from robofish.runtime import experiments as E

    # the figure with the most pixels (figures are built, not drawn, to find it)
    name, build, dpi = max(E._figure_specs(study), key=lambda spec: spec[2] ** 2 * spec[1]().get_size_inches().prod())
    pixels = atomic.render_png(build(), dpi)
    t_pil, t_own, n_pil, n_own = math.inf, math.inf, 0, 0
    for _ in range(5):
        buf, t0 = io.BytesIO(), time.process_time()
        Image.fromarray(pixels).save(buf, format="png", compress_level=1)
        t_pil, n_pil = min(t_pil, time.process_time() - t0), len(buf.getvalue())
        t0 = time.process_time()
        n_own = len(atomic.png_bytes(pixels))
        t_own = min(t_own, time.process_time() - t0)
    print(f"  PNG of {name} ({pixels.shape[1]} x {pixels.shape[0]}): Pillow level 1 {t_pil:.3f} s, "
          f"{n_pil / 1e3:.0f} kB; atomic.png_bytes {t_own:.3f} s, {n_own / 1e3:.0f} kB")
    return {"png_pillow_s": t_pil, "png_own_s": t_own, "png_pillow_bytes": n_pil, "png_own_bytes": n_own}


def _reproduce_end_to_end() -> float:
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "robofish.runtime.cli", "reproduce", "--out", str(Path(tmp) / "out"),
                        "--no-progress"], check=True, capture_output=True)
        wall = time.perf_counter() - t0
    print(f"== 3. robofish reproduce end to end (process start to the last file): {wall:.2f} s ==")
    return wall


class _Baseline:
    """solve_ivp + lambdify(cse=True) implementation of one trial (module docstring, part 4)."""

    def __init__(self) -> None:
        import sympy as sp

        from robofish.derivation import symbols as S
        from robofish.derivation.functions import NUMPY_FUNCTIONS
        from robofish.derivation.resolved_model import resolved_dynamics
        from robofish.derivation.tracking import aux_rhs_expressions, derive

        t0 = time.perf_counter()
        mods = [NUMPY_FUNCTIONS, "math"]
        self.rhs = sp.lambdify([S.STATE, S.ALPHA_JET, S.P_VECTOR], list(resolved_dynamics()), mods, cse=True)
        base = [S.Xe, S.Ye, S.psie, S.Vcx, S.Vcy, S.wz, S.LAM, S.psir, S.Vr, S.Vr1, S.wr, S.wr1, S.ur, S.ur1, S.ur2,
                S.P_VECTOR, S.K_VECTOR]
        d, di = derive(), derive("consistent", "integral")
        self.law = sp.lambdify(base, list(d.v_solution), mods, cse=True)
        self.law_i = sp.lambdify(base + [S.XI, S.KI_VECTOR],
                                 [*di.v_solution, di.xi_rates[S.XI[0]], di.xi_rates[S.XI[1]]], mods, cse=True)
        self.aux = sp.lambdify(base + [S.U, S.V], aux_rhs_expressions(d), mods, cse=True)
        g = sp.Symbol("g", positive=True)
        eta_g = d.eta.subs(S.ur, g * S.ur)
        self.rho = sp.lambdify([S.Xe, S.Ye, S.ur, g, S.P_VECTOR, S.K_VECTOR], eta_g / eta_g.subs(S.ur, 0), mods,
                               cse=True)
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

    def governed(self, e, ref, p, k, gov):
        rho_min, g_min = gov
        if self.rho(e[0], e[1], ref[8], 1.0, p, k) >= rho_min:
            return ref, 1.0
        lo, hi = g_min, 1.0
        for _ in range(10):
            mid = (lo + hi) / 2
            lo, hi = (mid, hi) if self.rho(e[0], e[1], ref[8], mid, p, k) >= rho_min else (lo, mid)
        r = ref.copy()
        r[8:11] *= lo
        return r, lo

    def run(self, sc) -> dict:
        from scipy.integrate import solve_ivp

        from robofish import generated as G
        from robofish.runtime.actuation import TailLimits
        from robofish.runtime.backstepping import build_backstepping
        from robofish.runtime.pi_controller import PIController, PIGains
        from robofish.runtime.scenario import InitialConditionSpec, random_initial_condition

        traj = sc.build_trajectory()
        p = G.make_params(**{n: float(v) for n, v in sc.params.items()})
        p_plant = G.make_params(**{n: float(v) for n, v in {**sc.params, **sc.plant_params}.items()})
        wa = p_plant[-1]
        Tb = 2 * math.pi / wa
        lim = TailLimits(**sc.limits)
        pi: PIController | None = None
        ctrl: Any = None  # the BacksteppingController unless pi
        if sc.controller == "pi":
            pi = PIController(p, PIGains(**sc.gains), lim, inverse=self.inverse)
        else:
            ctrl, _ = build_backstepping(sc.controller, p, dict(sc.gains), lim)  # its gains, ki, governor, options
        x = (np.asarray(sc.x0, float) if sc.x0 is not None
             else random_initial_condition(traj, sc.seed, InitialConditionSpec(**sc.initial)))
        x_hat, lam, xi = x.copy(), np.zeros(4), np.zeros(2)
        n = int(math.ceil(sc.duration / Tb - 1e-9))
        cfg = lim.cfg(Tb)
        errs = []
        for kk in range(n):
            t = kk * Tb
            if pi is not None:
                cmd = pi.step(t, x_hat, traj.jet(t), Tb)
            else:
                ref = traj.jet(t - Tb / 2 if (ctrl.ref_at_estimate_time and kk > 0) else t)
                e, path = self.errors(x_hat, ref)
                if ctrl.governor is not None:
                    ref, _g = self.governed(e, ref, p, ctrl.k, ctrl.governor)
                args = [*e, lam, *path, ref[8], ref[9], ref[10], p, ctrl.k]
                if ctrl.ki is None:
                    v = np.array(self.law(*args), dtype=float)
                else:
                    out = self.law_i(*args, xi, ctrl.ki)
                    v, xi_dot = np.array(out[:2], dtype=float), np.array(out[2:], dtype=float)
                cmd = self.inverse(v, cfg)
                # (B023: solve_ivp finishes with the right-hand side within this iteration)
                lam = solve_ivp(lambda _t, z: np.array(self.aux(*args[:6], z, *args[7:], cmd.u, v), dtype=float),  # noqa: B023
                                (0, Tb), lam, rtol=1e-6, atol=1e-9).y[:, -1]
                if ctrl.ki is not None:
                    ki = dict(zip(G.INTEGRAL_GAIN_NAMES, ctrl.ki))
                    bound = np.array([ki["band_x"] / ki["k_ix"], ki["angle_max"] / ki["k_iy"]])
                    xi = np.clip(xi + (0.0 if cmd.saturated else Tb) * xi_dot, -bound, bound)
            a0, aa = cmd.tail

            def f(tt, xx, a0=a0, aa=aa):
                th = wa * tt
                return np.array(self.rhs(xx,
                                         [a0 + aa * math.sin(th), aa * wa * math.cos(th),
                                          -aa * wa * wa * math.sin(th)], p_plant),
                                dtype=float)

            ts = t + Tb * np.arange(65) / 64
            ys = solve_ivp(f, (t, t + Tb), x, t_eval=ts, rtol=1e-6, atol=1e-9).y
            x = ys[:, -1]
            x_hat = (ys[:, 1:].sum(axis=1) - ys[:, -1] / 2 + ys[:, 0] / 2) / 64
            pr = traj.positions(ts[1:])
            errs.append(np.hypot(ys[0, 1:] - pr[0], ys[1, 1:] - pr[1]))
            if not np.all(np.isfinite(x)) or errs[-1][-1] > 5.0:
                break
        return {"end_error": float(errs[-1][-1])}


def _baseline(mode: str, cfg, study, study_wall: float) -> dict | None:
    if mode == "none":
        return None
    base = _Baseline()
    t0 = time.perf_counter()
    n_done, sim, checks, own, own_all, n_all = 0, 0.0, [], 0.0, 0.0, 0
    by_row: dict[str, list[float]] = {}
    fast = {(case, tr, ctrl): rs for case, res in study.cases() for (tr, ctrl), rs in res.items()}
    skipped = sorted({ctrl for _c, _t, ctrl, _i, sc in cfg.scenarios() if sc.controller not in ("pi",) and
                      not sc.controller.startswith("backstepping")})
    for case, tr, ctrl, i, sc in cfg.scenarios():
        if ctrl in skipped:
            continue
        g = fast[(case, tr, ctrl)][i]
        own_all += g.wall_time
        n_all += 1
        if mode == "subset" and i > 0:
            continue
        r = base.run(sc)
        n_done += 1
        sim += sc.duration
        own += g.wall_time
        checks.append(abs(r["end_error"] - float(g.position_error()[-1])) if g.ok else float("nan"))
        by_row.setdefault(f"{case}/{tr}/{ctrl}", []).append(checks[-1])
    wall = time.perf_counter() - t0
    full = wall if mode == "full" else wall * own_all / own
    err = np.array(checks)
    print(f"== 4. baseline solve_ivp + lambdify(cse=True): {n_done} trials in {wall:.0f} s"
          + ("" if mode == "full"
             else f" (subset; scaled by the study's own time to {full:.0f} s for its {n_all} trials)")
          + f" (+{base.setup_time:.1f} s lambdify setup); the study's own time for the same {n_all} trials "
            f"(sum of their wall times, whole study {study_wall:.2f} s): {own_all:.2f} s -> "
            f"{full / own_all:.0f}x faster ==")
    if skipped:
        print(f"  (not in the baseline, no lambdify counterpart: {', '.join(skipped)})")
    print(f"  check: |end error baseline - generated| median {np.nanmedian(err) * 1e3:.3f} mm, "
          f"max {np.nanmax(err) * 1e3:.3f} mm over {np.isfinite(err).sum()} trials "
          f"(failed trials left out: {int(np.isnan(err).sum())})")
    worst_first = sorted(by_row.items(), key=lambda kv: -np.nanmax(kv[1]) if np.isfinite(kv[1]).any() else 0.0)
    for row, vals in worst_first[:4]:
        print(f"    largest: {row:45s} max {np.nanmax(vals) * 1e3:8.3f} mm over {np.isfinite(vals).sum()} trials")
    return {"trials": n_done, "wall_s": wall, "full_study_s": full, "own_s": own_all, "speedup": full / own_all,
            "skipped": skipped, "setup_s": base.setup_time,
            "end_error_diff_median_m": float(np.nanmedian(err)), "end_error_diff_max_m": float(np.nanmax(err)),
            "mode": mode,
            "end_error_diff_max_m_by_row": {k: float(np.nanmax(v)) if np.isfinite(v).any() else None
                                            for k, v in by_row.items()}}


def _realtime_factor(duration: float = 600.0) -> float:
    from robofish.runtime.scenario import Scenario

    sc = Scenario(trajectory="circle", controller="backstepping", plant="resolved", duration=duration, seed=1)
    sc.run()
    t0 = time.perf_counter()
    sc.run()
    rtf = duration / (time.perf_counter() - t0)
    print(f"== 5. one resolved-model run (600 s circle, C loop): {rtf:.0f}x real time (target >= 1000x) ==")
    return rtf


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline", choices=("full", "subset", "none"), default="full")
    ap.add_argument("--json", help="write the numbers to this JSON file")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore")
    from robofish.runtime.scenario import Scenario

    Scenario(duration=2).run()  # warm-up: load the compiled library
    out: dict[str, Any] = {"trial": _trial_speed()}
    out["study"], cfg, study = _study()
    out["reproduce_end_to_end_s"] = _reproduce_end_to_end()
    out["baseline"] = _baseline(args.baseline, cfg, study, out["study"]["run_s"])
    out["realtime_factor"] = _realtime_factor()
    if args.json:
        from robofish.runtime import atomic

        atomic.write_text(args.json, json.dumps(out, indent=2, default=float) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
