"""Command line: ``robofish reproduce`` (the paper's study), ``robofish simulate`` (one run) and ``robofish gains``
(check a gain set). ``robofish --help`` and ``robofish CMD --help`` list every flag with its unit and default;
``python -m robofish`` is the same command.

``--gain`` sets controller options: backstepping gains and switches, PIGains fields, or for ``nmpc`` the
NMPCOptions fields (e.g. ``--gain horizon=30 --gain solver=ipopt``; docs/nmpc.md).

    robofish sweep DESIGN.toml [--out FOLDER.parquet] [--scheduler tcp://HOST:PORT] [--workers N] [--chunk N]
    robofish sweep --report FOLDER.parquet [--report-out DIR] [--sampled-grid N]
    robofish robustness [--out DIR] [--trials N] [--duration S] [--controller C ...] [--family F ...] [--workers N]

``--pil TARGET`` runs the backstepping controller (either law, with its governor) on the emulated target (processor
in the loop, runtime/pil.py;
needs a source checkout and the cross toolchain, see docs/embedded.md) instead of on the host.

Flags override the TOML file, whose keys are the ``Scenario`` fields (tables ``gains``, ``params``,
``trajectory_options``, ``limits``, ``initial``) plus ``output`` / ``npz`` (relative paths: to the file's folder).

Exit status: see EXIT_STATUS (printed by ``--help``; docs/contracts.md).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import sys
import tomllib
from pathlib import Path
from typing import NoReturn

from . import messages
from .messages import LOG

EXIT_USAGE = 2
EXIT_FAILED = 1
EXIT_INTERRUPTED = 130
EXIT_STATUS = """exit status:
  0    done (simulate: the run ended ok; gains: the sampled-data check passes)
  1    simulate: the run failed (diverged, ...); reproduce: a trial raised an unexpected error; gains: the
       sampled-data check fails; any command: an output could not be written
  2    invalid flags, keys, values or output paths, refused before anything runs, with one line naming the
       flag or key
  130  interrupted (Ctrl-C), with one line; the output folder is left as it was
