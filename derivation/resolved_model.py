"""Tail-beat-resolved ("original") planar model of the tail-actuated robotic fish (SymPy, build time).

This is the plant the paper simulates on (Sec. IV, "original dynamic model"); the controller is designed on
its average (eqs. 2-10). It is driven by the instantaneous tail angle jet ``alpha_jet = [alpha, alpha',
alpha'']`` (eq. 1: alpha = alpha_0 + alpha_a sin(omega_a t)) instead of the tail-beat parameters.

Body (Kirchhoff equations with added masses, docs/model.md §6; dividing by m1, m2, J3 gives f1..f3 of
eqs. 5-7 with the /J3 of f3 restored)::

    m1 Vcx' =  m2 Vcy wz - c1 |V| Vcx + c2 |V| Vcy beta + F_x
    m2 Vcy' = -m1 Vcx wz - c1 |V| Vcy - c2 |V| Vcx beta + F_y
    J3 wz'  = (m1 - m2) Vcx Vcy - K_D wz |wz|            + M

with |V| and beta = atan(Vcy/Vcx) taken from ``derivation.model.speed_and_attack_angle`` (the averaged
model's regularised forms, finite at rest and at Vcx = 0), so both plants share the body terms exactly, and
(F_x, F_y, M) the tail's hydrodynamic force and moment about the body centre C from Lighthill's large-amplitude
elongated-body theory (LAEBT):

* tip ("wake-shedding") term, at the tail tip T (derived here from the vectors, not copied)::

      F_tip = -m w u n + (1/2) m w^2 t_h,      M_tip = (r_T x F_tip)_z

  with the tail a rigid plate of length L pivoted at P = (-c, 0), positive alpha swinging the tip to -y,
  t_h = (cos a, sin a) (tip -> pivot), n = (-sin a, cos a), u = v_T . t_h, w = v_T . n, v_T the inertial
  velocity of the tip in body components and m = (pi/4) rho d^2 the displaced mass per unit length.
  At zero body velocity this reduces to (1/2) m L^2 alpha'^2 (cos a, sin a) and
  M = -(1/2) c m L^2 alpha'^2 sin a, whose beat averages are m1 c7 wa^2 u1, m2 c8 wa^2 u2 and
  J3 c9 wa^2 u2 of eqs. 8-10 (with the alpha_a^2 fix of eq. 22, docs/model.md §4(b)).
  This fixes the sign convention (c8 > 0, c9 < 0).

* optional "integral" (tail added-mass) term, the reaction to the rate of change of the fluid momentum
  m w(s) n carried along the tail (0 <= s <= L from the pivot)::

      F_int = -d/dt int_0^L m w(s) n ds,      M_int = -dH/dt - v_C x P_fluid

  H the fluid angular momentum about C. It contains Vcx', Vcy', wz' and alpha''; the acceleration terms
  are moved to the left and the 3x3 linear system M(alpha) a = b is solved symbolically.

Variants (``resolved_dynamics(variant)``):

* ``"added_mass"`` (DEFAULT): tip term + integral term. Its beat-mean steady speeds match the averaged model
  with the paper's K_f = 0.7 to within 13 % (effective K_f = 0.7 (V_resolved/V_averaged)^2 = 0.61-0.72 over
  alpha_0 = 0-40 deg; tests/test_resolved_model.py, docs/runtime.md), i.e.
  it is the model the published K_f was fitted to, as far as we can tell (docs/model.md §6).
* ``"tip"``: tip term only. 22-37 % too fast (effective K_f = 1.01-1.31), kept for comparison.
"""

from __future__ import annotations

import sympy as sp

from .model import speed_and_attack_angle
from .params import P, derived_constants
from .symbols import ALPHA_JET, CURRENT, STATE

VARIANTS: tuple[str, ...] = ("added_mass", "tip")
DEFAULT_VARIANT = "added_mass"


