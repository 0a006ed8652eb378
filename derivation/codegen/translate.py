"""Exact translation of SymPy expressions into CasADi SX graphs.

Every node type the derivation produces is mapped one to one; anything else raises ``TranslationError``
(no silent fallbacks). Sub-expressions are memoised, so shared SymPy sub-trees become shared SX nodes.
Rational constants become the correctly rounded double p/q; integer powers become products (exact
repeated multiplication), half-integer powers products of sqrt. Negative powers become products of one shared
reciprocal per base (b^-n = (1/b)^n, 1/b memoised): a divisor that appears in many terms is divided once.
The symbol map may also hold non-symbol SymPy expressions (e.g. sin(psi_bar_e)), whose given SX value is used
wherever the expression occurs (functions.py uses it for trig identities).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import casadi as ca
import sympy as sp

from ..functions import wrap_angle


class TranslationError(TypeError):
    """A SymPy construct with no exact CasADi counterpart."""


def _int_power(base: ca.SX, n: int) -> ca.SX:
    """base^n for n >= 0 by repeated squaring (exact products)."""
    if n < 0:
        raise ValueError("negative powers go through Translator._reciprocal")
    if n == 0:
        return ca.SX(1.0)
    if n == 1:
        return base
    if n == 2:
        return base * base
    half = _int_power(base, n // 2)
    sq = half * half
    return sq * base if n % 2 else sq


_UNARY = {
    sp.sin: ca.sin,
    sp.cos: ca.cos,
    sp.tan: ca.tan,
    sp.atan: ca.atan,
    sp.asin: ca.asin,
    sp.acos: ca.acos,
    sp.exp: ca.exp,
    sp.log: ca.log,
    sp.tanh: ca.tanh,
    sp.Abs: ca.fabs,
    sp.sign: ca.sign,
}


class Translator:
    """Translate SymPy expressions over given symbols into CasADi SX."""

    def __init__(self, symbols: Mapping[sp.Symbol, ca.SX]) -> None:
        self._memo: dict[sp.Basic, ca.SX] = dict(symbols)

    def __call__(self, expr: sp.Basic) -> ca.SX:
        expr = sp.sympify(expr)
        hit = self._memo.get(expr)
        if hit is not None:
            return hit
        out = self._translate(expr)
        self._memo[expr] = out
        return out

    def many(self, exprs: Sequence[sp.Basic]) -> ca.SX:
        """Translate a sequence into a column SX."""
        return ca.vertcat(*[self(e) for e in exprs]) if exprs else ca.SX(0, 1)

    def _translate(self, e: sp.Basic) -> ca.SX:
        if e.is_Symbol:
            raise TranslationError(f"symbol '{e}' has no CasADi input")
        if e.is_Integer or e.is_Rational or e.is_Float:
            return ca.SX(float(e))
        if e is sp.pi:
            return ca.SX(float(sp.pi))
        if e is sp.E:
            return ca.SX(float(sp.E))
        if e is sp.true:
            return ca.SX(1.0)
        if e is sp.false:
            return ca.SX(0.0)
        if isinstance(e, sp.Add):
            terms = [self(a) for a in e.args]
            acc = terms[0]
            for t in terms[1:]:
                acc = acc + t
            return acc
        if isinstance(e, sp.Mul):
            terms = [self(a) for a in e.args]
            acc = terms[0]
            for t in terms[1:]:
                acc = acc * t
            return acc
        if isinstance(e, sp.Pow):
            return self._pow(e)
        if e.func in _UNARY:
            return _UNARY[e.func](self(e.args[0]))
        if isinstance(e, sp.atan2):
            return ca.atan2(self(e.args[0]), self(e.args[1]))
        if isinstance(e, wrap_angle):
            a = self(e.args[0])
            return ca.atan2(ca.sin(a), ca.cos(a))
        if isinstance(e, sp.Max):
            return self._fold(ca.fmax, e.args)
        if isinstance(e, sp.Min):
            return self._fold(ca.fmin, e.args)
        if isinstance(e, sp.Piecewise):
            return self._piecewise(e)
        if isinstance(e, (sp.StrictLessThan, sp.LessThan, sp.StrictGreaterThan, sp.GreaterThan)):
            lhs, rhs = self(e.lhs), self(e.rhs)
            op = {sp.StrictLessThan: ca.lt, sp.LessThan: ca.le, sp.StrictGreaterThan: ca.gt, sp.GreaterThan: ca.ge}
            return op[type(e)](lhs, rhs)
        if isinstance(e, sp.And):
            return self._fold(ca.logic_and, e.args)
        if isinstance(e, sp.Or):
            return self._fold(ca.logic_or, e.args)
        if isinstance(e, sp.Not):
            return ca.logic_not(self(e.args[0]))
        raise TranslationError(f"no exact CasADi translation for {type(e).__name__}: {e}")

    def _reciprocal(self, base: sp.Basic) -> ca.SX:
        """1/base, one SX node per base."""
        key = sp.Pow(base, -1, evaluate=False)
        hit = self._memo.get(key)
        if hit is None:
            hit = 1 / self(base)
            self._memo[key] = hit
        return hit

    def _pow(self, e: sp.Pow) -> ca.SX:
        base, exp = e.base, e.exp
        if exp.is_Integer:
            n = int(exp)
            return _int_power(self(base), n) if n >= 0 else _int_power(self._reciprocal(base), -n)
        if exp.is_Rational and exp.q == 2:
            if exp.p < 0:  # b^(-p/2) = (1/sqrt(b))^p
                return _int_power(self._reciprocal(sp.sqrt(base)), -int(exp.p))
            return _int_power(ca.sqrt(self(base)), int(exp.p))
        return ca.power(self(base), self(exp))

    def _fold(self, fn, args: Sequence[sp.Basic]) -> ca.SX:
        acc = self(args[0])
        for a in args[1:]:
            acc = fn(acc, self(a))
        return acc

    def _piecewise(self, e: sp.Piecewise) -> ca.SX:
        pieces = list(e.args)
        value, last_cond = pieces[-1]
        if last_cond is not sp.true:
            raise TranslationError(f"Piecewise without a final 'True' branch: {e}")
        out = self(value)
        for val, cond in reversed(pieces[:-1]):
            out = ca.if_else(self(cond), self(val), out, True)
        return out

