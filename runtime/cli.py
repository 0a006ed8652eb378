"""Command line: ``robofish reproduce`` (the paper's study) and ``robofish simulate`` (one run).

    robofish reproduce [--out DIR] [--config STUDY.toml] [--trials N] [--duration S] [--seed N]
                       [--plant resolved|resolved_tip|averaged] [--no-figures]
    robofish simulate [--config FILE.toml] [--trajectory NAME] [--traj-opt KEY=VALUE ...]
                      [--controller backstepping|backstepping_integral|pi] [--plant resolved|resolved_tip|averaged] [--gain NAME=VALUE ...]
                      [--param NAME=VALUE ...] [--x0 X Y PSI VX VY WZ] [--duration S] [--seed N]
                      [--t-s S] [--estimator auto|beat_mean|latest] [--output FIG] [--npz FILE]
                      [--pil m4f|m3|rv32] [--pil-precision float32|double]

    robofish sweep DESIGN.toml [--out FOLDER.parquet] [--scheduler tcp://HOST:PORT] [--workers N] [--chunk N]
    robofish sweep --report FOLDER.parquet [--report-out DIR] [--sampled-grid N]
    robofish robustness [--out DIR] [--trials N] [--duration S] [--controller C ...] [--family F ...] [--workers N]

``--pil TARGET`` runs the backstepping controller on the emulated target (processor in the loop, runtime/pil.py;
needs a source checkout and the cross toolchain, see docs/embedded.md) instead of on the host.

Flags override the TOML file, whose keys are the ``Scenario`` fields (tables ``gains``, ``params``,
``trajectory_options``, ``limits``, ``initial``) plus ``output`` / ``npz``.

Exit status (docs/contracts.md): 0 done (``simulate``: the run ended ok); 1 ``simulate``: the run failed
(diverged, ...), ``reproduce``: a trial raised an unexpected error, or an output could not be written; 2
invalid flags, keys, values or output paths, refused before anything runs, with one line naming the flag or
key; 130 interrupted (Ctrl-C), with one line, the output folder left as it was.
"""

from __future__ import annotations

import argparse
import json
import sys
import tomllib
from pathlib import Path

EXIT_USAGE = 2
EXIT_FAILED = 1
EXIT_INTERRUPTED = 130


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


def _parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="robofish", description="Backstepping vs PI for a tail-actuated robotic fish")
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("reproduce", help="run the paper's study (Figs. 2-5) and write figures/tables")
    r.add_argument("--out", default="results/reproduce", help="output folder (default results/reproduce)")
    r.add_argument("--trials", type=int, default=None, help="trials per case (default 10)")
    r.add_argument("--duration", type=float, default=None, help="simulated seconds per trial (default 150)")
    r.add_argument("--seed", type=int, default=None, help="base seed (default 2019)")
    r.add_argument("--plant", choices=("resolved", "resolved_tip", "averaged"), default=None)
    r.add_argument("--config", type=Path, help="TOML file with StudyConfig keys (flags override it)")
    r.add_argument("--no-progress", action="store_true")
    r.add_argument("--no-figures", action="store_true", help="write the tables, time series and config only")
    s = sub.add_parser("simulate", help="one closed-loop run")
    s.add_argument("--config", type=Path, help="TOML scenario file")
    s.add_argument("--trajectory", choices=("line", "circle", "lemniscate", "waypoints"))
    s.add_argument("--traj-opt", action="append", default=[], metavar="KEY=VALUE",
                   help="trajectory option, e.g. radius=0.3 or points=[[0,0],[1,0.2]]")
    s.add_argument("--controller", choices=("backstepping", "backstepping_integral", "pi"))
    s.add_argument("--plant", choices=("resolved", "resolved_tip", "averaged"))
    s.add_argument("--gain", action="append", default=[], metavar="NAME=VALUE")
    s.add_argument("--param", action="append", default=[], metavar="NAME=VALUE")
    s.add_argument("--x0", type=float, nargs=6, metavar=("X", "Y", "PSI", "VX", "VY", "WZ"))
    s.add_argument("--duration", type=float)
    s.add_argument("--seed", type=int)
    s.add_argument("--t-s", dest="t_s", type=float)
    s.add_argument("--estimator", choices=("auto", "beat_mean", "latest", "ekf"))
    s.add_argument("--output", help="figure file (png/pdf/svg)")
    s.add_argument("--npz", help="write the time series to this NPZ file")
    s.add_argument("--no-progress", action="store_true")
    s.add_argument("--pil", choices=("m4f", "m3", "rv32"), help="run the controller on this emulated target (QEMU)")
    s.add_argument("--pil-precision", choices=("float32", "double"), default="float32",
                   help="precision of the PIL firmware (default float32)")
    g = sub.add_parser("gains", help="check a backstepping gain set: continuous-time conditions and sampled-data margin")
    g.add_argument("--controller", choices=("backstepping", "backstepping_integral"), default="backstepping")
    g.add_argument("--gain", action="append", default=[], metavar="NAME=VALUE",
                   help="gain, integral gain, governor setting or preset=NAME (as in simulate)")
    g.add_argument("--plant", choices=("resolved", "averaged"), default="resolved")
    g.add_argument("--path", action="append", choices=("line", "circle"), help="paths (default: line and circle)")
    _add_sweep_parser(sub)
    _add_robustness_parser(sub)
    return ap


