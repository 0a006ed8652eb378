"""Render the stable embedded C API (``templates/c/*.jinja``) into ``generated/c``.

``render_c_api(env, ctx, out_dir)`` is called by the generator after the CasADi C files are written.
It renders, deterministically (no timestamps, no absolute paths):

- ``robofish.h`` / ``robofish.c``: the allocation-free, name-prefixed C99 API wrapping the CasADi
  function ``controller_step`` (double, or float32 with ``-DROBOFISH_FLOAT32``);
- ``robofish_test_harness.c``: host golden-vector harness (reads a text file, may use stdio);
- ``robofish_fw_main.c``, ``robofish_startup.c``, ``robofish_mps2_an386.ld``: the test firmware (QEMU,
  semihosting: Cortex-M4F mps2-an386, Cortex-M3 mps2-an385, RISC-V virt) that checks golden vectors compiled in
  as a C array; ``robofish_fw_port.h``: its per-architecture instruction counter and semihosting call;
- ``robofish_pil_main.c``: the processor-in-the-loop firmware (robofish_init / robofish_step_full per frame
  received over semihosting from robofish.runtime.pil);
- ``robofish.mk``: a Makefile fragment listing sources and flags for firmware projects.

Context keys read (others are ignored): ``prefix``, ``casadi_version``,
``functions.controller_step.{c_name, c_name_f32, header, header_f32, inputs, outputs, sz_arg, sz_res,
sz_iw, sz_w, n_instructions}``, ``params``/``gains``/``cfg`` entries ``{name, default, unit?, doc?, rule?}``.
``gain_conditions`` (optional: ``[{text, why}]``, the Lyapunov gain conditions) become
``robofish_check_gain_conditions``. Validity rules missing from the context are taken from ``derivation.params`` (by name); the
parameter combination rules (``m_b - m_ax > 0`` ...) from ``ctx["param_rules"]`` if present, else from
``derivation.params.PARAM_COMBINATION_RULES``; both kinds of rule go through ``_expr_to_c`` (numbers as
``PREFIX_R(n)``). ``guards`` (the generator's GUARDS) supplies ``DT_MAX``, ``ZETA_DT_MAX`` and ``HALF_PI``, rendered
as header macros and enforced by init/step together with the gains ``zeta_1..zeta_4`` (max(zeta) * dt rule).
The cfg rules come from ``ctx["cfg_rules"]`` if present, else ``domain.CFG_RULES`` (the table the Python
validated call is rendered from too).
``TOLERANCES`` is the one definition of the golden-vector tolerances (harness, firmware, embedded/golden.py).
"""

from __future__ import annotations

import math
import pathlib
import re
from typing import Any

import jinja2

from .domain import CFG_RULES, cfg_rule_text, translate

TEMPLATE_DIR = "c"
# (template, output file) in render order.
TEMPLATES: tuple[tuple[str, str], ...] = (
    ("robofish.h.jinja", "{prefix}.h"),
    ("robofish.c.jinja", "{prefix}.c"),
    ("robofish_test_harness.c.jinja", "{prefix}_test_harness.c"),
    ("robofish_fw_port.h.jinja", "{prefix}_fw_port.h"),
    ("robofish_fw_main.c.jinja", "{prefix}_fw_main.c"),
    ("robofish_pil_main.c.jinja", "{prefix}_pil_main.c"),
    ("robofish_startup.c.jinja", "{prefix}_startup.c"),
    ("robofish_mps2_an386.ld.jinja", "{prefix}_mps2_an386.ld"),
    ("robofish.mk.jinja", "{prefix}.mk"),
)

