"""Command line: ``robofish reproduce`` (the paper's study) and ``robofish simulate`` (one run).

    robofish reproduce [--out DIR] [--config STUDY.toml] [--trials N] [--duration S] [--seed N]
                       [--plant resolved|resolved_tip|averaged]
    robofish simulate [--config FILE.toml] [--trajectory NAME] [--traj-opt KEY=VALUE ...]
                      [--controller backstepping|backstepping_integral|pi|nmpc] [--plant resolved|resolved_tip|averaged] [--gain NAME=VALUE ...]
                      [--param NAME=VALUE ...] [--x0 X Y PSI VX VY WZ] [--duration S] [--seed N]
                      [--t-s S] [--estimator auto|beat_mean|latest] [--output FIG] [--npz FILE]
                      [--pil m4f|m3|rv32] [--pil-precision float32|double]

``--gain`` sets controller options: backstepping gains and switches, PIGains fields, or for ``nmpc`` the
NMPCOptions fields (e.g. ``--gain horizon=30 --gain solver=ipopt``; docs/nmpc.md).

``--pil TARGET`` runs the backstepping controller on the emulated target (processor in the loop, runtime/pil.py;
needs a source checkout and the cross toolchain, see docs/embedded.md) instead of on the host.

Flags override the TOML file, whose keys are the ``Scenario`` fields (tables ``gains``, ``params``,
``trajectory_options``, ``limits``, ``initial``) plus ``output`` / ``npz``. Invalid input exits with status 2
and a message naming the offending flag or key.
"""

from __future__ import annotations

import argparse
import json
import sys
import tomllib
from pathlib import Path

EXIT_USAGE = 2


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
    s = sub.add_parser("simulate", help="one closed-loop run")
    s.add_argument("--config", type=Path, help="TOML scenario file")
    s.add_argument("--trajectory", choices=("line", "circle", "lemniscate", "waypoints"))
    s.add_argument("--traj-opt", action="append", default=[], metavar="KEY=VALUE",
                   help="trajectory option, e.g. radius=0.3 or points=[[0,0],[1,0.2]]")
    s.add_argument("--controller", choices=("backstepping", "backstepping_integral", "pi", "nmpc"))
    s.add_argument("--plant", choices=("resolved", "resolved_tip", "averaged"))
    s.add_argument("--gain", action="append", default=[], metavar="NAME=VALUE")
    s.add_argument("--param", action="append", default=[], metavar="NAME=VALUE")
    s.add_argument("--x0", type=float, nargs=6, metavar=("X", "Y", "PSI", "VX", "VY", "WZ"))
    s.add_argument("--duration", type=float)
    s.add_argument("--seed", type=int)
    s.add_argument("--t-s", dest="t_s", type=float)
    s.add_argument("--estimator", choices=("auto", "beat_mean", "latest"))
    s.add_argument("--output", help="figure file (png/pdf/svg)")
    s.add_argument("--npz", help="write the time series to this NPZ file")
    s.add_argument("--no-progress", action="store_true")
    s.add_argument("--pil", choices=("m4f", "m3", "rv32"), help="run the controller on this emulated target (QEMU)")
    s.add_argument("--pil-precision", choices=("float32", "double"), default="float32",
                   help="precision of the PIL firmware (default float32)")
    return ap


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


def _simulate(args: argparse.Namespace) -> int:
    from .scenario import Scenario

    d, outputs = scenario_dict(args)
    sc = Scenario.from_dict(d)
    if args.pil:
        res, pil_note = _simulate_pil(sc, args)
    else:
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
    return 0 if res.ok else 1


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
    from .experiments import StudyConfig, run_study, summary_markdown, write_outputs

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
    if not isinstance(cfg.duration, (int, float)) or cfg.duration <= 0:
        raise UsageError(f"duration must be a positive number of seconds, got {cfg.duration!r}")
    cfg.validate()
    study = run_study(cfg, progress=not args.no_progress)
    paths = write_outputs(study, args.out)
    print(summary_markdown(study))
    print(f"wrote {len(paths)} files to {args.out}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``robofish`` command."""
    ap = _parser()
    args = ap.parse_args(argv)
    try:
        if args.cmd == "simulate":
            return _simulate(args)
        return _reproduce(args)
    except ValueError as exc:  # includes UsageError
        print(f"robofish {args.cmd}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
