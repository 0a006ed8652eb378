"""The one time-derivative operator of the derivation (chain rule over known rates).

``TimeDerivative(rates, constants)(e)`` returns  de/dt = sum_s (de/ds) * rate[s]  over the free symbols s of
``e``. Every symbol must either have a rate or be declared constant; anything else is an error, so a
derivative can never silently drop a term (e.g. differentiating an expression that contains an input u).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import sympy as sp


class UnknownRateError(ValueError):
    """Raised when an expression depends on a symbol whose time derivative is not available."""


class TimeDerivative:
    """Total time derivative d/dt along given symbol rates."""

    def __init__(self, rates: Mapping[sp.Symbol, sp.Expr], constants: Iterable[sp.Symbol]) -> None:
        self.rates: dict[sp.Symbol, sp.Expr] = dict(rates)
        self.constants: frozenset[sp.Symbol] = frozenset(constants)
        both = self.constants.intersection(self.rates)
        if both:
            raise ValueError(f"symbols declared both constant and time-varying: {sorted(map(str, both))}")

    def with_rates(self, extra: Mapping[sp.Symbol, sp.Expr]) -> TimeDerivative:
        """A new operator with additional (or replaced) rates."""
        merged = dict(self.rates)
        merged.update(extra)
        return TimeDerivative(merged, self.constants)

    def __call__(self, expr: sp.Expr) -> sp.Expr:
        expr = sp.sympify(expr)
        total = sp.Integer(0)
        for s in sorted(expr.free_symbols, key=str):
            if s in self.constants:
                continue
            if s not in self.rates:
                raise UnknownRateError(f"d/dt needs the rate of '{s}', which is not available")
            partial = sp.diff(expr, s)
            if partial != 0:
                total += partial * self.rates[s]
        return total
