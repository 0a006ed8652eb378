"""Backstepping design, eqs. 14-60, derived with the chain-rule operator (nothing transcribed).

Steps (equation numbers of the paper):

1. Error coordinates e = R^T (C - P) (eq. 16) and their rates along the model (eqs. 11-13, 19). The rates
   are rewritten in error coordinates (X_e, Y_e, psi_bar_e) by exact simplification: this derives eq. 21.
2. Z_e = psi_bar_e + phi (eqs. 24-25). mu := dZ_e'/d omega_z and tau := Z_e' - mu omega_z + omega_bar_r, which
   is how eq. 29 defines them (eqs. 30-31 are then cross-checked, not used).
3. Virtual inputs alpha_1 = V_cx, alpha_2 = mu omega_z; the desired virtual inputs alpha_d1, alpha_d2 are
   *solved* from the first-stage closed-loop conditions  Xbar_e' = Zbar_1 - K_Xe Xbar_e,
   Zbar_e' = Zbar_2 - K_Ze Zbar_e  (the conditions that give eqs. 35 and 55).
4. The virtual errors' rates W = d/dt(alpha - alpha_d) are affine in u: W = W0 + B u. The auxiliary system
   is lambda_1' = -zeta_1 lambda_1 + lambda_2, lambda_2' = -zeta_2 lambda_2 + B[0,:](u - v),
   lambda_3' = -zeta_3 lambda_3 + lambda_4, lambda_4' = -zeta_4 lambda_4 + B[1,:](u - v); the input terms are
   B itself, which is what makes u cancel (the printed lambda_4' has the opposite sign: docs/errata.md).
5. The law v is *solved* from the second-stage conditions Zbar_1' = -K_1 Zbar_1, Zbar_2' = -K_2 Zbar_2
   (which give eqs. 44/57): B v = Gamma. With lambda = 0 this is the unconstrained law of eq. 46.

Law variants (``law``):

- ``"paper"``: the design above, exactly as the paper poses it.
- ``"integral"`` (beyond the paper, docs/derivation.md): integral states xi_x' = g(X_e; band_x) and
  xi_y' = g(Y_e; band_y), with the smooth bounded integrand g(e; b) = e / (1 + (e/b)^2) (``integrand``: ~e
  near the path, -> 0 far from it, so no wind-up during large transients), enter the errors the design stabilises,
  E_x = X_e + k_ix xi_x in place of X_e and Z_e = psi_bar_e + phi + k_iy xi_y in place of eq. 24. Steps 2-5
  are the same operations on these errors: the chain rule differentiates xi along its known rate, and
  alpha_d, the auxiliary system and the law come out re-derived. On E_x = Z_e = 0 a steady state needs
  xi' = 0, i.e. X_e = Y_e = 0 whatever constant disturbance (sideslip, model mismatch) holds Z_e's other
  terms away from zero; ``lyapunov.integral_zero_dynamics`` gives their linearised dynamics there.
- ``"integral_channel"`` (the candidate it was compared with and kept out of the generated code; studies/):
  integral backstepping on the first stage, xi_x' = Xbar_e, xi_y' = Zbar_e, the conditions Xbar_e' = Zbar_1 -
  K_Xe Xbar_e - k_ix xi_x, Zbar_e' = Zbar_2 - K_Ze Zbar_e - k_iy xi_y and V1 + (k_ix xi_x^2 + k_iy xi_y^2)/2,
  so that V2' is unchanged. It removes a constant offset of Z_e, not one of Y_e under sideslip.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import sympy as sp

from .chain_rule import TimeDerivative
from .functions import wrap_angle
from .model import AveragedModel, averaged_model
from .params import K, K_VECTOR, KI, KI_VECTOR, P_VECTOR
from .reference import reference_rates
from .symbols import (
    LAM,
    Vcx,
    Vr,
    X,
    Xe,
    Xr,
    Y,
    Ye,
    Yr,
    lam1,
    lam2,
    lam3,
    lam4,
    psi,
    psie,
    psir,
    u1,
    u2,
    ur,
    ur1,
    ur2,
    v1,
    v2,
    wr,
    wz,
    xi_x,
    xi_y,
)

LAWS: tuple[str, ...] = ("paper", "integral", "integral_channel")


def integrand(e: sp.Expr, band: sp.Expr) -> sp.Expr:
    """Integrand of the integral states: g(e; b) = e / (1 + (e/b)^2); g ~ e for |e| << b, |g| <= b/2."""
    return e / (1 + (e / band) ** 2)


class DerivationError(RuntimeError):
    """A structural property the derivation relies on did not hold."""


def _solve_affine(eq: sp.Eq, unknown: sp.Symbol) -> sp.Expr:
    """Solve ``eq`` for ``unknown`` in which it must be affine (checked), keeping the expression's structure."""
    f = eq.lhs - eq.rhs
    coef = sp.diff(f, unknown)
    if sp.diff(coef, unknown) != 0 or coef == 0:
        raise DerivationError(f"condition is not affine in {unknown}")
    return sp.expand(-f.subs(unknown, 0) / coef)


