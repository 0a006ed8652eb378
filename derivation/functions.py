"""Custom SymPy functions of the derivation and their numeric meaning.

``wrap_angle(a)`` is a in (-pi, pi] (computed as atan2(sin a, cos a)); its derivative is 1, so the chain rule
treats it as the identity while the generated code keeps heading errors bounded.
"""

from __future__ import annotations

import numpy as np
import sympy as sp


class wrap_angle(sp.Function):  # noqa: N801  (SymPy function naming)
    """Angle wrapped to (-pi, pi]; d/da wrap_angle(a) = 1 almost everywhere."""

    nargs = 1
    is_real = True

    def fdiff(self, argindex: int = 1) -> sp.Expr:
        return sp.Integer(1)

    @classmethod
    def eval(cls, arg: sp.Expr) -> sp.Expr | None:
        if arg.is_Number:
            return sp.atan2(sp.sin(arg), sp.cos(arg))
        return None


def _wrap_angle_numpy(a: np.ndarray) -> np.ndarray:
    return np.arctan2(np.sin(a), np.cos(a))


# Numeric meanings for sympy.lambdify(..., modules=[NUMPY_FUNCTIONS, "numpy"]).
NUMPY_FUNCTIONS = {"wrap_angle": _wrap_angle_numpy}
