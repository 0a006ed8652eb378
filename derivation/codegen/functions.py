"""The generated functions: a flat registry of small builders, one per function, in generation order.

Each builder returns the typed ``FunctionSpec`` (spec.py) of one function: its input ports by name
(ports.INPUTS), its outputs as (Port, SX) pairs, its doc, precisions and role (spec.KERNEL, the default: the
controller's functions the C API and a firmware call; spec.SIM: host only). The maths lives in law.py (the laws and
the controller period), numerics.py (tail inversion, matrix exponential / zero-order hold, RK4) and guards.py;
the builders only choose inputs and name outputs. Adding an output to a function is one line in its builder:
the C, the Python callables, their result types, the docs' port lists and the C API's index macros all follow
from the spec.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import lru_cache, cache

import casadi as ca
import sympy as sp

from .. import symbols as S
from ..model import averaged_model
from ..params import PARAMS
from ..reference import path_quantities, path_speed_jet as _path_speed_jet
from ..tracking import BacksteppingDesign, aux_rhs_expressions, error_definitions
from .guards import N_SUB_BEAT, guarded_jet
from .law import LawGraph, StepGraph, Symbols, governor_graph, law_graph, step_graph, step_of, zeta_of
from .numerics import aux_zoh, inv3, rk4, rk4_stages, u_of_tail
from .numerics import tail_inverse as invert_tail
from .ports import FLAGS, INPUTS, LAM, TAIL, U, V, X, XI, matrix, scalar, vector
from .spec import DOUBLE, SIM, FunctionSpec, Output, make, make_mx, sympy_size
from .translate import Translator

_OMEGA_INDEX = [e.name for e in PARAMS].index("omega_a")
_SFX = {"paper": "", "integral": "_integral"}


def composed_law_outputs(design: BacksteppingDesign) -> list[sp.Expr]:
    """The law's outputs as plain SymPy expressions of (x, lam, ref, p, k): path quantities and error
    coordinates substituted, no guards (the "un-shared SymPy" size that CasADi's graph is compared with)."""
    pq = path_quantities()
    errs = [e.subs(S.psir, pq[S.psir]) for e in error_definitions()]
    sub = {**dict(zip(S.ERROR, errs)), **{s: pq[s] for s in S.PATH}}
    outs = [
        *design.v_solution,
        design.Ze,
        design.mu,
        design.tau,
        design.eta,
        design.delta,
        design.Z1,
        design.Z2,
        design.V2,
    ]
    return [e.subs(sub) for e in outs]


# ---- ports shared by several functions ----------------------------------------------------------------
ETA = scalar("eta", "eta incl. omega_a^2 (true value, before the floor)", eqs="eq. 43")
V_NOMINAL = V.renamed("v", "nominal inputs")
U_OUT = U.renamed("u", "implementable inputs (eqs. 22-23 of the saturated tail)")
XDOT = X.derivative("xdot", "state derivative", "eqs. 2-4, 11-13")
X_NEXT = X.renamed("x_next", "state after one RK4 step", eqs="")
LAM_NEXT = LAM.renamed("lam_next", "lambda after dt (exact zero-order-hold discretisation, x and u - v held)")
XI_NEXT = XI.renamed(
    "xi_next",
    "xi after dt: xi + dt g(e) (rectangle rule), frozen while saturated, clamped to "
    "|k_ix xi_x| <= band_x, |k_iy xi_y| <= angle_max",
)
X_END = X.renamed("x_end", "state after one beat", eqs="")
X_MEAN = X.renamed("x_mean", "beat mean of the state (trapezoid)", eqs="")
X_SUB = matrix("x_sub", 6, N_SUB_BEAT, f"states after each of the {N_SUB_BEAT} RK4 steps", "units of x")

_LAW_DOC = {
    "paper": "Constrained backstepping law (eqs. 48-59); with lam = 0 the unconstrained law of eq. 46.",
    "integral": "Integral backstepping law (beyond the paper, docs/derivation.md): the design of eqs. 48-59 on "
    "E_x = X_e + k_ix xi_x and Z_e = psi_bar_e + phi + k_iy xi_y, xi' = g(e; band), re-derived.",
    "integral_channel": "Integral backstepping on the first stage (the compared candidate, not generated): "
    "xi' = (Xbar_e, Zbar_e), -k_i xi in the first-stage conditions.",
}


# ---- the laws (paper's and integral) --------------------------------------------------------------------
def _law_diagnostics(g: LawGraph) -> list[Output]:
    i = g.integral
    return [
        (scalar("Xe", "X_e", "m", "eq. 16"), g.errors[0]),
        (scalar("Ye", "Y_e", "m", "eq. 16"), g.errors[1]),
        (scalar("psie", "psi_bar_e wrapped to (-pi, pi]", "rad"), g.errors[2]),
        *([(scalar("Ex", "E_x = X_e + k_ix xi_x", "m"), g.Ex)] if i else []),
        (scalar("Ze", "Z_e" + (" + k_iy xi_y" if i else ""), "rad", "eq. 24"), g.Ze),
        (scalar("mu", "mu", "1", "eq. 31"), g.mu),
        (scalar("tau", "tau" + (" + k_iy xi_y'" if i else ""), "1/s", "eq. 30"), g.tau),
        (ETA, g.eta),
        (scalar("delta", "delta (corrected G)", "1/s^2", "eq. 40"), g.delta),
        (scalar("Z1", "Zbar_1", "m/s", "eq. 50"), g.Z1),
        (scalar("Z2", "Zbar_2", "rad/s", "eq. 51"), g.Z2),
        (scalar("V2", "Vbar_2", eqs="eq. 56"), g.V2),
        *(
            [
                (
                    vector("xi_dot", "integrands g(X_e; band_x), g(Y_e; band_y)", [("xi_x'", "m"), ("xi_y'", "m")]),
                    ca.vertcat(*g.xi_rates),
                )
            ]
            if i
            else []
        ),
        (scalar("ref_slow", "1 if V_r < V_MIN (reference lifted)", "0/1", flag=True), g.ref_slow),
        (scalar("eta_singular", "1 if |eta| below its floor", "0/1", flag=True), g.eta_singular),
    ]


def backstepping_law(law: str = "paper") -> FunctionSpec:
    g = law_graph(law)
    outs = [(V_NOMINAL.renamed("v", "nominal inputs (eq. 46 at lam = 0)"), g.v), *_law_diagnostics(g)]
    return make(
        f"backstepping_law{_SFX[law]}",
        g.inp.sx,
        [*g.state_in, "ref", *g.gain_in],
        outs,
        _LAW_DOC[law],
        sympy_size(composed_law_outputs(g.design)),
    )


def aux_rhs() -> FunctionSpec:
    """The input matrix B, hence the auxiliary system, is the same for every law (tested): generated once."""
    g = law_graph("paper")
    lam_dot = LAM.derivative("lam_dot", "auxiliary system rates (derived input terms; docs/errata.md)", "eq. 38")
    return make(
        "aux_rhs",
        g.inp.sx,
        ["x", "lam", "ref", "u", "v", "p", "k"],
        [(lam_dot, g.aux)],
        "Auxiliary system right-hand side (second eq. 38, corrected).",
        sympy_size(aux_rhs_expressions(g.design)),
    )


def law_rates(law: str = "paper") -> FunctionSpec:
    """The time derivatives the law relies on, from the chain-rule operator (for finite-difference checks)."""
    g = law_graph(law)
    d = g.design
    rates: list[tuple[str, str, sp.Expr]] = [
        ("X_e'", "m/s", d.error_rates[S.Xe]),
        ("Y_e'", "m/s", d.error_rates[S.Ye]),
        ("psi_bar_e'", "rad/s", d.error_rates[S.psie]),
        ("Z_e'", "rad/s", d.Ze_rate),
        ("mu'", "1/s", d.dt(d.mu)),
        ("tau'", "1/s^2", d.dt(d.tau)),
        ("Zbar_1'", "m/s^2", d.dt(d.Z1)),
        ("Zbar_2'", "rad/s^2", d.dt(d.Z2)),
        ("Vbar_2'", "", d.dt(d.V2)),
        *([("E_x'", "m/s", d.dt(d.Ex))] if g.integral else []),
    ]
    port = vector("rates", "along the averaged model with inputs u, nominal v", [(n, u) for n, u, _ in rates])
    exprs = [e for _, _, e in rates]
    return make(
        f"law_rates{_SFX[law]}",
        g.inp.sx,
        [*g.state_in, "ref", "u", "v", *g.gain_in],
        [(port, g.tr.many(exprs))],
        "Time derivatives used by the law, from the chain-rule operator (verification and diagnostics).",
        sympy_size(exprs),
    )


def _step_outputs(st: StepGraph) -> list[Output]:
    g = st.law
    return [
        (TAIL.renamed("tail", "tail bias and amplitude to apply over the next period"), st.tail),
        (U_OUT, st.u),
        (V_NOMINAL, g.v),
        (LAM_NEXT, st.lam_next),
        *([(XI_NEXT, st.xi_next)] if st.xi_next is not None else []),
        (FLAGS, st.flags),
        (ETA, g.eta),
    ]


def _controller_step(st: StepGraph, sfx: str) -> FunctionSpec:
    g = st.law
    what = "integral law" if g.integral else "law (eqs. 48-59)"
    doc = f"One controller period: {what} -> inversion of eqs. 22-23 -> saturation -> auxiliary update" + (
        " -> integral update." if g.integral else "."
    )
    return make(
        f"controller_step{sfx}",
        g.inp.sx,
        [*g.state_in, "ref", *g.gain_in, "cfg"],
        _step_outputs(st),
        doc,
        sympy_size(composed_law_outputs(g.design)),
    )


def controller_step(law: str = "paper") -> FunctionSpec:
    return _controller_step(step_graph(law), _SFX[law])


def controller_step_jacobian(law: str = "paper") -> FunctionSpec:
    """d(tail, u, lam_next[, xi_next]) / d(x, lam[, xi]): the sampled-data linearisation."""
    st = step_graph(law)
    g = st.law
    moved = ["tail", "u", "lam_next", *(["xi_next"] if st.xi_next is not None else [])]
    step_state = ca.vertcat(st.tail, st.u, st.lam_next, *([st.xi_next] if st.xi_next is not None else []))
    moving = [g.inp[n] for n in g.state_in]
    n_rows, n_cols = step_state.shape[0], sum(m.shape[0] for m in moving)
    port = matrix(
        "J", n_rows, n_cols, f"d({', '.join(moved)}) / d({', '.join(g.state_in)}); x is the state the controller sees"
    )
    return make(
        f"controller_step{_SFX[law]}_jacobian",
        g.inp.sx,
        [*g.state_in, "ref", *g.gain_in, "cfg"],
        [(port, ca.jacobian(step_state, ca.vertcat(*moving)))],
        f"Jacobian of controller_step{_SFX[law]} (sampled-data linearisation, robofish.runtime.sampled_data).",
        precisions=DOUBLE,
        role=SIM,
    )


def reference_governor() -> FunctionSpec:
    gv = governor_graph()
    outs = [
        (INPUTS["ref"].renamed("ref_gov", "the reference jet with [u_r, u_r', u_r''] scaled by g", eqs=""), gv.ref_gov),
        (scalar("g", "scale of the desired surge u_r (1: unchanged)", "1"), gv.g),
        (scalar("rho", "eta(X_e, Y_e, g u_r) / eta(u_r = 0) at the chosen g (eta = 0 at rho = 0)", "1"), gv.rho),
        (scalar("rho_nominal", "the same at g = 1 (the jet as given)", "1"), gv.rho_nominal),
        (scalar("governed", "1 if g < 1", "0/1", flag=True), gv.governed),
    ]
    return make("reference_governor", gv.inp.sx, ["x", "ref", "p", "k", "gov"], outs, governor_graph.__doc__ or "")


def aux_update() -> FunctionSpec:
    inp = Symbols()
    s = inp.sx
    lam_next = aux_zoh(s["lam"], s["delta"][0], s["delta"][1], zeta_of(s["k"]), s["cfg"][0])
    return make(
        "aux_update",
        s,
        ["lam", "delta", "k", "cfg"],
        [(LAM.renamed("lam_next", "lambda after dt (the update controller_step applies)"), lam_next)],
        "Exact zero-order-hold update of the auxiliary system over cfg[0] = dt with its input terms held "
        "(the last stage of controller_step).",
    )


# ---- tail-beat map --------------------------------------------------------------------------------------
@cache
def _tail() -> tuple[Symbols, ca.SX]:
    inp = Symbols()
    return inp, u_of_tail(inp["tail"][0], inp["tail"][1])


def tail_map() -> FunctionSpec:
    inp, u = _tail()
    m = averaged_model("consistent")
    return make(
        "tail_map",
        inp.sx,
        ["tail"],
        [(U.renamed("u", "inputs of the tail parameters (alpha_a^2 form)"), u)],
        "Tail-beat map (alpha_0, alpha_a) -> (u1, u2).",
        sympy_size([m.u1_of_tail, m.u2_of_tail]),
    )


def tail_map_jacobian() -> FunctionSpec:
    inp, u = _tail()
    return make(
        "tail_map_jacobian",
        inp.sx,
        ["tail"],
        [(matrix("J", 2, 2, "d(u1, u2)/d(alpha_0, alpha_a)"), ca.jacobian(u, inp["tail"]))],
        "Jacobian of the tail-beat map.",
    )


def tail_inverse() -> FunctionSpec:
    inp, _ = _tail()
    tail, u, sat = invert_tail(inp["v"], inp["cfg"])
    outs = [
        (TAIL.renamed("tail", "feasible tail parameters"), tail),
        (U_OUT, u),
        (scalar("saturated", "1 if u != v", "0/1", flag=True), sat),
    ]
    return make("tail_inverse", inp.sx, ["v", "cfg"], outs, invert_tail.__doc__ or "")


# ---- averaged model -------------------------------------------------------------------------------------
@cache
def _averaged() -> tuple[Symbols, list[sp.Expr], ca.SX, ca.SX]:
    """Symbols, the SymPy state derivative, its SX, and one RK4 step of it (u held)."""
    model = averaged_model("consistent")
    inp = Symbols()
    vel = model.velocity_rates
    exprs = [*model.kinematics(), vel[S.Vcx], vel[S.Vcy], vel[S.wz]]
    xdot = Translator(inp.base_map()).many(exprs)
    f_avg = ca.Function("f_avg", [inp["x"], inp["u"], inp["p"]], [xdot])
    x_next = rk4(lambda xx, _t: f_avg(xx, inp["u"], inp["p"]), inp["x"], 0, inp["h"])
    return inp, exprs, xdot, x_next


def averaged_dynamics() -> FunctionSpec:
    inp, exprs, xdot, _ = _averaged()
    return make(
        "averaged_dynamics",
        inp.sx,
        ["x", "u", "p"],
        [(XDOT, xdot)],
        "Averaged model (consistent variant).",
        sympy_size(exprs),
        role=SIM,
    )


def averaged_dynamics_jacobian() -> FunctionSpec:
    inp, _, xdot, _ = _averaged()
    outs = [
        (matrix("A", 6, 6, "d xdot / d x"), ca.jacobian(xdot, inp["x"])),
        (matrix("B", 6, 2, "d xdot / d u"), ca.jacobian(xdot, inp["u"])),
    ]
    return make(
        "averaged_dynamics_jacobian", inp.sx, ["x", "u", "p"], outs, "Jacobians of the averaged model.", role=SIM
    )


def averaged_dynamics_printed() -> FunctionSpec:
    inp = _averaged()[0]
    printed = averaged_model("printed")
    vel = printed.velocity_rates
    exprs = [*printed.kinematics(), vel[S.Vcx], vel[S.Vcy], vel[S.wz]]
    return make(
        "averaged_dynamics_printed",
        inp.sx,
        ["x", "u", "p"],
        [(XDOT.renamed("xdot", "state derivative exactly as printed"), Translator(inp.base_map()).many(exprs))],
        "Averaged model exactly as printed (f3 without 1/J3); u still in the units of eqs. 22-23.",
        sympy_size(exprs),
        role=SIM,
    )


def averaged_rk4() -> FunctionSpec:
    inp, _, _, x_next = _averaged()
    return make(
        "averaged_rk4",
        inp.sx,
        ["x", "u", "p", "h"],
        [(X_NEXT, x_next)],
        "One classical RK4 step of the averaged model, u held.",
        role=SIM,
    )


def averaged_rk4_jacobian() -> FunctionSpec:
    inp, _, _, x_next = _averaged()
    return make(
        "averaged_rk4_jacobian",
        inp.sx,
        ["x", "u", "p", "h"],
        [(matrix("J", 6, 8, "d x_next / d(x, u)"), ca.jacobian(x_next, ca.vertcat(inp["x"], inp["u"])))],
        "Jacobian of one averaged_rk4 step (sampled-data linearisation).",
        precisions=DOUBLE,
        role=SIM,
    )


def path_speed_jet() -> FunctionSpec:
    inp = Symbols()
    jet, _slow = guarded_jet(inp["ref"])
    jm = inp.base_map()
    jm.update({sym: jet[i] for i, sym in enumerate(S.REF)})
    exprs = _path_speed_jet()
    port = vector("ur", "path speed and its derivatives", [("V_r", "m/s"), ("V_r'", "m/s^2"), ("V_r''", "m/s^3")])
    return make(
        "path_speed_jet",
        inp.sx,
        ["ref"],
        [(port, Translator(jm).many(exprs))],
        "Path speed and its derivatives, to use as u_r (V_r lifted to V_MIN if slower).",
        sympy_size(exprs),
        role=SIM,
    )


# ---- EKF on the averaged model --------------------------------------------------------------------------
@cache
def _ekf() -> tuple[Symbols, ca.Function]:
    inp = Symbols()
    exprs = _averaged()[1]
    return inp, ca.Function("f_avg_ekf", [inp["x"], inp["u"], inp["p"]], [Translator(inp.base_map()).many(exprs)])


def ekf_predict() -> FunctionSpec:
    """x_next = one RK4 step of the averaged model with u held (as averaged_rk4), F = d x_next / d x (exact
    Jacobian of that step), P_next = F P F^T + diag(q) h (symmetrised)."""
    inp, f = _ekf()
    x, u, p, h, cov, q = (inp[n] for n in ("x", "u", "p", "h", "cov", "q"))
    x_next = rk4(lambda xx, _t: f(xx, u, p), x, 0, h)
    F = ca.jacobian(x_next, x)
    P_next = ca.mtimes(ca.mtimes(F, cov), F.T) + ca.diag(q) * h
    P_next = (P_next + P_next.T) / 2
    outs = [
        (X_NEXT.renamed("x_next", "predicted state (one RK4 step of the averaged model)"), x_next),
        (matrix("cov_next", 6, 6, "predicted covariance"), P_next),
        (matrix("F", 6, 6, "d x_next / d x"), F),
    ]
    return make(
        "ekf_predict",
        inp.sx,
        ["x", "cov", "u", "p", "h", "q"],
        outs,
        "EKF prediction over one RK4 step h of the averaged model, u held: x_next, P_next = F P F^T + diag(q) h.",
        precisions=DOUBLE,
        role=SIM,
    )


def ekf_update() -> FunctionSpec:
    """The measurement z = [X, Y, psi] + noise, H = [I_3 0]; innovation y = z - H x with the heading component
    wrapped to (-pi, pi], S = H P H^T + diag(r), K = P H^T S^-1, x+ = x + K y, P+ = (I - K H) P (I - K H)^T +
    K diag(r) K^T (Joseph form: stays symmetric positive semi-definite in floating point); nis = y^T S^-1 y
    (normalised innovation squared, chi^2 with 3 dof)."""
    inp, _ = _ekf()
    x, cov, z, r = (inp[n] for n in ("x", "cov", "z", "r"))
    Hm = ca.horzcat(ca.SX.eye(3), ca.SX.zeros(3, 3))
    y = z - x[0:3]
    y = ca.vertcat(y[0], y[1], ca.atan2(ca.sin(y[2]), ca.cos(y[2])))
    R = ca.diag(r)
    Sinv = inv3(cov[0:3, 0:3] + R)
    K = ca.mtimes(cov[:, 0:3], Sinv)
    ikh = ca.SX.eye(6) - ca.mtimes(K, Hm)
    P_upd = ca.mtimes(ca.mtimes(ikh, cov), ikh.T) + ca.mtimes(ca.mtimes(K, R), K.T)
    P_upd = (P_upd + P_upd.T) / 2
    nis = ca.mtimes(ca.mtimes(y.T, Sinv), y)
    outs = [
        (X.renamed("x_upd", "updated state", eqs=""), x + ca.mtimes(K, y)),
        (matrix("cov_upd", 6, 6, "updated covariance (Joseph form)"), P_upd),
        (vector("innovation", "z - [X, Y, psi] (heading wrapped)", [("y_X", "m"), ("y_Y", "m"), ("y_psi", "rad")]), y),
        (scalar("nis", "normalised innovation squared", "1"), nis),
    ]
    return make(
        "ekf_update",
        inp.sx,
        ["x", "cov", "z", "r"],
        outs,
        "EKF measurement update with the pose z = [X, Y, psi] (heading innovation wrapped).",
        precisions=DOUBLE,
        role=SIM,
    )


# ---- tail-beat-resolved model (the host simulator's plant: double only) ---------------------------------
_RESOLVED_DOC = {
    "added_mass": "Tail-beat-resolved model (Lighthill tip force + tail added mass; default variant)",
    "tip": "Tail-beat-resolved model, Lighthill tip force only (no tail added-mass term)",
}
_RESOLVED_SFX = {"added_mass": "", "tip": "_tip"}


@cache
def _resolved(variant: str) -> tuple[Symbols, list[sp.Expr], ca.SX, ca.Function, ca.SX]:
    """Symbols, the SymPy state derivative, its SX, that as a Function (x, alpha_jet, p), and one RK4 step
    (x, t, h, tail, p) with alpha(t) = alpha_0 + alpha_a sin(omega_a t) (the phase's sin/cos at each stage's time)."""
    from ..resolved_model import resolved_dynamics as _dynamics

    inp = Symbols()
    exprs = list(_dynamics(variant))
    xdot = Translator(inp.base_map()).many(exprs)
    f_res = ca.Function("f_res", [inp["x"], inp["alpha_jet"], inp["p"]], [xdot])
    w, tail, p = inp["p"][_OMEGA_INDEX], inp["tail"], inp["p"]

    def rhs(x: ca.SX, t: ca.SX) -> ca.SX:
        return f_res(x, _jet_of_phase(tail, w, ca.sin(w * t), ca.cos(w * t)), p)

    return inp, exprs, xdot, f_res, rk4(rhs, inp["x"], inp["t"], inp["h"])


def resolved_dynamics(variant: str = "added_mass") -> FunctionSpec:
    inp, exprs, xdot, _, _ = _resolved(variant)
    return make(
        f"resolved_dynamics{_RESOLVED_SFX[variant]}",
        inp.sx,
        ["x", "alpha_jet", "p"],
        [(XDOT.renamed("xdot", "state derivative", eqs=""), xdot)],
        f"{_RESOLVED_DOC[variant]}.",
        sympy_size(exprs),
        DOUBLE,
        role=SIM,
    )


def resolved_rk4(variant: str = "added_mass") -> FunctionSpec:
    inp, _, _, _, x_next = _resolved(variant)
    return make(
        f"resolved_rk4{_RESOLVED_SFX[variant]}",
        inp.sx,
        ["x", "t", "h", "tail", "p"],
        [(X_NEXT, x_next)],
        f"One RK4 step ({_RESOLVED_DOC[variant]}) with alpha(t) = alpha_0 + alpha_a sin(omega_a t).",
        precisions=DOUBLE,
        role=SIM,
    )


def _beat_means(x_sub: ca.MX, x0: ca.MX) -> tuple[ca.MX, ca.MX]:
    """The last of the N_SUB_BEAT samples and the beat mean by the trapezoidal rule over x0, x_sub[:, 0..N-1]."""
    x_end = x_sub[:, N_SUB_BEAT - 1]
    return x_end, (ca.sum2(x_sub) - x_end / 2 + x0 / 2) / N_SUB_BEAT


@cache
def _phase_table() -> ca.Function:
    """sin and cos of the tail phase omega_a t at the start, middle and end of each RK4 step of a beat from t0
    (6 x N_SUB_BEAT), by the angle sum from sin/cos(omega_a t0) and the constant sin/cos of 2 pi j / (2 N): one
    sincos per beat instead of three per step (the same values to rounding)."""
    t0, p_s = ca.SX.sym("t0"), ca.SX.sym("p_s", len(PARAMS))
    ph0 = p_s[_OMEGA_INDEX] * t0
    s0, c0 = ca.sin(ph0), ca.cos(ph0)
    th = [2 * math.pi * j / (2 * N_SUB_BEAT) for j in range(2 * N_SUB_BEAT + 1)]
    s = [s0 * math.cos(a) + c0 * math.sin(a) if j else s0 for j, a in enumerate(th)]
    c = [c0 * math.cos(a) - s0 * math.sin(a) if j else c0 for j, a in enumerate(th)]
    cols = [ca.vertcat(s[2 * i], c[2 * i], s[2 * i + 1], c[2 * i + 1], s[2 * i + 2], c[2 * i + 2])
            for i in range(N_SUB_BEAT)]
    return ca.Function("robofish_beat_phase", [t0, p_s], [ca.horzcat(*cols)], {"cse": True})


def _beat_step(variant: str) -> tuple[ca.SX, ca.SX, ca.SX, ca.SX, ca.SX]:
    """Symbols (x, tail, p, ph) and the RK4 step of the beat loops: resolved_rk4's step with the tail phase's
    sin/cos at its start, middle and end given (ph, a column of ``_phase_table``)."""
    f_res = _resolved(variant)[3]
    xs, ph = ca.SX.sym("xs", 6), ca.SX.sym("ph", 6)
    tail_s, p_s = ca.SX.sym("tail_s", 2), ca.SX.sym("p_s", len(PARAMS))
    w = p_s[_OMEGA_INDEX]

    def rhs(xx: ca.SX, sc: tuple[ca.SX, ca.SX]) -> ca.SX:
        return f_res(xx, _jet_of_phase(tail_s, w, *sc), p_s)

    hb = 2 * ca.pi / w / N_SUB_BEAT
    return xs, tail_s, p_s, ph, rk4_stages(rhs, xs, hb, ((ph[0], ph[1]), (ph[2], ph[3]), (ph[4], ph[5])))


def _jet_of_phase(tail: ca.SX, w: ca.SX, s: ca.SX, c: ca.SX) -> ca.SX:
    """[alpha, alpha', alpha''] of eq. 1 from s, c = sin, cos of the phase omega_a t (tail = [alpha_0, alpha_a])."""
    return ca.vertcat(tail[0] + tail[1] * s, tail[1] * w * c, -tail[1] * w * w * s)


def resolved_beat(variant: str = "added_mass") -> FunctionSpec:
    """One beat as a loop in the generated C (mapaccum over an MX graph), not unrolled; the tail phase's sin/cos
    at the RK4 stages from one table per beat (``_phase_table``), the step itself as resolved_rk4's."""
    sfx = _RESOLVED_SFX[variant]
    xs, tail_s, p_s, ph, x_next = _beat_step(variant)
    body = ca.Function(f"robofish_beat_body{sfx}", [xs, tail_s, p_s, ph], [x_next], {"cse": True})
    acc = body.mapaccum(f"robofish_beat_loop{sfx}", N_SUB_BEAT, [0], [0])
    xm, t0m, tailm, pm = ca.MX.sym("x", 6), ca.MX.sym("t0"), ca.MX.sym("tail", 2), ca.MX.sym("p", len(PARAMS))
    x_sub = acc(xm, tailm, pm, _phase_table()(t0m, pm))
    x_end, x_mean = _beat_means(x_sub, xm)
    outs = [X_END, X_SUB, X_MEAN]
    fb = ca.Function(
        f"robofish_resolved_beat{sfx}",
        [xm, t0m, tailm, pm],
        [ca.densify(e) for e in (x_end, x_sub, x_mean)],
        ["x", "t0", "tail", "p"],
        [o.name for o in outs],
    )
    doc = f"One tail-beat period 2 pi/omega_a ({_RESOLVED_DOC[variant]}) from t0, {N_SUB_BEAT} RK4 steps (a loop in C)."
    n_ops = N_SUB_BEAT * body.n_instructions() + _phase_table().n_instructions()
    return make_mx(f"resolved_beat{sfx}", fb, outs, doc, n_ops, DOUBLE, role=SIM)


def resolved_beat_sensitivity(variant: str = "added_mass") -> FunctionSpec:
    """One beat of the RK4 step of the resolved model with its variational equations.

    Along the N_SUB_BEAT steps x_{i+1} = F(x_i, tail) the sensitivity S_i = d x_i / d(x_0, tail) (6 x 8) obeys
    S_{i+1} = F_x S_i + [0 | F_tail], S_0 = [I | 0]: the exact Jacobian of the discrete beat map (what the
    sampled-data analysis linearises), not a finite-difference estimate. The beat mean's Jacobian is the same
    trapezoid over the S_i.
    """
    sfx = _RESOLVED_SFX[variant]
    xs, tail_s, p_s, ph, xn = _beat_step(variant)  # the step resolved_beat loops over (the same states)
    sv = ca.SX.sym("S", 48)
    sens = ca.reshape(sv, 6, 8)
    s_next = ca.mtimes(ca.jacobian(xn, xs), sens) + ca.horzcat(ca.SX.zeros(6, 6), ca.jacobian(xn, tail_s))
    body = ca.Function(
        f"robofish_beat_sens_body{sfx}", [xs, sv, tail_s, p_s, ph], [xn, ca.reshape(s_next, 48, 1)], {"cse": True}
    )
    acc = body.mapaccum(f"robofish_beat_sens_loop{sfx}", N_SUB_BEAT, [0, 1], [0, 1])
    xm, t0m, tailm, pm = ca.MX.sym("x", 6), ca.MX.sym("t0"), ca.MX.sym("tail", 2), ca.MX.sym("p", len(PARAMS))
    s0 = ca.reshape(ca.horzcat(ca.MX.eye(6), ca.MX.zeros(6, 2)), 48, 1)
    x_sub, s_sub = acc(xm, s0, tailm, pm, _phase_table()(t0m, pm))
    x_end, x_mean = _beat_means(x_sub, xm)
    s_end, s_mean = _beat_means(s_sub, s0)
    outs = [
        X_END,
        X_MEAN,
        matrix("J_end", 6, 8, "d x_end / d(x, tail); columns X..omega_z, alpha_0, alpha_a"),
        matrix("J_mean", 6, 8, "d x_mean / d(x, tail)"),
    ]
    exprs = [x_end, x_mean, ca.reshape(s_end, 6, 8), ca.reshape(s_mean, 6, 8)]
    fb = ca.Function(
        f"robofish_resolved_beat_sensitivity{sfx}",
        [xm, t0m, tailm, pm],
        [ca.densify(e) for e in exprs],
        ["x", "t0", "tail", "p"],
        [o.name for o in outs],
    )
    doc = (
        f"One beat ({_RESOLVED_DOC[variant]}) as resolved_beat{sfx}, with the exact Jacobians of x_end and x_mean "
        "(variational RK4)."
    )
    n_ops = N_SUB_BEAT * body.n_instructions()
    return make_mx(f"resolved_beat_sensitivity{sfx}", fb, outs, doc, n_ops, DOUBLE, role=SIM)


# ---- the default resolved model in a water current ------------------------------------------------------
_CURRENT_DOC = _RESOLVED_DOC["added_mass"] + " in a uniform water current"


@cache
def _resolved_current() -> tuple[Symbols, list[sp.Expr], ca.SX]:
    from ..resolved_model import resolved_dynamics_in_current

    inp = Symbols()
    exprs = list(resolved_dynamics_in_current("added_mass"))
    return inp, exprs, Translator(inp.base_map()).many(exprs)


def resolved_dynamics_current() -> FunctionSpec:
    """derivation/resolved_model.py ``resolved_dynamics_in_current``: velocities relative to the water."""
    inp, exprs, xdot = _resolved_current()
    return make(
        "resolved_dynamics_current",
        inp.sx,
        ["x", "alpha_jet", "p", "w"],
        [(XDOT.renamed("xdot", "state derivative (velocities relative to the water)", eqs=""), xdot)],
        f"{_CURRENT_DOC}.",
        sympy_size(exprs),
        DOUBLE,
        role=SIM,
    )


def resolved_beat_current() -> FunctionSpec:
    """One beat as resolved_beat with the current w(t) = w(t0) + w' (t - t0) (cur = [w(t0), w'])."""
    inp, _, xdot = _resolved_current()
    f_res = ca.Function("f_res_w", [inp["x"], inp["alpha_jet"], inp["p"], inp["w"]], [xdot])
    xs, ts, t0s = ca.SX.sym("xs", 6), ca.SX.sym("ts"), ca.SX.sym("t0s")
    tail_s, p_s, cur_s = ca.SX.sym("tail_s", 2), ca.SX.sym("p_s", len(PARAMS)), ca.SX.sym("cur_s", 4)
    w_a = p_s[_OMEGA_INDEX]
    hb = 2 * ca.pi / w_a / N_SUB_BEAT

    ph = ca.SX.sym("ph", 6)

    def rhs(xx: ca.SX, at: tuple[ca.SX, ca.SX, ca.SX]) -> ca.SX:  # at: sin, cos of the phase and the time
        s, c, tt = at
        return f_res(xx, _jet_of_phase(tail_s, w_a, s, c), p_s, cur_s[0:2] + cur_s[2:4] * (tt - t0s))

    x_next = rk4_stages(rhs, xs, hb, ((ph[0], ph[1], ts), (ph[2], ph[3], ts + hb / 2), (ph[4], ph[5], ts + hb)))
    body = ca.Function("robofish_beat_body_current", [xs, ts, tail_s, p_s, cur_s, t0s, ph], [x_next, ts + hb],
                       {"cse": True})
    acc = body.mapaccum("robofish_beat_loop_current", N_SUB_BEAT, [0, 1], [0, 1])
    xm, t0m, tailm, pm, curm = (
        ca.MX.sym("x", 6),
        ca.MX.sym("t0"),
        ca.MX.sym("tail", 2),
        ca.MX.sym("p", len(PARAMS)),
        ca.MX.sym("cur", 4),
    )
    x_sub, _ = acc(xm, t0m, tailm, pm, curm, t0m, _phase_table()(t0m, pm))
    x_end, x_mean = _beat_means(x_sub, xm)
    outs = [X_END, X_SUB, X_MEAN]
    fb = ca.Function(
        "robofish_resolved_beat_current",
        [xm, t0m, tailm, pm, curm],
        [ca.densify(e) for e in (x_end, x_sub, x_mean)],
        ["x", "t0", "tail", "p", "cur"],
        [o.name for o in outs],
    )
    doc = (
        f"One tail-beat period 2 pi/omega_a ({_CURRENT_DOC}) from t0, {N_SUB_BEAT} RK4 steps (a loop in C), current "
        "w(t) = cur[0:2] + cur[2:4] (t - t0)."
    )
    return make_mx("resolved_beat_current", fb, outs, doc, N_SUB_BEAT * body.n_instructions(), DOUBLE, role=SIM)


# ---- the registry ---------------------------------------------------------------------------------------
# (name, builder) in generation order: the order of the generated library's sources and of _spec.FUNCTIONS.
REGISTRY: tuple[tuple[str, Callable[[], FunctionSpec]], ...] = (
    ("backstepping_law", backstepping_law),
    ("aux_rhs", aux_rhs),
    ("law_rates", law_rates),
    ("tail_map", tail_map),
    ("tail_map_jacobian", tail_map_jacobian),
    ("tail_inverse", tail_inverse),
    ("controller_step", controller_step),
    ("averaged_dynamics", averaged_dynamics),
    ("averaged_dynamics_jacobian", averaged_dynamics_jacobian),
    ("averaged_dynamics_printed", averaged_dynamics_printed),
    ("averaged_rk4", averaged_rk4),
    ("path_speed_jet", path_speed_jet),
    ("resolved_dynamics", resolved_dynamics),
    ("resolved_rk4", resolved_rk4),
    ("resolved_beat", resolved_beat),
    ("resolved_beat_sensitivity", resolved_beat_sensitivity),
    ("resolved_dynamics_tip", lambda: resolved_dynamics("tip")),
    ("resolved_rk4_tip", lambda: resolved_rk4("tip")),
    ("resolved_beat_tip", lambda: resolved_beat("tip")),
    ("backstepping_law_integral", lambda: backstepping_law("integral")),
    ("law_rates_integral", lambda: law_rates("integral")),
    ("controller_step_integral", lambda: controller_step("integral")),
    ("reference_governor", reference_governor),
    ("aux_update", aux_update),
    ("ekf_predict", ekf_predict),
    ("ekf_update", ekf_update),
    ("resolved_dynamics_current", resolved_dynamics_current),
    ("resolved_beat_current", resolved_beat_current),
    ("controller_step_jacobian", controller_step_jacobian),
    ("averaged_rk4_jacobian", averaged_rk4_jacobian),
    ("controller_step_integral_jacobian", lambda: controller_step_jacobian("integral")),
)


@lru_cache(maxsize=1)
def build_functions() -> tuple[FunctionSpec, ...]:
    """All generated functions, in generation order."""
    specs = []
    for name, builder in REGISTRY:
        spec = builder()
        if spec.name != name:
            raise ValueError(f"registry entry {name!r} built {spec.name!r}")
        specs.append(spec)
    return tuple(specs)


def law_functions(design: BacksteppingDesign) -> dict[str, FunctionSpec]:
    """controller_step of a law that is not generated, on its own symbols (studies/compare_integral_candidates.py)."""
    return {"controller_step": _controller_step(step_of(LawGraph(Symbols(), design)), f"_{design.law}")}
