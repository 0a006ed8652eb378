"""Emit C for one CasADi Function: double and float32 variants, with the generated-file banner.

The float32 variant is really float32: casadi_real = float, every libm call mapped to its single-precision
version (sinf, cosf, ...), every floating literal given an ``f`` suffix; it compiles with -Wdouble-promotion.
Unused-parameter casts are added so the code compiles with -std=c99 -Wall -Wextra -Werror -pedantic.
CasADi's fmax/fmin helpers are written out with a fixed choice between +0 and -0 (``_fixed_minmax``).
Divisions by one value are shared (``_share_reciprocals``): CasADi folds x * (1/y) back into x / y, so the
emitter, not the SX graph, turns the k >= 2 divisions by one temporary into one reciprocal and k products.
"""

from __future__ import annotations

import re
import tempfile
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import jinja2

from .spec import FunctionSpec

CASADI_VERSION: str = ca.__version__  # type: ignore[attr-defined]  # (casadi has no stubs for it)

_LIBM = (
    "sin cos tan asin acos atan atan2 sinh cosh tanh exp expm1 log log1p sqrt fabs fmax fmin pow floor ceil fmod erf"
).split()
_LIBM_RE = re.compile(r"(?<![\w.])(" + "|".join(_LIBM) + r")\(")
_LITERAL_RE = re.compile(r"(?<![\w.])(\d+\.\d*(?:[eE][+-]?\d+)?)(?![\w.])")
_SIG_RE = re.compile(
    r"^(static int casadi_f\d+\(const casadi_real\*\* arg, casadi_real\*\* res, casadi_int\* iw, "
    r"casadi_real\* w, int mem\) \{)$",
    re.M,
)
_MEM_ONLY_RE = re.compile(r"^(CASADI_SYMBOL_EXPORT void \w+\(int mem\) \{)$", re.M)


@dataclass(frozen=True)
class EmittedC:
    """The C source and header of one function in one precision."""

    c_name: str
    source: str
    header: str


def _casadi_codegen(fn: ca.Function, real: str) -> tuple[str, str]:
    with tempfile.TemporaryDirectory() as tmp:
        name = fn.name()
        cg = ca.CodeGenerator(f"{name}.c", {"with_header": True, "casadi_real": real, "casadi_int": "int"})
        cg.add(fn)
        cg.generate(tmp + "/")
        return Path(tmp, f"{name}.c").read_text(), Path(tmp, f"{name}.h").read_text()


_FUNC_RE = re.compile(r"^static int casadi_f\d+\(.*\{$")
_ASSIGN_RE = re.compile(r"^\s*(a\d+)=")
_DIV_RE = re.compile(r"^(\s*)(a\d+)=\(([^()/]+)/(a\d+)\);$")
_DECL_RE = re.compile(r"^\s*casadi_real a\d+[,;]")


def _share_reciprocals(src: str) -> str:
    """In every CasADi function body, replace the k >= 2 divisions ``d=(x/y);`` by one value of ``y`` (the same
    assignment of the temporary y: CasADi reuses temporaries) with ``r=(1./y);`` before the first of them and
    ``d=(x*r);``. Mathematically the same; rounding differs by at most an ulp per division."""
    lines = src.split("\n")
    out: list[str] = []
    i = 0
    while i < len(lines):
        out.append(lines[i])
        if not _FUNC_RE.match(lines[i]):
            i += 1
            continue
        j = i + 1
        while lines[j] != "}":
            j += 1
        body = lines[i + 1 : j]
        version: dict[str, int] = {}
        uses: dict[tuple[str, int], list[int]] = {}
        for n, line in enumerate(body):
            m = _DIV_RE.match(line)
            if m:
                key = (m.group(4), version.get(m.group(4), 0))
                uses.setdefault(key, []).append(n)
            a = _ASSIGN_RE.match(line)
            if a:
                version[a.group(1)] = version.get(a.group(1), 0) + 1
        shared = sorted((ns for ns in uses.values() if len(ns) >= 2), key=lambda ns: ns[0])
        if shared:
            first_use = {ns[0]: k for k, ns in enumerate(shared)}
            name_of = {n: f"r{k}" for k, ns in enumerate(shared) for n in ns}
            new_body: list[str] = []
            last_decl = max(n for n, line in enumerate(body) if _DECL_RE.match(line))
            for n, line in enumerate(body):
                if n in first_use:
                    m = _DIV_RE.match(line)
                    assert m is not None  # first_use holds division lines only
                    new_body.append(f"{m.group(1)}r{first_use[n]}=(1./{m.group(4)});")
                if n in name_of:
                    m = _DIV_RE.match(line)
                    assert m is not None  # name_of holds division lines only
                    line = f"{m.group(1)}{m.group(2)}=({m.group(3)}*{name_of[n]});"
                new_body.append(line)
                if n == last_decl:
                    names = [f"r{k}" for k in range(len(shared))]
                    for c in range(0, len(names), 12):
                        new_body.append("  casadi_real " + ", ".join(names[c : c + 12]) + ";")
            body = new_body
        out.extend(body)
        out.append(lines[j])
        i = j + 1
    return "\n".join(out)


