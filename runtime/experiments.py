"""The paper's study (Sec. IV, Figs. 2-5): line and circle x {the paper's law, the integral variant, PI, PI on
the tail} x N seeded trials, and a second case of starts ahead of the reference at any heading.

Trial i of every (trajectory, controller) pair starts from the same ``random_initial_condition(traj,
seed + i)`` (paired comparison). All trials run on the resolved model by default. The "ahead" case
(``ahead_*`` settings) starts 0-0.4 m ahead of the path start at any heading, where eta (eq. 43) vanishes
inside the operating range, with and without the desired-surge governor. Outputs, written atomically into one
folder (``write_outputs``):

* ``fig2_line_trajectories.png``, ``fig3_circle_trajectories.png``: paths, start diamonds, path start circle;
* ``fig4_line_error.png``, ``fig5_circle_error.png``: mean +- std of |C - P_r| vs time over the successful
  trials (failed trials are left out, as in the summary; the legend gives the count);
* ``fig6_line_ahead_error.png``, ``fig7_circle_ahead_error.png``: the same for the starts ahead;
* ``summary.csv`` / ``summary.md``: per case, trajectory and controller, final error, RMS error, time to
  converge within ``band`` and within ``band2`` (mean +- std over the successful trials) and the failures; the
  claim verdict for each PI structure; for the starts ahead the last time away from the path and saturated
  and the share of updates with a small eta margin;
* ``trials.csv``: the same per trial (status, failure time and cause);
* ``timeseries.npz``: every trial's time series (keys ``[ahead/]<traj>/<controller>/<trial>/<series>``);
* ``config.json``: the exact study configuration, parameters and gains used.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from robofish import generated as G

from . import atomic
from .result import Result
from .scenario import InitialConditionSpec, Scenario

# Study case label -> (Scenario.controller, options). "pi_tail" is a sensitivity check of the PI structure
# (channels drive the tail parameters directly, LOS path guidance), not part of the paper's study;
# "backstepping_integral" is the derived variant (docs/derivation.md); the "_governed"/"_ungoverned" labels
# switch the desired-surge governor for the starts ahead.
CONTROLLER_PRESETS: dict[str, tuple[str, dict]] = {
    "backstepping": ("backstepping", {}),
    "backstepping_integral": ("backstepping_integral", {}),
    "pi": ("pi", {}),
    "pi_tail": ("pi", {"outputs": "tail", "guidance": "path", "lookahead": 0.2}),
    "backstepping_governed": ("backstepping", {"governor": True}),
    "backstepping_integral_ungoverned": ("backstepping_integral", {"governor": False}),
    # NMPC baseline (runtime/nmpc.py, docs/nmpc.md): real-time iteration (default), full solves, generated C
    "nmpc": ("nmpc", {}),
    "nmpc_ipopt": ("nmpc", {"solver": "ipopt"}),
    "nmpc_fatrop": ("nmpc", {"solver": "fatrop"}),
    "nmpc_sqp": ("nmpc", {"solver": "sqp"}),
    "nmpc_no_observer": ("nmpc", {"disturbance_gain": 0.0}),
    "nmpc_c": ("nmpc", {"backend": "c", "qpsol": "qrqp"}),
}
COLORS = {"backstepping": "tab:blue", "backstepping_integral": "tab:green", "pi": "tab:red", "pi_tail": "tab:orange",
          "backstepping_governed": "tab:cyan", "backstepping_integral_ungoverned": "tab:olive", "nmpc": "teal",
          "nmpc_ipopt": "tab:brown", "nmpc_fatrop": "tab:pink", "nmpc_sqp": "tab:gray", "nmpc_no_observer": "goldenrod",
          "nmpc_c": "black"}
PI_LABELS = ("pi", "pi_tail")

FIG_NAMES = {"line": ("fig2_line_trajectories.png", "fig4_line_error.png", "fig6_line_ahead_error.png"),
             "circle": ("fig3_circle_trajectories.png", "fig5_circle_error.png", "fig7_circle_ahead_error.png")}


@dataclass
class StudyConfig:
    """Configuration of the reproduction study (all of it is written to config.json)."""

    trajectories: tuple[str, ...] = ("line", "circle")
    controllers: tuple[str, ...] = ("backstepping", "backstepping_integral", "pi", "pi_tail", "nmpc")  # CONTROLLER_PRESETS labels
    n_trials: int = 10
    seed: int = 2019
    duration: float = 150.0
    plant: str = "resolved"
    t_s: float = 0.66
    band: float = 0.05  # m, convergence band of the position error
    band2: float = 0.07  # m, a second, wider band (the verdict should not hinge on one band)
    initial: dict = field(default_factory=lambda: dataclasses.asdict(InitialConditionSpec()))
    params: dict = field(default_factory=dict)
    gains: dict = field(default_factory=dict)  # {"backstepping": {...}, "pi": {...}}
    # starts ahead of the reference at any heading (0 trials: case skipped)
    ahead_controllers: tuple[str, ...] = ("backstepping", "backstepping_governed", "backstepping_integral_ungoverned",
                                          "backstepping_integral")
    ahead_trials: int = 10
    ahead_initial: dict = field(default_factory=lambda: {"along_min": 0.0, "along_max": 0.4, "lateral": 0.15,
                                                         "heading_deg": 180.0})

    def validate(self) -> None:
        if not isinstance(self.n_trials, int) or self.n_trials < 1:
            raise ValueError(f"n_trials must be a positive integer, got {self.n_trials!r}")
        if not isinstance(self.ahead_trials, int) or self.ahead_trials < 0:
            raise ValueError(f"ahead_trials must be a non-negative integer, got {self.ahead_trials!r}")
        for name in ("band", "band2"):
            val = getattr(self, name)
            if not (isinstance(val, (int, float)) and math.isfinite(val) and val > 0):
                raise ValueError(f"{name} must be a positive distance in m, got {val!r}")
        unknown = sorted((set(self.controllers) | set(self.ahead_controllers)) - set(CONTROLLER_PRESETS))
        if unknown:
            raise ValueError(f"unknown study controller(s) {unknown}; expected some of {sorted(CONTROLLER_PRESETS)}")
        unknown = sorted(set(self.gains) - set(self.controllers) - set(self.ahead_controllers))
        if unknown:
            raise ValueError(f"gains given for controller(s) not in the study: {unknown}")

    def scenarios(self):
        """(case, trajectory, controller, trial, Scenario) for every trial; case "paper" or "ahead"."""
        cases = (("paper", self.controllers, self.n_trials, self.initial),
                 ("ahead", self.ahead_controllers, self.ahead_trials, self.ahead_initial))
        for case, ctrls, n, initial in cases:
            for tr in self.trajectories:
                for ctrl in ctrls:
                    kind, preset = CONTROLLER_PRESETS[ctrl]
                    for i in range(n):
                        yield case, tr, ctrl, i, Scenario(
                            trajectory=tr, controller=kind, plant=self.plant,
                            gains={**preset, **self.gains.get(ctrl, {})},
                            params=dict(self.params), seed=self.seed + i, duration=self.duration, t_s=self.t_s,
                            initial=dict(initial), title=f"{ctrl} / {tr} / {case} trial {i}",
                        )


def _last_time(t: np.ndarray, mask: np.ndarray) -> float:
    """The last time at which ``mask`` holds (0 if never), s."""
    idx = np.nonzero(mask)[0]
    return float(t[idx[-1]]) if idx.size else 0.0


def transient_metrics(r: Result, band: float, rho_min: float) -> dict[str, float]:
    """For starts far from the path: the last time |C - P_r| >= band (s), the last saturated update (s), the
    share of updates with a small eta margin (rho < rho_min; eta = 0 at rho = 0) and the share governed."""
    if not r.ok:
        return {"last_away": float("nan"), "last_saturated": float("nan"), "eta_small_share": float("nan"),
                "governed_share": float("nan")}
    n = r.saturated.size
    rho = r.diagnostics.get("rho", np.full(n, np.nan))
    gov = r.diagnostics.get("governed", np.zeros(n))
    return {"last_away": _last_time(r.t_fine, r.position_error() >= band),
            "last_saturated": _last_time(r.t[:n], r.saturated),
            "eta_small_share": float(np.mean(rho < rho_min)) if n else float("nan"),
            "governed_share": float(np.mean(gov > 0.5)) if n else float("nan")}


def compute_metrics(rs: list[Result]) -> dict[str, float]:
    """Over the updates of the trials ``rs``: share of saturated updates, failed solves (NMPC; nan for a
    controller without a solver), and the wall time per controller step and per solver call (ms: median, p99, max;
    nan where not recorded)."""
    sat = [r.saturated for r in rs if r.saturated.size]
    out = {"saturated_share": float(np.mean(np.concatenate(sat))) if sat else float("nan")}
    has_solver = any("nmpc_failed" in r.diagnostics for r in rs)
    out["failed_solves"] = (float(sum(np.nansum(r.diagnostics.get("nmpc_failed", [])) for r in rs)) if has_solver
                            else float("nan"))
    for key, diag in (("step_ms", "step_s"), ("solve_ms", "nmpc_solve_s")):
        v = [r.diagnostics[diag] for r in rs if diag in r.diagnostics]
        v = np.concatenate(v) * 1e3 if v else np.zeros(0)
        v = v[np.isfinite(v)]
        for name, f in (("median", np.median), ("p99", lambda a: np.percentile(a, 99)), ("max", np.max)):
            out[f"{key}_{name}"] = float(f(v)) if v.size else float("nan")
    return out


@dataclass
class StudyResult:
    config: StudyConfig
    results: dict  # (traj, ctrl) -> list[Result], the paper's initial conditions
    wall_time: float
    ahead: dict = field(default_factory=dict)  # (traj, ctrl) -> list[Result], starts ahead at any heading

    def cases(self):
        """(case, results) for the cases that ran."""
        return [(c, res) for c, res in (("paper", self.results), ("ahead", self.ahead)) if res]

    def rows(self) -> list[dict]:
        """Per-trial metrics."""
        out = []
        for case, results in self.cases():
            for (tr, ctrl), rs in results.items():
                for i, r in enumerate(rs):
                    m = r.metrics(band=self.config.band)
                    m["t_converge2"] = r.metrics(band=self.config.band2)["t_converge"]
                    m.update(transient_metrics(r, self.config.band, float(G.DEFAULT_GOVERNOR[0])))
                    m.update(compute_metrics([r]))
                    out.append({"case": case, "trajectory": tr, "controller": ctrl, "trial": i,
                                "seed": self.config.seed + i, "status": r.status, "fail_time": r.fail_time,
                                "fail_cause": r.fail_cause or "", **m})
        return out

    def summary(self) -> list[dict]:
        """Per (case, trajectory, controller): mean +- std of the metrics over the successful trials; for
        the transient metrics the max (and share means)."""
        out = []
        rho_min = float(G.DEFAULT_GOVERNOR[0])
        for case, results in self.cases():
            for (tr, ctrl), rs in results.items():
                out.append(self._summary_row(case, tr, ctrl, rs, rho_min))
        return out

    def _summary_row(self, case: str, tr: str, ctrl: str, rs: list[Result], rho_min: float) -> dict:
        ms = [r.metrics(band=self.config.band) for r in rs if r.ok]
        tc2 = [r.metrics(band=self.config.band2)["t_converge"] for r in rs if r.ok]
        row = {"case": case, "trajectory": tr, "controller": ctrl, "trials": len(rs), "ok": len(ms),
               "failed": len(rs) - len(ms)}
        for key in ("final_error", "rms_error", "max_error"):
            vals = np.array([m[key] for m in ms]) if ms else np.array([np.nan])
            row[f"{key}_mean"], row[f"{key}_std"] = float(np.mean(vals)), float(np.std(vals))
        for suffix, tcs in (("", [m["t_converge"] for m in ms]), ("2", tc2)):
            tc = np.array(tcs, dtype=float)
            conv = tc[np.isfinite(tc)]
            row[f"converged{suffix}"] = int(conv.size)
            row[f"t_converge{suffix}_mean"] = float(np.mean(conv)) if conv.size else float("nan")
            row[f"t_converge{suffix}_std"] = float(np.std(conv)) if conv.size else float("nan")
        tm = [transient_metrics(r, self.config.band, rho_min) for r in rs if r.ok]
        for key in ("last_away", "last_saturated"):
            row[f"{key}_max"] = float(max(m[key] for m in tm)) if tm else float("nan")
        for key in ("eta_small_share", "governed_share"):
            row[key] = float(np.mean([m[key] for m in tm])) if tm else float("nan")
        # compute and saturation over every trial's updates (failed solves counted in failed trials too)
        row.update(compute_metrics([r for r in rs if r.ok]))
        row["failed_solves"] = compute_metrics(rs)["failed_solves"]
        return row


def run_study(config: StudyConfig = StudyConfig(), progress: bool = True) -> StudyResult:
    """Run every trial (serially); failed trials are recorded, the others still run."""
    config.validate()
    jobs = list(config.scenarios())
    it = jobs
    if progress:
        from tqdm import tqdm

        it = tqdm(jobs, desc="reproduce", unit="trial")
    t0 = time.perf_counter()
    results: dict = {"paper": {}, "ahead": {}}
    for case, tr, ctrl, i, sc in it:
        results[case].setdefault((tr, ctrl), []).append(_run_trial(sc))
    return StudyResult(config, results["paper"], time.perf_counter() - t0, results["ahead"])


def _run_trial(sc: Scenario) -> Result:
    """``sc.run()``; any exception it raises gives a failed Result (time unknown), so that one bad trial
    does not stop the study.

    ``simulate`` itself reports the failures inside the run with their time (``loop.TRIAL_ERRORS``); this
    catches what is raised outside them: set-up, the trajectory pre-check, or an unexpected exception type.
    """
    try:
        return sc.run()
    except Exception as exc:  # noqa: BLE001 -- recorded with its type in trials.csv / summary.md
        empty = np.zeros((0,))
        return Result(t=empty, x=np.zeros((6, 0)), x_hat=np.zeros((6, 0)), ref=np.zeros((11, 0)),
                      tail=np.zeros((2, 0)), u=np.zeros((2, 0)), v=np.zeros((2, 0)), saturated=np.zeros(0, bool),
                      ctrl_state=np.zeros((0, 0)), t_fine=empty, x_fine=np.zeros((6, 0)), ref_fine=np.zeros((2, 0)),
                      status="failed", fail_time=None, fail_cause=f"{type(exc).__name__}: {exc}",
                      config={"title": sc.title, "seed": sc.seed})


def _csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    if rows:
        w = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    return buf.getvalue()


def _fmt(mean: float, std: float, unit: str = "", scale: float = 1.0) -> str:
    if not math.isfinite(mean):
        return "n/a"
    return f"{mean * scale:.3g} ± {std * scale:.2g}{unit}"


def _case_table(study: StudyResult, case: str) -> list[str]:
    c = study.config
    lines = [
        f"| trajectory | controller | ok/trials | final error (cm) | RMS error (cm) | max error (cm) | "
        f"t to converge, {c.band * 100:g} cm (s) | converged | t to converge, {c.band2 * 100:g} cm (s) | converged |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in study.summary():
        if r["case"] != case:
            continue
        lines.append(
            f"| {r['trajectory']} | {r['controller']} | {r['ok']}/{r['trials']} | "
            f"{_fmt(r['final_error_mean'], r['final_error_std'], '', 100)} | "
            f"{_fmt(r['rms_error_mean'], r['rms_error_std'], '', 100)} | "
            f"{_fmt(r['max_error_mean'], r['max_error_std'], '', 100)} | "
            f"{_fmt(r['t_converge_mean'], r['t_converge_std'])} | {r['converged']}/{r['ok']} | "
            f"{_fmt(r['t_converge2_mean'], r['t_converge2_std'])} | {r['converged2']}/{r['ok']} |"
        )
    return lines


def _ahead_table(study: StudyResult) -> list[str]:
    c = study.config
    rho_min = float(G.DEFAULT_GOVERNOR[0])
    lines = [
        f"| trajectory | controller | ok/trials | final error (cm) | t to converge, {c.band * 100:g} cm (s) | converged | "
        f"last time away > {c.band * 100:g} cm, max (s) | last saturated update, max (s) | updates with rho < {rho_min:g} | "
        "updates governed |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in study.summary():
        if r["case"] != "ahead":
            continue
        lines.append(
            f"| {r['trajectory']} | {r['controller']} | {r['ok']}/{r['trials']} | "
            f"{_fmt(r['final_error_mean'], r['final_error_std'], '', 100)} | "
            f"{_fmt(r['t_converge_mean'], r['t_converge_std'])} | {r['converged']}/{r['ok']} | "
            f"{r['last_away_max']:.0f} | {r['last_saturated_max']:.0f} | "
            f"{100 * r['eta_small_share']:.1f} % | {100 * r['governed_share']:.1f} % |"
        )
    return lines


def _ms(v: float) -> str:
    """A time in ms with a precision that suits it (µs below 1 ms)."""
    if not math.isfinite(v):
        return "—"
    return f"{v * 1e3:.1f} µs" if v < 1 else f"{v:.2f} ms"


def _compute_table(study: StudyResult) -> list[str]:
    """Per (trajectory, controller) of the paper's case: saturated updates, failed solves, wall time per step."""
    lines = ["| trajectory | controller | saturated updates | failed solves | step, median | step, p99 | step, max | "
             "solver call, median | solver call, p99 | solver call, max |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in study.summary():
        if r["case"] != "paper":
            continue
        fs = r["failed_solves"]
        lines.append(
            f"| {r['trajectory']} | {r['controller']} | {100 * r['saturated_share']:.1f} % | "
            f"{'—' if not math.isfinite(fs) else f'{fs:.0f}'} | {_ms(r['step_ms_median'])} | {_ms(r['step_ms_p99'])} | "
            f"{_ms(r['step_ms_max'])} | {_ms(r['solve_ms_median'])} | {_ms(r['solve_ms_p99'])} | {_ms(r['solve_ms_max'])} |")
    return lines


def claim_verdicts(study: StudyResult) -> list[dict]:
    """The paper's claim ("smaller position error ... and faster convergence" than PI, Sec. IV) checked for every
    backstepping controller against every PI structure of the study, per path: final and RMS error smaller
    (means over the successful trials) and converging within the band in more trials, or as many and faster."""
    rows = {(r["trajectory"], r["controller"]): r for r in study.summary() if r["case"] == "paper"}
    out = []
    for tr in study.config.trajectories:
        for bs in (c for c in study.config.controllers if c.startswith("backstepping")):
            for pi in (c for c in study.config.controllers if c in PI_LABELS):
                b, q = rows.get((tr, bs)), rows.get((tr, pi))
                if b is None or q is None or not b["ok"] or not q["ok"]:
                    continue
                smaller = b["final_error_mean"] < q["final_error_mean"] and b["rms_error_mean"] < q["rms_error_mean"]
                nb, nq = b["converged"] / b["ok"], q["converged"] / q["ok"]
                faster = nb > nq or (nb == nq and nb > 0 and b["t_converge_mean"] < q["t_converge_mean"])
                out.append({"trajectory": tr, "backstepping": bs, "pi": pi, "smaller_error": smaller,
                            "faster": faster, "holds": smaller and faster})
    return out


def summary_markdown(study: StudyResult) -> str:
    c = study.config
    lines = [
        f"# Reproduction study: {c.n_trials} trials per case, {c.plant} plant, {c.duration:g} s, "
        f"bands {c.band * 100:g} cm and {c.band2 * 100:g} cm",
        "",
        *_case_table(study, "paper"),
    ]
    verdicts = claim_verdicts(study)
    if verdicts:
        lines += ["", "Claim verdict (Sec. IV: backstepping gives a smaller error and converges faster than PI), "
                  "for each PI structure:", ""]
        for v in verdicts:
            what = "holds" if v["holds"] else "does not hold"
            detail = [] if v["holds"] else [w for w, ok in (("error not smaller", v["smaller_error"]),
                                                            ("not faster", v["faster"])) if not ok]
            lines.append(f"- {v['trajectory']}: {v['backstepping']} vs {v['pi']}: {what}"
                         + (f" ({', '.join(detail)})" if detail else ""))
    lines += ["", "Saturation and compute per controller update (wall time of the Python controller step on this "
              "machine, over the updates of the successful trials; solver call: the NMPC's solver alone; failed "
              "solves: updates that fell back to the shifted previous plan):", "", *_compute_table(study)]
    if study.ahead:
        ai = c.ahead_initial
        lines += ["", f"## Starts ahead of the reference: {c.ahead_trials} trials, along "
                  f"{ai.get('along_min', 0):g}..{ai.get('along_max', 0):g} m, lateral ±{ai.get('lateral', 0):g} m, "
                  f"heading ±{ai.get('heading_deg', 0):g}°", "", *_ahead_table(study)]
    fails = [r for r in study.rows() if r["status"] != "ok"]
    if fails:
        lines += ["", "Failed trials:", ""]
        lines += [f"- {r['case']}: {r['trajectory']}/{r['controller']} trial {r['trial']} (seed {r['seed']}): "
                  f"{r['fail_cause']} " + (f"at t = {r['fail_time']:.1f} s" if r["fail_time"] is not None else "(time unknown)")
                  for r in fails]
    lines += ["", f"Mean ± std over the successful trials (failed trials, if any, are listed above and left out). "
              f"Final error: mean over the last 10 s. t to converge: first time after which |C - P_r| stays "
              f"below the band ({c.band * 100:g} cm, {c.band2 * 100:g} cm) until the end (mean over the trials "
              f"that converged). rho = eta / eta(u_r = 0): eta (eq. 43) vanishes at rho = 0. Wall time "
              f"{study.wall_time:.1f} s."]
    return "\n".join(lines) + "\n"


def _error_matrix(rs: list[Result]) -> tuple[np.ndarray, np.ndarray]:
    """Common fine time grid and the error of each successful trial (rows); failed trials are left out.

    The successful trials of one case share plant, hold and duration, hence the fine grid; the grid is cut
    to the shortest one should they differ.
    """
    ok = [r for r in rs if r.ok]
    if not ok:
        return np.zeros(0), np.zeros((0, 0))
    n = min(r.t_fine.size for r in ok)
    t = ok[0].t_fine[:n]
    E = np.array([r.position_error()[:n] for r in ok])
    if not np.all(np.isfinite(E)):
        raise ValueError("non-finite position error in a successful trial")
    return t, E


def _error_figure(plt, results: dict, tr: str, ctrls: list[str], band: float, n_trials: int, title: str):
    """Mean +- std of |C - P_r| (cm) over the successful trials of each controller."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for ctrl in ctrls:
        rs = results[(tr, ctrl)]
        t, E = _error_matrix(rs)
        n_ok = E.shape[0]
        if n_ok == 0:
            ax.plot([], [], color=COLORS.get(ctrl), label=f"{ctrl}: all {len(rs)} trials failed")
            continue
        mu, sd = E.mean(axis=0), E.std(axis=0)
        failed = f", {len(rs) - n_ok} failed left out" if n_ok < len(rs) else ""
        ax.plot(t, mu * 100, color=COLORS.get(ctrl), label=f"{ctrl} mean ({n_ok} ok trials{failed})")
        ax.fill_between(t, (mu - sd) * 100, (mu + sd) * 100, color=COLORS.get(ctrl), alpha=0.2, label=f"{ctrl} ± STD")
    ax.axhline(band * 100, color="gray", ls=":", lw=1, label="convergence band")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("|position error| (cm)")
    ax.set_title(f"{tr}: {title}, mean ± std over the successful trials (of {n_trials})")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def _figures(study: StudyResult, out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    c = study.config
    for tr in c.trajectories:
        names = FIG_NAMES.get(tr, (f"fig_{tr}_trajectories.png", f"fig_{tr}_error.png", f"fig_{tr}_ahead_error.png"))
        ctrls = [k for k in c.controllers if (tr, k) in study.results]
        ncol = min(2, len(ctrls))
        nrow = -(-len(ctrls) // ncol)
        fig, axes = plt.subplots(nrow, ncol, figsize=(6 * ncol, 5 * nrow), squeeze=False)
        for ax in axes.flat[len(ctrls):]:
            ax.set_visible(False)
        for ax, ctrl in zip(axes.flat, ctrls):
            rs = study.results[(tr, ctrl)]
            ref = max(rs, key=lambda r: r.t_fine.size)
            ax.plot(ref.ref_fine[0], ref.ref_fine[1], "k--", lw=1.5, label="reference")
            for r in rs:
                ax.plot(r.x_fine[0], r.x_fine[1], lw=0.8, color=COLORS.get(ctrl), alpha=0.8 if r.ok else 0.3,
                        ls="-" if r.ok else ":")
                if r.x.shape[1]:
                    ax.plot(r.x[0, 0], r.x[1, 0], "D", color="tab:purple", ms=5)
            if ref.ref.shape[1]:
                ax.plot(ref.ref[0, 0], ref.ref[4, 0], "o", color="g", ms=9, label="path start")
            ok = sum(r.ok for r in rs)
            ax.set_title(f"{tr}: {ctrl} ({ok}/{len(rs)} ok" + (", failed dotted)" if ok < len(rs) else ")"))
            ax.set_xlabel("X (m)")
            ax.set_ylabel("Y (m)")
            ax.set_aspect("equal", adjustable="datalim")
            ax.legend(fontsize=8, loc="best")
        fig.tight_layout()
        written.append(atomic.save_figure(out / names[0], fig, dpi=120))
        plt.close(fig)
        fig = _error_figure(plt, study.results, tr, ctrls, c.band, c.n_trials, "position error")
        written.append(atomic.save_figure(out / names[1], fig, dpi=120))
        plt.close(fig)
        ahead = [k for k in c.ahead_controllers if (tr, k) in study.ahead]
        if ahead:
            fig = _error_figure(plt, study.ahead, tr, ahead, c.band, c.ahead_trials, "starts ahead, position error")
            written.append(atomic.save_figure(out / names[2], fig, dpi=120))
            plt.close(fig)
    return written


def write_outputs(study: StudyResult, out_dir: str | Path, figures: bool = True) -> list[Path]:
    """Write every output file atomically into ``out_dir``; returns the paths written."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = [
        atomic.write_text(out / "summary.csv", _csv(study.summary())),
        atomic.write_text(out / "summary.md", summary_markdown(study)),
        atomic.write_text(out / "trials.csv", _csv(study.rows())),
    ]
    arrays = {}
    for case, results in study.cases():
        for (tr, ctrl), rs in results.items():
            for i, r in enumerate(rs):
                arrays.update(r.arrays(prefix=("" if case == "paper" else f"{case}/") + f"{tr}/{ctrl}/{i}/"))
    written.append(atomic.save_npz(out / "timeseries.npz", **arrays))
    first = next(iter(study.results.values()))[0].config if study.results else {}
    every = [(case, key, rs) for case, results in study.cases() for key, rs in results.items()]
    cfg = {"study": dataclasses.asdict(study.config), "params_used": first.get("params_used"),
           "gains_used": {ctrl: rs[0].config.get("gains_used") for _case, (_tr, ctrl), rs in every},
           "hold_period": first.get("hold_period"), "estimator": first.get("estimator_used"),
           "x0": {("" if case == "paper" else f"{case}/") + f"{tr}/{ctrl}": [r.config.get("x0_used") for r in rs]
                  for case, (tr, ctrl), rs in every},
           "wall_time_s": study.wall_time}
    written.append(atomic.write_text(out / "config.json", json.dumps(cfg, indent=2, default=float) + "\n"))
    if figures:
        written += _figures(study, out)
    return written
