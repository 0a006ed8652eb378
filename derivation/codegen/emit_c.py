"""Emit C for one CasADi Function: double and float32 variants, with the generated-file banner.

The float32 variant is really float32: casadi_real = float, every libm call mapped to its single-precision
version (sinf, cosf, ...), every floating literal given an ``f`` suffix; it compiles with -Wdouble-promotion.
Unused-parameter casts are added so the code compiles with -std=c99 -Wall -Wextra -Werror -pedantic.
"""

from __future__ import annotations

import re
import tempfile
from dataclasses import dataclass
from pathlib import Path

import casadi as ca
import jinja2

from .functions import GenSpec

_LIBM = "sin cos tan asin acos atan atan2 sinh cosh tanh exp expm1 log log1p sqrt fabs fmax fmin pow floor ceil fmod erf".split()
_LIBM_RE = re.compile(r"(?<![\w.])(" + "|".join(_LIBM) + r")\(")
_LITERAL_RE = re.compile(r"(?<![\w.])(\d+\.\d*(?:[eE][+-]?\d+)?)(?![\w.])")
_SIG_RE = re.compile(r"^(static int casadi_f\d+\(const casadi_real\*\* arg, casadi_real\*\* res, casadi_int\* iw, casadi_real\* w, int mem\) \{)$", re.M)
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


def emit(spec: GenSpec, precision: str, banner: jinja2.Template) -> EmittedC:
    """C source + header for ``spec`` in ``precision`` ("double" or "float32")."""
    fn = spec.function
    if precision == "float32":
        fn = _rename(fn, fn.name() + "_f32")
    src, hdr = _casadi_codegen(fn, "double" if precision == "double" else "float")
    src = _silence_unused(src)
    if precision == "float32":
        src, hdr = _to_float32(src), _to_float32(hdr)
    head = banner.render(
        c_name=fn.name(),
        precision=precision,
        doc=spec.doc,
        casadi_version=ca.__version__,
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
