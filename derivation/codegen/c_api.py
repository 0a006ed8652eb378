"""Render the generated parts of the embedded C API (``templates/c/*.jinja``) into ``generated/c`` and copy the
hand-written C of ``csrc/`` there, by role: ``api/`` (robofish.h, robofish.c, robofish_config.h), ``test/``
(harness, golden check, test and PIL firmware, startup, port, linker script), ``robofish.mk`` at the top.

``render_c_api(env, ctx, out_dir)`` is called by the generator after the CasADi C files are written.
It renders, deterministically (no timestamps, no absolute paths):

- ``robofish_config.h``: everything of the C API that comes from the derivation (API version and source hash,
  dimensions, guards, element index macros, defaults, rule tables as X-macros, gain conditions, status codes and
  messages, the sizes of the generated functions the API calls), included by the hand-written ``robofish.h``;
- ``robofish_golden_check.h``: the golden-vector metric and tolerances, shared by the host harness and the test
  firmware (one definition, one NaN rule);
- ``robofish.mk``: a Makefile fragment listing sources and flags for firmware projects;
- copied from the hand-written ``csrc/`` (no generated content, plain lintable C): ``robofish.h`` /
  ``robofish.c`` (the allocation-free C99 API wrapping the CasADi function ``controller_step``, double, or float32
  with ``-DROBOFISH_FLOAT32``; its numbers are robofish_config.h's macros), ``robofish_test_harness.c`` (host
  golden-vector harness: reads a text file, may use stdio), ``robofish_fw_main.c`` (the
  test firmware for QEMU with semihosting: Cortex-M4F mps2-an386, Cortex-M3 mps2-an385, RISC-V virt, that checks
  the golden vectors compiled in as a C array, with robofish_golden_check.h's metric), ``robofish_startup.c`` and
  ``robofish_mps2_an386.ld`` (the firmware's startup and linker script), ``robofish_fw_port.h`` (its
  per-architecture instruction counter and semihosting call), ``robofish_pil_main.c`` (the processor-in-the-loop
  firmware: robofish_init / robofish_step_full per frame received over semihosting from robofish.runtime.pil).

The context is the generator's (``generate.c_api_context``), plain data: ``functions`` (per generated function
its ports with element names, C identifiers and units, from the typed spec), ``params`` / ``gains`` /
``integral_gains`` / ``governor`` / ``cfg`` entries (every one with its rule), ``guards``, ``cfg_rules``,
``gov_rules``, ``param_rules`` and ``gain_conditions`` (SymPy relations / expressions, printed here with SymPy's C
printer, printers.py). Nothing is taken from elsewhere when missing: a missing key is an error. Status codes,
the API version and the golden tolerances are the tables of api_tables.py.
"""

from __future__ import annotations

import hashlib
import math
import pathlib
from typing import Any

import jinja2
import sympy as sp

from . import api_tables as T
from .domain import HOLD, rule_text
from .printers import c_code
from .spec import KERNEL