def _add_sweep_parser(sub) -> None:
    """``robofish sweep DESIGN.toml [--out FOLDER.parquet] ...`` and ``robofish sweep --report FOLDER.parquet``."""
    w = sub.add_parser("sweep", help="run a sweep (TOML design) on Dask into Parquet rows, or report on one")
    w.add_argument("design", nargs="?", type=Path, help="sweep design (TOML: [base], [grid], [random], seeds)")
    w.add_argument("--out", type=Path, help="Parquet folder of the rows (default: DESIGN with suffix .parquet)")
    w.add_argument("--scheduler", help="address of an existing Dask scheduler, tcp://HOST:PORT (default: a LocalCluster)")
    w.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    w.add_argument("--chunk", type=int, help="trials per task (default: about 2 s of work)")
    w.add_argument("--report", type=Path, metavar="FOLDER.parquet", help="write the reports of this sweep folder")
    w.add_argument("--report-out", type=Path, help="report folder (default: FOLDER_report beside it)")
    w.add_argument("--sampled-grid", type=int, default=7, help="points per axis of the sampled-data boundary (0: skip)")
    w.add_argument("--no-progress", action="store_true")


def _add_robustness_parser(sub) -> None:
    """``robofish robustness --out DIR`` (runtime/robustness.py)."""
    b = sub.add_parser("robustness", help="robustness study: mismatch, sensing, current, actuation")
    b.add_argument("--out", type=Path, default=Path("results/robustness"), help="output folder (default results/robustness)")
    b.add_argument("--trials", type=int, help="trials per setting (default 5)")
    b.add_argument("--duration", type=float, help="simulated seconds per trial (default 150)")
    b.add_argument("--controller", action="append", help="controller label (repeat; default: every registered one)")
    b.add_argument("--trajectory", action="append", help="line, circle, lemniscate (repeat; default: all three)")
    b.add_argument("--perturbation", action="append", help="perturbation name (repeat; default: all)")
    b.add_argument("--family", action="append", choices=("mismatch", "sensing", "current", "actuation"),
                   help="perturbation family (repeat; default: all)")
    b.add_argument("--estimator", action="append", choices=("beat_mean", "ekf"), help="estimators of the sensing family")
    b.add_argument("--scheduler", help="address of an existing Dask scheduler (default: a LocalCluster)")
    b.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    b.add_argument("--chunk", type=int, help="trials per task (default: about 2 s of work)")
    b.add_argument("--no-figures", action="store_true")
    b.add_argument("--no-progress", action="store_true")


def _load_toml(path: Path) -> dict:
    try:
        with open(path, "rb") as fh:
            return tomllib.load(fh)
    except FileNotFoundError:
        raise UsageError(f"--config: file not found: {path}") from None
    except tomllib.TOMLDecodeError as exc:
        raise UsageError(f"--config {path}: invalid TOML: {exc}") from None


def scenario_dict(args: argparse.Namespace) -> tuple[dict, dict]:
    """Merge the TOML file and the flags into Scenario keys and output options."""
    d = _load_toml(args.config) if args.config else {}
    outputs = {k: d.pop(k) for k in ("output", "npz") if k in d}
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
    for k in ("output", "npz"):
        if getattr(args, k):
            outputs[k] = getattr(args, k)
    return d, outputs


def _check_outputs(outputs: dict) -> None:
    """Output paths of ``simulate``, before the run: a known figure format, not a folder, a writable parent."""
    from . import atomic

    if "output" in outputs:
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


