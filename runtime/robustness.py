"""The robustness study (``robofish robustness --out DIR``, ``make robustness``): every controller of the registry
on the line, the circle and the lemniscate, seeded trials, under one perturbation at a time of growing size.

Perturbations (``PERTURBATIONS``; the size unit in brackets; size 0 is the unperturbed loop):

* mismatch: each of Table I's parameters, and all of them at once (each off by +-size with a seeded random
  sign per trial), off by -30..+30 % from the controller's model (``perturbations.mismatch_params``; K_f and
  K_m, which the resolved plant does not contain, are mismatched on the controller's side);
* sensing, with the beat-mean estimator and with the EKF (runtime/ekf.py), both on the same pose sensor (8
  measurements per hold): position noise 1/3/10 mm, heading noise 1/3/5 deg, velocities from differentiated
  positions, one hold of measurement delay;
* current: a uniform current of 0.5/1/2 cm/s towards a seeded random direction per trial, constant or turning
  once per 100 s (slowly varying), in the resolved plant's kinematics;
* actuation: tail-beat frequency off by -10/+10 %, tail limits 0.9/0.7/0.5 x those the controller believes,
  one hold of actuation delay.

Trials run on the sweep engine (Dask, resumable Parquet rows in ``DIR/trials.parquet``). Outputs in ``DIR``:
``summary.md`` / ``summary.csv`` (a table per perturbation: final error, RMS error, convergence rate, diverged
share, mean +- std over the trials; the CSV's units in its headers, errors in cm, as the study's),
``verdict.md`` (per controller: what breaks it first, and at what size),
``fig_<perturbation>.png`` (final error against size per controller, mean and +-std band, and the diverged share).

A setting *fails* a controller on a path when more than ``fail_share`` of its trials diverge or the mean final
error of the others exceeds ``fail_error`` (10 cm, twice the study's band).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import atomic
from .scenario import resolve_controller
from .perturbations import TABLE_I, mismatch_params
from .scenario import Scenario

MISMATCH_SIZES = (-30.0, -20.0, -10.0, 10.0, 20.0, 30.0)
SENSOR_SAMPLES = 8  # pose measurements per hold of the sensing family (both estimators)
CURRENT_PERIOD = 100.0  # s, the slowly varying current turns once per period


@dataclass(frozen=True)
class PerturbationAxis:
    """One perturbation: its family, name, size unit and sizes (0, the unperturbed loop, is added)."""

    family: str
    name: str
    unit: str
    sizes: tuple[float, ...]
    label: str

    def magnitude(self, size: float) -> float:
        """How far ``size`` is from the unperturbed loop (a factor: 1 - size)."""
        return 1.0 - size if self.unit == "x" else abs(size)

    def overrides(self, size: float, seed: int, plant: str) -> dict:
        """Scenario overrides (params, plant_params, perturbation) for ``size`` in trial ``seed``."""
        n, fam = self.name, self.family
        if size == 0:
            return {"perturbation": {"samples_per_hold": SENSOR_SAMPLES}} if fam == "sensing" else {}
        if fam == "mismatch":
            delta = size / 100
            if n == "mismatch_all":
                rng = np.random.default_rng([seed, 0x3A11])
                errors = {p: float(delta * s) for p, s in zip(TABLE_I, rng.choice([-1.0, 1.0], len(TABLE_I)))}
            else:
                errors = {n.removeprefix("mismatch_"): delta}
            params, plant_params = mismatch_params(errors, plant)
            return {"params": params, "plant_params": plant_params}
        if fam == "sensing":
            key = {"position_noise": ("position_noise", size / 1000), "heading_noise": ("heading_noise_deg", size),
                   "differentiated_velocity": ("velocity", "differentiated"),
                   "sensor_delay": ("sensor_delay", int(size))}[n]
            return {"perturbation": {"samples_per_hold": SENSOR_SAMPLES, key[0]: key[1]}}
        if fam == "current":
            heading = float(np.random.default_rng([seed, 0xC0]).uniform(0.0, 360.0))
            pert = {"current_speed": size / 100, "current_heading_deg": heading}
            if n == "current_varying":
                pert["current_period"] = CURRENT_PERIOD
            return {"perturbation": pert}
        if n == "omega_a":
            from robofish import generated as G

            w = float(G.DEFAULT_PARAMS[list(G.PARAM_NAMES).index("omega_a")])
            return {"plant_params": {"omega_a": w * (1 + size / 100)}}
        if n == "tail_limits":
            return {"perturbation": {"alpha_a_max_deg": 30.0 * size, "alpha0_max_deg": 50.0 * size}}
        if n == "actuation_delay":
            return {"perturbation": {"actuation_delay": int(size)}}
        raise ValueError(f"unknown perturbation {n!r}")


def _axes() -> tuple[PerturbationAxis, ...]:
    out = [PerturbationAxis("mismatch", f"mismatch_{p}", "%", MISMATCH_SIZES,
                            f"{p} off (plant vs model)") for p in TABLE_I]
    out.append(PerturbationAxis("mismatch", "mismatch_all", "%", MISMATCH_SIZES, "all of Table I off (random signs)"))
    out += [
        PerturbationAxis("sensing", "position_noise", "mm", (1.0, 3.0, 10.0), "position noise sigma"),
        PerturbationAxis("sensing", "heading_noise", "deg", (1.0, 3.0, 5.0), "heading noise sigma"),
        PerturbationAxis("sensing", "differentiated_velocity", "on", (1.0,),
                         "velocities from differentiated positions"),
        PerturbationAxis("sensing", "sensor_delay", "holds", (1.0,), "measurement delay"),
        PerturbationAxis("current", "current_uniform", "cm/s", (0.5, 1.0, 2.0), "uniform current, random direction"),
        PerturbationAxis("current", "current_varying", "cm/s", (0.5, 1.0, 2.0),
                         f"current turning once per {CURRENT_PERIOD:g} s"),
        PerturbationAxis("actuation", "omega_a", "%", (-10.0, 10.0), "tail-beat frequency off"),
        PerturbationAxis("actuation", "tail_limits", "x", (0.9, 0.7, 0.5), "tail limits x those believed"),
        PerturbationAxis("actuation", "actuation_delay", "holds", (1.0,), "actuation delay"),
    ]
    return tuple(out)


PERTURBATIONS: dict[str, PerturbationAxis] = {a.name: a for a in _axes()}
FAMILIES = ("mismatch", "sensing", "current", "actuation")


# The controllers compared by default (the measured set of docs/robustness.md): every backstepping variant and
# both PI structures. Any other label of scenario.controller_names() joins by name (--controller nmpc).
DEFAULT_CONTROLLERS = ("backstepping", "backstepping_integral", "pi", "pi_tail", "backstepping_governed",
                       "backstepping_integral_ungoverned")


@dataclass
class RobustnessConfig:
    """Settings of the study (all written to DIR/config.json)."""

    controllers: tuple[str, ...] = DEFAULT_CONTROLLERS
    trajectories: tuple[str, ...] = ("line", "circle", "lemniscate")
    perturbations: tuple[str, ...] = tuple(PERTURBATIONS)
    estimators: tuple[str, ...] = ("beat_mean", "ekf")  # for the sensing perturbations
    trials: int = 5
    seed: int = 2019
    duration: float = 150.0
    t_s: float = 0.66
    plant: str = "resolved"
    fail_error: float = 0.10  # m
    fail_share: float = 0.2

    def validate(self) -> None:
        for key in ("controllers", "trajectories", "perturbations", "estimators"):
            v = getattr(self, key)
            if (isinstance(v, str) or not isinstance(v, (list, tuple)) or not v
                    or not all(isinstance(s, str) for s in v)):
                raise ValueError(f"robustness {key} must be a non-empty list of names, got {v!r}")
        for c in self.controllers:
            resolve_controller(c)
        bad = sorted(set(self.perturbations) - set(PERTURBATIONS))
        if bad:
            raise ValueError(f"unknown perturbation(s) {bad}; expected some of {list(PERTURBATIONS)}")
        bad = sorted(set(self.estimators) - {"beat_mean", "ekf"})
        if bad:
            raise ValueError(f"robustness estimators must be 'beat_mean' and/or 'ekf', got {bad}")
        if not isinstance(self.trials, int) or isinstance(self.trials, bool) or not 1 <= self.trials <= 10_000:
            raise ValueError(f"robustness trials must be an integer in [1, 10000], got {self.trials!r}")
        if not isinstance(self.seed, int) or isinstance(self.seed, bool) or self.seed < 0:
            raise ValueError(f"robustness seed must be a non-negative integer, got {self.seed!r}")
        for k in ("duration", "t_s", "fail_error", "fail_share"):
            v = getattr(self, k)
            if not (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v > 0):
                raise ValueError(f"robustness {k} must be a positive number, got {v!r}")
        if not self.duration > 10:
            raise ValueError(f"robustness duration must exceed the 10 s final-error window, got {self.duration}")
        # the first size of every (perturbation, estimator, trajectory, controller) builds (nothing simulated)
        for inputs in self._check_inputs():
            try:
                build_trial(self.context(), inputs).build()
            except ValueError as exc:
                raise ValueError(f"robustness trial {inputs}: {exc}") from None

    def context(self) -> dict:
        return {"duration": float(self.duration), "t_s": float(self.t_s), "plant": self.plant}

    def settings(self) -> list[tuple[str, float, str]]:
        """(perturbation, size, estimator) of every setting; size 0 once per family and estimator."""
        out = [("nominal", 0.0, "beat_mean")]
        for fam in FAMILIES:
            names = [n for n in self.perturbations if PERTURBATIONS[n].family == fam]
            if not names:
                continue
            ests = self.estimators if fam == "sensing" else ("beat_mean",)
            for est in ests:
                if fam == "sensing":
                    out.append(("sensing_nominal", 0.0, est))
                for n in names:
                    if est == "ekf" and n == "differentiated_velocity":
                        continue  # the EKF never sees velocities: the same as its nominal
                    out += [(n, float(s), est) for s in PERTURBATIONS[n].sizes]
        return out

    def trials_inputs(self) -> list[dict]:
        """Every trial's inputs (the Parquet input columns), in a fixed order."""
        out = []
        for pert, size, est in self.settings():
            for tr in self.trajectories:
                for ctrl in self.controllers:
                    for i in range(self.trials):
                        out.append({"perturbation": pert, "size": size, "estimator": est, "trajectory": tr,
                                    "controller": ctrl, "seed": self.seed + i})
        return out

    def _check_inputs(self) -> list[dict]:
        picks, seen = [], set()
        for inputs in self.trials_inputs():
            key = (inputs["perturbation"], inputs["estimator"], inputs["trajectory"], inputs["controller"])
            if key not in seen:
                seen.add(key)
                picks.append(inputs)
        return picks

    def digest(self) -> str:
        return hashlib.sha256(json.dumps(dataclasses.asdict(self), sort_keys=True).encode()).hexdigest()


