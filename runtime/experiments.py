"""The paper's study (Sec. IV, Figs. 2-5): line and circle x {the paper's law, the integral variant, PI, PI on
the tail} x N seeded trials, and a second case of starts ahead of the reference at any heading.

Trial i of every (trajectory, controller) pair starts from the same ``random_initial_condition(traj,
seed + i)`` (paired comparison). All trials run on the resolved model by default. The "ahead" case
(``ahead_*`` settings) starts 0-0.4 m ahead of the path start at any heading, where eta (eq. 43) vanishes
inside the operating range, with and without the desired-surge governor. Outputs, written atomically into one
folder (``write_outputs``):

* ``fig2_line_trajectories.png``, ``fig3_circle_trajectories.png``: paths, start diamonds, path start circle
  (equal aspect, the same limits for every controller);
* ``fig4_line_error.png``, ``fig5_circle_error.png``: mean +- std of |C - P_r| (cm) vs time over the successful
  trials (failed trials are left out, as in the summary; the legend gives the count), both bands drawn;
* ``fig8_line_inputs.png``, ``fig9_circle_inputs.png``: the control inputs alpha_0, alpha_a (deg) of every trial
  against time with the tail limits, and the share of trials saturated at each update, per controller;
* ``fig6_line_ahead_error.png``, ``fig7_circle_ahead_error.png``: the same for the starts ahead;
* ``summary.csv`` / ``summary.md``: (units: position errors in cm, times in s, named in every column header)
  per case, trajectory and controller, final error, RMS error, time to converge within ``band`` and within
  ``band2`` (mean +- std over the successful trials) and the failures; the
  claim verdict for each PI structure; for the starts ahead the last time away from the path and saturated
  and the share of updates with a small eta margin;
* ``trials.csv``: the same per trial (status, failure time and cause); both CSVs hold results only, the same in
  every run with the same configuration;
* ``compute.csv``: per case, trajectory and controller the wall time per controller step and per solver call
  (ms: median, p99, max over the successful trials' updates; a measurement of this machine, also in summary.md);
* ``timeseries.npz``: every trial's time series in SI (keys ``[ahead/]<traj>/<controller>/<trial>/<series>``), with
  ``rows/<series>``, ``units/<series>`` and ``about/<series>`` (result.SERIES);
* ``config.json``: the exact study configuration, parameters and gains used, and the provenance (package
  version, git commit in a checkout, library versions, command line, platform, backend).

The study is written into a temporary sibling folder that replaces ``out_dir`` only when complete, so an
interrupted or killed run leaves the previous study (or nothing), never a mix of two; stale temporaries of
killed runs are removed (and a study lost between the two renames of the swap restored) by the next run.
"""

from __future__ import annotations

import csv
import dataclasses
import functools
import glob
import io
import json
import math
import os
import shutil
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from robofish import generated as G

from . import atomic
from . import trajectories as trj
from .result import Result, series_labels
from .scenario import CONTROLLER_PRESETS, InitialConditionSpec, Scenario

COLORS = {"backstepping": "tab:blue", "backstepping_integral": "tab:green", "pi": "tab:red", "pi_tail": "tab:orange",
          "backstepping_governed": "tab:cyan", "backstepping_integral_ungoverned": "tab:olive", "nmpc": "teal",
          "nmpc_ipopt": "tab:brown", "nmpc_fatrop": "tab:pink", "nmpc_sqp": "tab:gray", "nmpc_no_observer": "goldenrod",
          "nmpc_c": "black"}
PI_LABELS = ("pi", "pi_tail")

MAX_TRIALS = 100_000
STUDY_MARKER = ".robofish-study"  # in every study folder: marks it as one write_outputs may replace


def _is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


FIG_NAMES = {"line": ("fig2_line_trajectories.png", "fig4_line_error.png", "fig6_line_ahead_error.png",
                      "fig8_line_inputs.png"),
             "circle": ("fig3_circle_trajectories.png", "fig5_circle_error.png", "fig7_circle_ahead_error.png",
                        "fig9_circle_inputs.png")}