# Expected order of the controller_step arguments/results (docs/interfaces.md); checked against ctx.
STEP_INPUTS = ("x", "lam", "ref", "p", "k", "cfg")
STEP_OUTPUTS = ("tail", "u", "v", "lam_next", "flags", "eta")
# Per-element names for the vectors whose names are not in ctx (docs/interfaces.md).
ELEMENT_NAMES = {
    "x": ("X", "Y", "psi", "V_cx", "V_cy", "omega_z"),
    "lam": ("lambda_1", "lambda_2", "lambda_3", "lambda_4"),
    "ref": ("X_r", "X_r1", "X_r2", "X_r3", "Y_r", "Y_r1", "Y_r2", "Y_r3", "u_r", "u_r1", "u_r2"),
    "tail": ("alpha_0", "alpha_a"),
    "u": ("u_1", "u_2"),
    "v": ("v_1", "v_2"),
    "lam_next": ("lambda_1", "lambda_2", "lambda_3", "lambda_4"),
    "flags": ("saturated", "ref_slow", "eta_singular"),
}
ELEMENT_UNITS = {
    "x": "m, m, rad, m/s, m/s, rad/s",
    "lam": "m, m/s, rad, rad/s",
    "ref": "m, m/s, m/s^2, m/s^3, m, m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3",
    "tail": "rad, rad",
    "u": "1 (rad^2, rad^3)",
    "v": "1 (rad^2, rad^3)",
    "lam_next": "m, m/s, rad, rad/s",
    "flags": "0.0/1.0",
}
# Accepted-domain guards the C API enforces (the generator's GUARDS; defaults only for stand-alone rendering).
GUARD_NAMES = ("DT_MAX", "ZETA_DT_MAX", "HALF_PI")
GUARD_DEFAULTS = {"DT_MAX": 5.0, "ZETA_DT_MAX": 16.0, "HALF_PI": math.pi / 2}
ZETA_GAINS = ("zeta_1", "zeta_2", "zeta_3", "zeta_4")

# Golden-vector tolerances: the one source, rendered into the host harness and the test firmware and imported
# by embedded/golden.py. Per output element err = |c - e| / max(|e|, floor): relative, with an absolute floor
# (rad for the tail, the outputs' units for u, v, lam_next) below which the allowance is tol * floor.
# u, v, lam_next: floor 1e-3 in both precisions (their elements are O(0.01..1); lambda elements that are 0 up to
# roundoff come out as +-1e-18 on the target, whose newlib libm differs from glibc by an ulp).
TOLERANCES = {
    "double": {"tail": 1e-12, "floor_tail": 1e-9, "other": 1e-12, "floor_other": 1e-3},
    # float32 tail floor 1e-3 rad (0.057 deg; allowance 1e-7 rad below it): alpha_0 = v2 / A where v2 comes from a
    # cancellation in the law, so tiny alpha_0 carry float32 errors of ~1e-8 rad absolute (docs/embedded.md).
    "float32": {"tail": 1e-4, "floor_tail": 1e-3, "other": 1e-4, "floor_other": 1e-3},
}


_RULE_CODE = {"any": 0, "positive": 1, "nonnegative": 2, "negative_or_zero": 3, "negative": 4}


def _c_literal(value: float) -> str:
    """Exact C99 literal of a double (hex float), valid for both precisions via ROBOFISH_R()."""
    if not math.isfinite(value):
        raise ValueError(f"non-finite default {value!r}")
    return float(value).hex()


def _derivation_params():
    """derivation.params (the source of the fallback validity rules), or None when not importable."""
    try:
        from robofish.derivation import params as dp  # type: ignore
    except Exception:  # pragma: no cover - package not importable
        try:
            from derivation import params as dp  # type: ignore
        except Exception:
            return None
    return dp


def _fallback_rules(kind: str) -> dict[str, str]:
    dp = _derivation_params()
    if dp is None:
        return {}
    return {e.name: e.rule for e in (dp.PARAMS if kind == "params" else dp.GAINS)}


def _fallback_combination_rules() -> list[tuple[str, str]]:
    dp = _derivation_params()
    return list(getattr(dp, "PARAM_COMBINATION_RULES", ())) if dp is not None else []


def _macro(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9]", "_", name).upper()


def _entries(kind: str, raw: list[dict[str, Any]], prefix: str, vec: str) -> list[dict[str, Any]]:
    fallback = _fallback_rules(kind) if kind in ("params", "gains") else {}
    out = []
    seen = set()
    for i, e in enumerate(raw):
        name = str(e["name"])
        macro = f"{prefix.upper()}_{vec.upper()}_{_macro(name)}"
        if macro in seen:
            raise ValueError(f"duplicate {kind} macro {macro}")
        seen.add(macro)
        rule = e.get("rule", fallback.get(name, "positive" if kind == "gains" else "any"))
        if rule not in _RULE_CODE:
            raise ValueError(f"unknown rule {rule!r} for {kind} entry {name}")
        out.append(
            {
                "index": i,
                "name": name,
                "macro": macro,
                "default": float(e["default"]),
                "literal": _c_literal(float(e["default"])),
                "unit": str(e.get("unit", "")),
                "doc": " ".join(str(e.get("doc", "")).split()).replace("*/", "* /"),
                "rule": rule,
                "rule_code": _RULE_CODE[rule],
            }
        )
    return out