def build_trial(context: dict, inputs: dict) -> Scenario:
    """The Scenario of one robustness trial (the sweep engine's builder)."""
    kind, preset = resolve_controller(inputs["controller"])
    pert, size = inputs["perturbation"], float(inputs["size"])
    d: dict = {"params": {}, "plant_params": {}, "perturbation": {}}
    if pert == "sensing_nominal":
        d["perturbation"] = {"samples_per_hold": SENSOR_SAMPLES}
    elif pert != "nominal":
        d.update(PERTURBATIONS[pert].overrides(size, int(inputs["seed"]), context["plant"]))
    return Scenario(trajectory=inputs["trajectory"], controller=kind, plant=context["plant"], gains=dict(preset),
                    params=d.get("params", {}), plant_params=d.get("plant_params", {}),
                    perturbation=d.get("perturbation", {}), seed=int(inputs["seed"]), duration=context["duration"],
                    t_s=context["t_s"], estimator="auto" if inputs["estimator"] == "beat_mean" else "ekf",
                    title=f"{inputs['controller']} / {inputs['trajectory']} / {pert} {size:g}")


# ---- analysis ------------------------------------------------------------------------------------------------
def _col(table, name: str) -> np.ndarray:
    return np.array(table.column(name).to_pylist())


def summarise(table, config: RobustnessConfig) -> list[dict]:
    """One row per (perturbation, size, estimator, trajectory, controller): counts, means and stds over the
    trials (errors over the successful ones), ``fails``."""
    cols = {k: _col(table, k) for k in ("perturbation", "size", "estimator", "trajectory", "controller", "ok",
                                        "final_error", "rms_error", "conv_rate", "t_converge")}
    keys = list(zip(cols["perturbation"], cols["size"], cols["estimator"], cols["trajectory"], cols["controller"]))
    groups: dict = {}
    for i, k in enumerate(keys):
        groups.setdefault(k, []).append(i)
    out = []
    for (pert, size, est, tr, ctrl), idx in groups.items():
        idx = np.array(idx)
        ok = cols["ok"][idx].astype(bool)
        row = {"perturbation": pert, "size": float(size), "estimator": est, "trajectory": tr, "controller": ctrl,
               "trials": int(idx.size), "ok": int(ok.sum()), "diverged_share": float(1 - ok.mean())}
        for m in ("final_error", "rms_error", "conv_rate"):
            v = cols[m][idx][ok].astype(float)
            v = v[np.isfinite(v)]
            row[f"{m}_mean"] = float(v.mean()) if v.size else float("nan")
            row[f"{m}_std"] = float(v.std()) if v.size else float("nan")
        tc = cols["t_converge"][idx][ok].astype(float)
        row["converged_share"] = float(np.mean(np.isfinite(tc))) if tc.size else 0.0
        fe = row["final_error_mean"]
        row["fails"] = bool(row["diverged_share"] > config.fail_share or not (fe <= config.fail_error))
        out.append(row)
    order = {n: i for i, n in enumerate(["nominal", "sensing_nominal", *PERTURBATIONS])}
    out.sort(key=lambda r: (order.get(r["perturbation"], 99), r["estimator"], r["size"], r["trajectory"],
                            r["controller"]))
    return out


