"""Four-lane batch kernels: the emitted double C of one function, statement by statement on 4 rows at once.

``lane_kernel(c_name, source, n_in, n_out, shared)`` reads the body of the CasADi function in ``source`` (the
final double C that ``emit_c.emit`` wrote, reciprocal sharing and fmax/fmin helpers included) and returns a C
function ``<c_name>_x4`` that evaluates rows begin..end-1 of a batch four at a time with GCC vector types
(``vector_size(32)``: AVX2 when the CPU has it, chosen at run time by
``templates/c/robofish_batch_lanes.c.jinja``), the statements that depend only on the ``shared`` inputs hoisted.
Each statement becomes the same IEEE operation on every lane, in the same order, so each row is bit-identical
to a single call:

- + - * / and negation, sqrt (IEEE, correctly rounded), fabs (sign bit) and constants: vector operations;
- ``c ? y : 0``, ``!c``, comparisons, ``&&``, ``||``, ``casadi_sign``: bit masks, with C's truth rules (NaN is
  true, -0 is false) and the 1.0 / +0.0 results of the scalar code;
- ``casadi_fmax`` / ``casadi_fmin``: the same compares and select as the helpers ``emit_c`` writes (C99 fmax /
  fmin, ``y`` for +0 / -0);
- sin, cos, atan, atan2 (and every other libm call): the scalar libm, lane by lane (vector libms round
  differently from the scalar one).

A statement of any other form raises ``LaneError``, and ``make generate`` fails: a function of up to
LANE_MAX_OPS instructions gets a translated kernel or none is written, never a guessed one.
"""

from __future__ import annotations

import re

from .spec import FunctionSpec

LANES = 4
# Functions of up to this many CasADi instructions get a lane kernel: the laws, controller steps, governor,
# dynamics, maps, single RK4 steps and the EKF update. The beats (34 000 to 530 000 instructions), the EKF
# prediction and the Jacobians run row by row (see docs/runtime.md, "Batches", for the compile-time cost).
LANE_MAX_OPS = 1500
# Inputs that a batch over states usually broadcasts (model parameters, gains, settings, step size): the
# statements that depend on them and on constants only are hoisted out of the per-row work (``lane_kernel``).
SHARED_PORTS = frozenset({"p", "k", "ki", "cfg", "gov", "h"})


def has_lane_kernel(spec: FunctionSpec) -> bool:
    """Whether ``spec`` gets a lane kernel: a double variant of at most LANE_MAX_OPS instructions."""
    return "double" in spec.precisions and spec.op_count <= LANE_MAX_OPS


def shared_inputs(names: list[str]) -> frozenset[int]:
    """The indices of the inputs among ``names`` (a function's input names) that are SHARED_PORTS."""
    return frozenset(k for k, name in enumerate(names) if name in SHARED_PORTS)


class LaneError(ValueError):
    """A statement of the emitted C that the lane translator does not know."""


_BODY_RE = re.compile(
    r"^static int casadi_f0\(const casadi_real\*\* arg, casadi_real\*\* res, casadi_int\* iw, casadi_real\* w, "
    r"int mem\) \{\n(.*?)\n\}$",
    re.M | re.S,
)
_V = r"[ar]\d+"  # a temporary of the CasADi body, or a shared reciprocal of emit_c._share_reciprocals
_NUM = r"-?\d+\.\d*(?:e[-+]?\d+)?"
_VECTOR_LIBM = {"sqrt": "RF_SQRT"}
_LANE_LIBM_1 = {"sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "exp", "expm1", "log",
                "log1p", "floor", "ceil", "erf"}
_LANE_LIBM_2 = {"atan2", "pow", "fmod"}

_RULES: list[tuple[re.Pattern[str], str]] = [
    (re.compile(rf"^casadi_real ((?:{_V}, )*{_V});$"), "decl"),
    (re.compile(rf"^({_V})=arg\[(\d+)\]\? arg\[\2\]\[(\d+)\] : 0;$"), "load"),
    (re.compile(rf"^if \(res\[(\d+)\]!=0\) res\[\1\]\[(\d+)\]=({_V});$"), "store"),
    (re.compile(rf"^({_V})=({_NUM});$"), "const"),
    (re.compile(rf"^({_V})=\(({_V}|{_NUM})([-+*/])({_V})\);$"), "binop"),
    (re.compile(rf"^({_V})=\(-({_V})\);$"), "neg"),
    (re.compile(rf"^({_V})=\(({_V})\?({_V}):0\);$"), "select_zero"),
    (re.compile(rf"^({_V})=\(!({_V})\);$"), "not"),
    (re.compile(rf"^({_V})=\(({_V})(<=|<|==|!=)({_V})\);$"), "compare"),
    (re.compile(rf"^({_V})=\(({_V})(&&|\|\|)({_V})\);$"), "logic"),
    (re.compile(rf"^({_V})=casadi_(sq|fabs|sign)\(({_V})\);$"), "helper1"),
    (re.compile(rf"^({_V})=casadi_(fmax|fmin)\(({_V}),({_V})\);$"), "minmax"),
    (re.compile(rf"^({_V})=(\w+)\(({_V})\);$"), "libm1"),
    (re.compile(rf"^({_V})=(\w+)\(({_V}),({_V})\);$"), "libm2"),
]