TEMPLATE_DIR = "c"
# generated/c by role: API (what a firmware compiles besides the kernels: robofish.h/.c, robofish_config.h),
# KERNEL / SIM (the CasADi C, spec.FunctionSpec.role), TEST (host harness, test and PIL firmware). robofish.mk
# stays at the top: it is the embedded user's entry point and names files of api/, kernels/ and test/.
API = "api"
TEST = "test"
# The -I folders (relative to generated/c) of code built against the C API: robofish.c includes robofish.h (api/)
# and the kernels' headers (kernels/); files include each other by name only, never by a relative path.
API_INCLUDE_DIRS: tuple[str, ...] = (API, KERNEL)
# (template, output file relative to generated/c) in render order.
TEMPLATES: tuple[tuple[str, str], ...] = (
    ("robofish_config.h.jinja", API + "/{prefix}_config.h"),
    ("robofish_golden_check.h.jinja", TEST + "/{prefix}_golden_check.h"),
    ("robofish.mk.jinja", "{prefix}.mk"),
)
# Hand-written C without generated content (csrc/, installed as robofish/csrc): copied verbatim under a one-line
# banner that names the source. Every generated number reaches them through robofish_config.h's macros; they
# name the generated functions they call (KERNELS, checked against the spec) and fix the prefix "robofish".
CSRC = pathlib.Path(__file__).resolve().parents[2] / "csrc"
# (folder of generated/c, file).
HAND_WRITTEN: tuple[tuple[str, str], ...] = (
    (API, "robofish.h"),
    (API, "robofish.c"),
    (TEST, "robofish_test_harness.c"),
    (TEST, "robofish_fw_main.c"),
    (TEST, "robofish_fw_port.h"),
    (TEST, "robofish_pil_main.c"),
    (TEST, "robofish_startup.c"),
    (TEST, "robofish_mps2_an386.ld"),
)

# The ports of the generated functions the hand-written parts of the templates rely on (checked against ctx).
STEP_INPUTS = ("x", "lam", "ref", "p", "k", "cfg")
STEP_OUTPUTS = ("tail", "u", "v", "lam_next", "flags", "eta")
INTEGRAL_STEP_INPUTS = ("x", "lam", "xi", "ref", "p", "k", "ki", "cfg")
INTEGRAL_STEP_OUTPUTS = ("tail", "u", "v", "lam_next", "xi_next", "flags", "eta")
GOVERNOR_INPUTS = ("x", "ref", "p", "k", "gov")
GOVERNOR_OUTPUTS = ("ref_gov", "g", "rho", "rho_nominal", "governed")
# Accepted-domain guards the C API enforces (rendered as exact ROBOFISH_R(hex) macros).
GUARD_NAMES = ("DT_MAX", "ZETA_DT_MAX", "HALF_PI")
ZETA_GAINS = HOLD.zeta  # the gains of the max(zeta) * dt rule (domain.HOLD, also the Python check_hold)
TOLERANCES = T.TOLERANCES  # re-exported: embedded/golden.py and the PIL comparison read it from here
# The C names robofish.c calls (and includes the headers of); the serialised functions of ROBOFISH_SOURCE_SHA256.
KERNELS = {
    "controller_step": "robofish_controller_step",
    "controller_step_integral": "robofish_controller_step_integral",
    "reference_governor": "robofish_reference_governor",
}
ENTRY_VECTORS = ("p", "k", "cfg", "ki", "gov")  # index macros from their parameter tables (with defaults, rules)
RULE_CODE = {"any": 0, "positive": 1, "nonnegative": 2, "negative_or_zero": 3, "negative": 4}


def c_literal(value: float) -> str:
    """Exact C99 literal of a double (hex float), valid for both precisions via ROBOFISH_R()."""
    if not math.isfinite(value):
        raise ValueError(f"non-finite value {value!r}")
    return float(value).hex()


def source_sha256(ctx: dict[str, Any]) -> str:
    """ROBOFISH_SOURCE_SHA256: the SHA-256 of the text ``sha256sum`` prints for the serialised functions of the
    API (generated/casadi/<name>.casadi in KERNELS order), i.e. ``sha256sum a b c | sha256sum`` in that folder."""
    lines = "".join(f"{ctx['functions'][n]['serialized_sha256']}  {n}.casadi\n" for n in KERNELS)
    return hashlib.sha256(lines.encode()).hexdigest()


def _comment(text: str) -> str:
    return " ".join(str(text).split()).replace("*/", "* /")


def _port(p: dict[str, Any]) -> dict[str, Any]:
    """A port of the generator's function context, for the templates (element identifiers for the macros)."""
    units = list(p["units"])
    return {
        "name": p["name"],
        "size": int(p["size"]),
        "doc": _comment(p["doc"]),
        "macro": p["name"].upper(),
        "elements": list(p["idents"]) if p["size"] > 1 and p["name"] not in ENTRY_VECTORS else [],
        "units": units[0] if len(set(units)) == 1 else ", ".join(units),
    }