@dataclass
class StudyConfig:
    """Configuration of the reproduction study (all of it is written to config.json)."""

    trajectories: tuple[str, ...] = ("line", "circle")
    # CONTROLLER_PRESETS labels
    controllers: tuple[str, ...] = ("backstepping", "backstepping_integral", "pi", "pi_tail", "nmpc")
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
        """Raise ValueError naming the first invalid setting. Beyond the study's own keys, the first trial of
        every (case, trajectory, controller) is built (``Scenario.build``: the checks of ``robofish simulate``,
        incl. the run budget) without running; the other trials differ only in the seed."""
        for key in ("trajectories", "controllers", "ahead_controllers"):
            val = getattr(self, key)
            if isinstance(val, str) or not isinstance(val, (list, tuple)) or not all(isinstance(v, str) for v in val) \
                    or (not val and key != "ahead_controllers"):
                raise ValueError(f"{key} must be a {'non-empty ' if key != 'ahead_controllers' else ''}list of names, "
                                 f"got {val!r}")
            if len(set(val)) != len(val):
                raise ValueError(f"{key} lists a name twice: {list(val)}")
        if not _is_int(self.n_trials) or not 1 <= self.n_trials <= MAX_TRIALS:
            raise ValueError(f"n_trials must be an integer in [1, {MAX_TRIALS}], got {self.n_trials!r}")
        if not _is_int(self.ahead_trials) or not 0 <= self.ahead_trials <= MAX_TRIALS:
            raise ValueError(f"ahead_trials must be an integer in [0, {MAX_TRIALS}], got {self.ahead_trials!r}")
        if not _is_int(self.seed) or self.seed < 0:
            raise ValueError(f"seed must be a non-negative integer, got {self.seed!r}")
        for name, unit in (("duration", "s"), ("t_s", "s"), ("band", "m"), ("band2", "m")):
            val = getattr(self, name)
            if not (isinstance(val, (int, float)) and not isinstance(val, bool) and math.isfinite(val) and val > 0):
                raise ValueError(f"{name} must be a positive finite number ({unit}), got {val!r}")
        if not isinstance(self.plant, str):
            raise ValueError(f"plant must be a name, got {self.plant!r}")
        for name in ("initial", "ahead_initial", "params", "gains"):
            if not isinstance(getattr(self, name), dict):
                raise ValueError(f"{name} must be a table, got {getattr(self, name)!r}")
        for key in ("controllers", "ahead_controllers"):
            unknown = sorted(set(getattr(self, key)) - set(CONTROLLER_PRESETS))
            if unknown:
                raise ValueError(f"{key}: unknown study controller(s) {unknown}; expected some of "
                                 f"{sorted(CONTROLLER_PRESETS)}")
        unknown = sorted(set(self.trajectories) - set(trj.BUILTIN))
        if unknown:
            raise ValueError(f"trajectories: unknown trajectory name(s) {unknown}; expected some of "
                             f"{sorted(trj.BUILTIN)}")
        unknown = sorted(set(self.gains) - set(self.controllers) - set(self.ahead_controllers))
        if unknown:
            raise ValueError(f"gains given for controller(s) not in the study's controllers {list(self.controllers)} "
                             f"or ahead_controllers {list(self.ahead_controllers)}: {unknown}")
        for ctrl, g in self.gains.items():
            if not isinstance(g, dict):
                raise ValueError(f"gains.{ctrl} must be a table of NAME = value, got {g!r}")
        for case, ctrls, n, _initial in self._cases():
            for tr in self.trajectories:
                for ctrl in ctrls if n else ():
                    try:
                        self.scenario(case, tr, ctrl, 0).build()
                    except ValueError as exc:
                        raise ValueError(f"study case {case} {tr}/{ctrl}: {exc}") from None
                    except Exception as exc:  # noqa: BLE001 -- e.g. a user trajectory raising in its pre-check
                        raise ValueError(f"study case {case} {tr}/{ctrl}: {type(exc).__name__}: {exc}") from None

    def _cases(self):
        return (("paper", self.controllers, self.n_trials, self.initial),
                ("ahead", self.ahead_controllers, self.ahead_trials, self.ahead_initial))

    def scenario(self, case: str, tr: str, ctrl: str, i: int) -> Scenario:
        """Trial ``i`` of case ``case`` ("paper" or "ahead"), trajectory ``tr``, study controller ``ctrl``."""
        kind, preset = CONTROLLER_PRESETS[ctrl]
        initial = self.initial if case == "paper" else self.ahead_initial
        return Scenario(
            trajectory=tr, controller=kind, plant=self.plant,
            gains={**preset, **self.gains.get(ctrl, {})},
            params=dict(self.params), seed=self.seed + i, duration=self.duration, t_s=self.t_s,
            initial=dict(initial), title=f"{ctrl} / {tr} / {case} trial {i}",
        )

    def scenarios(self):
        """(case, trajectory, controller, trial, Scenario) for every trial; case "paper" or "ahead"."""
        for case, ctrls, n, _initial in self._cases():
            for tr in self.trajectories:
                for ctrl in ctrls:
                    for i in range(n):
                        yield case, tr, ctrl, i, self.scenario(case, tr, ctrl, i)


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