def _operand(tok: str) -> str:
    return tok if re.fullmatch(_V, tok) else f"RF_V({tok})"


_VAR_RE = re.compile(rf"\b({_V})\b")


def _translate(stmt: str, n_in: int, n_out: int) -> tuple[str, str]:
    """One scalar statement as its 4-lane form, and its kind (the name of the rule that matched)."""
    for rx, kind in _RULES:
        m = rx.match(stmt)
        if not m:
            continue
        g = m.groups()
        if kind == "decl":
            return f"rf_v4 {g[0]};", kind
        if kind == "load":
            k, j = int(g[1]), int(g[2])
            if k >= n_in:
                raise LaneError(f"argument {k} of a function with {n_in} inputs: {stmt}")
            return f"{g[0]}=(rf_v4){{" + ", ".join(f"A{k}_{lane}[{j}]" for lane in range(LANES)) + "};", kind
        if kind == "store":
            k = int(g[0])
            if k >= n_out:
                raise LaneError(f"result {k} of a function with {n_out} outputs: {stmt}")
            return f"RF_STORE({k}, {g[1]}, {g[2]});", kind
        if kind == "const":
            return f"{g[0]}=RF_V({g[1]});", kind
        if kind == "binop":
            return f"{g[0]}=({_operand(g[1])}{g[2]}{g[3]});", kind
        if kind == "neg":
            return f"{g[0]}=(-{g[1]});", kind
        if kind == "select_zero":
            return f"{g[0]}=RF_SELZ({g[1]},{g[2]});", kind
        if kind == "not":
            return f"{g[0]}=RF_BOOL({g[1]}==RF_V(0.));", kind
        if kind == "compare":
            return f"{g[0]}=RF_BOOL({g[1]}{g[2]}{g[3]});", kind
        if kind == "logic":
            op = "&" if g[2] == "&&" else "|"
            return f"{g[0]}=RF_BOOL(({g[1]}!=RF_V(0.)){op}({g[3]}!=RF_V(0.)));", kind
        if kind == "helper1":
            macro = {"sq": "RF_SQ", "fabs": "RF_FABS", "sign": "rf_sign"}[g[1]]
            return f"{g[0]}={macro}({g[2]});", kind
        if kind == "minmax":
            return f"{g[0]}=rf_{g[1]}({g[2]},{g[3]});", kind
        if kind == "libm1":
            if g[1] in _VECTOR_LIBM:
                return f"{g[0]}={_VECTOR_LIBM[g[1]]}({g[2]});", kind
            if g[1] not in _LANE_LIBM_1:
                raise LaneError(f"unknown function {g[1]}: {stmt}")
            lanes = ", ".join(f"{g[1]}({g[2]}[{lane}])" for lane in range(LANES))
            return f"{g[0]}=(rf_v4){{{lanes}}};", kind
        if kind == "libm2":
            if g[1] not in _LANE_LIBM_2:
                raise LaneError(f"unknown function {g[1]}: {stmt}")
            lanes = ", ".join(f"{g[1]}({g[2]}[{lane}],{g[3]}[{lane}])" for lane in range(LANES))
            return f"{g[0]}=(rf_v4){{{lanes}}};", kind
    raise LaneError(f"statement not translated: {stmt}")


def _statements(c_name: str, source: str) -> list[str]:
    """The statements of the one CasADi function body in ``source``, up to its ``return 0;``."""
    if len(re.findall(r"^static int casadi_f\d+\(", source, re.M)) != 1:
        raise LaneError(f"{c_name}: not exactly one CasADi function body")
    m = _BODY_RE.search(source)
    if m is None:
        raise LaneError(f"{c_name}: no CasADi function body")
    out: list[str] = []
    for line in m.group(1).split("\n"):
        stmt = line.strip()
        if not stmt or stmt.startswith("(void)arg;"):
            continue
        if stmt == "return 0;":
            return out
        out.append(stmt)
    raise LaneError(f"{c_name}: the body does not end with return 0")


