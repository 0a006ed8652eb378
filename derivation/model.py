"""Averaged ("simplified averaged") model of the tail-actuated fish, eqs. 2-13, and its variants.

Two variants (``docs/model.md`` gives the evidence):

- ``"consistent"`` (default): f3's Munk-moment term divided by J3, and u1 = alpha_a^2 (3 - 1.5 alpha_0^2 -
  0.375 alpha_a^2). Both follow from averaging the Lighthill tip force (docs/model.md §3) and agree with the
  authors' robot code; the printed forms are dimensionally inconsistent (f3) or odd in alpha_a (u1).
- ``"printed"``: eqs. 7 and 8/22 exactly as printed.

In both, the inputs enter as K_f c7 f4bar = K_f c7 omega_a^2 u1 etc. (eqs. 2-4 with 8-10, 22-23).

Numerical guard (both variants): the speed |V| and the angle of attack beta = atan(V_cy/V_cx) use
V_cx, |V| regularised by ``SPEED_EPS`` so the model and its Jacobian are finite at rest and at V_cx = 0;
the change is below 1e-15 relative at the paper's speeds (>= 1e-3 m/s).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .params import P, derived_constants
from .symbols import Vcx, Vcy, alpha0, alpha_a, psi, u1, u2, wz

VARIANTS = ("consistent", "printed")
SPEED_EPS = sp.Float("1e-9")  # m/s


@dataclass(frozen=True)
class AveragedModel:
    """Averaged dynamics (eqs. 2-10) and kinematics (eqs. 11-13) of one variant."""

    variant: str
    f1: sp.Expr
    f2: sp.Expr
    f3: sp.Expr
    u1_of_tail: sp.Expr  # eq. 22
    u2_of_tail: sp.Expr  # eq. 23
    b1: sp.Expr  # coefficient of u1 in V_cx' : K_f c7 omega_a^2
    b2: sp.Expr  # coefficient of u2 in V_cy' : K_f c8 omega_a^2
    b3: sp.Expr  # coefficient of u2 in omega_z': K_m c9 omega_a^2

    @property
    def velocity_rates(self) -> dict[sp.Symbol, sp.Expr]:
        """V_cx', V_cy', omega_z' of eqs. 2-4 with f4bar = omega_a^2 u1, f5bar = f6bar = omega_a^2 u2."""
        return {Vcx: self.f1 + self.b1 * u1, Vcy: self.f2 + self.b2 * u2, wz: self.f3 + self.b3 * u2}

    def kinematics(self) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
        """X', Y', psi' of eqs. 11-13."""
        return (Vcx * sp.cos(psi) - Vcy * sp.sin(psi), Vcx * sp.sin(psi) + Vcy * sp.cos(psi), wz)


def speed_and_attack_angle() -> tuple[sp.Expr, sp.Expr]:
    """|V| = sqrt(V_cx^2 + V_cy^2) and beta = atan(V_cy / V_cx), regularised by SPEED_EPS."""
    speed = sp.sqrt(Vcx**2 + Vcy**2 + SPEED_EPS**2)
    vcx_safe = sp.Piecewise((SPEED_EPS, sp.Abs(Vcx) < SPEED_EPS), (Vcx, True))
    return speed, sp.atan(Vcy / vcx_safe)


def averaged_model(variant: str = "consistent") -> AveragedModel:
    """Build the averaged model, eqs. 2-10, for ``variant`` in VARIANTS."""
    if variant not in VARIANTS:
        raise ValueError(f"unknown model variant {variant!r}; expected one of {VARIANTS}")
    k = derived_constants()
    speed, beta = speed_and_attack_angle()
    f1 = (k.m2 / k.m1) * Vcy * wz - (k.c1 / k.m1) * Vcx * speed + (k.c2 / k.m1) * Vcy * speed * beta  # eq. 5
    f2 = -(k.m1 / k.m2) * Vcx * wz - (k.c1 / k.m2) * Vcy * speed - (k.c2 / k.m2) * Vcx * speed * beta  # eq. 6
    munk = (k.m1 - k.m2) * Vcx * Vcy
    drag_moment = -k.c4 * wz * sp.Abs(wz)  # -c4 omega^2 sgn(omega)
    if variant == "consistent":
        f3 = munk / k.J3 + drag_moment
        u1_tail = alpha_a**2 * (3 - sp.Rational(3, 2) * alpha0**2 - sp.Rational(3, 8) * alpha_a**2)
    else:  # eq. 7 and eq. 22 as printed
        f3 = munk + drag_moment
        u1_tail = alpha_a * (3 - sp.Rational(3, 2) * alpha0**2 - sp.Rational(3, 8) * alpha_a**2)
    u2_tail = alpha_a**2 * alpha0
    w2 = P["omega_a"] ** 2
    return AveragedModel(
        variant=variant,
        f1=f1,
        f2=f2,
        f3=f3,
        u1_of_tail=u1_tail,
        u2_of_tail=u2_tail,
        b1=P["K_f"] * k.c7 * w2,
        b2=P["K_f"] * k.c8 * w2,
        b3=P["K_m"] * k.c9 * w2,
    )