# Wall-time metrics of compute_metrics: measurements of the machine, not results, so they go to compute.csv and
# summary.md only (summary.csv and trials.csv stay the same from run to run).
TIMING_KEYS = tuple(f"{k}_{s}" for k in ("step_ms", "solve_ms") for s in ("median", "p99", "max"))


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
        parts = [r.diagnostics[diag] for r in rs if diag in r.diagnostics]
        v = np.concatenate(parts) * 1e3 if parts else np.zeros(0)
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


def run_study(config: StudyConfig | None = None, progress: bool = True) -> StudyResult:
    """Run every trial (serially); failed trials are recorded, the others still run. ``config``: default
    ``StudyConfig()``, the paper's study."""
    config = StudyConfig() if config is None else config
    config.validate()
    jobs = list(config.scenarios())
    it = jobs
    if progress:
        from tqdm import tqdm

        it = tqdm(jobs, desc="reproduce", unit="trial")
    t0 = time.perf_counter()
    results: dict = {"paper": {}, "ahead": {}}
    for case, tr, ctrl, _i, sc in it:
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


def csv_column(key: str, band: float | None = None, band2: float | None = None) -> tuple[str, float]:
    """(header, factor) of a metric column: the unit in the name, position errors in cm, times in s, shares in
    %, the bands (m) named (e.g. ``final_error_mean_cm``, ``t_converge_5cm_mean_s``, ``converged_7cm``); the
    convergence columns need their band."""
    base, _, stat = key.rpartition("_") if key.endswith(("_mean", "_std", "_max")) else (key, "", "")
    stat = f"_{stat}" if stat else ""
    if base in ("final_error", "rms_error", "max_error"):
        return f"{base}{stat}_cm", 100.0
    if base in ("t_converge", "t_converge2", "converged", "converged2"):
        b = band2 if base.endswith("2") else band
        if b is None:
            raise ValueError(f"column {key!r} needs its convergence band")
        name = f"{base.rstrip('2')}_{b * 100:g}cm"
        return (f"{name}{stat}_s", 1.0) if base.startswith("t_") else (name, 1.0)
    if base in ("last_away", "last_saturated", "fail_time"):
        return f"{base}{stat}_s", 1.0
    if base in ("eta_small_share", "governed_share", "saturated_share"):
        return f"{base}{stat}_pct", 100.0
    return key, 1.0


