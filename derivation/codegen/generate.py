"""`make generate` / `make check-generated`: emit generated/ from the derivation, or check it is current.

Usage: python -m robofish.derivation.codegen.generate --out generated
       python -m robofish.derivation.codegen.generate --check generated

Output is deterministic: no timestamps, no machine paths; CasADi, SymPy and Jinja2 versions are pinned
(pyproject.toml) and checked here.
"""

from __future__ import annotations

import argparse
import difflib
import hashlib
import shutil
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import jinja2
import sympy as sp

from ..lyapunov import gain_conditions, integral_gain_conditions
from ..params import GAIN_NAMES, GAIN_PRESET_NOTES, GAIN_PRESETS, GAINS, GOVERNOR, INTEGRAL_GAINS, PARAMS, Entry
from . import api_tables
from . import pyformat  # the Python templates' filters
from .c_api import render_c_api
from .domain import CFG_RULES, GOV_RULES, HOLD, checks_for, combination_rules
from .emit_c import CASADI_VERSION, emit
from .emit_lanes import LANES, has_lane_kernel, lane_kernel, shared_inputs
from .functions import build_functions
from .guards import GUARDS, N_SUB_BEAT
from .ports import CFG, INPUTS, Port
from .printers import py_code
from .spec import ROLES, SIM, FunctionSpec

PINNED = {"casadi": "3.8.2", "sympy": "1.14.0", "jinja2": "3.1.6"}
REPO = Path(__file__).resolve().parents[2]
TEMPLATES = REPO / "templates"


def _check_versions() -> None:
    found = {"casadi": CASADI_VERSION, "sympy": sp.__version__, "jinja2": jinja2.__version__}
    bad = {k: v for k, v in found.items() if v != PINNED[k]}
    if bad:
        raise SystemExit(f"generator versions differ from the pins {PINNED}: {bad}; output would not be reproducible")


def environment() -> jinja2.Environment:
    """The Jinja2 environment of all templates (rooted at templates/)."""
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(TEMPLATES)),
        keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
        trim_blocks=False,
        lstrip_blocks=False,
    )
    env.filters["pyrepr"] = repr
    # the Python templates' literals and docstrings, wrapped at 120 columns (derivation/codegen/pyformat.py)
    env.filters["pyfmt"] = pyformat.pyfmt
    env.filters["pystr"] = pyformat.pystr
    env.filters["wraptext"] = pyformat.wraptext
    env.filters["tuple"] = tuple
    return env


_RULE_SIZES = {"p": len(PARAMS), "k": len(GAINS), "cfg": len(CFG), "ki": len(INTEGRAL_GAINS), "gov": len(GOVERNOR)}


def _port_context(p: Port) -> dict:
    """A port as plain template data: shape, doc, element names, their C identifiers and units, flag."""
    return {
        "name": p.name,
        "rows": p.rows,
        "cols": p.cols,
        "size": p.size,
        "doc": p.doc,
        "elements": list(p.names),
        "idents": [e.ident for e in p.elements],
        "units": list(p.units),
        "flag": p.flag,
    }


def _function_context(spec: FunctionSpec) -> dict:
    """Template context of one generated function: names, ports, CasADi work sizes, op counts."""
    f = spec.function
    return {
        "name": spec.name,
        "c_name": f.name(),
        "c_name_f32": f.name() + "_f32",
        "header": f"{f.name()}.h",
        "header_f32": f"{f.name()}_f32.h",
        "doc": spec.doc,
        "inputs": [_port_context(p) for p in spec.inputs],
        "outputs": [_port_context(p) for p in spec.outputs],
        "checks": checks_for(spec.name, [(p.name, p.size) for p in spec.inputs], _RULE_SIZES),
        "sz_arg": f.sz_arg(),
        "sz_res": f.sz_res(),
        "sz_iw": f.sz_iw(),
        "sz_w": f.sz_w(),
        "n_instructions": spec.op_count,
        "sympy_size": spec.sympy_size,
        "has_f32": "float32" in spec.precisions,
        "lane_kernel": has_lane_kernel(spec),
        "role": spec.role,  # its folder of generated/c (spec.KERNEL or spec.SIM)
        # of generated/casadi/<name>.casadi (the bytes `make generate` writes)
        "serialized_sha256": hashlib.sha256((f.serialize() + "\n").encode()).hexdigest(),
    }


def _combination_context() -> list[tuple[str, str]]:
    """Parameter combination rules as Python code over the dict ``p`` (SymPy's Python printer; the C API prints
    the same relations with its C printer)."""
    names = {sp.Symbol(e.name, real=True): f"p[{e.name!r}]" for e in PARAMS}
    return [(py_code(rel, names), msg) for _text, rel, msg in combination_rules()]