_MINMAX_RE = re.compile(
    r"casadi_real casadi_(fmax|fmin)\(casadi_real x, casadi_real y\) \{\n"
    r"/\* Pre-c99 compatibility \*/\n#if __STDC_VERSION__ < 199901L\n  return x[<>]y \? x : y;\n#else\n"
    r"  return (?:fmax|fmin)\(x, y\);\n#endif\n\}"
)


def _fixed_minmax(src: str) -> str:
    """CasADi's ``casadi_fmax``/``casadi_fmin`` helpers as C99 fmax/fmin written out: the larger (smaller) of two
    ordered values, the other one where one is NaN, and ``y`` where x and y compare equal (+0 and -0). libm's
    fmax returns its second operand for +0/-0, and the compiler swaps the operands of the builtin as it likes,
    so which zero came out depended on the compilation (and a vector translation could not follow it). Raises
    RuntimeError if a helper definition is not of the known form or any fmax/fmin call is left."""
    def body(m: re.Match[str]) -> str:
        op = ">" if m.group(1) == "fmax" else "<"
        return (f"casadi_real casadi_{m.group(1)}(casadi_real x, casadi_real y) {{\n"
                f"  /* C99 {m.group(1)}; y for equal values (+0, -0): robofish, derivation/codegen/emit_c.py */\n"
                f"  return (x {op} y || y != y) ? x : y;\n}}")

    out, n = _MINMAX_RE.subn(body, src)
    defined = len(re.findall(r"^casadi_real casadi_f(?:max|min)\(", src, re.M))
    if n != defined or re.search(r"(?<![\w.])(?:__builtin_)?f(?:max|min)f?\s*\(", out):
        raise RuntimeError(f"CasADi's fmax/fmin helpers or calls changed (rewrote {n} of {defined} helper "
                           "definitions); update emit_c._fixed_minmax")
    return out


def _silence_unused(src: str) -> str:
    src = _SIG_RE.sub(r"\1\n  (void)arg; (void)res; (void)iw; (void)w; (void)mem;", src)
    return _MEM_ONLY_RE.sub(r"\1\n  (void)mem;", src)


def _to_float32(src: str) -> str:
    src = _LIBM_RE.sub(lambda m: m.group(1) + "f(", src)
    return _LITERAL_RE.sub(lambda m: m.group(1) + "f", src)


def _rename(fn: ca.Function, name: str) -> ca.Function:
    if fn.is_a("SXFunction"):
        sx_in = fn.sx_in()
        return ca.Function(name, sx_in, fn.call(sx_in), fn.name_in(), fn.name_out(), {"cse": True})
    mx_in = fn.mx_in()
    return ca.Function(name, mx_in, fn.call(mx_in), fn.name_in(), fn.name_out())


def emit(spec: FunctionSpec, precision: str, banner: jinja2.Template) -> EmittedC:
    """C source + header for ``spec`` in ``precision`` ("double" or "float32")."""
    fn = spec.function
    if precision == "float32":
        fn = _rename(fn, fn.name() + "_f32")
    src, hdr = _casadi_codegen(fn, "double" if precision == "double" else "float")
    src = _share_reciprocals(_silence_unused(_fixed_minmax(src)))
    if precision == "float32":
        src, hdr = _to_float32(src), _to_float32(hdr)
    head = banner.render(
        c_name=fn.name(),
        precision=precision,
        doc=spec.doc,
        casadi_version=CASADI_VERSION,
        n_instructions=spec.op_count,
        n_nodes=fn.n_nodes(),
        sympy_size=spec.sympy_size,
        inputs=spec.inputs,
        outputs=spec.outputs,
        sz_arg=fn.sz_arg(),
        sz_res=fn.sz_res(),
        sz_iw=fn.sz_iw(),
        sz_w=fn.sz_w(),
    )
    return EmittedC(fn.name(), head + src, head + hdr)