def _combination_rules(ctx: dict[str, Any], params: list[dict[str, Any]], prefix: str) -> list[dict[str, str]]:
    rules = ctx.get("param_rules")
    if rules is None:
        rules = _fallback_combination_rules()
    names = {p["name"]: p["macro"] for p in params}
    out = []
    for rule in rules:
        expr, msg = (rule["expr"], rule.get("doc", "")) if isinstance(rule, dict) else (rule[0], rule[1])
        out.append({"expr": expr, "c_expr": _expr_to_c(expr, names, "p", prefix),
                    "doc": " ".join(str(msg).split()).replace("*/", "* /")})
    return out


def _expr_to_c(expr: str, names: dict[str, str], vec: str, prefix: str) -> str:
    """Translate a rule like 'K_1*K_Xe - 1/4 > 0' into C on vec[MACRO], numerals as PREFIX_R(n) (float-safe)."""

    def name(tok: str) -> str:
        if tok not in names:
            raise ValueError(f"unknown name {tok!r} in rule {expr!r}")
        return f"{vec}[{names[tok]}]"

    try:
        return translate(expr, name, lambda tok: f"{prefix.upper()}_R({tok})")
    except ValueError as exc:
        raise ValueError(f"cannot translate rule {expr!r} to C: {exc}") from None


def _cfg_rules(ctx: dict[str, Any], cfg: list[dict[str, Any]], prefix: str) -> list[dict[str, str]]:
    """The cfg rules (ctx["cfg_rules"], else domain.CFG_RULES) as C conditions on cfg[MACRO] and guard macros."""
    rules = ctx.get("cfg_rules") or CFG_RULES
    macros = {c["name"]: c["macro"] for c in cfg}
    P = prefix.upper()

    def operand(tok: str) -> str:
        neg, tok = (tok[0] == "-", tok[1:]) if tok.startswith("-") else (False, tok)
        if tok in macros:
            text = f"cfg[{macros[tok]}]"
        elif tok in GUARD_NAMES:
            text = f"{P}_{tok}"
        elif re.fullmatch(r"\d+\.?\d*(?:[eE][+-]?\d+)?", tok):
            text = f"{P}_R({tok})"
        else:
            raise ValueError(f"unknown operand {tok!r} in cfg rule")
        return f"-{text}" if neg else text

    out = []
    for element, comparisons, _msg in rules:
        if element not in macros:
            raise ValueError(f"cfg rule for unknown element {element!r}")
        c_expr = " && ".join(f"{operand(a)} {op} {operand(b)}" for a, op, b in comparisons)
        out.append({"element": element, "macro": macros[element], "c_expr": c_expr, "text": cfg_rule_text(comparisons)})
    return out


def _gain_conditions(ctx: dict[str, Any], gains: list[dict[str, Any]], prefix: str) -> list[dict[str, str]]:
    names = {g["name"]: g["macro"] for g in gains}
    out = []
    for c in ctx.get("gain_conditions", ()) or ():
        text = c["text"] if isinstance(c, dict) else str(c[0])
        why = c.get("why", "") if isinstance(c, dict) else (str(c[1]) if len(c) > 1 else "")
        if not re.search(r"[<>=]", text):  # the generator passes the expression that must be positive
            text = f"{text} > 0"
        out.append({"expr": text, "c_expr": _expr_to_c(text, names, "k", prefix),
                    "doc": " ".join(str(why).split()).replace("*/", "* /")})
    if len(out) > 30:
        raise ValueError("more than 30 gain conditions do not fit the int bitmask")
    return out