def _simulate(args: argparse.Namespace) -> int:
    from .scenario import Scenario

    d, outputs = scenario_dict(args)
    sc = Scenario.from_dict(d)
    _check_outputs(outputs)
    if args.pil:
        res, pil_note = _simulate_pil(sc, args)
    else:
        sc.build()  # every setting, incl. the run budget, before the run (progress bar) starts
        res, pil_note = sc.run(progress=not args.no_progress), None
    m = res.metrics()
    status = "ok" if res.ok else f"FAILED at t = {res.fail_time:.2f} s: {res.fail_cause}"
    print(f"{sc.controller} / {res.config.get('trajectory')} / {sc.plant}: {status}")
    print("  " + ", ".join(f"{k} = {v:.4g}" for k, v in m.items()))
    if pil_note:
        print("  " + pil_note)
    from . import atomic

    if "output" in outputs:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig = res.plot()
        atomic.save_figure(outputs["output"], fig, dpi=120)
        plt.close(fig)
        print(f"  figure: {outputs['output']}")
    if "npz" in outputs:
        atomic.save_npz(outputs["npz"], **res.arrays())
        print(f"  time series: {outputs['npz']}")
    return 0 if res.ok else EXIT_FAILED


def _simulate_pil(sc, args: argparse.Namespace):
    """The scenario with its backstepping controller on the emulated target; (Result, one-line PIL summary)."""
    from . import pil

    if sc.controller != "backstepping":
        raise UsageError(f"--pil runs the backstepping controller on the target, not {sc.controller!r}")
    try:
        cmd = pil.firmware_command(args.pil, args.pil_precision)
    except (RuntimeError, SystemExit) as exc:  # missing toolchain or failed cross build
        raise UsageError(f"--pil {args.pil}: cannot build the PIL firmware: {exc}") from None
    box = []

    def make(p, k, limits):
        box.append(pil.CApiController(link, p, k, limits, name=f"backstepping (PIL {args.pil} {args.pil_precision})"))
        return box[-1]

    try:
        with pil.PILLink(cmd) as link:
            res = sc.run(progress=not args.no_progress, make_controller=make)
    except pil.PILError as exc:
        raise UsageError(f"--pil {args.pil}: {exc}") from None
    ins = box[0].instructions if box else []
    note = (f"PIL {args.pil} {args.pil_precision}: {len(ins)} steps on the target, instructions per step mean "
            f"{sum(ins) / len(ins):.0f} max {max(ins)}" if ins else f"PIL {args.pil}: no step ran")
    return res, note


def _reproduce(args: argparse.Namespace) -> int:
    from .experiments import StudyConfig, check_output_dir, run_study, summary_markdown, write_outputs

    import dataclasses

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
    cfg.validate()  # every key and value, and each case's Scenario (the checks of simulate), before running
    check_output_dir(args.out)
    study = run_study(cfg, progress=not args.no_progress)
    paths = write_outputs(study, args.out, figures=not args.no_figures)
    print(summary_markdown(study))
    print(f"wrote {len(paths)} files to {args.out}")
    unexpected = [r for r in study.rows() if r["status"] != "ok" and r["fail_time"] is None]
    if unexpected:
        print(f"robofish reproduce: {len(unexpected)} trial(s) raised an unexpected error (see summary.md)", file=sys.stderr)
        return EXIT_FAILED
    return 0


def _gains(args: argparse.Namespace) -> int:
    from .sampled_data import gain_report

    rep = gain_report(args.controller, dict(_kv(t, "--gain") for t in args.gain), tuple(args.path or ("line", "circle")),
                      args.plant)
    print(rep)
    return 0 if rep.sampled_stable else 1


def _sweep(args: argparse.Namespace) -> int:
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
    durations = [t.get("duration") for t in trials if isinstance(t.get("duration"), (int, float))]
    duration = max(durations) if durations else float(design.base.get("duration", 120.0))
    run = sweep_engine.run_sweep(sweep_design.scenario_for, design.base, trials, out,
                                 {"digest": design.digest(), "design": design.to_dict()}, chunk=args.chunk,
                                 scheduler=args.scheduler, workers=args.workers, progress=not args.no_progress,
                                 duration=duration)
    print(run.line())
    print(f"rows: {out} (robofish sweep --report {out})")
    return 0


def _robustness(args: argparse.Namespace) -> int:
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
                                 progress=not args.no_progress, duration=cfg.duration)
    print(run.line())
    paths = robustness.write_report(sweep_engine.read_rows(out / "trials.parquet"), cfg, out, with_figures=not args.no_figures)
    print((out / "verdict.md").read_text())
    print(f"wrote {len(paths)} files to {out}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``robofish`` command."""
    ap = _parser()
    args = ap.parse_args(argv)
    try:
        if args.cmd == "simulate":
            return _simulate(args)
        if args.cmd == "gains":
            return _gains(args)
        if args.cmd == "sweep":
            return _sweep(args)
        if args.cmd == "robustness":
            return _robustness(args)
        return _reproduce(args)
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


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