def _csv(rows: list[dict], band: float | None = None, band2: float | None = None) -> str:
    """``rows`` as CSV with csv_column's headers and units (bands in m, for the convergence columns)."""
    buf = io.StringIO()
    if rows:
        cols = {k: csv_column(k, band, band2) for k in rows[0]}
        w = csv.writer(buf, lineterminator="\n")
        w.writerow([h for h, _ in cols.values()])
        for r in rows:
            w.writerow([f"{v * cols[k][1]:.6g}" if isinstance(v, float) else v for k, v in r.items()])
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
        f"| trajectory | controller | ok/trials | final error (cm) | t to converge, {c.band * 100:g} cm (s) | "
        f"converged | last time away > {c.band * 100:g} cm, max (s) | last saturated update, max (s) | "
        f"updates with rho < {rho_min:g} | updates governed |",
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
            f"{_ms(r['step_ms_max'])} | {_ms(r['solve_ms_median'])} | {_ms(r['solve_ms_p99'])} | "
            f"{_ms(r['solve_ms_max'])} |")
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
                  f"{r['fail_cause']} "
                  + (f"at t = {r['fail_time']:.1f} s" if r["fail_time"] is not None else "(time unknown)")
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


def _margins(fig, left: float, right: float, bottom: float, top: float, wspace: float = 0.0,
             hspace: float = 0.0) -> None:
    """Fixed margins and gaps between the panels of ``fig``'s grid, in inches (``subplots_adjust``).

    The study's figures are regular grids whose labels have known sizes, so fixed margins give tight_layout's
    result without its extra layout pass (a full text layout of every tick label: about 40 % of the figures'
    CPU time, ``make bench-runtime``)."""
    w, h = fig.get_size_inches()
    nrow, ncol = fig.axes[0].get_subplotspec().get_gridspec().get_geometry()
    aw = (w - left - right - (ncol - 1) * wspace) / ncol
    ah = (h - bottom - top - (nrow - 1) * hspace) / nrow
    fig.subplots_adjust(left=left / w, right=1 - right / w, bottom=bottom / h, top=1 - top / h,
                        wspace=wspace / aw, hspace=hspace / ah)


def _error_figure(results: dict, tr: str, ctrls: list[str], bands: tuple[float, ...], n_trials: int, title: str):
    """Mean +- std of |C - P_r| (cm) over the successful trials of each controller, with every band reported."""
    from matplotlib.figure import Figure  # no pyplot: figures of studies in parallel threads do not share state

    from .figure_ticks import in_view_ticks

    fig = Figure(figsize=(8, 4.5))
    ax = fig.subplots()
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
        ax.fill_between(t, (mu - sd) * 100, (mu + sd) * 100, color=COLORS.get(ctrl), alpha=0.2, label=f"{ctrl} ± std")
    for band, ls in zip(bands, (":", "-.", "--")):
        ax.axhline(band * 100, color="gray", ls=ls, lw=1, label=f"{band * 100:g} cm band")
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("position error |C − Pᵣ| (cm)")
    ax.set_ylim(bottom=0)
    # y=1.0: the place matplotlib finds (x ticks below), without its search over every tick label's extent
    ax.set_title(f"{tr}: {title}, mean ± std over the successful trials (of {n_trials})", y=1.0)
    ax.legend(fontsize=7, loc="upper right", ncol=2, framealpha=0.85)  # the errors decay: the upper right is freest
    _margins(fig, left=0.75, right=0.15, bottom=0.55, top=0.4)
    in_view_ticks(fig, 5)
    return fig


def _bounds(runs: list[Result]) -> tuple[float, float, float, float]:
    """Common (x0, x1, y0, y1) in m of the paths and references of ``runs``, with a margin."""
    xs = [a for r in runs for a in (r.x_fine[0], r.ref_fine[0], r.x[0, :1]) if a.size]
    ys = [a for r in runs for a in (r.x_fine[1], r.ref_fine[1], r.x[1, :1]) if a.size]
    if not xs:
        return -1.0, 1.0, -1.0, 1.0
    x0, x1 = min(float(np.min(a)) for a in xs), max(float(np.max(a)) for a in xs)
    y0, y1 = min(float(np.min(a)) for a in ys), max(float(np.max(a)) for a in ys)
    m = max(0.05 * max(x1 - x0, y1 - y0), 0.03)
    return x0 - m, x1 + m, y0 - m, y1 + m