def first_failures(summary: list[dict]) -> dict:
    """(controller, estimator) -> {perturbation: (size, trajectory) of the smallest |size| that fails on any path}."""
    out: dict = {}
    for r in summary:
        if not r["fails"] or r["perturbation"] in ("nominal", "sensing_nominal"):
            continue
        d = out.setdefault((r["controller"], r["estimator"]), {})
        cur = d.get(r["perturbation"])
        mag = PERTURBATIONS[r["perturbation"]].magnitude
        if cur is None or mag(r["size"]) < mag(cur[0]) or (mag(r["size"]) == mag(cur[0]) and r["size"] < cur[0]):
            d[r["perturbation"]] = (r["size"], r["trajectory"])
    return out


def _fmt_size(pert: str, size: float) -> str:
    ax = PERTURBATIONS.get(pert)
    if ax is None:
        return "0"
    if ax.unit == "on":
        return "on"
    if ax.unit == "%":
        return f"{size:+g} %"
    return f"{size:g} {ax.unit}"


def verdicts(summary: list[dict], config: RobustnessConfig) -> list[str]:
    """A short verdict per controller (and estimator for sensing): what breaks it first, and at what size."""
    first = first_failures(summary)
    nominal_fail = {(r["controller"], r["trajectory"])
                    for r in summary if r["perturbation"] == "nominal" and r["fails"]}
    lines = []
    for ctrl in config.controllers:
        for est in ("beat_mean", "ekf") if "ekf" in config.estimators else ("beat_mean",):
            fails = first.get((ctrl, est), {})
            if est == "ekf":
                fails = {p: v for p, v in fails.items() if PERTURBATIONS[p].family == "sensing"}
                if not any(r["controller"] == ctrl and r["estimator"] == "ekf" for r in summary):
                    continue
            tag = f"{ctrl}" + (" with the EKF (sensing only)" if est == "ekf" else "")
            nf = sorted(tr for c, tr in nominal_fail if c == ctrl)
            head = f"- **{tag}**: " + (f"fails already unperturbed on {', '.join(nf)}; "
                                       if nf and est == "beat_mean" else "")
            if not fails:
                lines.append(head + "no tested perturbation makes it fail.")
                continue
            # rank by the failing size as a share of the largest size tested for that perturbation
            def rank(item):
                pert, (size, _tr) = item
                ax = PERTURBATIONS[pert]
                top = max(ax.magnitude(s) for s in ax.sizes)
                return (ax.magnitude(size) / top if top else 0.0, ax.family)
            items = sorted(fails.items(), key=rank)
            pert, (size, tr) = items[0]
            desc = f"breaks first under {PERTURBATIONS[pert].label} at {_fmt_size(pert, size)} ({tr})"
            more = [f"{PERTURBATIONS[p].label} {_fmt_size(p, s)} ({t})" for p, (s, t) in items[1:]]
            held = [PERTURBATIONS[n].label for n in config.perturbations
                    if n not in fails and (est == "beat_mean" or PERTURBATIONS[n].family == "sensing")
                    and not (est == "ekf" and n == "differentiated_velocity")]
            text = head + desc
            if more:
                text += "; also fails under " + "; ".join(more)
            if held:
                text += f". Holds within the tested range under {len(held)} others"
            lines.append(text + ".")
    return lines