# The integral law and the governor behind robofish_init_integral / robofish_set_governor (compiled in with
# -DROBOFISH_WITH_INTEGRAL): their generated functions' argument / result orders, checked against ctx.
INTEGRAL_STEP_INPUTS = ("x", "lam", "xi", "ref", "p", "k", "ki", "cfg")
INTEGRAL_STEP_OUTPUTS = ("tail", "u", "v", "lam_next", "xi_next", "flags", "eta")
GOVERNOR_INPUTS = ("x", "ref", "p", "k", "gov")
GOVERNOR_OUTPUTS = ("ref_gov", "g", "rho", "rho_nominal", "governed")


def _function_binding(ctx: dict[str, Any], name: str, inputs: tuple[str, ...], outputs: tuple[str, ...]) -> dict[str, Any] | None:
    """C names and work sizes of the generated function ``name`` (None if the generator did not make it)."""
    fn = (ctx.get("functions") or {}).get(name)
    if fn is None:
        return None
    got_in, got_out = tuple(i["name"] for i in fn["inputs"]), tuple(o["name"] for o in fn["outputs"])
    if got_in != inputs or got_out != outputs:
        raise ValueError(f"{name}: ports {got_in} -> {got_out} differ from the C API's {inputs} -> {outputs}")
    return {
        "c_name": fn["c_name"], "c_name_f32": fn["c_name_f32"],
        "header": fn.get("header", fn["c_name"] + ".h"), "header_f32": fn.get("header_f32", fn["c_name_f32"] + ".h"),
        "source": fn.get("source", fn["c_name"] + ".c"), "source_f32": fn.get("source_f32", fn["c_name_f32"] + ".c"),
        "sz_arg": int(fn["sz_arg"]), "sz_res": int(fn["sz_res"]), "sz_iw": int(fn["sz_iw"]), "sz_w": int(fn["sz_w"]),
        "n_in": len(inputs), "n_out": len(outputs), "sizes": {p["name"]: int(p["size"]) for p in (*fn["inputs"], *fn["outputs"])},
    }