def error_definitions() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """X_e, Y_e, psi_bar_e from the state and the reference (eq. 16; psi_bar_e wrapped to (-pi, pi])."""
    dx, dy = X - Xr, Y - Yr
    return (
        sp.cos(psi) * dx + sp.sin(psi) * dy,
        -sp.sin(psi) * dx + sp.cos(psi) * dy,
        wrap_angle(psi - psir),
    )


def _error_rates(model: AveragedModel) -> dict[sp.Symbol, sp.Expr]:
    """Rates of (X_e, Y_e, psi_bar_e) in error coordinates: derives eq. 21 (first three rows)."""
    xd, yd, psid = model.kinematics()
    full = TimeDerivative(
        {X: xd, Y: yd, psi: psid, **model.velocity_rates, Xr: Vr * sp.cos(psir), Yr: Vr * sp.sin(psir), psir: wr},
        constants=P_VECTOR,
    )
    back = {X: Xr + sp.cos(psi) * Xe - sp.sin(psi) * Ye, Y: Yr + sp.sin(psi) * Xe + sp.cos(psi) * Ye}
    rates = {}
    for sym, definition in zip((Xe, Ye, psie), error_definitions()):
        rate = full(definition).subs(back).subs(psir, psi - psie)
        rate = sp.simplify(sp.expand_trig(sp.expand(rate)))
        leftover = rate.free_symbols & {X, Y, Xr, Yr, psi, psir}
        if leftover:
            raise DerivationError(f"rate of {sym} not expressible in error coordinates: {leftover}")
        rates[sym] = rate
    return rates


@dataclass(frozen=True)
class BacksteppingDesign:
    """All intermediates of the constrained backstepping law (unconstrained: lambda = 0).

    Expressions are in error coordinates (X_e, Y_e, psi_bar_e), body velocities, lambda, path quantities
    (symbols.PATH), u_r jet, parameters P and gains K. ``u`` denotes the implementable, ``v`` the nominal input.
    """

    model: AveragedModel
    law: str  # "paper" or "integral"
    dt: TimeDerivative  # chain rule incl. the auxiliary system (rates of lambda_2, lambda_4 contain u - v)
    error_rates: dict[sp.Symbol, sp.Expr]  # eq. 21, rows 1-3 (derived)
    phi: sp.Expr  # eq. 25
    Ex: sp.Expr  # along-track error the design stabilises: X_e (paper), X_e + k_ix xi_x (integral)
    Ze: sp.Expr  # eq. 24 (integral variant: + k_iy xi_y)
    Ze_rate: sp.Expr
    mu: sp.Expr  # eq. 31 (derived)
    tau: sp.Expr  # eq. 30 (derived)
    Xe_bar: sp.Expr  # eq. 48
    Ze_bar: sp.Expr  # eq. 49
    alpha1: sp.Expr
    alpha2: sp.Expr
    alpha_d1: sp.Expr  # eq. 53 (eq. 33 at lambda = 0)
    alpha_d2: sp.Expr  # eq. 54 (eq. 34 at lambda = 0)
    Z1: sp.Expr  # eq. 50 (eq. 27 at lambda = 0)
    Z2: sp.Expr  # eq. 51 (eq. 28 at lambda = 0)
    B: sp.Matrix  # input matrix of the virtual errors; eq. 46's matrix
    W0: sp.Matrix  # input-free part of d/dt(alpha - alpha_d)
    Gamma: sp.Matrix  # right-hand sides of B v = Gamma (eqs. 58-59; eqs. 38-39 at lambda = 0)
    eta: sp.Expr  # B[1, 1] (eq. 43)
    delta: sp.Expr  # input-free part of tau' (eq. 40)
    D_phi: sp.Expr  # (k_ze2 u_r Y_e)^2 + 1, from d phi / d Y_e
    N_tau: sp.Expr  # tau = k_ze1 k_ze2 N_tau / D_phi
    F: sp.Expr  # eq. 41 (derived): input-free part of N_tau'
    G: sp.Expr  # eq. 42 (derived): N_tau * D_phi'
    lam_rates: dict[sp.Symbol, sp.Expr]  # auxiliary system (derived input terms)
    V1: sp.Expr  # eq. 52 (eq. 26 at lambda = 0)
    V2: sp.Expr  # eq. 56 (eq. 36 at lambda = 0)
    xi_rates: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)  # integral states (empty for "paper")
    v_solution: tuple[sp.Expr, sp.Expr] = field(default=(sp.Integer(0), sp.Integer(0)))