def _trajectory_figure(study: StudyResult, tr: str, ctrls: list[str]):
    """Paths of every trial per controller, equal aspect and the same limits in every panel; long, flat paths
    (the line) get one panel per row so that equal aspect stays readable. Symbols are Unicode, not mathtext
    (matplotlib's mathtext parser is not thread-safe; studies may be drawn in parallel threads)."""
    from matplotlib.figure import Figure

    from .figure_ticks import in_view_ticks

    runs = [r for k in ctrls for r in study.results[(tr, k)]]
    x0, x1, y0, y1 = _bounds(runs)
    wide = (x1 - x0) > 3 * (y1 - y0)
    ncol = 1 if wide or len(ctrls) == 1 else 2
    nrow = -(-len(ctrls) // ncol)
    w = 12.0 if ncol == 1 else 6.0
    h = max(1.2, 0.85 * w * (y1 - y0) / (x1 - x0)) + 1.0  # equal aspect (axes ~85 % of the width) + labels
    fig = Figure(figsize=(w * ncol, h * nrow))
    grid = fig.add_gridspec(nrow, ncol)  # only the panels drawn: an empty grid cell costs no Axes
    for i, ctrl in enumerate(ctrls):
        ax = fig.add_subplot(grid[i // ncol, i % ncol])
        rs = study.results[(tr, ctrl)]
        ref = max(rs, key=lambda r: r.t_fine.size)
        ax.plot(ref.ref_fine[0], ref.ref_fine[1], "k--", lw=1.5, label="reference Pᵣ")
        for i, r in enumerate(rs):
            ax.plot(r.x_fine[0], r.x_fine[1], lw=0.8, color=COLORS.get(ctrl), alpha=0.8 if r.ok else 0.3,
                    ls="-" if r.ok else ":", label="fish C (one line per trial)" if i == 0 else None)
        starts = np.array([r.x[:2, 0] for r in rs if r.x.shape[1]]).reshape(-1, 2)
        ax.plot(starts[:, 0], starts[:, 1], "D", color="tab:purple", ms=5, ls="none", label="start of a trial")
        if ref.ref.shape[1]:
            ax.plot(ref.ref[0, 0], ref.ref[4, 0], "o", color="g", ms=9, label="path start Pᵣ(0)")
        ok = sum(r.ok for r in rs)
        ax.set_title(f"{tr}: {ctrl} ({ok}/{len(rs)} ok" + (", failed dotted)" if ok < len(rs) else ")"), y=1.0)
        ax.set_xlabel("X (m)")
        ax.set_ylabel("Y (m)")
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal", adjustable="box")
        ax.legend(fontsize=7, loc="best", ncol=4 if wide else 1)
    _margins(fig, left=0.7, right=0.15, bottom=0.55, top=0.35, wspace=0.8, hspace=0.95)
    in_view_ticks(fig, 5, nbins_x="auto" if wide else 5)  # a long strip keeps its denser X ticks
    return fig


def _inputs_figure(study: StudyResult, tr: str, ctrls: list[str]):
    """The control inputs per controller (columns): alpha_0 and alpha_a (deg) of every trial against time, with
    the tail limits, and the share of trials saturated at each update (%)."""
    from matplotlib.cbook import pts_to_poststep
    from matplotlib.collections import LineCollection
    from matplotlib.figure import Figure

    from .actuation import TailLimits
    from .figure_ticks import in_view_ticks

    fig = Figure(figsize=(4.2 * len(ctrls), 8))
    axes = fig.subplots(3, len(ctrls), squeeze=False, sharex=True, sharey="row")
    for j, ctrl in enumerate(ctrls):
        rs = [r for r in study.results[(tr, ctrl)] if r.tail.shape[1]]
        lim = TailLimits(**(rs[0].config.get("limits") or {})) if rs else TailLimits()
        for row in (0, 1):  # one collection of post-steps per panel: the pixels of one step line per trial
            steps = [pts_to_poststep(r.t[: r.tail.shape[1]], np.degrees(r.tail[row])).T for r in rs]
            axes[row, j].add_collection(LineCollection(steps, lw=0.7, color=COLORS.get(ctrl), alpha=0.45,
                                                       capstyle="projecting", joinstyle="round"))
        for y in (lim.alpha0_min_deg, lim.alpha0_max_deg):
            axes[0, j].axhline(y, color="gray", ls="--", lw=0.8)
        axes[1, j].axhline(lim.alpha_a_max_deg, color="gray", ls="--", lw=0.8)
        n = min((r.saturated.size for r in rs), default=0)
        share = float(np.mean([np.mean(r.saturated) for r in rs])) if rs and n else float("nan")
        if n:
            S = np.array([r.saturated[:n] for r in rs], dtype=float)
            axes[2, j].step(rs[0].t[:n], 100 * S.mean(axis=0), where="post", color=COLORS.get(ctrl), lw=1)
        axes[0, j].set_title(f"{tr}: {ctrl} ({len(rs)} trials)\nsaturated in {100 * share:.0f} % of the updates",
                             fontsize=9, y=1.0)
        axes[2, j].set_xlabel("time t (s)")
    axes[0, 0].set_ylabel("tail bias α₀ (deg)")
    axes[1, 0].set_ylabel("tail amplitude αₐ (deg)")
    axes[2, 0].set_ylabel("trials saturated (%)")
    axes[2, 0].set_ylim(-5, 105)
    axes[0, 0].plot([], [], color="gray", ls="--", lw=0.8, label="tail limits")
    axes[0, 0].legend(fontsize=7, loc="lower right")
    _margins(fig, left=0.75, right=0.15, bottom=0.55, top=0.55, wspace=0.15, hspace=0.15)
    in_view_ticks(fig, 4)
    return fig


def _figure_specs(study: StudyResult) -> list[tuple[str, Callable[[], Any], int]]:
    """(file name, figure builder, dpi) of every study figure, in the order they are written."""
    specs: list[tuple[str, Callable[[], Any], int]] = []
    c = study.config
    for tr in c.trajectories:
        names = FIG_NAMES.get(tr, (f"fig_{tr}_trajectories.png", f"fig_{tr}_error.png", f"fig_{tr}_ahead_error.png",
                                   f"fig_{tr}_inputs.png"))
        ctrls = [k for k in c.controllers if (tr, k) in study.results]
        specs.append((names[0], functools.partial(_trajectory_figure, study, tr, ctrls), 120))
        specs.append((names[1], functools.partial(_error_figure, study.results, tr, ctrls, (c.band, c.band2),
                                                  c.n_trials, "position error"), 120))
        ahead = [k for k in c.ahead_controllers if (tr, k) in study.ahead]
        if ahead:
            specs.append((names[2], functools.partial(_error_figure, study.ahead, tr, ahead, (c.band, c.band2),
                                                      c.ahead_trials, "starts ahead, position error"), 120))
        specs.append((names[3], functools.partial(_inputs_figure, study, tr, ctrls), 110))
    return specs


def _figures(study: StudyResult, out: Path) -> list[Path]:
    """Draw and write the study's figures, one after the other (PNG from Agg's pixels: atomic.render_png).
    Encoding in a worker thread while the next figure is drawn was measured: 0.19 s less wall clock, 0.08 s
    more CPU for the 8 figures (make bench-runtime); not done."""
    return [atomic.write_png(out / name, atomic.render_png(build(), dpi)) for name, build, dpi in _figure_specs(study)]


def _replaceable(out: Path) -> bool:
    """An existing ``out`` may be replaced: empty, a study folder (marker), or only files a study writes."""
    if not out.is_dir():
        return False
    names = {p.name for p in out.iterdir()}
    known = {"summary.csv", "summary.md", "trials.csv", "compute.csv", "timeseries.npz", "config.json", STUDY_MARKER}
    return not names or STUDY_MARKER in names or all(n in known or n.startswith("fig") or n.startswith(".")
                                                     for n in names)


def check_output_dir(out_dir: str | os.PathLike) -> Path:
    """Raise ValueError unless the study can be written to ``out_dir`` (checked before a study runs): not a
    file, no file among its ancestors, a writable parent, and not a folder holding other files."""
    out = Path(out_dir).absolute()
    if out.exists() and not out.is_dir():
        raise ValueError(f"output folder {out} exists and is not a folder")
    if out.exists() and not _replaceable(out):
        raise ValueError(f"output folder {out} holds files that are not a robofish study; choose a new or empty folder")
    atomic.check_writable_dir(out.parent, f"output folder {out}")
    return out


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def clean_stale(out: Path) -> None:
    """Remove the temporaries that killed runs left beside ``out`` (``.NAME.tmp-PID-*``, ``.NAME.old-PID-*`` of
    processes no longer running); if ``out`` itself is missing, a stale ``.old`` (a complete earlier study,
    moved away by a swap that was killed halfway) is put back."""
    if not out.parent.is_dir():
        return
    for p in sorted(out.parent.glob(f".{glob.escape(out.name)}.*-*-*")):
        kind, _, rest = p.name[len(out.name) + 2:].partition("-")
        pid = rest.split("-", 1)[0]
        if kind not in ("tmp", "old") or not pid.isdigit() or int(pid) == os.getpid() or _alive(int(pid)):
            continue
        if kind == "old" and not out.exists():
            os.rename(p, out)
        else:
            shutil.rmtree(p, ignore_errors=True)


def _swap_in(tmp: Path, out: Path) -> None:
    """Replace ``out`` by the complete folder ``tmp`` (two renames; clean_stale repairs a kill in between)."""
    if out.exists():
        old = Path(tempfile.mkdtemp(prefix=f".{out.name}.old-{os.getpid()}-", dir=out.parent))
        os.rename(out, old)  # onto the empty folder just made: a unique name, taken atomically
        os.rename(tmp, out)
        shutil.rmtree(old, ignore_errors=True)
    else:
        os.rename(tmp, out)


def write_outputs(study: StudyResult, out_dir: str | Path, figures: bool = True,
                  command: list[str] | None = None) -> list[Path]:
    """Write every output file into ``out_dir``, atomically as a whole (see the module docstring); returns the
    paths written. ValueError (before writing) if ``out_dir`` cannot take a study (``check_output_dir``).
    ``command``: the command line recorded in config.json (default sys.argv)."""
    out = Path(out_dir).absolute()  # "." and "dir/" have a name and a parent
    clean_stale(out)
    check_output_dir(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.name}.tmp-{os.getpid()}-", dir=out.parent))
    try:
        os.chmod(tmp, 0o777 & ~atomic.umask())
        written = _write_files(study, tmp, figures, command)
        _swap_in(tmp, out)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return [Path(out_dir) / p.name for p in written]


def _results_only(rows: list[dict]) -> list[dict]:
    """``rows`` without the wall-time columns (TIMING_KEYS)."""
    return [{k: v for k, v in r.items() if k not in TIMING_KEYS} for r in rows]


def _write_files(study: StudyResult, out: Path, figures: bool, command: list[str] | None) -> list[Path]:
    from .provenance import provenance

    c = study.config
    written = [
        atomic.write_text(out / STUDY_MARKER, "robofish study output folder (replaced as a whole by the next run)\n"),
        atomic.write_text(out / "summary.csv", _csv(_results_only(study.summary()), c.band, c.band2)),
        atomic.write_text(out / "summary.md", summary_markdown(study)),
        atomic.write_text(out / "trials.csv", _csv(_results_only(study.rows()), c.band, c.band2)),
        atomic.write_text(out / "compute.csv",
                          _csv([{k: r[k] for k in ("case", "trajectory", "controller", *TIMING_KEYS)}
                                                     for r in study.summary()], c.band, c.band2)),
    ]
    arrays = series_labels()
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
           "wall_time_s": study.wall_time,
           "units": "SI (m, s, rad; tail limits in deg); summary.csv/trials.csv: the unit in each column name "
                    "(position errors in cm); timeseries.npz: rows/<series>, units/<series>",
           "provenance": provenance(command)}
    written.append(atomic.write_text(out / "config.json", json.dumps(cfg, indent=2, default=float) + "\n"))
    if figures:
        written += _figures(study, out)
    return written
