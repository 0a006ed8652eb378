"""SymPy's own C and Python printers for the rule expressions of the generated code (parameter combination
rules, gain conditions): symbols are replaced by array elements, numbers are wrapped in ``ROBOFISH_R()`` in C so
that a float32 build compares in float (no double promotion)."""

from __future__ import annotations

from collections.abc import Mapping

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.pycode import PythonCodePrinter


class _RealCPrinter(C99CodePrinter):
    """C99 with every number as ROBOFISH_R(n) (rationals as ROBOFISH_R(p)/ROBOFISH_R(q), evaluated in the build's
    precision); a negative number keeps its sign outside, so sums print as differences."""

    def _print_Integer(self, expr: sp.Integer) -> str:
        n = int(expr)
        return f"-ROBOFISH_R({-n})" if n < 0 else f"ROBOFISH_R({n})"

    def _print_Rational(self, expr: sp.Rational) -> str:
        p, q = int(expr.p), int(expr.q)
        return f"{'-' if p < 0 else ''}ROBOFISH_R({abs(p)})/ROBOFISH_R({q})"

    def _print_Float(self, expr: sp.Float) -> str:
        x = float(expr)
        return f"{'-' if x < 0 else ''}ROBOFISH_R({abs(x)!r})"


def _substituted(expr: sp.Basic, names: Mapping[sp.Symbol, str]) -> sp.Basic:
    missing = expr.free_symbols - set(names)
    if missing:
        raise ValueError(f"no array element for {sorted(map(str, missing))} in {expr}")
    return expr.xreplace({s: sp.Symbol(n) for s, n in names.items()})


def c_code(expr: sp.Basic, names: Mapping[sp.Symbol, str]) -> str:
    """``expr`` (an expression or relation) in C over the array elements ``names[symbol]``."""
    return _RealCPrinter().doprint(_substituted(expr, names))


def py_code(expr: sp.Basic, names: Mapping[sp.Symbol, str]) -> str:
    """``expr`` in Python over ``names[symbol]`` (true division: 1/4 is 0.25)."""
    return PythonCodePrinter().doprint(_substituted(expr, names))