def summary_markdown(summary: list[dict], config: RobustnessConfig) -> str:
    lines = [f"# Robustness study: {config.trials} trials per setting, {config.plant} plant, {config.duration:g} s",
             "",
             f"Fails: diverged share > {100 * config.fail_share:g} % or mean final error > "
             f"{100 * config.fail_error:g} cm (over the successful trials). Errors in cm, mean ± std over the "
             "successful trials; conv. rate = "
             "ln(e0 / e_final) / t_converge (1/s, converged trials).", ""]
    current = None
    for r in summary:
        key = (r["perturbation"], r["estimator"])
        if key != current:
            current = key
            ax = PERTURBATIONS.get(r["perturbation"])
            title = ax.label if ax else ("unperturbed" if r["perturbation"] == "nominal"
                                         else "sensing, unperturbed (8 samples per hold)")
            unit = f" [{ax.unit}]" if ax else ""
            lines += ["", f"## {r['perturbation']}: {title}{unit}, estimator {r['estimator']}", "",
                      "| size | trajectory | controller | ok | diverged | final error (cm) | RMS error (cm) | "
                      "conv. rate (1/s) | fails |",
                      "|---|---|---|---|---|---|---|---|---|"]
        lines.append(f"| {r['size']:g} | {r['trajectory']} | {r['controller']} | {r['ok']}/{r['trials']} | "
                     f"{100 * r['diverged_share']:.0f} % | {_pm(r, 'final_error', 100)} | {_pm(r, 'rms_error', 100)} | "
                     f"{_pm(r, 'conv_rate', 1)} | {'**yes**' if r['fails'] else 'no'} |")
    return "\n".join(lines) + "\n"