def _gain_condition_context(conditions=None) -> list[dict[str, str]]:
    """Derived gain conditions as text, Python code over k[i] (and ki[i]) and the reason."""
    names = {sp.Symbol(n, real=True): f"k[{i}]" for i, n in enumerate(GAIN_NAMES)}
    names.update({sp.Symbol(e.name, real=True): f"ki[{i}]" for i, e in enumerate(INTEGRAL_GAINS)})
    out = []
    for c in gain_conditions() if conditions is None else conditions:
        used = {s: n for s, n in names.items() if s in c.expr.free_symbols}
        out.append({"text": str(c.expr), "why": c.why, "code": py_code(c.expr, used)})
    return out


def _entries(vector: str, table: tuple[Entry, ...]) -> list[dict]:
    """A parameter table with the C identifiers of its port's elements (ports.INPUTS)."""
    port = INPUTS[vector]
    if port.names != tuple(e.name for e in table):
        raise ValueError(f"port {vector} {port.names} differs from its parameter table")
    return [
        {"name": e.name, "ident": el.ident, "default": e.default, "unit": e.unit, "doc": e.doc, "rule": e.rule}
        for e, el in zip(table, port.elements)
    ]


def c_api_context(fn_ctx: list[dict] | None = None) -> dict:
    """The context render_c_api (derivation/codegen/c_api.py) receives (plain data; tests vary it)."""
    if fn_ctx is None:
        fn_ctx = [_function_context(s) for s in build_functions()]
    return {
        "prefix": "robofish",
        "casadi_version": CASADI_VERSION,
        "functions": {f["name"]: f for f in fn_ctx},
        "params": _entries("p", PARAMS),
        "gains": _entries("k", GAINS),
        "integral_gains": _entries("ki", INTEGRAL_GAINS),
        "governor": _entries("gov", GOVERNOR),
        "cfg": _entries("cfg", CFG),
        "gain_presets": GAIN_PRESETS,
        "guards": GUARDS,
        "cfg_rules": CFG_RULES,
        "gov_rules": GOV_RULES,
        "param_rules": combination_rules(),
        "gain_conditions": [{"expr": c.expr, "why": c.why} for c in gain_conditions()],
    }


def _flag_outputs(fn_ctx: list[dict]) -> list[str]:
    """Names of the 0/1 outputs (Port.flag): bools (bool arrays for vectors) in the Python results. A name is a
    flag in every function or in none."""
    flags: dict[str, bool] = {}
    for f in fn_ctx:
        for o in f["outputs"]:
            if flags.setdefault(o["name"], o["flag"]) != o["flag"]:
                raise ValueError(f"output {o['name']!r} is a flag in one function and not in another")
    return [n for n, is_flag in flags.items() if is_flag]