def tail_tip_kinematics(state=STATE, alpha_jet=ALPHA_JET) -> dict[str, sp.Expr]:
    """Tip position r_T, tip velocity v_T (body components, m/s) and its tangential/normal parts u, w."""
    _, _, _, vx, vy, wz = state
    a, ad, _ = alpha_jet
    L, c = P["L"], P["c"]
    r_T = sp.Matrix([-c - L * sp.cos(a), -L * sp.sin(a)])
    # v_T = V_C + wz x r_T + d/dt(r_T)|body  (planar cross product wz x r = wz (-r_y, r_x))
    v_T = sp.Matrix([vx, vy]) + wz * sp.Matrix([-r_T[1], r_T[0]]) + sp.diff(r_T, a) * ad
    t_h = sp.Matrix([sp.cos(a), sp.sin(a)])
    n = sp.Matrix([-sp.sin(a), sp.cos(a)])
    u = sp.expand(v_T.dot(t_h))
    w = sp.expand(v_T.dot(n))
    return {"r_T": r_T, "v_T": v_T, "t_h": t_h, "n": n, "u": sp.simplify(u), "w": sp.simplify(w)}


def _cross2(r: sp.Matrix, f: sp.Matrix) -> sp.Expr:
    return r[0] * f[1] - r[1] * f[0]


def tip_force(state=STATE, alpha_jet=ALPHA_JET) -> sp.Matrix:
    """Lighthill tip reactive force and moment about C, [F_x (N), F_y (N), M (N m)] in body axes."""
    kin = tail_tip_kinematics(state, alpha_jet)
    m = derived_constants().m_tail
    u, w, n, t_h = kin["u"], kin["w"], kin["n"], kin["t_h"]
    F = -m * w * u * n + sp.Rational(1, 2) * m * w**2 * t_h
    return sp.Matrix([F[0], F[1], _cross2(kin["r_T"], F)])


def _integral_term(state, alpha_jet, accel) -> sp.Matrix:
    """Tail added-mass ("integral") force and moment, linear in the body accelerations ``accel``."""
    _, _, _, vx, vy, wz = state
    a, ad, add = alpha_jet
    L, c = P["L"], P["c"]
    m = derived_constants().m_tail
    s = sp.Symbol("s", real=True)
    t = sp.Symbol("t", real=True)
    # Time-dependent stand-ins to differentiate through, then substitute the jets back.
    fvx, fvy, fwz, fa = (sp.Function(nm, real=True)(t) for nm in ("fvx", "fvy", "fwz", "fa"))
    n = sp.Matrix([-sp.sin(fa), sp.cos(fa)])
    r_s = sp.Matrix([-c - s * sp.cos(fa), -s * sp.sin(fa)])
    v_s = sp.Matrix([fvx, fvy]) + fwz * sp.Matrix([-r_s[1], r_s[0]]) + sp.diff(r_s, t)
    w_s = sp.simplify(v_s.dot(n))
    Q = sp.integrate(m * w_s, (s, 0, L))  # fluid momentum magnitude along n (kg m/s)
    H = sp.integrate(m * w_s * _cross2(r_s, n), (s, 0, L))  # fluid angular momentum about C
    P_fluid = Q * n
    # d/dt of a body-axis vector in the inertial frame: component derivative + wz x (.)
    dP = sp.diff(P_fluid, t) + fwz * sp.Matrix([-P_fluid[1], P_fluid[0]])
    F_int = -dP
    M_int = -sp.diff(H, t) - _cross2(sp.Matrix([fvx, fvy]), P_fluid)
    expr = sp.Matrix([F_int[0], F_int[1], M_int])
    subs_d = {
        sp.Derivative(fvx, t): accel[0],
        sp.Derivative(fvy, t): accel[1],
        sp.Derivative(fwz, t): accel[2],
        sp.Derivative(fa, (t, 2)): add,
        sp.Derivative(fa, t): ad,
    }
    # Substitute the second derivative first, then first derivatives, then the functions. Not expanded: the
    # factored form (products of the integrals' polynomials in L) costs 40 % fewer operations than the expanded
    # sum of monomials in the generated code.
    expr = expr.subs(sp.Derivative(fa, (t, 2)), add)
    expr = expr.subs(subs_d)
    return expr.subs({fvx: vx, fvy: vy, fwz: wz, fa: a})


def body_forces() -> sp.Matrix:
    """Rigid-body (Coriolis/Munk), drag, lift and drag-moment terms (N, N, N m): the tail-free part of b."""
    _, _, _, vx, vy, wz = STATE
    k = derived_constants()
    speed, beta = speed_and_attack_angle()  # shared with the averaged model (eqs. 5-6)
    return sp.Matrix(
        [
            k.m2 * vy * wz - k.c1 * speed * vx + k.c2 * speed * vy * beta,
            -k.m1 * vx * wz - k.c1 * speed * vy - k.c2 * speed * vx * beta,
            (k.m1 - k.m2) * vx * vy - P["K_D"] * wz * sp.Abs(wz),
        ]
    )