"""


class UsageError(ValueError):
    """Invalid flag or configuration value."""


def _kv(text: str, flag: str) -> tuple[str, float | str | bool]:
    if "=" not in text:
        raise UsageError(f"{flag} expects NAME=VALUE, got {text!r}")
    k, v = text.split("=", 1)
    k = k.strip()
    if not k:
        raise UsageError(f"{flag} expects NAME=VALUE, got {text!r}")
    low = v.strip().lower()
    if low in ("true", "false"):
        return k, low == "true"
    try:
        return k, float(v)
    except ValueError:
        try:
            return k, json.loads(v)
        except json.JSONDecodeError:
            return k, v


def _version() -> str:
    from importlib import metadata

    import robofish

    def v(d: str) -> str:
        try:
            return metadata.version(d)
        except metadata.PackageNotFoundError:
            return "not installed"

    return (f"robofish {robofish.__version__} (numpy {v('numpy')}, casadi {v('casadi')}, matplotlib "
            f"{v('matplotlib')}, Python {sys.version.split()[0]})")


def _names(units: tuple[str, ...], names: tuple[str, ...]) -> str:
    return ", ".join(f"{n} [{u}]" if u else n for n, u in zip(names, units))


class _OneLineErrors(argparse.ArgumentParser):
    """argparse with a one-line usage error (``PROG: error: ...``, exit 2) instead of the whole usage block; the
    sub-command parsers inherit it (add_subparsers uses the parent's class)."""

    def error(self, message: str) -> NoReturn:
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _parser() -> argparse.ArgumentParser:
    from robofish import generated as G

    from . import trajectories as trj
    from .estimator import MODES
    from .experiments import StudyConfig
    from .scenario import CONTROLLER_PRESETS, PLANTS, Scenario, controller_names

    fmt = argparse.RawDescriptionHelpFormatter
    common = _OneLineErrors(add_help=False)
    common.add_argument("-q", "--quiet", action="count", default=0,
                        help="errors only: no notes, warnings or progress bar")
    common.add_argument("-v", "--verbose", action="count", default=0,
                        help="details on stderr: backend and cache folder, settings used, files written")
    ap = _OneLineErrors(
        prog="robofish", formatter_class=fmt,
        description="Backstepping vs PI trajectory tracking for a tail-actuated robotic fish (Castano & Tan): "
                    "reproduce the paper's study, simulate one run, check a gain set, run sweeps and the "
                    "robustness study.",
        epilog="examples:\n  robofish reproduce --out results/reproduce\n  robofish simulate --trajectory circle "
               "--controller pi_tail --duration 60 --output run.png\n  robofish gains --controller "
               "backstepping_integral\n\nunits: SI in files and flags (m, s, rad; tail limits in deg); "
               "position errors are printed, tabulated and drawn in cm.\n\n" + EXIT_STATUS)
    ap.add_argument("--version", action="version", version=_version())
    sub = ap.add_subparsers(dest="cmd", metavar="{reproduce,simulate,gains,sweep,robustness}")

    sd = StudyConfig()
    r = sub.add_parser("reproduce", parents=[common], formatter_class=fmt, epilog=EXIT_STATUS,
                       help="run the paper's study (Figs. 2-5 and more) and write figures, tables, time series",
                       description="The paper's study (Sec. IV): line and circle x the study's controllers x N seeded "
                                   "trials, plus starts ahead of the reference. Writes OUT/summary.md, summary.csv, "
                                   "trials.csv, timeseries.npz, config.json and the figures (docs/runtime.md).")
    r.add_argument("--out", default="results/reproduce", metavar="DIR",
                   help="output folder, replaced as a whole when the study is complete (default results/reproduce)")
    r.add_argument("--config", type=Path, metavar="STUDY.toml",
                   help="TOML file with StudyConfig keys (docs/runtime.md); flags override it")
    r.add_argument("--trials", type=int, default=None, metavar="N", help=f"trials per case (default {sd.n_trials})")
    r.add_argument("--duration", type=float, default=None, metavar="S",
                   help=f"simulated time per trial (s, default {sd.duration:g})")
    r.add_argument("--seed", type=int, default=None, metavar="N",
                   help=f"base seed: trial i starts from seed + i (default {sd.seed})")
    r.add_argument("--plant", choices=PLANTS, default=None, help=f"plant model (default {sd.plant})")
    r.add_argument("--no-progress", action="store_true",
                   help="no progress bar (there is none unless stderr is a terminal)")
    r.add_argument("--no-figures", action="store_true",
                   help="write the tables, time series and config only (no matplotlib needed)")

    d = Scenario()
    ctrl_help = ", ".join(f"{k} = {v[0]} with {v[1]}" for k, v in CONTROLLER_PRESETS.items() if v[1])
    s = sub.add_parser("simulate", parents=[common], formatter_class=fmt, epilog=EXIT_STATUS,
                       help="one closed-loop run: prints the errors, optionally writes a figure and the time series",
                       description="One closed-loop run (the Scenario API, docs/runtime.md). Prints the outcome "
                                   "and the errors in cm.")
    s.add_argument("--config", type=Path, metavar="FILE.toml",
                   help="TOML scenario file: Scenario keys plus output and npz (paths relative to the file); "
                        "flags override it")
    s.add_argument("--trajectory", choices=sorted(trj.BUILTIN), help=f"reference path (default {d.trajectory})")
    s.add_argument("--traj-opt", action="append", default=[], metavar="KEY=VALUE",
                   help="trajectory option (SI), repeatable, e.g. radius=0.3 (m) or points=[[0,0],[1,0.2]] (m)")
    s.add_argument("--controller", choices=controller_names(),
                   help=f"controller (default {d.controller}); presets: {ctrl_help}")
    s.add_argument("--preset", choices=sorted(G.GAIN_PRESETS),
                   help="backstepping gain preset (default: paper for backstepping, sampled_data for "
                        "backstepping_integral): " + "; ".join(f"{k}: {v}" for k, v in G.GAIN_PRESET_NOTES.items()))
    s.add_argument("--plant", choices=PLANTS, help=f"plant model (default {d.plant})")
    s.add_argument("--gain", action="append", default=[], metavar="NAME=VALUE",
                   help="gain or controller option, repeatable; backstepping: "
                        + _names(G.parameters.GAIN_UNITS, G.GAIN_NAMES)
                        + "; pi: the PIGains fields (docs/runtime.md); nmpc: the NMPCOptions fields, e.g. horizon=30 "
                        "solver=ipopt (docs/nmpc.md); check a backstepping set with robofish gains")
    s.add_argument("--param", action="append", default=[], metavar="NAME=VALUE",
                   help="model parameter override (Table I), repeatable: "
                        + _names(G.parameters.PARAM_UNITS, G.PARAM_NAMES))
    s.add_argument("--x0", type=float, nargs=6, metavar=("X", "Y", "PSI", "VX", "VY", "WZ"),
                   help="initial state (m, m, rad, m/s, m/s, rad/s); default: drawn from --seed as a study trial")
    s.add_argument("--duration", type=float, metavar="S",
                   help=f"simulated time (s, default {d.duration:g}; rounded up to whole holds, with a note)")
    s.add_argument("--seed", type=int, metavar="N", help=f"seed of the random start without --x0 (default {d.seed})")
    s.add_argument("--t-s", dest="t_s", type=float, metavar="S",
                   help=f"controller period (s, default {d.t_s:g}; the resolved plant holds whole tail beats)")
    s.add_argument("--estimator", choices=MODES,
                   help=f"state the controller sees (default {d.estimator}: beat_mean on the resolved plants, "
                        "latest on the averaged one)")
    s.add_argument("--output", metavar="FIG",
                   help="write the figure (path, error, tail angles) to FIG: .png, .pdf, .svg, ... (needs "
                        "matplotlib: pip install 'robofish[plot]'); missing folders are created")
    s.add_argument("--npz", metavar="FILE", help="write the time series (SI, with row labels and units) to FILE")
    s.add_argument("--no-progress", action="store_true",
                   help="no progress bar (there is none unless stderr is a terminal)")
    s.add_argument("--pil", choices=("m4f", "m3", "rv32"),
                   help="run the controller on this emulated target (QEMU, source checkout)")
    s.add_argument("--pil-precision", choices=("float32", "double"), default="float32",
                   help="precision of the PIL firmware (default float32)")

    g = sub.add_parser("gains", parents=[common], formatter_class=fmt, epilog=EXIT_STATUS,
                       help="check a backstepping gain set: continuous-time conditions and sampled-data margin",
                       description="The continuous-time conditions (Lyapunov) and the sampled-data margin (spectral "
                                   "radius of the one-hold map, < 1: locally stable) of a gain set.")
    g.add_argument("--controller", choices=tuple(n for n in controller_names() if n.startswith("backstepping")),
                   default="backstepping", help="backstepping controller (default backstepping)")
    g.add_argument("--preset", choices=sorted(G.GAIN_PRESETS),
                   help="gain preset (default: the controller's): "
                        + "; ".join(f"{k}: {v}" for k, v in G.GAIN_PRESET_NOTES.items()))
    g.add_argument("--gain", action="append", default=[], metavar="NAME=VALUE",
                   help="gain, integral gain or governor setting, repeatable (as in simulate)")
    g.add_argument("--plant", choices=("resolved", "averaged"), default="resolved",
                   help="plant model (default resolved)")
    g.add_argument("--path", action="append", choices=("line", "circle"),
                   help="paths, repeatable (default: line and circle)")
    _add_sweep_parser(sub, common, fmt)
    _add_robustness_parser(sub, common, fmt)
    return ap


def _add_sweep_parser(sub, common: argparse.ArgumentParser, fmt) -> None:
    """``robofish sweep DESIGN.toml [--out FOLDER.parquet] ...`` and ``robofish sweep --report FOLDER.parquet``."""
    w = sub.add_parser("sweep", parents=[common], formatter_class=fmt, epilog=EXIT_STATUS,
                       help="run a sweep (TOML design) on Dask into Parquet rows, or report on one",
                       description="A parameter/gain/start sweep (docs/sweeps.md): a TOML design of grid, random and "
                                   "seed axes over Scenario fields, run on a Dask LocalCluster or an existing "
                                   "scheduler into resumable Parquet rows; --report draws the basin and gain maps.")
    w.add_argument("design", nargs="?", type=Path, help="sweep design (TOML: [base], [grid], [random], seeds)")
    w.add_argument("--out", type=Path, help="Parquet folder of the rows (default: DESIGN with suffix .parquet)")
    w.add_argument("--scheduler",
                   help="address of an existing Dask scheduler, tcp://HOST:PORT (default: a LocalCluster)")
    w.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    w.add_argument("--chunk", type=int, help="trials per task (default: about 2 s of work)")
    w.add_argument("--report", type=Path, metavar="FOLDER.parquet",
                   help="write the reports of this sweep folder instead of running a design (default: run DESIGN)")
    w.add_argument("--report-out", type=Path, help="report folder (default: FOLDER_report beside it)")
    w.add_argument("--sampled-grid", type=int, default=7,
                   help="points per axis of the sampled-data boundary in the gain map (0: skip; default 7)")
    w.add_argument("--no-progress", action="store_true",
                   help="no progress bar (there is none unless stderr is a terminal)")


def _add_robustness_parser(sub, common: argparse.ArgumentParser, fmt) -> None:
    """``robofish robustness --out DIR`` (runtime/robustness.py)."""
    b = sub.add_parser("robustness", parents=[common], formatter_class=fmt, epilog=EXIT_STATUS,
                       help="robustness study: mismatch, sensing, current, actuation",
                       description="Every controller under model mismatch, noisy/delayed sensing, water currents and "
                                   "actuator limits/delay, on line, circle and lemniscate (docs/robustness.md); "
                                   "writes the first failure per perturbation and the verdicts.")
    b.add_argument("--out", type=Path, default=Path("results/robustness"),
                   help="output folder (default results/robustness)")
    b.add_argument("--trials", type=int, help="trials per setting (default 5)")
    b.add_argument("--duration", type=float, help="simulated time per trial (s, default 150)")
    b.add_argument("--controller", action="append",
                   help="controller label (repeat; default: the backstepping variants and both PIs; nmpc by name)")
    b.add_argument("--trajectory", action="append", help="line, circle, lemniscate (repeat; default: all three)")
    b.add_argument("--perturbation", action="append", help="perturbation name (repeat; default: all)")
    b.add_argument("--family", action="append", choices=("mismatch", "sensing", "current", "actuation"),
                   help="perturbation family (repeat; default: all)")
    b.add_argument("--estimator", action="append", choices=("beat_mean", "ekf"),
                   help="estimators of the sensing family")
    b.add_argument("--scheduler", help="address of an existing Dask scheduler (default: a LocalCluster)")
    b.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    b.add_argument("--chunk", type=int, help="trials per task (default: about 2 s of work)")
    b.add_argument("--no-figures", action="store_true", help="tables only (no matplotlib needed)")
    b.add_argument("--no-progress", action="store_true",
                   help="no progress bar (there is none unless stderr is a terminal)")


def _load_toml(path: Path) -> dict:
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise UsageError(f"--config: file not found: {path}") from None
    except tomllib.TOMLDecodeError as exc:
        raise UsageError(f"--config {path}: invalid TOML: {exc}") from None


OUTPUT_KEYS = ("output", "npz")


def scenario_dict(args: argparse.Namespace) -> tuple[dict, dict]:
    """Merge the TOML file and the flags into Scenario keys and output options (TOML output paths are relative
    to the file's folder, flag paths to the current one)."""
    from .scenario import Scenario

    d = _load_toml(args.config) if args.config else {}
    valid = sorted({f.name for f in dataclasses.fields(Scenario)} | set(OUTPUT_KEYS))
    unknown = sorted(set(d) - set(valid))
    if unknown:
        raise UsageError(f"--config {args.config}: unknown key(s) {unknown}; valid keys: {valid}")
    outputs = {k: d.pop(k) for k in OUTPUT_KEYS if k in d}
    for k, v in outputs.items():
        if not isinstance(v, str) or not v:
            raise UsageError(f"--config {args.config}: {k} must be a file name, got {v!r}")
        outputs[k] = str(Path(args.config).parent / v) if not Path(v).is_absolute() else v
    for flag, key in (("trajectory", "trajectory"), ("controller", "controller"), ("plant", "plant"),
                      ("duration", "duration"), ("seed", "seed"), ("t_s", "t_s"), ("estimator", "estimator")):
        val = getattr(args, flag)
        if val is not None:
            d[key] = val
    if args.x0 is not None:
        d["x0"] = list(args.x0)
    for flag, attr, key in (("--gain", "gain", "gains"), ("--param", "param", "params"),
                            ("--traj-opt", "traj_opt", "trajectory_options")):
        items = getattr(args, attr)
        if items:
            table = dict(d.get(key, {}))
            table.update(_kv(t, flag) for t in items)
            d[key] = table
    if getattr(args, "preset", None):
        d["gains"] = {**d.get("gains", {}), "preset": args.preset}
    for k in OUTPUT_KEYS:
        if getattr(args, k):
            outputs[k] = getattr(args, k)
    return d, outputs


def need_matplotlib(what: str, alternative: str = "") -> None:
    """UsageError saying how to get figures when matplotlib is not installed."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise UsageError(f"{what} needs matplotlib, which is not installed: pip install 'robofish[plot]' "
                         f"(or pip install matplotlib){alternative}") from None


def _check_outputs(outputs: dict) -> None:
    """Output paths of ``simulate``, before the run: a known figure format, not a folder, a writable parent."""
    from . import atomic

    if "output" in outputs:
        need_matplotlib(f"--output {outputs['output']}")
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        formats = sorted(FigureCanvasAgg.get_supported_filetypes())
        if not isinstance(outputs["output"], str) or Path(outputs["output"]).suffix.lstrip(".").lower() not in formats:
            raise UsageError(f"--output {outputs['output']!r}: give a figure file ending in one of "
                             f"{', '.join('.' + f for f in formats)}")
        atomic.check_output_file(outputs["output"], "--output")
    if "npz" in outputs:
        if not isinstance(outputs["npz"], str) or not outputs["npz"]:
            raise UsageError(f"--npz must be a file name, got {outputs['npz']!r}")
        atomic.check_output_file(outputs["npz"], "--npz")


def _say_created(path: str) -> None:
    """Note the folders about to be created for ``path``."""
    parent = Path(path).absolute().parent
    if not parent.exists():
        LOG.info("creating folder %s", parent)


def _note_rounded_duration(duration: float, hold: float) -> None:
    """A note when the run covers more than ``duration`` (s): the loop runs whole holds of ``hold`` s."""
    from .loop import hold_count

    n = hold_count(duration, hold)
    if n * hold > duration * (1 + 1e-9):
        LOG.info("simulating %.6g s: the duration %.6g s is rounded up to whole holds of %.6g s", n * hold, duration,
                 hold)


def _simulate(args: argparse.Namespace, router: messages.WarningRouter) -> int:
    from .result import format_metrics
    from .scenario import Scenario

    d, outputs = scenario_dict(args)
    sc = Scenario.from_dict(d)
    _check_outputs(outputs)
    progress = messages.progress_enabled(args.no_progress, args.verbosity)
    if args.pil:
        res, pil_note = _simulate_pil(sc, args, router, progress)
    else:
        config = sc.build()[-1]  # every setting, incl. the run budget, before the run (progress bar) starts
        LOG.debug("settings: %s", json.dumps({k: config[k] for k in ("gains_used", "hold_period", "estimator_used")},
                                             default=float))
        router.flush_gains()
        _note_rounded_duration(sc.duration, float(config["hold_period"]))
        res, pil_note = sc.run(progress=progress), None
    status = "ok" if res.ok else f"FAILED at t = {res.fail_time:.2f} s: {res.fail_cause}"
    print(f"{sc.controller} / {res.config.get('trajectory')} / {sc.plant}: {status}")
    print("  " + format_metrics(res.metrics(), 0.05))
    if pil_note:
        print("  " + pil_note)
    from . import atomic

    if "output" in outputs:
        from matplotlib.figure import Figure  # no pyplot: no GUI backend, no global state

        _say_created(outputs["output"])
        fig = Figure(figsize=(15, 4.5))
        res.plot(axes=fig.subplots(1, 3))
        atomic.save_figure(outputs["output"], fig, dpi=120)
        print(f"  figure: {outputs['output']}")
    if "npz" in outputs:
        import numpy as np

        from .provenance import provenance
        from .result import series_labels

        _say_created(outputs["npz"])
        meta = {"scenario": res.config, "provenance": provenance(["robofish", *args.argv])}
        atomic.save_npz(outputs["npz"], **res.arrays(), **series_labels(),
                        config=np.array(json.dumps(meta, default=_json_default)))
        print(f"  time series: {outputs['npz']}")
    return 0 if res.ok else EXIT_FAILED


def _json_default(o):  # noqa: ANN001, ANN202
    import numpy as np

    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.generic,)):
        return o.item()
    return str(o)


def _simulate_pil(sc, args: argparse.Namespace, router: messages.WarningRouter, progress: bool):
    """The scenario with its backstepping controller on the emulated target; (Result, one-line PIL summary)."""
    from . import pil
    from .scenario import resolve_controller

    if not resolve_controller(sc.controller)[0].startswith("backstepping"):
        raise UsageError(f"--pil runs a backstepping controller on the target, not {sc.controller!r}")
    try:
        cmd = pil.firmware_command(args.pil, args.pil_precision)
    except (RuntimeError, SystemExit) as exc:  # missing toolchain or failed cross build
        raise UsageError(f"--pil {args.pil}: cannot build the PIL firmware: {exc}") from None
    box = []

    def make(p, k, limits, **law):
        box.append(pil.CApiController(link, p, k, limits, **law,
                                      name=f"{sc.controller} (PIL {args.pil} {args.pil_precision})"))
        return box[-1]

    try:
        with pil.PILLink(cmd) as link:
            router.flush_gains()
            res = sc.run(progress=progress, make_controller=make)
    except pil.PILError as exc:
        raise UsageError(f"--pil {args.pil}: {exc}") from None
    ins = box[0].instructions if box else []
    note = (f"PIL {args.pil} {args.pil_precision}: {len(ins)} steps on the target, instructions per step mean "
            f"{sum(ins) / len(ins):.0f} max {max(ins)}" if ins else f"PIL {args.pil}: no step ran")
    return res, note


def _reproduce(args: argparse.Namespace, router: messages.WarningRouter) -> int:
    from .experiments import StudyConfig, check_output_dir, run_study, summary_markdown, write_outputs

    d = _load_toml(args.config) if args.config else {}
    valid = {f.name for f in dataclasses.fields(StudyConfig)}
    unknown = sorted(set(d) - valid)
    if unknown:
        raise UsageError(f"--config {args.config}: unknown study key(s) {unknown}; valid keys: {sorted(valid)}")
    for key in ("trajectories", "controllers", "ahead_controllers"):
        if key in d:
            if not isinstance(d[key], list) or not all(isinstance(v, str) for v in d[key]):
                raise UsageError(f"--config {args.config}: {key} must be a list of names, e.g. {key} = "
                                 f"[\"{'line' if key == 'trajectories' else 'backstepping'}\"], got {d[key]!r}")
            d[key] = tuple(d[key])
    cfg = StudyConfig(**d)
    for k in ("trials", "duration", "seed", "plant"):
        v = getattr(args, k)
        if v is not None:
            setattr(cfg, "n_trials" if k == "trials" else k, v)
    if not args.no_figures:
        need_matplotlib("the study's figures", ", or pass --no-figures")
    cfg.validate()  # every key and value, and each case's Scenario (the checks of simulate), before running
    check_output_dir(args.out)
    router.flush_gains()
    study = run_study(cfg, progress=messages.progress_enabled(args.no_progress, args.verbosity))
    paths = write_outputs(study, args.out, figures=not args.no_figures, command=["robofish", *args.argv])
    for p in paths:
        LOG.debug("wrote %s", p)
    if args.verbosity >= 0:
        print(summary_markdown(study))
    print(f"wrote {len(paths)} files to {args.out}")
    unexpected = [r for r in study.rows() if r["status"] != "ok" and r["fail_time"] is None]
    if unexpected:
        print(f"robofish reproduce: {len(unexpected)} trial(s) raised an unexpected error (see summary.md)",
              file=sys.stderr)
        return EXIT_FAILED
    return 0


def _gains(args: argparse.Namespace, router: messages.WarningRouter) -> int:
    from .sampled_data import gain_report

    options = dict(_kv(t, "--gain") for t in args.gain)
    if args.preset:
        options["preset"] = args.preset
    rep = gain_report(args.controller, options, tuple(args.path or ("line", "circle")), args.plant)
    print(rep)
    return 0 if rep.sampled_stable else 1


def _sweep(args: argparse.Namespace, router: messages.WarningRouter) -> int:
    from . import sweep_design, sweep_engine

    if args.report is not None:
        from .sweep_report import write_report

        if args.design is not None:
            raise UsageError("give either a design to run or --report FOLDER, not both")
        if args.sampled_grid < 0:
            raise UsageError(f"--sampled-grid must be >= 0, got {args.sampled_grid}")
        paths = write_report(args.report, args.report_out, sampled_grid=args.sampled_grid)
        print(f"wrote {len(paths)} files to {paths[0].parent}")
        return 0
    if args.design is None:
        raise UsageError("give a sweep design (TOML) to run, or --report FOLDER.parquet")
    design = sweep_design.SweepDesign.from_dict(_load_toml(args.design))
    trials = design.trials()
    design.check_scenarios(trials)  # every setting, before anything runs
    out = args.out or args.design.with_suffix(".parquet")
    durations = [t["duration"] for t in trials if isinstance(t.get("duration"), (int, float))]
    duration = max(durations) if durations else float(design.base.get("duration", 120.0))
    run = sweep_engine.run_sweep(sweep_design.scenario_for, design.base, trials, out,
                                 {"digest": design.digest(), "design": design.to_dict()}, chunk=args.chunk,
                                 scheduler=args.scheduler, workers=args.workers,
                                 progress=messages.progress_enabled(args.no_progress, args.verbosity),
                                 duration=duration)
    print(run.line())
    print(f"rows: {out} (robofish sweep --report {out})")
    return 0


def _robustness(args: argparse.Namespace, router: messages.WarningRouter) -> int:
    import dataclasses

    from . import robustness, sweep_engine
    from .atomic import check_writable_dir

    cfg = robustness.RobustnessConfig()
    for flag, key in (("trials", "trials"), ("duration", "duration")):
        if getattr(args, flag) is not None:
            setattr(cfg, key, getattr(args, flag))
    for flag, key in (("controller", "controllers"), ("trajectory", "trajectories"), ("perturbation", "perturbations"),
                      ("estimator", "estimators")):
        if getattr(args, flag):
            setattr(cfg, key, tuple(getattr(args, flag)))
    if args.family:
        cfg.perturbations = tuple(n for n in cfg.perturbations if robustness.PERTURBATIONS[n].family in args.family)
    cfg.validate()
    out = args.out.absolute()
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out} exists and is not a folder")
    check_writable_dir(out.parent, f"--out {out}")
    trials = cfg.trials_inputs()
    run = sweep_engine.run_sweep(robustness.build_trial, cfg.context(), trials, out / "trials.parquet",
                                 {"digest": cfg.digest(), "design": {"robustness": dataclasses.asdict(cfg)}},
                                 chunk=args.chunk, scheduler=args.scheduler, workers=args.workers,
                                 progress=messages.progress_enabled(args.no_progress, args.verbosity),
                                 duration=cfg.duration)
    print(run.line())
    paths = robustness.write_report(sweep_engine.read_rows(out / "trials.parquet"), cfg, out,
                                    with_figures=not args.no_figures)
    print((out / "verdict.md").read_text())
    print(f"wrote {len(paths)} files to {out}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``robofish`` command."""
    argv = list(sys.argv[1:] if argv is None else argv)
    ap = _parser()
    args = ap.parse_args(argv)
    if args.cmd is None:  # bare `robofish`
        ap.print_help()
        return 0
    args.argv = argv
    args.verbosity = args.verbose - args.quiet
    messages.setup_logging(args.verbosity)
    try:
        with messages.WarningRouter() as router:
            run = {"simulate": _simulate, "gains": _gains, "reproduce": _reproduce, "sweep": _sweep,
                   "robustness": _robustness}[args.cmd]
            return run(args, router)
    except ValueError as exc:  # includes UsageError
        print(f"robofish {args.cmd}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        where = {"reproduce": f"; {args.out} left as it was",
                 "sweep": "; the rows written so far are kept: run it again to resume",
                 "robustness": "; the rows written so far are kept: run it again to resume"}.get(args.cmd, "")
        print(f"robofish {args.cmd}: interrupted{where}", file=sys.stderr)
        return EXIT_INTERRUPTED
    except OSError as exc:
        print(f"robofish {args.cmd}: error: {exc}", file=sys.stderr)
        return EXIT_FAILED
    finally:
        LOG.handlers[:] = [h for h in LOG.handlers if not getattr(h, "_robofish_cli", False)]
        LOG.propagate = True
        LOG.setLevel(logging.NOTSET)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