def _pm(r: dict, key: str, scale: float) -> str:
    m, s = r[f"{key}_mean"], r[f"{key}_std"]
    return "n/a" if not math.isfinite(m) else f"{m * scale:.3g} ± {s * scale:.2g}"


def first_failure_table(summary: list[dict], config: RobustnessConfig) -> str:
    """Markdown: perturbation x controller -> the smallest failing size (any path), '-' if none."""
    first = first_failures(summary)
    ctrls = list(config.controllers)
    lines = ["| perturbation | estimator | " + " | ".join(ctrls) + " |", "|---|---|" + "---|" * len(ctrls)]
    for pert, _size, est in dict.fromkeys((p, 0, e) for p, _s, e in config.settings() if p in PERTURBATIONS):
        cells = []
        for c in ctrls:
            hit = first.get((c, est), {}).get(pert)
            cells.append("-" if hit is None else f"{_fmt_size(pert, hit[0])} ({hit[1]})")
        lines.append(f"| {pert} | {est} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def figures(summary: list[dict], config: RobustnessConfig, out: Path) -> list[Path]:
    """fig_<perturbation>.png: final error (log, mean and +-std band) and diverged share against size, a panel per
    path, a line per controller (dashed: the EKF)."""
    from matplotlib.figure import Figure

    from .experiments import COLORS

    written = []
    nominal = {(r["trajectory"], r["controller"]): r for r in summary if r["perturbation"] == "nominal"}
    snominal = {(r["trajectory"], r["controller"], r["estimator"]): r
                for r in summary if r["perturbation"] == "sensing_nominal"}
    palette = ["tab:purple", "tab:brown", "tab:pink", "tab:gray"]
    for pert in dict.fromkeys(r["perturbation"] for r in summary if r["perturbation"] in PERTURBATIONS):
        ax_def = PERTURBATIONS[pert]
        fig = Figure(figsize=(max(7.0, 5 * len(config.trajectories)), 7))
        axes = fig.subplots(2, len(config.trajectories), squeeze=False, sharex="col")
        for j, tr in enumerate(config.trajectories):
            for ci, ctrl in enumerate(config.controllers):
                color = COLORS.get(ctrl, palette[ci % len(palette)])
                for est in config.estimators if ax_def.family == "sensing" else ("beat_mean",):
                    rows = [r for r in summary if r["perturbation"] == pert and r["trajectory"] == tr
                            and r["controller"] == ctrl and r["estimator"] == est]
                    base = snominal.get((tr, ctrl, est)) if ax_def.family == "sensing" else nominal.get((tr, ctrl))
                    if base is not None:  # the unperturbed loop: size 0 (1 for a factor)
                        rows = [{**base, "size": 1.0 if ax_def.unit == "x" else 0.0}, *rows]
                    if not rows:
                        continue
                    rows.sort(key=lambda r: r["size"])
                    s = np.array([r["size"] for r in rows])
                    mu = np.array([r["final_error_mean"] for r in rows]) * 100
                    sd = np.array([r["final_error_std"] for r in rows]) * 100
                    ls = "--" if est == "ekf" else "-"
                    lab = ctrl + (" (EKF)" if est == "ekf" else "")
                    axes[0, j].plot(s, mu, ls, marker="o", ms=3, color=color, label=lab)
                    axes[0, j].fill_between(s, np.maximum(mu - sd, 1e-3), mu + sd, color=color, alpha=0.15)
                    axes[1, j].plot(s, [100 * r["diverged_share"] for r in rows], ls, marker="o", ms=3, color=color)
            axes[0, j].axhline(100 * config.fail_error, color="k", ls=":", lw=1)
            axes[0, j].set_yscale("log")
            axes[0, j].set_title(f"{tr}")
            axes[0, j].set_ylabel("final error (cm)")
            axes[1, j].set_ylabel("diverged (%)")
            axes[1, j].set_ylim(-5, 105)
            axes[1, j].set_xlabel(f"{ax_def.label} ({ax_def.unit})")
        axes[0, 0].legend(fontsize=7)
        fig.suptitle(f"{pert}: {ax_def.label}\nmean ± std over {config.trials} trials per point (dotted: fail level)",
                     fontsize=10)
        fig.tight_layout()
        written.append(atomic.save_figure(out / f"fig_{pert}.png", fig, dpi=100))
    return written


def write_report(table, config: RobustnessConfig, out: Path, with_figures: bool = True) -> list[Path]:
    """summary.md / summary.csv / verdict.md / first_failures.md / config.json (+ figures) into ``out``."""
    from .experiments import _csv

    summary = summarise(table, config)
    written = [
        atomic.write_text(out / "summary.md", summary_markdown(summary, config)),
        atomic.write_text(out / "summary.csv", _csv(summary)),
        atomic.write_text(out / "first_failures.md",
                          "# Smallest failing size per perturbation and controller (any path)\n\n"
                          + first_failure_table(summary, config)),
        atomic.write_text(out / "verdict.md",
                          "# Verdict per controller\n\n" + "\n".join(verdicts(summary, config)) + "\n"),
        atomic.write_text(out / "config.json", json.dumps(dataclasses.asdict(config), indent=2) + "\n"),
    ]
    if with_figures:
        written += figures(summary, config, out)
    return written
