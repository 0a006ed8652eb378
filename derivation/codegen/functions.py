"""The generated functions, built as CasADi SX Functions from the SymPy derivation.

Each entry of ``build_functions()`` is a ``GenSpec``: a CasADi Function with named inputs/outputs plus
docs. Numerical guards (documented in docs/derivation.md and in the generated docstrings) live here, in
one place, applied on top of the exact derivation:

- reference speed: if V_r < V_MIN the reference velocity is lifted to V_MIN in its own direction
  (+X if at rest) before the path quantities are formed; flag ``ref_slow``.
- eta: if |eta| < ETA_FLOOR_REL * omega_a^2 |K_m c9| the law divides by that floor with eta's sign
  (sign(0) := +1); flag ``eta_singular``. The auxiliary system keeps the true eta.
- tail inversion (eqs. 22-23): monotone Newton iteration, see ``_tail_inverse``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import math

import casadi as ca
import numpy as np
import sympy as sp

from .. import symbols as S
from ..model import averaged_model
from ..params import GAINS, GOVERNOR, INTEGRAL_GAINS, PARAMS, derived_constants
from ..reference import path_quantities, path_speed_jet
from ..tracking import BacksteppingDesign, aux_rhs_expressions, derive, error_definitions
from .translate import Translator

V_MIN = 1e-4  # m/s, slowest reference speed the law uses as is
ETA_FLOOR_REL = 1e-3  # eta floor relative to omega_a^2 |K_m c9| (i.e. mu-equivalent 1e-3)
NEWTON_ITERATIONS = 6
GOVERNOR_BISECTIONS = 10  # bisection steps of the desired-surge governor: g resolved to (1 - g_min) / 2^10
EXPM_DEGREE = 8  # Taylor degree of the auxiliary system's matrix exponential
EXPM_SQUARINGS = 5
ZETA_DT_MAX = 16.0  # max zeta_i * dt of the auxiliary update: ||M / 2^5|| <= 0.5 (Taylor-8 error < 1e-7 there)
DT_MAX = 5.0  # s, longest hold period the APIs accept (cfg dt); the paper's is 0.66 s
SAT_TOL = 1e-5  # |u - v| above this (per component) reports "saturated"
N_SUB_BEAT = 64
_OMEGA_INDEX = [e.name for e in PARAMS].index("omega_a")

CFG = (
    ("dt", 0.66, "s", "hold period over which lambda is advanced"),
    ("alpha0_min", math.radians(-50.0), "rad", "lower tail-bias limit (Sec. IV: -50 deg)"),
    ("alpha0_max", math.radians(50.0), "rad", "upper tail-bias limit (Sec. IV: 50 deg)"),
    ("alpha_a_max", math.radians(30.0), "rad", "tail-amplitude limit (Sec. IV: 30 deg; the minimum is 0)"),
)


@dataclass(frozen=True)
class Port:
    """A named input or output: name, shape (rows, cols), doc with order and units."""

    name: str
    rows: int
    cols: int
    doc: str


@dataclass(frozen=True)
class GenSpec:
    """One generated function."""

    name: str
    function: ca.Function
    inputs: tuple[Port, ...]
    outputs: tuple[Port, ...]
    doc: str
    sympy_size: int  # count_ops of the un-shared SymPy expressions it was built from (0 if not SymPy-built)
    loop_ops: int = 0  # for MX loops (resolved_beat*): SX instructions executed per call (body x iterations)

    @property
    def op_count(self) -> int:
        """SX instructions per call (the CasADi instruction count, or loop_ops for MX loops)."""
        return self.loop_ops or int(self.function.n_instructions())


def _vec_doc(names: list[str], unit: str = "") -> str:
    return "[" + ", ".join(names) + "]" + (f" ({unit})" if unit else "")


IN_DOCS = {
    "x": _vec_doc(["X", "Y", "psi", "V_cx", "V_cy", "omega_z"], "m, m, rad, m/s, m/s, rad/s"),
    "lam": _vec_doc(["lambda_1", "lambda_2", "lambda_3", "lambda_4"], "auxiliary system, eqs. 48-51"),
    "ref": _vec_doc(["X_r", "X_r'", "X_r''", "X_r'''", "Y_r", "Y_r'", "Y_r''", "Y_r'''", "u_r", "u_r'", "u_r''"], "m, m/s, ..."),
    "p": _vec_doc([e.name for e in PARAMS], "Table I; omega_a in rad/s"),
    "k": _vec_doc([e.name for e in GAINS], "Sec. IV"),
    "xi": _vec_doc(["xi_x", "xi_y"], "integral states of the integral law variant, m s"),
    "ki": _vec_doc([e.name for e in INTEGRAL_GAINS], "integral law variant: 1/s, rad/(m s), m, m, rad"),
    "gov": _vec_doc([e.name for e in GOVERNOR], "desired-surge governor: 1, 1"),
    "delta": "[B[0,:] (u - v), B[1,:] (u - v)] input terms of lambda_2', lambda_4' (m/s^2, rad/s^2)",
    "cfg": _vec_doc([c[0] for c in CFG], "s, rad, rad, rad"),
    "u": "[u1, u2] implementable inputs of eqs. 22-23",
    "v": "[v1, v2] nominal inputs of eqs. 58-59",
    "tail": "[alpha_0, alpha_a] tail bias and amplitude (rad)",
    "alpha_jet": "[alpha, alpha', alpha''] instantaneous tail angle (rad, rad/s, rad/s^2)",
    "t": "time (s); tail angle alpha(t) = alpha_0 + alpha_a sin(omega_a t)",
    "t0": "start time of the beat (s)",
    "h": "step (s)",
    "w": _vec_doc(["w_x", "w_y"], "uniform water current in {I}, m/s"),
    "cur": _vec_doc(["w_x", "w_y", "w_x'", "w_y'"], "water current in {I} at t0 and its rate: w(t) = w(t0) + w'(t - t0); m/s, m/s^2"),
    "cov": "state covariance (6 x 6, symmetric; units of x squared)",
    "q": _vec_doc(["q_X", "q_Y", "q_psi", "q_Vcx", "q_Vcy", "q_omega"], "process noise spectral densities (units of x squared per s)"),
    "z": _vec_doc(["X_meas", "Y_meas", "psi_meas"], "measured pose, m, m, rad"),
    "r": _vec_doc(["r_X", "r_Y", "r_psi"], "measurement noise variances, m^2, m^2, rad^2"),
}


class _Inputs:
    """CasADi symbols for every input vector, and their map from the SymPy symbols."""

    def __init__(self) -> None:
        self.sx = {
            "x": ca.SX.sym("x", 6),
            "lam": ca.SX.sym("lam", 4),
            "ref": ca.SX.sym("ref", 11),
            "p": ca.SX.sym("p", len(PARAMS)),
            "k": ca.SX.sym("k", len(GAINS)),
            "xi": ca.SX.sym("xi", 2),
            "ki": ca.SX.sym("ki", len(INTEGRAL_GAINS)),
            "gov": ca.SX.sym("gov", len(GOVERNOR)),
            "delta": ca.SX.sym("delta", 2),
            "cfg": ca.SX.sym("cfg", len(CFG)),
            "u": ca.SX.sym("u", 2),
            "v": ca.SX.sym("v", 2),
            "tail": ca.SX.sym("tail", 2),
            "alpha_jet": ca.SX.sym("alpha_jet", 3),
            "t": ca.SX.sym("t"),
            "t0": ca.SX.sym("t0"),
            "h": ca.SX.sym("h"),
            "w": ca.SX.sym("w", 2),
            "cur": ca.SX.sym("cur", 4),
            "cov": ca.SX.sym("cov", 6, 6),
            "q": ca.SX.sym("q", 6),
            "z": ca.SX.sym("z", 3),
            "r": ca.SX.sym("r", 3),
        }

    def base_map(self) -> dict[sp.Symbol, ca.SX]:
        s = self.sx
        m: dict[sp.Symbol, ca.SX] = {}
        m.update({sym: s["x"][i] for i, sym in enumerate(S.STATE)})
        m.update({sym: s["lam"][i] for i, sym in enumerate(S.LAM)})
        m.update({sym: s["ref"][i] for i, sym in enumerate(S.REF)})
        m.update({sym: s["p"][i] for i, sym in enumerate(S.P_VECTOR)})
        m.update({sym: s["k"][i] for i, sym in enumerate(S.K_VECTOR)})
        m.update({sym: s["xi"][i] for i, sym in enumerate(S.XI)})
        m.update({sym: s["ki"][i] for i, sym in enumerate(S.KI_VECTOR)})
        m.update({sym: s["u"][i] for i, sym in enumerate(S.U)})
        m.update({sym: s["v"][i] for i, sym in enumerate(S.V)})
        m.update({sym: s["tail"][i] for i, sym in enumerate(S.TAIL)})
        m.update({sym: s["alpha_jet"][i] for i, sym in enumerate(S.ALPHA_JET)})
        m.update({sym: s["w"][i] for i, sym in enumerate(S.CURRENT)})
        return m


SPEED_TINY = 1e-30  # m/s, below this the lift's scale V_MIN/speed is capped (finite in float32 too)


def _guarded_jet(ref: ca.SX) -> tuple[ca.SX, ca.SX]:
    """The jet with the reference velocity lifted to V_MIN if slower; returns (jet, ref_slow flag).

    (X_r', Y_r') -> (X_r', Y_r') V_MIN / |P_r'| keeps the direction without trigonometry (+X at rest). SX's
    if_else evaluates both branches, so the lifted branch is one division and two products, not atan2/cos/sin.
    """
    xd, yd = ref[1], ref[5]
    speed = ca.sqrt(xd * xd + yd * yd)
    slow = speed < V_MIN
    scale = V_MIN / ca.fmax(speed, SPEED_TINY)
    jet = ca.SX(ref)
    jet[1] = ca.if_else(slow, ca.if_else(speed > 0, xd * scale, V_MIN, True), xd, True)
    jet[5] = ca.if_else(slow, yd * scale, yd, True)
    return jet, slow


class _LawGraph:
    """SX graph of the law and its diagnostics for given input symbols (shared by several functions)."""

    def __init__(self, inp: _Inputs, design: BacksteppingDesign) -> None:
        s = inp.sx
        jet, self.ref_slow = _guarded_jet(s["ref"])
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


def _governor(design: BacksteppingDesign) -> GenSpec:
    """Desired-surge governor: the reference jet with u_r, u_r', u_r'' scaled by g (docs/derivation.md).

    eta (eq. 43) vanishes on a parabola X_e = 1/(k_ze1 k_ze2 u_r) + K_f c8/(K_m c9) + (k_ze2 u_r/k_ze1) Y_e^2 inside
    the operating range (fish ahead of its reference); beyond it eta changes sign and the law turns the fish
    the wrong way. u_r enters the law only through phi, mu, tau (eqs. 25, 30-31) and eta; a smaller u_r moves the
    parabola away (~1/u_r). g is the largest value in [g_min, 1] with rho(g) = eta(X_e, Y_e, g u_r) / eta(u_r = 0)
    >= rho_min, found by bisection (eta(u_r = 0) = K_m c9 omega_a^2 < 0); g = 1 (the jet unchanged) whenever
    rho(1) >= rho_min. The law itself is untouched; the path X_r, Y_r and its timing are unchanged.
    """
    inp = _Inputs()
    law = _LawGraph(inp, design)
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
    return _fn(
        "reference_governor",
        inp,
        ["x", "ref", "p", "k", "gov"],
        [
            ("ref_gov", jet, "the reference jet with [u_r, u_r', u_r''] scaled by g (same order as ref)"),
            ("g", g_out, "scale of the desired surge u_r (1: unchanged)"),
            ("rho", rho_fn(g_out, *args), "eta(X_e, Y_e, g u_r) / eta(u_r = 0) at the chosen g (eta = 0 at rho = 0)"),
            ("rho_nominal", rho_fn(ca.SX(1.0), *args), "the same at g = 1 (the jet as given)"),
            ("governed", g_out < 1, "1 if g < 1"),
        ],
        _governor.__doc__ or "",
        0,
    )


def _u_of_tail(alpha0: ca.SX, alpha_a: ca.SX) -> ca.SX:
    m = averaged_model("consistent")
    tr = Translator({S.alpha0: alpha0, S.alpha_a: alpha_a})
    return ca.vertcat(tr(m.u1_of_tail), tr(m.u2_of_tail))


def _tail_inverse(v: ca.SX, cfg: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """Invert eqs. 22-23 (consistent variant), saturate, and map back.

    With A = alpha_a^2 and alpha_0 = v2/A, eq. 22 becomes g(A) = 0.375 A^3 - 3 A^2 + v1 A + 1.5 v2^2 = 0.
    The thrust h(A) = 3A - 0.375A^2 - 1.5 v2^2/A reached at amplitude A is increasing on (0, A_max], so
    the root in (0, A_max] is unique when v1 < h(A_max); otherwise A = A_max. g is concave there and
    decreasing at its root, so Newton from any A0 >= root converges monotonically from above; A0 is the
    root of the quadratic upper bound -a A^2 + v1 A + 1.5 v2^2 (a = 3 - 0.375 A_max), which is >= root.
    Then alpha_0 = v2/A is clipped to [alpha0_min, alpha0_max] (alpha_0 = 0 if A = 0) and
    alpha_a = sqrt(A) (<= alpha_a_max). u is recomputed from the clipped tail parameters.
    """
    v1, v2 = v[0], v[1]
    a0_min, a0_max, aa_max = cfg[1], cfg[2], cfg[3]
    a_max = aa_max * aa_max
    v2sq = v2 * v2
    h_max = 3 * a_max - 0.375 * a_max * a_max - 1.5 * v2sq / ca.fmax(a_max, 1e-30)
    a_coef = 3 - 0.375 * a_max
    disc = ca.sqrt(v1 * v1 + 6 * a_coef * v2sq)
    a_q = ca.if_else(v1 >= 0, (v1 + disc) / (2 * a_coef), 3 * v2sq / ca.fmax(disc - v1, 1e-30), True)
    A = ca.fmin(a_q, a_max)
    for _ in range(NEWTON_ITERATIONS):
        g = ((0.375 * A - 3) * A + v1) * A + 1.5 * v2sq
        gp = (1.125 * A - 6) * A + v1
        step = ca.if_else(gp < 0, g / gp, 0, True)
        A = ca.fmin(ca.fmax(A - step, 0), a_max)
    A = ca.if_else(v1 >= h_max, a_max, A, True)
    alpha0_raw = ca.if_else(A > 0, v2 / ca.fmax(A, 1e-30), 0, True)
    alpha0 = ca.fmin(ca.fmax(alpha0_raw, a0_min), a0_max)
    alpha_a = ca.fmin(ca.sqrt(A), aa_max)
    u = _u_of_tail(alpha0, alpha_a)
    saturated = ca.logic_or(ca.fabs(u[0] - v1) > SAT_TOL, ca.fabs(u[1] - v2) > SAT_TOL)
    return ca.vertcat(alpha0, alpha_a), u, saturated


def _expm_taylor(m: ca.SX) -> ca.SX:
    """exp(m) by scaling and squaring: Taylor degree EXPM_DEGREE of m / 2^EXPM_SQUARINGS, squared back."""
    n = m.shape[0]
    scaled = m / (2**EXPM_SQUARINGS)
    eye = ca.SX.eye(n)
    e = eye
    for j in range(EXPM_DEGREE, 0, -1):  # Horner: I + M (I + M/2 (I + M/3 (...)))
        e = eye + ca.mtimes(scaled, e) / j
    for _ in range(EXPM_SQUARINGS):
        e = ca.mtimes(e, e)
    return e


def _aux_zoh(lam: ca.SX, delta2: ca.SX, delta4: ca.SX, zeta: ca.SX, dt: ca.SX) -> ca.SX:
    """Exact zero-order-hold discretisation of the auxiliary system over dt, input held.

    Each chain (lambda_1, lambda_2 | input delta_2) and (lambda_3, lambda_4 | delta_4) is advanced by the
    exponential of its 3x3 augmented matrix [[-z_a, 1, 0], [0, -z_b, 1], [0, 0, 0]] * dt (no divided
    differences, so zeta_a = zeta_b, as in the paper's zeta_3 = zeta_4, needs no special case). Exact to
    ~1e-15 for max(zeta) dt <= 1 and ~1e-7 at max(zeta) dt = ZETA_DT_MAX; dt is clamped to that range.
    """
    # dt is clamped to [0, ZETA_DT_MAX / max(zeta)]: the APIs reject max(zeta) dt > ZETA_DT_MAX (and
    # dt > DT_MAX), so the clamp only keeps the raw function finite for inputs outside that domain.
    zeta_max = ca.fmax(ca.fmax(zeta[0], zeta[1]), ca.fmax(zeta[2], zeta[3]))
    dt = ca.fmin(ca.fmax(dt, 0), ZETA_DT_MAX / zeta_max)
    out = []
    for i, d in ((0, delta2), (2, delta4)):
        m = ca.SX(3, 3)
        m[0, 0] = -zeta[i] * dt
        m[0, 1] = dt
        m[1, 1] = -zeta[i + 1] * dt
        m[1, 2] = dt
        e = _expm_taylor(m)
        z = ca.mtimes(e, ca.vertcat(lam[i], lam[i + 1], d))
        out += [z[0], z[1]]
    return ca.vertcat(*out)


def _ports(inp: _Inputs, names: list[str]) -> tuple[list[ca.SX], tuple[Port, ...]]:
    sx = [inp.sx[n] for n in names]
    return sx, tuple(Port(n, inp.sx[n].shape[0], inp.sx[n].shape[1], IN_DOCS[n]) for n in names)


def _fn(name: str, inp: _Inputs, in_names: list[str], outs: list[tuple[str, ca.SX, str]], doc: str, size: int) -> GenSpec:
    sx_in, in_ports = _ports(inp, in_names)
    out_ports = tuple(Port(o[0], o[1].shape[0], o[1].shape[1], o[2]) for o in outs)
    # outputs are densified: the C buffers then hold every entry, column-major
    f = ca.Function(f"robofish_{name}", sx_in, [ca.densify(o[1]) for o in outs], in_names, [o[0] for o in outs], {"cse": True})
    return GenSpec(name, f, in_ports, out_ports, doc, size)


def _size(exprs: list[sp.Expr]) -> int:
    """Operation count of the expression trees, every repeated sub-tree counted again (no sharing)."""
    return int(sum(sp.count_ops(e, visual=False) for e in exprs))


def composed_law_outputs(design: BacksteppingDesign) -> list[sp.Expr]:
    """The law's outputs as plain SymPy expressions of (x, lam, ref, p, k): path quantities and error
    coordinates substituted, no guards (the "un-shared SymPy" size that CasADi's graph is compared with)."""
    pq = path_quantities()
    errs = [e.subs(S.psir, pq[S.psir]) for e in error_definitions()]
    sub = {**dict(zip(S.ERROR, errs)), **{s: pq[s] for s in S.PATH}}
    outs = [*design.v_solution, design.Ze, design.mu, design.tau, design.eta, design.delta, design.Z1, design.Z2, design.V2]
    return [e.subs(sub) for e in outs]


def _rk4(f, x: ca.SX, t: ca.SX, h: ca.SX) -> ca.SX:  # type: ignore[no-untyped-def]
    """One classical RK4 step of x' = f(x, t) from t over h."""
    k1 = f(x, t)
    k2 = f(x + h / 2 * k1, t + h / 2)
    k3 = f(x + h / 2 * k2, t + h / 2)
    k4 = f(x + h * k3, t + h)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


_LAW_DOC = {
    "paper": "Constrained backstepping law (eqs. 48-59); with lam = 0 the unconstrained law of eq. 46.",
    "integral": "Integral backstepping law (beyond the paper, docs/derivation.md): the design of eqs. 48-59 on "
    "E_x = X_e + k_ix xi_x and Z_e = psi_bar_e + phi + k_iy xi_y, xi' = g(e; band), re-derived.",
    "integral_channel": "Integral backstepping on the first stage (the compared candidate, not generated): "
    "xi' = (Xbar_e, Zbar_e), -k_i xi in the first-stage conditions.",
}


def _law_specs(design: BacksteppingDesign) -> dict[str, GenSpec]:
    """backstepping_law, law_rates, controller_step[_jacobian] (suffix ``_<law>`` for laws other than the
    paper's) and, for the paper's law, aux_rhs."""
    integral = bool(design.xi_rates)  # a law with integral states (xi, ki inputs; xi_next output)
    sfx = "" if design.law == "paper" else f"_{design.law}"
    inp = _Inputs()
    law = _LawGraph(inp, design)
    s = inp.sx
    state_in = ["x", "lam", "xi"] if integral else ["x", "lam"]
    gain_in = ["p", "k", "ki"] if integral else ["p", "k"]
    diag = [
        ("Xe", law.errors[0], "X_e (m), eq. 16"),
        ("Ye", law.errors[1], "Y_e (m), eq. 16"),
        ("psie", law.errors[2], "psi_bar_e (rad) wrapped to (-pi, pi]"),
        *([("Ex", law.Ex, "E_x = X_e + k_ix xi_x (m)")] if integral else []),
        ("Ze", law.Ze, "Z_e (rad), eq. 24" + (" + k_iy xi_y" if integral else "")),
        ("mu", law.mu, "mu, eq. 31"),
        ("tau", law.tau, "tau (1/s), eq. 30" + (" + k_iy xi_y'" if integral else "")),
        ("eta", law.eta, "eta, eq. 43 incl. omega_a^2 (true value, before the floor)"),
        ("delta", law.delta, "delta (1/s^2), eq. 40 (corrected G)"),
        ("Z1", law.Z1, "Zbar_1 (m/s), eq. 50"),
        ("Z2", law.Z2, "Zbar_2 (rad/s), eq. 51"),
        ("V2", law.V2, "Vbar_2, eq. 56"),
        *([("xi_dot", ca.vertcat(*law.xi_rates), "[xi_x', xi_y'] = [g(X_e; band_x), g(Y_e; band_y)] (m)")] if integral else []),
    ]
    flags = [("ref_slow", law.ref_slow, "1 if V_r < V_MIN (reference lifted)"), ("eta_singular", law.eta_singular, "1 if |eta| below its floor")]
    law_size = _size(composed_law_outputs(design))
    out: dict[str, GenSpec] = {}
    out["backstepping_law"] = _fn(
        f"backstepping_law{sfx}",
        inp,
        [*state_in, "ref", *gain_in],
        [("v", law.v, "[v1, v2] nominal inputs, eqs. 58-59 (eq. 46 at lam = 0)"), *diag, *flags],
        _LAW_DOC[design.law],
        law_size,
    )
    if design.law == "paper":  # the input matrix B, hence the auxiliary system, is the same for every law (tested)
        out["aux_rhs"] = _fn(
            "aux_rhs",
            inp,
            ["x", "lam", "ref", "u", "v", "p", "k"],
            [("lam_dot", law.aux, "[lambda_1' .. lambda_4'] (derived input terms; see errata)")],
            "Auxiliary system right-hand side (second eq. 38, corrected).",
            _size(aux_rhs_expressions(design)),
        )

    # the time derivatives the law relies on (for finite-difference verification)
    rate_exprs = [
        design.error_rates[S.Xe],
        design.error_rates[S.Ye],
        design.error_rates[S.psie],
        design.Ze_rate,
        design.dt(design.mu),
        design.dt(design.tau),
        design.dt(design.Z1),
        design.dt(design.Z2),
        design.dt(design.V2),
        *([design.dt(design.Ex)] if integral else []),
    ]
    names = "X_e', Y_e', psi_bar_e', Z_e', mu', tau', Zbar_1', Zbar_2', Vbar_2'" + (", E_x'" if integral else "")
    out["law_rates"] = _fn(
        f"law_rates{sfx}",
        inp,
        [*state_in, "ref", "u", "v", *gain_in],
        [("rates", law.tr.many(rate_exprs), f"[{names}] along the averaged model with inputs u, nominal v")],
        "Time derivatives used by the law, from the chain-rule operator (verification and diagnostics).",
        _size(rate_exprs),
    )

    tail_c, u_c, sat_c = _tail_inverse(law.v, s["cfg"])
    held = ca.substitute(law.aux, ca.vertcat(s["lam"], s["u"], s["v"]), ca.vertcat(ca.SX.zeros(4), u_c, law.v))
    zeta = s["k"][[e.name for e in GAINS].index("zeta_1") + np.arange(4)]
    lam_next = _aux_zoh(s["lam"], held[1], held[3], zeta, s["cfg"][0])
    outs = [
        ("tail", tail_c, "[alpha_0, alpha_a] to apply over the next period (rad)"),
        ("u", u_c, "[u1, u2] implementable inputs"),
        ("v", law.v, "[v1, v2] nominal inputs"),
        ("lam_next", lam_next, "lambda after dt (exact zero-order-hold discretisation, x and u - v held)"),
    ]
    if integral:
        outs.append(("xi_next", _xi_update(s["xi"], law.xi_rates, sat_c, s["ki"], s["cfg"][0]), XI_UPDATE_DOC))
    outs += [
        ("flags", ca.vertcat(sat_c, law.ref_slow, law.eta_singular), "[saturated, ref_slow, eta_singular] (0/1)"),
        ("eta", law.eta, "eta, eq. 43 incl. omega_a^2 (true value, before the floor)"),
    ]
    what = "law (eqs. 48-59)" if not integral else "integral law"
    moving = [s[n] for n in state_in]
    step_state = ca.vertcat(tail_c, u_c, *[o[1] for o in outs[3:-2]])  # tail, u, lam_next[, xi_next]
    out["controller_step_jacobian"] = _fn(
        f"controller_step{sfx}_jacobian",
        inp,
        [*state_in, "ref", *gain_in, "cfg"],
        [("J", ca.jacobian(step_state, ca.vertcat(*moving)),
          f"d(tail, u, lam_next{', xi_next' if integral else ''}) / d({', '.join(state_in)}) "
          f"({step_state.shape[0]} x {sum(m.shape[0] for m in moving)}; x is the state the controller sees)")],
        f"Jacobian of controller_step{sfx} (sampled-data linearisation, robofish.runtime.sampled_data).",
        0,
    )
    out["controller_step"] = _fn(
        f"controller_step{sfx}",
        inp,
        [*state_in, "ref", *gain_in, "cfg"],
        outs,
        f"One controller period: {what} -> inversion of eqs. 22-23 -> saturation -> auxiliary update"
        + (" -> integral update." if integral else "."),
        law_size,
    )
    return out


XI_UPDATE_DOC = (
    "xi after dt: xi + dt g(e) (rectangle rule), frozen while saturated, clamped to |k_ix xi_x| <= band_x, "
    "|k_iy xi_y| <= angle_max"
)


def _xi_update(xi: ca.SX, rates: list[ca.SX], saturated: ca.SX, ki: ca.SX, dt: ca.SX) -> ca.SX:
    """Integral states after one hold: conditional (no integration while saturated), clamped (anti-windup)."""
    names = [e.name for e in INTEGRAL_GAINS]
    k_ix, k_iy, band_x, angle_max = (ki[names.index(n)] for n in ("k_ix", "k_iy", "band_x", "angle_max"))
    run = 1 - saturated
    bounds = (band_x / k_ix, angle_max / k_iy)
    nxt = [ca.fmin(ca.fmax(xi[i] + dt * run * rates[i], -bounds[i]), bounds[i]) for i in range(2)]
    return ca.vertcat(*nxt)


@lru_cache(maxsize=1)
def build_functions() -> tuple[GenSpec, ...]:
    """All generated functions, in generation order (the order of the generated library's sources)."""
    design = derive("consistent")
    model = design.model
    paper = _law_specs(design)
    specs: list[GenSpec] = [paper["backstepping_law"], paper["aux_rhs"], paper["law_rates"]]

    # --- tail map / inverse --------------------------------------------------------------------------
    inp_t = _Inputs()
    u_tail = _u_of_tail(inp_t.sx["tail"][0], inp_t.sx["tail"][1])
    specs.append(_fn("tail_map", inp_t, ["tail"], [("u", u_tail, "[u1, u2], eqs. 22-23 (alpha_a^2 form)")], "Tail-beat map (alpha_0, alpha_a) -> (u1, u2).", _size([model.u1_of_tail, model.u2_of_tail])))
    specs.append(_fn("tail_map_jacobian", inp_t, ["tail"], [("J", ca.jacobian(u_tail, inp_t.sx["tail"]), "d(u1, u2)/d(alpha_0, alpha_a)")], "Jacobian of the tail-beat map.", 0))
    tail, u_sat, sat = _tail_inverse(inp_t.sx["v"], inp_t.sx["cfg"])
    specs.append(
        _fn(
            "tail_inverse",
            inp_t,
            ["v", "cfg"],
            [("tail", tail, "[alpha_0, alpha_a] feasible tail parameters (rad)"), ("u", u_sat, "[u1, u2] implementable inputs"), ("saturated", sat, "1 if u != v")],
            _tail_inverse.__doc__ or "",
            0,
        )
    )
    specs.append(paper["controller_step"])
    jacobians = [paper["controller_step_jacobian"]]

    # --- averaged dynamics ---------------------------------------------------------------------------
    inp_m = _Inputs()
    trm = Translator(inp_m.base_map())
    kin = model.kinematics()
    vel = model.velocity_rates
    xdot_exprs = [*kin, vel[S.Vcx], vel[S.Vcy], vel[S.wz]]
    xdot = trm.many(xdot_exprs)
    specs.append(_fn("averaged_dynamics", inp_m, ["x", "u", "p"], [("xdot", xdot, "state derivative, eqs. 2-4, 11-13")], "Averaged model (consistent variant).", _size(xdot_exprs)))
    specs.append(
        _fn(
            "averaged_dynamics_jacobian",
            inp_m,
            ["x", "u", "p"],
            [("A", ca.jacobian(xdot, inp_m.sx["x"]), "d xdot / d x (6x6)"), ("B", ca.jacobian(xdot, inp_m.sx["u"]), "d xdot / d u (6x2)")],
            "Jacobians of the averaged model.",
            0,
        )
    )
    printed = averaged_model("printed")
    pvel = printed.velocity_rates
    p_exprs = [*printed.kinematics(), pvel[S.Vcx], pvel[S.Vcy], pvel[S.wz]]
    specs.append(_fn("averaged_dynamics_printed", inp_m, ["x", "u", "p"], [("xdot", trm.many(p_exprs), "state derivative, eqs. 2-4, 11-13 exactly as printed")], "Averaged model exactly as printed (f3 without 1/J3); u still in the units of eqs. 22-23.", _size(p_exprs)))
    f_avg = ca.Function("f_avg", [inp_m.sx["x"], inp_m.sx["u"], inp_m.sx["p"]], [xdot])
    u_m, p_m = inp_m.sx["u"], inp_m.sx["p"]
    x_next = _rk4(lambda xx, _t: f_avg(xx, u_m, p_m), inp_m.sx["x"], 0, inp_m.sx["h"])
    specs.append(_fn("averaged_rk4", inp_m, ["x", "u", "p", "h"], [("x_next", x_next, "state after one RK4 step")], "One classical RK4 step of the averaged model, u held.", 0))
    jacobians.append(
        _fn(
            "averaged_rk4_jacobian",
            inp_m,
            ["x", "u", "p", "h"],
            [("J", ca.jacobian(x_next, ca.vertcat(inp_m.sx["x"], u_m)), "d x_next / d(x, u) (6 x 8)")],
            "Jacobian of one averaged_rk4 step (sampled-data linearisation).",
            0,
        )
    )

    # --- path speed jet ------------------------------------------------------------------------------
    inp_r = _Inputs()
    jet, slow = _guarded_jet(inp_r.sx["ref"])
    jm = inp_r.base_map()
    jm.update({sym: jet[i] for i, sym in enumerate(S.REF)})
    psj = path_speed_jet()
    specs.append(_fn("path_speed_jet", inp_r, ["ref"], [("ur", Translator(jm).many(psj), "[V_r, V_r', V_r''] (m/s, m/s^2, m/s^3)")], "Path speed and its derivatives, to use as u_r (V_r lifted to V_MIN if slower).", _size(psj)))

    specs.extend(_resolved_functions("added_mass", "", sensitivity=True))
    specs.extend(_resolved_functions("tip", "_tip"))
    integral = _law_specs(derive("consistent", "integral"))
    specs += [integral["backstepping_law"], integral["law_rates"], integral["controller_step"], _governor(design)]
    jacobians.append(integral["controller_step_jacobian"])
    inp_a = _Inputs()
    sa = inp_a.sx
    zeta_a = sa["k"][[e.name for e in GAINS].index("zeta_1") + np.arange(4)]
    specs.append(
        _fn(
            "aux_update",
            inp_a,
            ["lam", "delta", "k", "cfg"],
            [("lam_next", _aux_zoh(sa["lam"], sa["delta"][0], sa["delta"][1], zeta_a, sa["cfg"][0]), "lambda after dt (the update controller_step applies)")],
            "Exact zero-order-hold update of the auxiliary system over cfg[0] = dt with its input terms held (the last stage of controller_step).",
            0,
        )
    )
    specs += _ekf_functions(xdot_exprs)
    specs += _resolved_current_functions()
    return tuple(specs + jacobians)


def _inv3(a: ca.SX) -> ca.SX:
    """Inverse of a 3 x 3 matrix by its adjugate (branch-free; the innovation covariance is SPD, det > 0)."""
    c = [[a[(i + 1) % 3, (j + 1) % 3] * a[(i + 2) % 3, (j + 2) % 3] - a[(i + 1) % 3, (j + 2) % 3] * a[(i + 2) % 3, (j + 1) % 3]
          for j in range(3)] for i in range(3)]
    det = a[0, 0] * c[0][0] + a[0, 1] * c[0][1] + a[0, 2] * c[0][2]
    return ca.vertcat(*[ca.horzcat(*[c[j][i] / det for j in range(3)]) for i in range(3)])


def _ekf_functions(xdot_exprs: list[sp.Expr]) -> list[GenSpec]:
    """Extended Kalman filter on the averaged model (eqs. 2-13), pose measured (runtime/ekf.py).

    ``ekf_predict``: x_next = one classical RK4 step of the averaged model with u held (as ``averaged_rk4``),
    F = d x_next / d x (exact Jacobian of that step, from the translated derivation), P_next = F P F^T + diag(q) h
    (symmetrised). ``ekf_update``: the measurement z = [X, Y, psi] + noise, H = [I_3 0]; innovation
    y = z - H x with the heading component wrapped to (-pi, pi], S = H P H^T + diag(r), K = P H^T S^-1,
    x+ = x + K y, P+ = (I - K H) P (I - K H)^T + K diag(r) K^T (Joseph form: stays symmetric positive
    semi-definite in floating point); nis = y^T S^-1 y (normalised innovation squared, chi^2 with 3 dof).
    """
    inp = _Inputs()
    tr = Translator(inp.base_map())
    x, u, p, h, cov, q = (inp.sx[n] for n in ("x", "u", "p", "h", "cov", "q"))
    f = ca.Function("f_avg_ekf", [x, u, p], [tr.many(xdot_exprs)])
    x_next = _rk4(lambda xx, _t: f(xx, u, p), x, 0, h)
    F = ca.jacobian(x_next, x)
    P_next = ca.mtimes(ca.mtimes(F, cov), F.T) + ca.diag(q) * h
    P_next = (P_next + P_next.T) / 2
    out = [_fn("ekf_predict", inp, ["x", "cov", "u", "p", "h", "q"],
               [("x_next", x_next, "predicted state (one RK4 step of the averaged model)"), ("cov_next", P_next, "predicted covariance (6 x 6)"),
                ("F", F, "d x_next / d x (6 x 6)")],
               "EKF prediction over one RK4 step h of the averaged model, u held: x_next, P_next = F P F^T + diag(q) h.", 0)]
    z, r = inp.sx["z"], inp.sx["r"]
    Hm = ca.horzcat(ca.SX.eye(3), ca.SX.zeros(3, 3))
    y = z - x[0:3]
    y = ca.vertcat(y[0], y[1], ca.atan2(ca.sin(y[2]), ca.cos(y[2])))
    R = ca.diag(r)
    Sinv = _inv3(cov[0:3, 0:3] + R)
    K = ca.mtimes(cov[:, 0:3], Sinv)
    ikh = ca.SX.eye(6) - ca.mtimes(K, Hm)
    P_upd = ca.mtimes(ca.mtimes(ikh, cov), ikh.T) + ca.mtimes(ca.mtimes(K, R), K.T)
    P_upd = (P_upd + P_upd.T) / 2
    nis = ca.mtimes(ca.mtimes(y.T, Sinv), y)
    out.append(_fn("ekf_update", inp, ["x", "cov", "z", "r"],
                   [("x_upd", x + ca.mtimes(K, y), "updated state"), ("cov_upd", P_upd, "updated covariance (6 x 6, Joseph form)"),
                    ("innovation", y, "z - [X, Y, psi] (heading wrapped)"), ("nis", nis, "normalised innovation squared")],
                   "EKF measurement update with the pose z = [X, Y, psi] (heading innovation wrapped).", 0))
    return out


def _resolved_current_functions() -> list[GenSpec]:
    """The default resolved model (``added_mass``) in a uniform water current that varies linearly in time over a
    beat (derivation/resolved_model.py ``resolved_dynamics_in_current``): dynamics and one beat as
    ``resolved_beat`` with w(t) = w(t0) + w'(t - t0) (cur = [w(t0), w'])."""
    from ..resolved_model import resolved_dynamics_in_current

    inp = _Inputs()
    tr = Translator(inp.base_map())
    exprs = list(resolved_dynamics_in_current("added_mass"))
    xdot = tr.many(exprs)
    what = _RESOLVED_DOC["added_mass"] + " in a uniform water current"
    out = [_fn("resolved_dynamics_current", inp, ["x", "alpha_jet", "p", "w"], [("xdot", xdot, "state derivative (velocities relative to the water)")], f"{what}.", _size(exprs))]
    f_res = ca.Function("f_res_w", [inp.sx["x"], inp.sx["alpha_jet"], inp.sx["p"], inp.sx["w"]], [xdot])
    xs, ts, t0s = ca.SX.sym("xs", 6), ca.SX.sym("ts"), ca.SX.sym("t0s")
    tail_s, p_s, cur_s = ca.SX.sym("tail_s", 2), ca.SX.sym("p_s", len(PARAMS)), ca.SX.sym("cur_s", 4)
    w_a = p_s[_OMEGA_INDEX]
    hb = 2 * ca.pi / w_a / N_SUB_BEAT

    def rhs(xx: ca.SX, tt: ca.SX) -> ca.SX:
        ph = w_a * tt
        jet = ca.vertcat(tail_s[0] + tail_s[1] * ca.sin(ph), tail_s[1] * w_a * ca.cos(ph), -tail_s[1] * w_a * w_a * ca.sin(ph))
        return f_res(xx, jet, p_s, cur_s[0:2] + cur_s[2:4] * (tt - t0s))

    body = ca.Function("robofish_beat_body_current", [xs, ts, tail_s, p_s, cur_s, t0s], [_rk4(rhs, xs, ts, hb), ts + hb])
    acc = body.mapaccum("robofish_beat_loop_current", N_SUB_BEAT, [0, 1], [0, 1])
    xm, t0m, tailm, pm, curm = ca.MX.sym("x", 6), ca.MX.sym("t0"), ca.MX.sym("tail", 2), ca.MX.sym("p", len(PARAMS)), ca.MX.sym("cur", 4)
    x_sub, _ = acc(xm, t0m, tailm, pm, curm, t0m)
    x_end = x_sub[:, N_SUB_BEAT - 1]
    x_mean = (ca.sum2(x_sub) - x_end / 2 + xm / 2) / N_SUB_BEAT
    names_in = ["x", "t0", "tail", "p", "cur"]
    outs = [("x_end", x_end, "state after one beat"), ("x_sub", x_sub, f"states after each of the {N_SUB_BEAT} RK4 steps (6 x N)"), ("x_mean", x_mean, "beat mean of the state (trapezoid)")]
    fb = ca.Function("robofish_resolved_beat_current", [xm, t0m, tailm, pm, curm], [ca.densify(o[1]) for o in outs], names_in, [o[0] for o in outs])
    ports_in = tuple(Port(n, *inp.sx[n].shape, IN_DOCS[n]) for n in names_in)
    ports_out = tuple(Port(o[0], o[1].shape[0], o[1].shape[1], o[2]) for o in outs)
    doc = f"One tail-beat period 2 pi/omega_a ({what}) from t0, {N_SUB_BEAT} RK4 steps (a loop in C), current w(t) = cur[0:2] + cur[2:4] (t - t0)."
    out.append(GenSpec("resolved_beat_current", fb, ports_in, ports_out, doc, 0, N_SUB_BEAT * body.n_instructions()))
    return out


_RESOLVED_DOC = {
    "added_mass": "Tail-beat-resolved model (Lighthill tip force + tail added mass; default variant)",
    "tip": "Tail-beat-resolved model, Lighthill tip force only (no tail added-mass term)",
}


def _resolved_functions(variant: str, suffix: str, sensitivity: bool = False) -> list[GenSpec]:
    """Tail-beat-resolved model ``variant`` (derivation/resolved_model.py): dynamics, RK4 step, one beat, and
    (``sensitivity``) one beat with the exact Jacobians of its end state and beat mean (``_beat_sensitivity``)."""
    from ..resolved_model import resolved_dynamics

    inp = _Inputs()
    tr = Translator(inp.base_map())
    exprs = list(resolved_dynamics(variant))
    xdot = tr.many(exprs)
    what = _RESOLVED_DOC[variant]
    out = [_fn(f"resolved_dynamics{suffix}", inp, ["x", "alpha_jet", "p"], [("xdot", xdot, "state derivative")], f"{what}.", _size(exprs))]
    f_res = ca.Function("f_res", [inp.sx["x"], inp.sx["alpha_jet"], inp.sx["p"]], [xdot])
    w = inp.sx["p"][_OMEGA_INDEX]

    def rhs(x: ca.SX, t: ca.SX, a0: ca.SX, aa: ca.SX, p: ca.SX) -> ca.SX:
        ph = w * t
        return f_res(x, ca.vertcat(a0 + aa * ca.sin(ph), aa * w * ca.cos(ph), -aa * w * w * ca.sin(ph)), p)

    a0, aa, p = inp.sx["tail"][0], inp.sx["tail"][1], inp.sx["p"]
    x, t, h = inp.sx["x"], inp.sx["t"], inp.sx["h"]
    x_next = _rk4(lambda xx, tt: rhs(xx, tt, a0, aa, p), x, t, h)
    out.append(_fn(f"resolved_rk4{suffix}", inp, ["x", "t", "h", "tail", "p"], [("x_next", x_next, "state after one RK4 step")], f"One RK4 step ({what}) with alpha(t) = alpha_0 + alpha_a sin(omega_a t).", 0))
    step = ca.Function("res_step", [x, t, h, inp.sx["tail"], inp.sx["p"]], [x_next])
    # One beat as a loop in the generated C (mapaccum over an MX graph), not unrolled.
    xs, ts = ca.SX.sym("xs", 6), ca.SX.sym("ts")
    tail_s, p_s = ca.SX.sym("tail_s", 2), ca.SX.sym("p_s", len(PARAMS))
    hb = 2 * ca.pi / p_s[_OMEGA_INDEX] / N_SUB_BEAT
    body = ca.Function(f"robofish_beat_body{suffix}", [xs, ts, tail_s, p_s], [step(xs, ts, hb, tail_s, p_s), ts + hb])
    acc = body.mapaccum(f"robofish_beat_loop{suffix}", N_SUB_BEAT, [0, 1], [0, 1])
    xm, t0m, tailm, pm = ca.MX.sym("x", 6), ca.MX.sym("t0"), ca.MX.sym("tail", 2), ca.MX.sym("p", len(PARAMS))
    x_sub, _ = acc(xm, t0m, tailm, pm)
    x_end = x_sub[:, N_SUB_BEAT - 1]
    # beat mean by the trapezoidal rule over the N_SUB_BEAT + 1 samples x(t0), x_sub[:, 0..N-1]
    x_mean = (ca.sum2(x_sub) - x_end / 2 + xm / 2) / N_SUB_BEAT
    names_in = ["x", "t0", "tail", "p"]
    outs = [("x_end", x_end, "state after one beat"), ("x_sub", x_sub, f"states after each of the {N_SUB_BEAT} RK4 steps (6 x N)"), ("x_mean", x_mean, "beat mean of the state (trapezoid)")]
    fb = ca.Function(f"robofish_resolved_beat{suffix}", [xm, t0m, tailm, pm], [ca.densify(o[1]) for o in outs], names_in, [o[0] for o in outs])
    ports_in = tuple(Port(n, *inp.sx[n].shape, IN_DOCS[n]) for n in names_in)
    ports_out = tuple(Port(o[0], o[1].shape[0], o[1].shape[1], o[2]) for o in outs)
    doc = f"One tail-beat period 2 pi/omega_a ({what}) from t0, {N_SUB_BEAT} RK4 steps (a loop in C)."
    out.append(GenSpec(f"resolved_beat{suffix}", fb, ports_in, ports_out, doc, 0, N_SUB_BEAT * body.n_instructions()))
    if sensitivity:
        out.append(_beat_sensitivity(step, suffix, what, ports_in))
    return out


def _beat_sensitivity(step: ca.Function, suffix: str, what: str, ports_in: tuple[Port, ...]) -> GenSpec:
    """One beat of ``step`` (RK4 of the resolved model) with its variational equations.

    Along the N_SUB_BEAT steps x_{i+1} = F(x_i, tail) the sensitivity S_i = d x_i / d(x_0, tail) (6 x 8) obeys
    S_{i+1} = F_x S_i + [0 | F_tail], S_0 = [I | 0]: the exact Jacobian of the discrete beat map (what the
    sampled-data analysis linearises), not a finite-difference estimate. The beat mean's Jacobian is the same
    trapezoid over the S_i.
    """
    xs, ts = ca.SX.sym("xs", 6), ca.SX.sym("ts")
    sv = ca.SX.sym("S", 48)
    tail_s, p_s = ca.SX.sym("tail_s", 2), ca.SX.sym("p_s", len(PARAMS))
    hb = 2 * ca.pi / p_s[_OMEGA_INDEX] / N_SUB_BEAT
    xn = step(xs, ts, hb, tail_s, p_s)
    S = ca.reshape(sv, 6, 8)
    s_next = ca.mtimes(ca.jacobian(xn, xs), S) + ca.horzcat(ca.SX.zeros(6, 6), ca.jacobian(xn, tail_s))
    body = ca.Function(f"robofish_beat_sens_body{suffix}", [xs, sv, ts, tail_s, p_s], [xn, ca.reshape(s_next, 48, 1), ts + hb])
    acc = body.mapaccum(f"robofish_beat_sens_loop{suffix}", N_SUB_BEAT, [0, 1, 2], [0, 1, 2])
    xm, t0m, tailm, pm = ca.MX.sym("x", 6), ca.MX.sym("t0"), ca.MX.sym("tail", 2), ca.MX.sym("p", len(PARAMS))
    s0 = ca.reshape(ca.horzcat(ca.MX.eye(6), ca.MX.zeros(6, 2)), 48, 1)
    x_sub, s_sub, _ = acc(xm, s0, t0m, tailm, pm)
    x_end, s_end = x_sub[:, N_SUB_BEAT - 1], s_sub[:, N_SUB_BEAT - 1]
    x_mean = (ca.sum2(x_sub) - x_end / 2 + xm / 2) / N_SUB_BEAT
    s_mean = (ca.sum2(s_sub) - s_end / 2 + s0 / 2) / N_SUB_BEAT
    outs = [
        ("x_end", x_end, "state after one beat"),
        ("x_mean", x_mean, "beat mean of the state (trapezoid)"),
        ("J_end", ca.reshape(s_end, 6, 8), "d x_end / d(x, tail) (6 x 8: columns X..omega_z, alpha_0, alpha_a)"),
        ("J_mean", ca.reshape(s_mean, 6, 8), "d x_mean / d(x, tail) (6 x 8)"),
    ]
    names_in = [q.name for q in ports_in]
    fb = ca.Function(f"robofish_resolved_beat_sensitivity{suffix}", [xm, t0m, tailm, pm], [ca.densify(o[1]) for o in outs], names_in, [o[0] for o in outs])
    ports_out = tuple(Port(o[0], o[1].shape[0], o[1].shape[1], o[2]) for o in outs)
    doc = f"One beat ({what}) as resolved_beat{suffix}, with the exact Jacobians of x_end and x_mean (variational RK4)."
    return GenSpec(f"resolved_beat_sensitivity{suffix}", fb, ports_in, ports_out, doc, 0, N_SUB_BEAT * body.n_instructions())