def _entries(raw: list[dict[str, Any]], prefix: str, vec: str) -> list[dict[str, Any]]:
    out = []
    for i, e in enumerate(raw):
        rule = e["rule"]
        if rule not in RULE_CODE:
            raise ValueError(f"unknown rule {rule!r} for {vec} entry {e['name']}")
        out.append(
            {
                "index": i,
                "name": e["name"],
                "macro": f"{prefix.upper()}_{vec.upper()}_{e['ident'].upper()}",
                "default": float(e["default"]),
                "literal": c_literal(float(e["default"])),
                "unit": str(e["unit"]),
                "doc": _comment(e["doc"]),
                "rule": rule,
                "rule_code": RULE_CODE[rule],
            }
        )
    if len({e["macro"] for e in out}) != len(out):
        raise ValueError(f"duplicate {vec} macros")
    return out


def _symbols(vec: str, entries: list[dict[str, Any]]) -> dict[sp.Symbol, str]:
    return {sp.Symbol(e["name"], real=True): f"{vec}[{e['macro']}]" for e in entries}


def _element_rules(vec: str, rules: Any, entries: list[dict[str, Any]], prefix: str) -> list[dict[str, str]]:
    """A rule table (domain.CFG_RULES, GOV_RULES) as C conditions on vec[MACRO] and the guard macros."""
    macros = {e["name"]: e["macro"] for e in entries}
    P = prefix.upper()

    def operand(tok: str) -> str:
        neg, name = (True, tok[1:]) if tok.startswith("-") else (False, tok)
        if name in macros:
            text = f"{vec}[{macros[name]}]"
        elif name in GUARD_NAMES:
            text = f"{P}_{name}"
        else:
            x = float(name)  # a number (ValueError otherwise)
            text = f"{P}_R({int(x) if x == int(x) else x!r})"
        return f"-{text}" if neg else text

    out = []
    for element, comparisons, _msg in rules:
        if element not in macros:
            raise ValueError(f"{vec} rule for unknown element {element!r}")
        out.append(
            {
                "element": element,
                "macro": macros[element],
                "text": rule_text(comparisons),
                "c_expr": " && ".join(f"{operand(a)} {op} {operand(b)}" for a, op, b in comparisons),
            }
        )
    return out


def _binding(ctx: dict[str, Any], name: str, inputs: tuple[str, ...], outputs: tuple[str, ...]) -> dict[str, Any]:
    """C names and work sizes of the generated function ``name``. Its inputs must be ``inputs`` (the C passes
    them); its outputs must start with ``outputs`` (the C reads those positions; outputs appended after them are
    skipped with NULL result pointers, so a new output needs no change here: append, never reorder)."""
    fn = ctx["functions"][name]
    if fn["c_name"] != KERNELS[name] or fn["c_name_f32"] != KERNELS[name] + "_f32":
        raise ValueError(f"{name}: C name {fn['c_name']} differs from the one robofish.c calls ({KERNELS[name]})")
    if fn["role"] != KERNEL:
        raise ValueError(f"{name}: robofish.c calls it, so its role must be {KERNEL!r}, not {fn['role']!r}")
    got_in, got_out = tuple(i["name"] for i in fn["inputs"]), tuple(o["name"] for o in fn["outputs"])
    if got_in != inputs or got_out[: len(outputs)] != outputs:
        raise ValueError(f"{name}: ports {got_in} -> {got_out} differ from the C API's inputs {inputs} -> {outputs}")
    return {
        "c_name": fn["c_name"],
        "c_name_f32": fn["c_name_f32"],
        "header": fn["header"],
        "header_f32": fn["header_f32"],
        "source": f"{KERNEL}/{fn['c_name']}.c",
        "source_f32": f"{KERNEL}/{fn['c_name_f32']}.c",
        "sz_arg": int(fn["sz_arg"]),
        "sz_res": int(fn["sz_res"]),
        "sz_iw": int(fn["sz_iw"]),
        "sz_w": int(fn["sz_w"]),
        "n_instructions": int(fn["n_instructions"]),
        "n_in": len(got_in),
        "n_out": len(got_out),
        "sizes": {p["name"]: int(p["size"]) for p in (*fn["inputs"], *fn["outputs"])},
    }


