"""The paper's study (Sec. IV, Figs. 2-5): line and circle x backstepping and PI x N seeded trials.

Trial i of every (trajectory, controller) pair starts from the same ``random_initial_condition(traj,
seed + i)`` (paired comparison). All trials run on the resolved model by default. Outputs, written
atomically into one folder (``write_outputs``):

* ``fig2_line_trajectories.png``, ``fig3_circle_trajectories.png``: paths, start diamonds, path start circle;
* ``fig4_line_error.png``, ``fig5_circle_error.png``: mean +- std of |C - P_r| over the trials vs time;
* ``summary.csv`` / ``summary.md``: per trajectory and controller, final error, RMS error, time to converge
  within ``band`` (mean +- std over the successful trials) and the failures;
* ``trials.csv``: the same per trial (status, failure time and cause);
* ``timeseries.npz``: every trial's time series (keys ``<traj>/<controller>/<trial>/<series>``);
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

from . import atomic
from .result import Result
from .scenario import InitialConditionSpec, Scenario

# Study case label -> (Scenario.controller, gain overrides). "pi_tail" is a sensitivity check of the PI
# structure (channels drive the tail parameters directly, LOS path guidance), not part of the paper's study.
CONTROLLER_PRESETS: dict[str, tuple[str, dict]] = {
    "backstepping": ("backstepping", {}),
    "pi": ("pi", {}),
    "pi_tail": ("pi", {"outputs": "tail", "guidance": "path", "lookahead": 0.2}),
}

FIG_NAMES = {"line": ("fig2_line_trajectories.png", "fig4_line_error.png"),
             "circle": ("fig3_circle_trajectories.png", "fig5_circle_error.png")}


@dataclass
class StudyConfig:
    """Configuration of the reproduction study (all of it is written to config.json)."""

    trajectories: tuple[str, ...] = ("line", "circle")
    controllers: tuple[str, ...] = ("backstepping", "pi", "pi_tail")  # labels of CONTROLLER_PRESETS
    n_trials: int = 10
    seed: int = 2019
    duration: float = 150.0
    plant: str = "resolved"
    t_s: float = 0.66
    band: float = 0.05  # m, convergence band of the position error
    initial: dict = field(default_factory=lambda: dataclasses.asdict(InitialConditionSpec()))
    params: dict = field(default_factory=dict)
    gains: dict = field(default_factory=dict)  # {"backstepping": {...}, "pi": {...}}

    def validate(self) -> None:
        if not isinstance(self.n_trials, int) or self.n_trials < 1:
            raise ValueError(f"n_trials must be a positive integer, got {self.n_trials!r}")
        if not (math.isfinite(self.band) and self.band > 0):
            raise ValueError(f"band must be a positive distance in m, got {self.band!r}")
        unknown = sorted(set(self.controllers) - set(CONTROLLER_PRESETS))
        if unknown:
            raise ValueError(f"unknown study controller(s) {unknown}; expected some of {sorted(CONTROLLER_PRESETS)}")
        unknown = sorted(set(self.gains) - set(self.controllers))
        if unknown:
            raise ValueError(f"gains given for controller(s) not in the study: {unknown}")

    def scenarios(self):
        """(trajectory, controller, trial, Scenario) for every trial."""
        for tr in self.trajectories:
            for ctrl in self.controllers:
                kind, preset = CONTROLLER_PRESETS[ctrl]
                for i in range(self.n_trials):
                    yield tr, ctrl, i, Scenario(
                        trajectory=tr, controller=kind, plant=self.plant,
                        gains={**preset, **self.gains.get(ctrl, {})},
                        params=dict(self.params), seed=self.seed + i, duration=self.duration, t_s=self.t_s,
                        initial=dict(self.initial), title=f"{ctrl} / {tr} / trial {i}",
                    )


@dataclass
class StudyResult:
    config: StudyConfig
    results: dict  # (traj, ctrl) -> list[Result]
    wall_time: float

    def rows(self) -> list[dict]:
        """Per-trial metrics."""
        out = []
        for (tr, ctrl), rs in self.results.items():
            for i, r in enumerate(rs):
                m = r.metrics(band=self.config.band)
                out.append({"trajectory": tr, "controller": ctrl, "trial": i, "seed": self.config.seed + i,
                            "status": r.status, "fail_time": r.fail_time, "fail_cause": r.fail_cause or "", **m})
        return out

    def summary(self) -> list[dict]:
        """Per (trajectory, controller): mean +- std of the metrics over the successful trials."""
        out = []
        for (tr, ctrl), rs in self.results.items():
            ms = [r.metrics(band=self.config.band) for r in rs if r.ok]
            row = {"trajectory": tr, "controller": ctrl, "trials": len(rs), "ok": len(ms), "failed": len(rs) - len(ms)}
            for key in ("final_error", "rms_error", "max_error"):
                vals = np.array([m[key] for m in ms]) if ms else np.array([np.nan])
                row[f"{key}_mean"], row[f"{key}_std"] = float(np.mean(vals)), float(np.std(vals))
            tc = np.array([m["t_converge"] for m in ms]) if ms else np.array([np.nan])
            conv = tc[np.isfinite(tc)]
            row["converged"] = int(conv.size)
            row["t_converge_mean"] = float(np.mean(conv)) if conv.size else float("nan")
            row["t_converge_std"] = float(np.std(conv)) if conv.size else float("nan")
            out.append(row)
        return out


def run_study(config: StudyConfig = StudyConfig(), progress: bool = True) -> StudyResult:
    """Run every trial (serially); failed trials are recorded, the others still run."""
    config.validate()
    jobs = list(config.scenarios())
    it = jobs
    if progress:
        from tqdm import tqdm

        it = tqdm(jobs, desc="reproduce", unit="trial")
    t0 = time.perf_counter()
    results: dict = {}
    for tr, ctrl, i, sc in it:
        results.setdefault((tr, ctrl), []).append(sc.run())
    return StudyResult(config, results, time.perf_counter() - t0)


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


def summary_markdown(study: StudyResult) -> str:
    c = study.config
    lines = [
        f"# Reproduction study: {c.n_trials} trials per case, {c.plant} plant, {c.duration:g} s, band {c.band * 100:g} cm",
        "",
        "| trajectory | controller | ok/trials | final error (cm) | RMS error (cm) | max error (cm) | t to converge (s) | converged |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for r in study.summary():
        lines.append(
            f"| {r['trajectory']} | {r['controller']} | {r['ok']}/{r['trials']} | "
            f"{_fmt(r['final_error_mean'], r['final_error_std'], '', 100)} | "
            f"{_fmt(r['rms_error_mean'], r['rms_error_std'], '', 100)} | "
            f"{_fmt(r['max_error_mean'], r['max_error_std'], '', 100)} | "
            f"{_fmt(r['t_converge_mean'], r['t_converge_std'])} | {r['converged']}/{r['ok']} |"
        )
    fails = [r for r in study.rows() if r["status"] != "ok"]
    if fails:
        lines += ["", "Failed trials:", ""]
        lines += [f"- {r['trajectory']}/{r['controller']} trial {r['trial']} (seed {r['seed']}): "
                  f"{r['fail_cause']} at t = {r['fail_time']:.1f} s" for r in fails]
    lines += ["", f"Final error: mean over the last 10 s. t to converge: first time after which |C - P_r| stays "
              f"below {c.band * 100:g} cm (mean over the trials that converged). Wall time {study.wall_time:.1f} s."]
    return "\n".join(lines) + "\n"


def _error_matrix(rs: list[Result]) -> tuple[np.ndarray, np.ndarray]:
    """Common fine time grid and per-trial error (NaN after a failure)."""
    t = max((r.t_fine for r in rs), key=len)
    E = np.full((len(rs), t.size), np.nan)
    for i, r in enumerate(rs):
        e = r.position_error()
        n = min(e.size, t.size)
        E[i, :n] = e[:n]
    return t, E


def _figures(study: StudyResult, out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    colors = {"backstepping": "tab:blue", "pi": "tab:red", "pi_tail": "tab:orange"}
    for tr in study.config.trajectories:
        names = FIG_NAMES.get(tr, (f"fig_{tr}_trajectories.png", f"fig_{tr}_error.png"))
        ctrls = [c for c in study.config.controllers if (tr, c) in study.results]
        fig, axes = plt.subplots(1, len(ctrls), figsize=(6 * len(ctrls), 5), squeeze=False)
        for ax, ctrl in zip(axes[0], ctrls):
            rs = study.results[(tr, ctrl)]
            ref = rs[0]
            ax.plot(ref.ref_fine[0], ref.ref_fine[1], "k--", lw=1.5, label="reference")
            for r in rs:
                ax.plot(r.x_fine[0], r.x_fine[1], lw=0.8, color=colors.get(ctrl), alpha=0.8 if r.ok else 0.3)
                ax.plot(r.x[0, 0], r.x[1, 0], "D", color="tab:purple", ms=5)
            ax.plot(ref.ref[0, 0], ref.ref[4, 0], "o", color="g", ms=9, label="path start")
            ok = sum(r.ok for r in rs)
            ax.set_title(f"{tr}: {ctrl} ({ok}/{len(rs)} ok)")
            ax.set_xlabel("X (m)")
            ax.set_ylabel("Y (m)")
            ax.set_aspect("equal", adjustable="datalim")
            ax.legend(fontsize=8, loc="best")
        fig.tight_layout()
        written.append(atomic.save_figure(out / names[0], fig, dpi=120))
        plt.close(fig)

        fig, ax = plt.subplots(figsize=(8, 4.5))
        for ctrl in ctrls:
            t, E = _error_matrix(study.results[(tr, ctrl)])
            with np.errstate(all="ignore"):
                import warnings

                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)
                    mu, sd = np.nanmean(E, axis=0), np.nanstd(E, axis=0)
            ax.plot(t, mu * 100, color=colors.get(ctrl), label=f"{ctrl} mean")
            ax.fill_between(t, (mu - sd) * 100, (mu + sd) * 100, color=colors.get(ctrl), alpha=0.2,
                            label=f"{ctrl} ± STD")
        ax.axhline(study.config.band * 100, color="gray", ls=":", lw=1, label="convergence band")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("|position error| (cm)")
        ax.set_title(f"{tr}: position error, mean ± std over {study.config.n_trials} trials")
        ax.legend(fontsize=8)
        fig.tight_layout()
        written.append(atomic.save_figure(out / names[1], fig, dpi=120))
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
    for (tr, ctrl), rs in study.results.items():
        for i, r in enumerate(rs):
            arrays.update(r.arrays(prefix=f"{tr}/{ctrl}/{i}/"))
    written.append(atomic.save_npz(out / "timeseries.npz", **arrays))
    first = next(iter(study.results.values()))[0].config if study.results else {}
    cfg = {"study": dataclasses.asdict(study.config), "params_used": first.get("params_used"),
           "gains_used": {ctrl: rs[0].config.get("gains_used") for (tr, ctrl), rs in study.results.items()},
           "hold_period": first.get("hold_period"), "estimator": first.get("estimator_used"),
           "x0": {f"{tr}/{ctrl}": [r.config.get("x0_used") for r in rs] for (tr, ctrl), rs in study.results.items()},
           "wall_time_s": study.wall_time}
    written.append(atomic.write_text(out / "config.json", json.dumps(cfg, indent=2, default=float) + "\n"))
    if figures:
        written += _figures(study, out)
    return written