def build_context(ctx: dict[str, Any]) -> dict[str, Any]:
    """Normalise the generator's ctx into the template context (pure function of ctx)."""
    prefix = str(ctx.get("prefix", "robofish"))
    fn = ctx["functions"]["controller_step"]
    ins = [dict(i) for i in fn["inputs"]]
    outs = [dict(o) for o in fn["outputs"]]
    if tuple(i["name"] for i in ins) != STEP_INPUTS:
        raise ValueError(f"controller_step inputs {[i['name'] for i in ins]} != {list(STEP_INPUTS)}")
    if tuple(o["name"] for o in outs) != STEP_OUTPUTS:
        raise ValueError(f"controller_step outputs {[o['name'] for o in outs]} != {list(STEP_OUTPUTS)}")
    for v in ins + outs:
        v["size"] = int(v["size"])
        v["doc"] = " ".join(str(v.get("doc", "")).split()).replace("*/", "* /")
        v["elements"] = list(ELEMENT_NAMES.get(v["name"], ()))
        v["units"] = ELEMENT_UNITS.get(v["name"], "")
        v["macro"] = _macro(v["name"])
    sizes = {v["name"]: v["size"] for v in ins + outs}
    params = _entries("params", ctx["params"], prefix, "p")
    gains = _entries("gains", ctx["gains"], prefix, "k")
    cfg = _entries("cfg", ctx["cfg"], prefix, "cfg")
    for name, n in (("p", len(params)), ("k", len(gains)), ("cfg", len(cfg))):
        if sizes[name] != n:
            raise ValueError(f"input {name} has size {sizes[name]} but ctx lists {n} entries")
    cfg_names = [c["name"] for c in cfg]
    if cfg_names[:4] != ["dt", "alpha0_min", "alpha0_max", "alpha_a_max"]:
        raise ValueError(f"cfg order {cfg_names} != dt, alpha0_min, alpha0_max, alpha_a_max")
    by_name = {g["name"]: g["macro"] for g in gains}
    if any(n not in by_name for n in ZETA_GAINS):
        raise ValueError(f"gains must include {ZETA_GAINS} (the max(zeta) * dt rule)")
    zeta = [by_name[n] for n in ZETA_GAINS]
    zeta_idx = [next(g["index"] for g in gains if g["name"] == n) for n in ZETA_GAINS]
    if sizes["tail"] != 2 or sizes["flags"] != 3 or sizes["lam"] != sizes["lam_next"]:
        raise ValueError("unexpected controller_step output sizes")
    step_int = _function_binding(ctx, "controller_step_integral", INTEGRAL_STEP_INPUTS, INTEGRAL_STEP_OUTPUTS)
    governor = _function_binding(ctx, "reference_governor", GOVERNOR_INPUTS, GOVERNOR_OUTPUTS)
    integral = None
    if step_int is not None and governor is not None:
        ki = _entries("integral_gains", ctx["integral_gains"], prefix, "ki")
        gov = _entries("governor", ctx["governor"], prefix, "gov")
        if step_int["sizes"]["ki"] != len(ki) or governor["sizes"]["gov"] != len(gov) or step_int["sizes"]["xi"] != 2:
            raise ValueError("integral-law port sizes differ from the ki / governor entries")
        preset = (ctx.get("gain_presets") or {}).get("sampled_data", {})
        integral = {
            "step": step_int, "governor": governor, "ki": ki, "gov": gov,
            "sampled_data_gains": [{"name": g["name"], "literal": _c_literal(float(preset.get(g["name"], g["default"])))} for g in gains],
            "n_xi": step_int["sizes"]["xi"],
        }
    return {
        "prefix": prefix,
        "PREFIX": prefix.upper(),
        "casadi_version": str(ctx.get("casadi_version", "unknown")),
        "fn": {
            "c_name": fn["c_name"],
            "c_name_f32": fn["c_name_f32"],
            "header": fn.get("header", fn["c_name"] + ".h"),
            "header_f32": fn.get("header_f32", fn["c_name_f32"] + ".h"),
            "source": fn.get("source", fn["c_name"] + ".c"),
            "source_f32": fn.get("source_f32", fn["c_name_f32"] + ".c"),
            "sz_arg": int(fn["sz_arg"]),
            "sz_res": int(fn["sz_res"]),
            "sz_iw": int(fn["sz_iw"]),
            "sz_w": int(fn["sz_w"]),
            "n_instructions": int(fn.get("n_instructions", -1)),
        },
        "inputs": ins,
        "outputs": outs,
        "sizes": sizes,
        "params": params,
        "gains": gains,
        "cfg": cfg,
        "param_rules": _combination_rules(ctx, params, prefix),
        "cfg_rules": _cfg_rules(ctx, cfg, prefix),
        "gain_conditions": _gain_conditions(ctx, gains, prefix),
        "guards": {n: _c_literal(float((ctx.get("guards") or {}).get(n, GUARD_DEFAULTS[n]))) for n in GUARD_NAMES},
        "guard_values": {n: float((ctx.get("guards") or {}).get(n, GUARD_DEFAULTS[n])) for n in GUARD_NAMES},
        "zeta_macros": zeta,
        "zeta_contiguous": zeta_idx == list(range(zeta_idx[0], zeta_idx[0] + len(zeta_idx))),
        "tol": TOLERANCES,
        "integral": integral,
    }


def render_c_api(env: jinja2.Environment, ctx: dict[str, Any], out_dir: pathlib.Path) -> list[pathlib.Path]:
    """Render every template of ``templates/c`` into ``out_dir``; return the written paths (sorted by render order)."""
    tctx = build_context(ctx)
    # Our templates are written for trim_blocks/lstrip_blocks; overlay so the caller's choice does not matter.
    env = env.overlay(trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True, undefined=jinja2.StrictUndefined)
    out_dir = pathlib.Path(out_dir)
    # Render everything first, then write: a template error leaves out_dir untouched (no half-rendered API).
    rendered = []
    for tname, oname in TEMPLATES:
        template = env.get_template(f"{TEMPLATE_DIR}/{tname}")
        text = template.render(**tctx, template_name=f"templates/{TEMPLATE_DIR}/{tname}")
        if not text.endswith("\n"):
            text += "\n"
        rendered.append((out_dir / oname.format(prefix=tctx["prefix"]), text))
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for path, text in rendered:
        path.write_text(text, encoding="utf-8", newline="\n")
        written.append(path)
    return written