def _status_context() -> dict:
    return {
        "status": [(s.name, s.bit, s.message, s.error) for s in api_tables.STATUS],
        "status_priority": api_tables.STATUS_PRIORITY,
        "api_version": api_tables.API_VERSION,
        "tolerances": api_tables.TOLERANCES,
        "flag_mask": f"0x{api_tables.FLAG_MASK:04X}",
        "err_mask": f"0x{api_tables.ERR_MASK:04X}",
    }


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def generate(out: Path) -> list[Path]:
    """Write the complete generated tree into ``out`` (which is emptied first)."""
    _check_versions()
    if out.exists():
        for child in out.iterdir():
            if child.name == "_build":
                continue
            shutil.rmtree(child) if child.is_dir() else child.unlink()
    env = environment()
    banner = env.get_template("codegen/c_banner.jinja")
    written: list[Path] = []
    fn_ctx = []
    c_sources: list[str] = []
    c_sources_f32: list[str] = []
    lane_kernels: list[tuple[str, str]] = []
    for spec in build_functions():
        for prec in spec.precisions:
            e = emit(spec, prec, banner)
            if prec == "double" and has_lane_kernel(spec):
                fn = spec.function
                shared = shared_inputs(fn.name_in())
                lane_kernels.append((e.c_name, lane_kernel(e.c_name, e.source, fn.n_in(), fn.n_out(), shared)))
            written.append(_write(out / "c" / spec.role / f"{e.c_name}.c", e.source))
            written.append(_write(out / "c" / spec.role / f"{e.c_name}.h", e.header))
            (c_sources if prec == "double" else c_sources_f32).append(f"{spec.role}/{e.c_name}.c")
        written.append(_write(out / "casadi" / f"{spec.name}.casadi", spec.function.serialize() + "\n"))
        fn_ctx.append(_function_context(spec))

    # the batch loop of the Python callables (host only), one file per precision
    batch = env.get_template("c/robofish_batch.c.jinja")
    for real, sfx, lst in (("double", "", c_sources), ("float", "_f32", c_sources_f32)):
        name = f"robofish_batch{sfx}"
        written.append(
            _write(
                out / "c" / SIM / f"{name}.c",
                batch.render(c_name=name, real=real, template_name="templates/c/robofish_batch.c.jinja"),
            )
        )
        lst.append(f"{SIM}/{name}.c")
    lanes_src = env.get_template("c/robofish_batch_lanes.c.jinja").render(
        template_name="templates/c/robofish_batch_lanes.c.jinja",
        c_name="robofish_batch_lanes",
        lanes=LANES,
        kernel_list="\n".join(" *   " + line for line in textwrap.wrap(", ".join(n for n, _ in lane_kernels), 105)),
        kernel_sources=[k for _, k in lane_kernels],
    )
    written.append(_write(out / "c" / SIM / "robofish_batch_lanes.c", lanes_src))
    c_sources.append(f"{SIM}/robofish_batch_lanes.c")

    # the closed loop of runtime/loop.py in C for the built-in backstepping controllers (host, double)
    loop_src = env.get_template("c/robofish_sim_loop.c.jinja").render(
        template_name="templates/c/robofish_sim_loop.c.jinja",
        step="robofish_controller_step",
        step_integral="robofish_controller_step_integral",
        governor="robofish_reference_governor",
        beat="robofish_resolved_beat",
        beat_tip="robofish_resolved_beat_tip",
        n_sub_beat=N_SUB_BEAT,
    )
    written.append(_write(out / "c" / SIM / "robofish_sim_loop.c", loop_src))
    c_sources.append(f"{SIM}/robofish_sim_loop.c")

    def digest(names: list[str]) -> str:
        h = hashlib.sha256()
        for n in names:
            h.update(n.encode() + b"\0" + (out / "c" / n).read_bytes())
        return h.hexdigest()

    conds = _gain_condition_context()
    ctx = {
        "casadi_version": CASADI_VERSION,
        "sympy_version": sp.__version__,
        "functions": fn_ctx,
        "c_sources": c_sources,
        "c_sources_f32": c_sources_f32,
        "source_sha256": digest(c_sources),
        "source_sha256_f32": digest(c_sources_f32),
        "c_include_dirs": ROLES,  # the shared library's -I folders (sim_loop.c includes kernel headers)
        "params": PARAMS,
        "gains": GAINS,
        "integral_gains": INTEGRAL_GAINS,
        "governor": GOVERNOR,
        "gain_presets": GAIN_PRESETS,
        "gain_preset_notes": GAIN_PRESET_NOTES,
        "cfg": [(e.name, e.default, e.unit, e.doc) for e in CFG],
        "param_combinations": _combination_context(),
        "cfg_rules": CFG_RULES,
        "gov_rules": GOV_RULES,
        "hold_zeta": HOLD.zeta,
        "gain_conditions": conds,
        "integral_gain_conditions": _gain_condition_context(integral_gain_conditions()),
        "guards": GUARDS,
        "flag_outputs": _flag_outputs(fn_ctx),
        **_status_context(),
    }
    for template, target in (
        ("python/init.py.jinja", "__init__.py"),
        ("python/spec.py.jinja", "_spec.py"),
        ("python/backend.py.jinja", "_backend.py"),
        ("python/parameters.py.jinja", "parameters.py"),
        ("python/results.py.jinja", "results.py"),
        ("python/README.md.jinja", "README.md"),
    ):
        text = env.get_template(template).render(**ctx, template=template.split("/", 1)[1])
        written.append(_write(out / target, text))
    written += render_c_api(env, c_api_context(fn_ctx), out / "c")
    return written


def _tree(root: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes()
        for p in sorted(root.rglob("*"))
        if p.is_file() and "_build" not in p.parts and "__pycache__" not in p.parts
    }


def check(committed: Path) -> int:
    """Regenerate into a temporary folder and diff against ``committed``; 0 if identical."""
    with tempfile.TemporaryDirectory() as tmp:
        fresh = Path(tmp) / "generated"
        generate(fresh)
        a, b = _tree(committed), _tree(fresh)
    problems = []
    for name in sorted(set(a) | set(b)):
        if name not in a:
            problems.append(f"missing from {committed}: {name}")
        elif name not in b:
            problems.append(f"stale extra file in {committed}: {name}")
        elif a[name] != b[name]:
            diff = difflib.unified_diff(
                a[name].decode(errors="replace").splitlines(),
                b[name].decode(errors="replace").splitlines(),
                f"committed/{name}",
                f"fresh/{name}",
                lineterm="",
                n=1,
            )
            problems.append("\n".join(list(diff)[:40]))
    if problems:
        print("generated/ is stale; run `make generate` and commit:\n" + "\n".join(problems), file=sys.stderr)
        return 1
    print(f"generated/ is up to date ({len(a)} files)")
    return 0


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--out", type=Path, help="write the generated tree here")
    g.add_argument("--check", type=Path, help="fail with a diff if this tree differs from a fresh generation")
    args = ap.parse_args(argv)
    if args.check:
        return check(args.check)
    t0 = time.perf_counter()
    files = generate(args.out)
    print(f"wrote {len(files)} files into {args.out} in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