def generalized_system(variant: str = DEFAULT_VARIANT):
    """Mass matrix M (3x3) and right-hand side b (3) of M [Vcx', Vcy', wz']^T = b for ``variant``."""
    if variant not in VARIANTS:
        raise ValueError(f"variant must be one of {VARIANTS}, got {variant!r}")
    k = derived_constants()
    M = sp.diag(k.m1, k.m2, k.J3)
    state, alpha_jet = STATE, ALPHA_JET
    b = body_forces() + tip_force(state, alpha_jet)
    if variant == "added_mass":
        acc = sp.symbols("a_vx a_vy a_wz", real=True)
        f_int = _integral_term(state, alpha_jet, acc)
        # f_int is linear in acc: f_int = A acc + f_int(acc = 0); move A acc to the left-hand side.
        A = f_int.jacobian(acc)
        if any(e.has(*acc) for e in A):
            raise AssertionError("the tail added-mass term is not linear in the body accelerations")
        M = M - A
        b = b + f_int.subs({a_: 0 for a_ in acc})
    return M, b


def solve_staged(M: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    """M^-1 b as SymPy's LU solution of a 3x3 system of placeholders with M and b put in afterwards: the same
    formula as ``M.LUsolve(b)`` (no pivoting needed: M is symmetric positive definite, the body inertia plus the
    tail's added mass; tests/test_resolved_model.py), but the entries of M and b stay
    shared sub-trees instead of being multiplied out (with the unexpanded added-mass term: 394 instead of 548
    CasADi instructions per right-hand side)."""
    m_sym = sp.Matrix(3, 3, sp.symbols("M_0:9"))
    b_sym = sp.Matrix(sp.symbols("b_0:3"))
    sol = m_sym.LUsolve(b_sym)
    put = {**dict(zip(m_sym, M)), **dict(zip(b_sym, b))}
    return sol.xreplace(put)


def resolved_dynamics(variant: str = DEFAULT_VARIANT) -> sp.Matrix:
    """State derivative [Xdot, Ydot, psidot, Vcx', Vcy', wz'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2).

    Inputs: ``STATE`` (x), ``ALPHA_JET`` ([alpha, alpha', alpha'']; alpha'' appears only in
    ``"added_mass"``) and ``P``. ``variant``: ``"added_mass"`` (default, tip + tail added-mass term) or
    ``"tip"`` (Lighthill tip term only). Kinematics are eqs. 11-13.
    """
    X, Y, psi, vx, vy, wz = STATE
    M, b = generalized_system(variant)
    if variant == "tip":
        acc = sp.Matrix([b[i] / M[i, i] for i in range(3)])
    else:
        acc = solve_staged(M, b)
    kin = sp.Matrix([vx * sp.cos(psi) - vy * sp.sin(psi), vx * sp.sin(psi) + vy * sp.cos(psi), wz])
    return sp.Matrix.vstack(kin, acc)


def resolved_dynamics_in_current(variant: str = DEFAULT_VARIANT, current=CURRENT) -> sp.Matrix:
    """``resolved_dynamics(variant)`` in a uniform water current ``current`` = [w_x, w_y] (m/s, frame {I}).

    The body velocities (V_cx, V_cy) and omega_z of the state are taken relative to the water, so the
    hydrodynamic terms (drag, lift, Lighthill tail force, added mass) see them unchanged, and the current
    enters the kinematics only (eqs. 11-12 plus w): Xdot = V_cx cos psi - V_cy sin psi + w_x,
    Ydot = V_cx sin psi + V_cy cos psi + w_y. For a uniform constant current this is exact (Kirchhoff's
    equations of the relative motion are those of still water). For a current that varies in time the fluid
    acceleration adds a force of about -m_a dw/dt (added masses m_ax, m_ay; Froude-Krylov and the body's own
    inertia cancel for a neutrally buoyant body); it is neglected here (for the slowly varying currents of the
    robustness study |dw/dt| <= 2 pi w / T_var, about 2e-3 m/s^2 at 2 cm/s and T_var = 60 s).
    """
    still = resolved_dynamics(variant)
    w = sp.Matrix(list(current))
    return sp.Matrix.vstack(still[:2, 0] + w, still[2:, 0])