def _status() -> dict[str, Any]:
    by_name = {s.name: s for s in T.STATUS}
    return {
        "status": [
            {"name": s.name, "bit": f"0x{s.bit:04X}", "doc": _comment(s.doc)}
            for s in sorted(T.STATUS, key=lambda s: s.bit)
        ],
        "status_messages": [{"name": n, "message": by_name[n].message} for n in T.STATUS_PRIORITY],
        "flag_mask": f"0x{T.FLAG_MASK:04X}",
        "err_mask": f"0x{T.ERR_MASK:04X}",
        "nonfinite": list(T.NONFINITE),
        "api_version": T.API_VERSION,
    }


def build_context(ctx: dict[str, Any]) -> dict[str, Any]:
    """Normalise the generator's ctx into the template context (pure function of ctx)."""
    prefix = str(ctx["prefix"])
    fn = _binding(ctx, "controller_step", STEP_INPUTS, STEP_OUTPUTS)
    step = ctx["functions"]["controller_step"]
    ins, outs = [_port(p) for p in step["inputs"]], [_port(p) for p in step["outputs"]]
    xi = next(_port(p) for p in ctx["functions"]["controller_step_integral"]["inputs"] if p["name"] == "xi")
    sizes = fn["sizes"]
    params = _entries(ctx["params"], prefix, "p")
    gains = _entries(ctx["gains"], prefix, "k")
    cfg = _entries(ctx["cfg"], prefix, "cfg")
    for name, n in (("p", len(params)), ("k", len(gains)), ("cfg", len(cfg))):
        if sizes[name] != n:
            raise ValueError(f"input {name} has size {sizes[name]} but ctx lists {n} entries")
    if [c["name"] for c in cfg][:4] != ["dt", "alpha0_min", "alpha0_max", "alpha_a_max"]:
        raise ValueError(f"cfg order {[c['name'] for c in cfg]} != dt, alpha0_min, alpha0_max, alpha_a_max")
    by_name = {g["name"]: g for g in gains}
    if any(n not in by_name for n in ZETA_GAINS):
        raise ValueError(f"gains must include {ZETA_GAINS} (the max(zeta) * dt rule)")
    zeta_idx = [by_name[n]["index"] for n in ZETA_GAINS]
    if zeta_idx != list(range(zeta_idx[0], zeta_idx[0] + len(zeta_idx))):
        raise ValueError(f"the hold rule's gains {ZETA_GAINS} must be contiguous in k (robofish_dt_ok loops over them)")
    if sizes["tail"] != 2 or sizes["flags"] != 3 or sizes["lam"] != sizes["lam_next"]:
        raise ValueError("unexpected controller_step output sizes")
    step_int = _binding(ctx, "controller_step_integral", INTEGRAL_STEP_INPUTS, INTEGRAL_STEP_OUTPUTS)
    governor = _binding(ctx, "reference_governor", GOVERNOR_INPUTS, GOVERNOR_OUTPUTS)
    ki = _entries(ctx["integral_gains"], prefix, "ki")
    gov = _entries(ctx["governor"], prefix, "gov")
    if step_int["sizes"]["ki"] != len(ki) or governor["sizes"]["gov"] != len(gov) or step_int["sizes"]["xi"] != 2:
        raise ValueError("integral-law port sizes differ from the ki / governor entries")
    preset = ctx["gain_presets"]["sampled_data"]
    integral = {
        "step": step_int,
        "governor": governor,
        "ki": ki,
        "gov": gov,
        "n_xi": step_int["sizes"]["xi"],
        "sampled_data_gains": [
            {"name": g["name"], "literal": c_literal(float(preset.get(g["name"], g["default"])))} for g in gains
        ],
    }
    p_sym, k_sym = _symbols("p", params), _symbols("k", gains)
    param_rules = [
        {"expr": text, "c_expr": c_code(rel, p_sym), "doc": _comment(msg)} for text, rel, msg in ctx["param_rules"]
    ]
    gain_conditions = [
        {
            "expr": f"{c['expr']} > 0",
            "c_expr": c_code(sp.StrictGreaterThan(c["expr"], 0), k_sym),
            "doc": _comment(c["why"]),
        }
        for c in ctx["gain_conditions"]
    ]
    if len(gain_conditions) > 30:
        raise ValueError("more than 30 gain conditions do not fit the int bitmask")
    guards = ctx["guards"]
    return {
        "prefix": prefix,
        "PREFIX": prefix.upper(),
        "api_dir": API,
        "kernel_dir": KERNEL,
        "test_dir": TEST,
        "include_dirs": list(API_INCLUDE_DIRS),
        "casadi_version": str(ctx["casadi_version"]),
        "fn": fn,
        "inputs": ins,
        "outputs": outs,
        "extra_vectors": [xi],  # vectors of the integral law with index macros (ki, gov: their entry tables)
        "sizes": sizes,
        "params": params,
        "gains": gains,
        "cfg": cfg,
        "param_rules": param_rules,
        "cfg_rules": _element_rules("cfg", ctx["cfg_rules"], cfg, prefix),
        "gov_rules": _element_rules("gov", ctx["gov_rules"], gov, prefix),
        "gain_conditions": gain_conditions,
        "guards": {n: c_literal(float(guards[n])) for n in GUARD_NAMES},
        "guard_values": {n: float(guards[n]) for n in GUARD_NAMES},
        "zeta_macros": [by_name[n]["macro"] for n in ZETA_GAINS],
        "source_files": [f"{n}.casadi" for n in KERNELS],
        "source_sha256": source_sha256(ctx),
        "tol": T.TOLERANCES,
        "ill_conditioned": f"0x{T.GOLDEN_ILL_CONDITIONED_F32:X}",
        "integral": integral,
        **_status(),
    }


