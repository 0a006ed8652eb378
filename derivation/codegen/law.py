"""SX graphs of the backstepping laws, shared by the builders of functions.py.

``Symbols`` holds one CasADi symbol per input port (ports.INPUTS) and their map from the SymPy symbols.
``law_graph(law)`` is the law of derivation/tracking.py with the guards (guards.py) for one set of symbols,
``step_graph(law)`` the stages of one controller period on top of it (tail inversion, saturation, the exact
zero-order hold of the auxiliary system, the integral update), ``governor_graph()`` the desired-surge governor.
The graphs are cached: every function of one law shares them (backstepping_law, law_rates, controller_step and
its Jacobian are views of one graph).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import casadi as ca
import sympy as sp

from .. import symbols as S
from ..params import GAINS, GOVERNOR, INTEGRAL_GAINS, derived_constants
from ..reference import path_quantities
from ..tracking import BacksteppingDesign, aux_rhs_expressions, derive, error_definitions
from .domain import HOLD
from .guards import ETA_FLOOR_REL, GOVERNOR_BISECTIONS, guarded_jet
from .numerics import aux_zoh, tail_inverse
from .ports import INPUTS
from .translate import Translator


class Symbols:
    """CasADi symbols for every input port, and their map from the SymPy symbols."""

    def __init__(self) -> None:
        self.sx: dict[str, ca.SX] = {n: ca.SX.sym(n, p.rows, p.cols) for n, p in INPUTS.items()}

    def __getitem__(self, name: str) -> ca.SX:
        return self.sx[name]

    def base_map(self) -> dict[sp.Symbol, ca.SX]:
        s = self.sx
        m: dict[sp.Symbol, ca.SX] = {}
        for port, syms in (
            ("x", S.STATE),
            ("lam", S.LAM),
            ("ref", S.REF),
            ("p", S.P_VECTOR),
            ("k", S.K_VECTOR),
            ("xi", S.XI),
            ("ki", S.KI_VECTOR),
            ("u", S.U),
            ("v", S.V),
            ("tail", S.TAIL),
            ("alpha_jet", S.ALPHA_JET),
            ("w", S.CURRENT),
        ):
            m.update({sym: s[port][i] for i, sym in enumerate(syms)})
        return m


class LawGraph:
    """SX graph of the law and its diagnostics for given input symbols."""

    def __init__(self, inp: Symbols, design: BacksteppingDesign) -> None:
        s = inp.sx
        self.inp = inp
        self.design = design
        jet, self.ref_slow = guarded_jet(s["ref"])
        jet_map = inp.base_map()
        jet_map.update({sym: jet[i] for i, sym in enumerate(S.REF)})
        tr_jet = Translator(jet_map)
        pq = path_quantities()
        path_vals = {sym: tr_jet(pq[sym]) for sym in S.PATH if sym is not S.psir}
        xe, ye, _ = error_definitions()
        err_vals = {S.Xe: tr_jet(xe), S.Ye: tr_jet(ye)}
        # psi_bar_e = wrap(psi - psi_bar_r) through identities (no trig of psi_bar_r or of the wrapped angle):
        # cos/sin psi_bar_r = X_r'/V_r, Y_r'/V_r; sin/cos(psi - psi_bar_r) by the difference formulas; the law's
        # sin(psi_bar_e), cos(psi_bar_e) are those, and psi_bar_e = atan2(sin, cos) lies in (-pi, pi].
        inv_vr = 1 / path_vals[S.Vr]
        c_r, s_r = jet[1] * inv_vr, jet[5] * inv_vr
        sin_psi, cos_psi = tr_jet(sp.sin(S.psi)), tr_jet(sp.cos(S.psi))
        sin_e, cos_e = sin_psi * c_r - cos_psi * s_r, cos_psi * c_r + sin_psi * s_r
        err_vals[S.psie] = ca.atan2(sin_e, cos_e)
        law_map = inp.base_map()
        law_map.update(path_vals)
        law_map.update(err_vals)
        law_map.update({sp.sin(S.psie): sin_e, sp.cos(S.psie): cos_e, sp.Pow(S.Vr, -1): inv_vr})
        tr = Translator(law_map)
        self.symbol_map = law_map  # SymPy symbol -> SX of the law's inputs, path quantities and errors
        self.tr = tr
        self.errors = [err_vals[S.Xe], err_vals[S.Ye], err_vals[S.psie]]
        self.Ex = tr(design.Ex)
        self.xi_rates = [tr(design.xi_rates[s_]) for s_ in S.XI] if design.xi_rates else []
        self.Ze = tr(design.Ze)
        self.mu = tr(design.mu)
        self.tau = tr(design.tau)
        self.delta = tr(design.delta)
        self.Z1 = tr(design.Z1)
        self.Z2 = tr(design.Z2)
        self.V2 = tr(design.V2)
        self.B = [[tr(design.B[i, j]) for j in range(2)] for i in range(2)]
        self.eta = self.B[1][1]
        gamma = [tr(design.Gamma[0]), tr(design.Gamma[1])]
        k = derived_constants()
        floor_expr = ETA_FLOOR_REL * S.P["omega_a"] ** 2 * sp.Abs(S.P["K_m"] * k.c9)
        floor = tr(floor_expr)
        self.eta_singular = ca.fabs(self.eta) < floor
        eta_sign = ca.if_else(self.eta >= 0, 1.0, -1.0, True)
        eta_used = ca.if_else(self.eta_singular, eta_sign * floor, self.eta, True)
        v2 = gamma[1] / eta_used
        v1 = (gamma[0] - self.B[0][1] * v2) / self.B[0][0]
        self.v = ca.vertcat(v1, v2)
        self.aux = tr.many(aux_rhs_expressions(design))

    @property
    def integral(self) -> bool:
        """A law with integral states (xi, ki inputs; xi_next output)."""
        return bool(self.design.xi_rates)

    @property
    def state_in(self) -> list[str]:
        """The moving inputs of the law: x, lam (and xi)."""
        return ["x", "lam", "xi"] if self.integral else ["x", "lam"]

    @property
    def gain_in(self) -> list[str]:
        return ["p", "k", "ki"] if self.integral else ["p", "k"]


@cache
def law_graph(law: str) -> LawGraph:
    """The law ``law`` (tracking.LAWS) of the consistent averaged model on its own symbols."""
    return LawGraph(Symbols(), derive("consistent", law))


def zeta_of(k: ca.SX) -> ca.SX:
    """The poles of the auxiliary system in the gain vector (domain.HOLD.zeta: also the gains of the hold rule)."""
    names = [e.name for e in GAINS]
    return k[[names.index(z) for z in HOLD.zeta]]


def xi_update(xi: ca.SX, rates: list[ca.SX], saturated: ca.SX, ki: ca.SX, dt: ca.SX) -> ca.SX:
    """Integral states after one hold: conditional (no integration while saturated), clamped (anti-windup)."""
    names = [e.name for e in INTEGRAL_GAINS]
    k_ix, k_iy, band_x, angle_max = (ki[names.index(n)] for n in ("k_ix", "k_iy", "band_x", "angle_max"))
    run = 1 - saturated
    bounds = (band_x / k_ix, angle_max / k_iy)
    nxt = [ca.fmin(ca.fmax(xi[i] + dt * run * rates[i], -bounds[i]), bounds[i]) for i in range(2)]
    return ca.vertcat(*nxt)


@dataclass(frozen=True)
class StepGraph:
    """One controller period of a law: law -> inversion of eqs. 22-23 -> saturation -> auxiliary update
    (-> integral update). ``xi_next`` is None for a law without integral states."""

    law: LawGraph
    tail: ca.SX
    u: ca.SX
    saturated: ca.SX
    lam_next: ca.SX
    xi_next: ca.SX | None
    flags: ca.SX


def step_of(g: LawGraph) -> StepGraph:
    """The controller period of the law graph ``g``."""
    s = g.inp.sx
    tail_c, u_c, sat_c = tail_inverse(g.v, s["cfg"])
    held = ca.substitute(g.aux, ca.vertcat(s["lam"], s["u"], s["v"]), ca.vertcat(ca.SX.zeros(4), u_c, g.v))
    lam_next = aux_zoh(s["lam"], held[1], held[3], zeta_of(s["k"]), s["cfg"][0])
    xi_next = xi_update(s["xi"], g.xi_rates, sat_c, s["ki"], s["cfg"][0]) if g.integral else None
    flags = ca.vertcat(sat_c, g.ref_slow, g.eta_singular)
    return StepGraph(g, tail_c, u_c, sat_c, lam_next, xi_next, flags)


@cache
def step_graph(law: str) -> StepGraph:
    """The controller period of ``law_graph(law)``."""
    return step_of(law_graph(law))


@dataclass(frozen=True)
class GovernorGraph:
    """The desired-surge governor on its own symbols: the scaled jet, g, rho at g and at g = 1, governed."""

    inp: Symbols
    ref_gov: ca.SX
    g: ca.SX
    rho: ca.SX
    rho_nominal: ca.SX
    governed: ca.SX


def governor_graph() -> GovernorGraph:
    """Desired-surge governor: the reference jet with u_r, u_r', u_r'' scaled by g (docs/derivation.md).

    eta (eq. 43) vanishes on a parabola X_e = 1/(k_ze1 k_ze2 u_r) + K_f c8/(K_m c9) + (k_ze2 u_r/k_ze1) Y_e^2 inside
    the operating range (fish ahead of its reference); beyond it eta changes sign and the law turns the fish
    the wrong way. u_r enters the law only through phi, mu, tau (eqs. 25, 30-31) and eta; a smaller u_r moves the
    parabola away (~1/u_r). g is the largest value in [g_min, 1] with rho(g) = eta(X_e, Y_e, g u_r) / eta(u_r = 0)
    >= rho_min, found by bisection (eta(u_r = 0) = K_m c9 omega_a^2 < 0); g = 1 (the jet unchanged) whenever
    rho(1) >= rho_min. The law itself is untouched; the path X_r, Y_r and its timing are unchanged.
    """
    design = derive("consistent")
    inp = Symbols()
    law = LawGraph(inp, design)
    s = inp.sx
    g = ca.SX.sym("g")
    gs = sp.Symbol("_g", positive=True)
    eta_g = design.eta.subs(S.ur, gs * S.ur)
    tr = Translator({**law.symbol_map, gs: g})
    eta_rest = tr(eta_g.subs(S.ur, 0))
    rho_fn = ca.Function("rho", [g, *[s[n] for n in ("x", "ref", "p", "k")]], [tr(eta_g) / eta_rest])
    args = [s[n] for n in ("x", "ref", "p", "k")]
    names = [e.name for e in GOVERNOR]
    rho_min, g_min = s["gov"][names.index("rho_min")], s["gov"][names.index("g_min")]

    def admissible(gg: ca.SX) -> ca.SX:
        return rho_fn(gg, *args) >= rho_min

    lo, hi = g_min, ca.SX(1.0)
    for _ in range(GOVERNOR_BISECTIONS):  # invariant (when rho(g_min) >= rho_min): rho(lo) >= rho_min
        mid = (lo + hi) / 2
        good = admissible(mid)
        lo, hi = ca.if_else(good, mid, lo, True), ca.if_else(good, hi, mid, True)
    g_out = ca.if_else(admissible(ca.SX(1.0)), 1.0, lo, True)
    jet = ca.SX(s["ref"])
    for i in (8, 9, 10):
        jet[i] = g_out * s["ref"][i]
    return GovernorGraph(inp, jet, g_out, rho_fn(g_out, *args), rho_fn(ca.SX(1.0), *args), g_out < 1)