@lru_cache(maxsize=8)
def derive(variant: str = "consistent", law: str = "paper") -> BacksteppingDesign:
    """Derive the constrained backstepping law ``law`` (LAWS) for the averaged model ``variant``."""
    if law not in LAWS:
        raise ValueError(f"unknown law {law!r}; expected one of {LAWS}")
    model = averaged_model(variant)
    err_rates = _error_rates(model)
    integral = law == "integral"
    channel = law == "integral_channel"
    kz1, kz2 = K["k_ze1"], K["k_ze2"]
    phi = kz1 * sp.atan(kz2 * ur * Ye)
    Ex = Xe + KI["k_ix"] * xi_x if integral else Xe
    Ze = psie + phi + (KI["k_iy"] * xi_y if integral else 0)
    if integral:
        xi_rates = {xi_x: integrand(Xe, KI["band_x"]), xi_y: integrand(Ye, KI["band_y"])}
    elif channel:  # integral of the compensated first-stage errors
        xi_rates = {xi_x: Ex - lam1, xi_y: Ze - lam3}
    else:
        xi_rates = {}
    constants = [*P_VECTOR, *K_VECTOR, *(KI_VECTOR if xi_rates else [])]
    base_rates = {**err_rates, **model.velocity_rates, **reference_rates(), ur: ur1, ur1: ur2, **xi_rates}
    aux_first = {lam1: -K["zeta_1"] * lam1 + lam2, lam3: -K["zeta_3"] * lam3 + lam4}
    dt1 = TimeDerivative({**base_rates, **aux_first}, constants=constants)

    # Z_e and the split of its rate into mu omega_z - omega_bar_r + tau (eq. 29).
    Ze_rate = dt1(Ze)
    mu = sp.diff(Ze_rate, wz)
    if sp.diff(mu, wz) != 0:
        raise DerivationError("Z_e' is not affine in omega_z")
    tau = Ze_rate.subs(wz, 0) + wr

    # First stage: solve alpha_d from the closed-loop conditions on Xbar_e, Zbar_e.
    Xe_bar, Ze_bar = Ex - lam1, Ze - lam3
    alpha1, alpha2 = Vcx, mu * wz
    ad1, ad2 = sp.symbols("alpha_d1 alpha_d2", real=True)
    # "integral_channel": the first-stage conditions carry -k_i xi (integral backstepping); V1 gains (k_i/2) xi^2
    i1, i2 = (KI["k_ix"] * xi_x, KI["k_iy"] * xi_y) if channel else (0, 0)
    cond1 = sp.Eq(dt1(Xe_bar), (alpha1 - ad1 - lam2) - K["K_Xe"] * Xe_bar - i1)
    cond2 = sp.Eq(dt1(Ze_bar), (alpha2 - ad2 - lam4) - K["K_Ze"] * Ze_bar - i2)
    alpha_d1 = _solve_affine(cond1, ad1)
    alpha_d2 = _solve_affine(cond2, ad2)

    # Second stage: the virtual errors' rates are affine in u.
    W = sp.Matrix([dt1(alpha1 - alpha_d1), dt1(alpha2 - alpha_d2)])
    U = sp.Matrix([u1, u2])
    B = W.jacobian(U)
    if any(sp.diff(B[i, j], s) != 0 for i in range(2) for j in range(2) for s in (u1, u2)):
        raise DerivationError("virtual-error rates are not affine in u")
    if sp.simplify(B[1, 0]) != 0:
        raise DerivationError("B[1, 0] != 0: the law would not be triangular (eq. 46)")
    W0 = W.subs({u1: 0, u2: 0})

    # Auxiliary system: its input terms are the rows of B (what cancels u in Zbar').
    du = sp.Matrix([u1 - v1, u2 - v2])
    lam_rates = {
        lam1: aux_first[lam1],
        lam2: -K["zeta_2"] * lam2 + (B[0, :] * du)[0],
        lam3: aux_first[lam3],
        lam4: -K["zeta_4"] * lam4 + (B[1, :] * du)[0],
    }
    dt = TimeDerivative({**base_rates, **lam_rates}, constants=constants)

    Z1 = alpha1 - alpha_d1 - lam2
    Z2 = alpha2 - alpha_d2 - lam4
    residual = sp.Matrix([dt(Z1) + K["K_1"] * Z1, dt(Z2) + K["K_2"] * Z2])
    if any(sp.expand(e) != 0 for e in residual.jacobian(U)):
        raise DerivationError("u does not cancel from the compensated virtual errors")
    Vm = sp.Matrix([v1, v2])
    Bv = residual.jacobian(Vm)
    if any(sp.expand(e) != 0 for e in (Bv - B)):
        raise DerivationError("the law's input matrix differs from B")
    Gamma = -residual.subs({v1: 0, v2: 0, u1: 0, u2: 0})
    eta = B[1, 1]
    v2_sol = Gamma[1] / eta
    v1_sol = (Gamma[0] - B[0, 1] * v2_sol) / B[0, 0]

    # tau' split (eqs. 40-42): D_phi from d phi/d Y_e, tau = k1 k2 N / D, delta = input-free part of tau'.
    D_phi = sp.simplify(kz1 * kz2 * ur / sp.diff(phi, Ye))
    N_tau = sp.simplify(tau * D_phi / (kz1 * kz2))
    delta = dt1(tau).subs({u1: 0, u2: 0})
    F = dt1(N_tau).subs({u1: 0, u2: 0})
    G = N_tau * dt1(D_phi)

    V1 = (Xe_bar**2 + Ze_bar**2 + (KI["k_ix"] * xi_x**2 + KI["k_iy"] * xi_y**2 if channel else 0)) / 2
    V2 = V1 + (Z1**2 + Z2**2) / 2
    return BacksteppingDesign(
        model=model,
        law=law,
        dt=dt,
        error_rates=err_rates,
        phi=phi,
        Ex=Ex,
        Ze=Ze,
        Ze_rate=Ze_rate,
        mu=mu,
        tau=tau,
        Xe_bar=Xe_bar,
        Ze_bar=Ze_bar,
        alpha1=alpha1,
        alpha2=alpha2,
        alpha_d1=alpha_d1,
        alpha_d2=alpha_d2,
        Z1=Z1,
        Z2=Z2,
        B=B,
        W0=W0,
        Gamma=Gamma,
        eta=eta,
        delta=delta,
        D_phi=D_phi,
        N_tau=N_tau,
        F=F,
        G=G,
        lam_rates=lam_rates,
        V1=V1,
        V2=V2,
        xi_rates=xi_rates,
        v_solution=(v1_sol, v2_sol),
    )


def aux_rhs_expressions(design: BacksteppingDesign) -> list[sp.Expr]:
    """The auxiliary system's right-hand side [lambda_1' .. lambda_4'] (derived input terms)."""
    return [design.lam_rates[s] for s in LAM]