def render_c_api(env: jinja2.Environment, ctx: dict[str, Any], out_dir: pathlib.Path) -> list[pathlib.Path]:
    """Render every template of ``templates/c`` into ``out_dir`` and copy the hand-written C of ``csrc/``; return
    the written paths (render order, then the copies)."""
    tctx = build_context(ctx)
    # Our templates are written for trim_blocks/lstrip_blocks; overlay so the caller's choice does not matter.
    env = env.overlay(
        trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True, undefined=jinja2.StrictUndefined
    )
    out_dir = pathlib.Path(out_dir)
    # Render everything first, then write: a template error leaves out_dir untouched (no half-rendered API).
    rendered = []
    for tname, oname in TEMPLATES:
        template = env.get_template(f"{TEMPLATE_DIR}/{tname}")
        text = template.render(**tctx, template_name=f"templates/{TEMPLATE_DIR}/{tname}")
        if not text.endswith("\n"):
            text += "\n"
        rendered.append((out_dir / oname.format(prefix=tctx["prefix"]), text))
    for folder, name in HAND_WRITTEN:
        banner = f"/* COPIED by `make generate` from csrc/{name} (hand-written; edit that file, not this copy). */\n"
        rendered.append((out_dir / folder / name, banner + (CSRC / name).read_text(encoding="utf-8")))
    written = []
    for path, text in rendered:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8", newline="\n")
        written.append(path)
    return written