def lane_kernel(c_name: str, source: str, n_in: int, n_out: int, shared: frozenset[int] = frozenset()) -> str:
    """The C of ``<c_name>_x4`` from the emitted double ``source`` of ``c_name``: rows begin..end-1 of a batch
    (end - begin a multiple of 4), four at a time.

    ``shared`` are the inputs (by index) that a batch usually broadcasts (parameters, gains, settings). The
    statements that depend on them and on constants only are hoisted: evaluated for the first four rows and
    kept while every shared input has stride 0, evaluated again for every four rows otherwise. Raises LaneError
    if the source holds more than one CasADi function or a statement of an unknown form."""
    stmts = _statements(c_name, source)
    text: list[str] = []
    kind: list[str] = []
    defines: list[str | None] = []  # the temporary a statement assigns (None: a declaration or a store)
    uses: list[list[str]] = []  # the temporaries it reads
    port: list[int] = []  # the input a load reads, the result a store writes (-1 otherwise)
    for stmt in stmts:
        t, k = _translate(stmt, n_in, n_out)
        text.append(t)
        kind.append(k)
        lhs, _, rhs = stmt.partition("=")
        m = re.match(r"^(?:\w+=arg|if \(res)\[(\d+)\]", stmt) if k in ("load", "store") else None
        port.append(int(m.group(1)) if m else -1)
        defines.append(None if k in ("decl", "store") else lhs)
        uses.append([] if k == "decl" else _VAR_RE.findall(stmt.rsplit("=", 1)[1] if k == "store" else rhs))
    # is_shared[n]: statement n depends on shared inputs and constants only; needed[n]: its value is read by a
    # statement that is not (or stored), so the row part must get it (from pre[slot], or as the constant)
    is_shared = [False] * len(stmts)
    needed = [False] * len(stmts)
    current: dict[str, int] = {}  # temporary -> the statement whose value it holds
    used_in = {port[n] for n in range(len(stmts)) if kind[n] == "load"}
    used_out = {port[n] for n in range(len(stmts)) if kind[n] == "store"}
    for n in range(len(stmts)):
        if kind[n] == "decl":
            continue
        if kind[n] == "load":
            is_shared[n] = port[n] in shared
        elif kind[n] != "store":
            is_shared[n] = all(v in current and is_shared[current[v]] for v in uses[n])
        if not is_shared[n]:
            for v in uses[n]:
                if v in current and is_shared[current[v]]:
                    needed[current[v]] = True
        d = defines[n]
        if d is not None:
            current[d] = n
    slot: dict[int, int] = {}
    for n in range(len(stmts)):
        if needed[n] and kind[n] != "const":
            slot[n] = len(slot)
    pre: list[str] = []
    row: list[str] = []
    decls: list[str] = []
    for n in range(len(stmts)):
        if kind[n] == "decl":
            decls.append("  " + text[n])
        elif is_shared[n]:
            pre.append("      " + text[n])
            if n in slot:
                pre.append(f"      pre[{slot[n]}]={defines[n]};")
                row.append(f"    {defines[n]}=pre[{slot[n]}];")
            elif needed[n]:  # a constant
                row.append("    " + text[n])
        else:
            row.append("    " + text[n])
    shared_used = sorted(used_in & shared)
    lines = [
        f"/* {c_name}: {len(pre) - len(slot)} of {len(stmts) - len(decls)} statements hoisted */",
        f"RF_LANES int {c_name}_x4(const double *const *in_base, const long *in_stride, double *const *out_base,",
        "        const long *out_stride, long begin, long end)",
        "{",
        *decls,
    ]
    if slot:
        lines.append(f"  rf_v4 pre[{len(slot)}] = {{{{0.}}}};  /* set for the first four rows (zeroed: no warning) */")
    cond = " && ".join(f"in_stride[{k}] == 0" for k in shared_used) or "1"
    lines += [f"  const int shared = {cond};", "  long i;"]
    lines.append("  for (i = begin; i < end; i += 4) {")
    lines += [f"    RF_IN({k});" for k in sorted(used_in)]
    lines += [f"    RF_OUT({k});" for k in sorted(used_out)]
    if pre:
        lines += ["    if (i == begin || !shared) {", *pre, "    }"]
    lines += row
    lines += ["  }"]
    if not used_out:
        lines.append("  (void)out_base; (void)out_stride;")
    if not used_in:
        lines.append("  (void)in_base;")
    if not used_in and not shared_used:
        lines.append("  (void)in_stride;")
    lines += ["  (void)shared;", "  return 0;", "}"]
    return "\n".join(lines) + "\n"
