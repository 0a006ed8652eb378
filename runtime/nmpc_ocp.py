"""The NMPC's optimal control problem, built at run time from the generated CasADi functions.

Model: the averaged model (eqs. 2-13) exactly as generated: ``averaged_rk4`` (one classical RK4 step of the
generated ``averaged_dynamics``) ``n_rk4`` times per hold period dt, with u = ``tail_map(alpha_0, alpha_a)``
(eqs. 22-23, alpha_a^2 form), both deserialised from generated/casadi. No model is written here.

Multiple shooting over ``horizon`` = N holds. The stage state z_j = (x_j, b_j) carries the previous tail
command b_j = a_{j-1} (lifted, so that the rate cost is stage-wise: the block-diagonal Hessian fatrop and
hpipm require). Decision vector (stage-wise, the order fatrop's structure detection expects), nw = 10 N + 8::

    w = [z_0, a_0, z_1, a_1, ..., z_{N-1}, a_{N-1}, z_N]    z_j = (x_j (6), b_j (2)), a_j = (alpha_0, alpha_a) (rad)

Initial stage: z_0 = (x_0, a_prev) is fixed through its bounds (lbx = ubx), with x_0 = Phi(x_hat, a_prev, lag)
(``initial_stage``: delay compensation, the estimate describes the time ``lag`` s before the update, when a_prev
was already applied; lag = 0: x_0 = x_hat). Constraints g (all equalities, 8 N): z_{j+1} = (F(x_j, a_j) + d,
a_j), F = the averaged model over dt and d an additive model-error estimate (0 unless the controller's
disturbance observer is on). Box limits on a_j (the paper's: alpha_0 in [alpha0_min, alpha0_max], alpha_a in
[0, alpha_a_max]); the states are free.

Cost, a sum of squares (Gauss-Newton Hessian = J^T J), node j = 1..N at t_k + j dt::

    1/2 sum_j  s_j [ q_pos |(X_j, Y_j) - P_r(t_j)|^2 + q_psi |(cos psi_j, sin psi_j) - (cos, sin) psi_bar_r(t_j)|^2 ]
  + 1/2 r_rate sum_{j=0}^{N-1} |a_j - b_j|^2            (the term of j = 0 only if has_prev)

with s_j = 1, s_N = ``terminal`` (terminal cost). The heading residual 2 - 2 cos(psi - psi_bar_r) is wrap-free.
The problem is not convex: at alpha_a = 0 both u (eqs. 22-23, alpha_a^2 form) and its Jacobian vanish, a
stationary region a solver started from a poor guess can settle in (the controller's cold guess, a line-of-sight
roll-out, avoids it; docs/nmpc.md).

Parameter vector P (``ParamLayout``): has_prev, dt, the model parameters p (16), d (6), the weights (q_pos,
q_psi, r_rate, terminal) and the reference nodes [X_r, Y_r, cos psi_bar_r, sin psi_bar_r] for j = 1..N (4 N).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import casadi as ca
import numpy as np

from robofish import generated as G

NX, NA = 6, 2  # model state, tail command
NZ = NX + NA  # stage state (x, previous command)
STRIDE = NZ + NA
N_WEIGHTS = 4  # q_pos, q_psi, r_rate, terminal
N_REF = 4  # per node: X_r, Y_r, cos psi_bar_r, sin psi_bar_r
DEFAULT_HORIZON = 15  # holds (10 s at the study's hold): the shortest horizon at which tracking stops improving
SOLVERS = ("rti", "sqp", "ipopt", "fatrop")
QP_SOLVERS = ("qrqp", "hpipm", "daqp", "osqp")


@dataclass(frozen=True)
class ParamLayout:
    """Offsets into the parameter vector P of a horizon-N problem."""

    horizon: int

    @property
    def n_model(self) -> int:
        return len(G.PARAM_NAMES)

    def slices(self) -> dict[str, slice]:
        sizes = (("has_prev", 1), ("dt", 1), ("p", self.n_model), ("d", NX), ("weights", N_WEIGHTS),
                 ("ref", N_REF * self.horizon))
        out, i = {}, 0
        for name, n in sizes:
            out[name] = slice(i, i + n)
            i += n
        return out

    @property
    def size(self) -> int:
        return self.slices()["ref"].stop

    def pack(self, has_prev: bool, dt: float, p, d, weights, ref_nodes) -> np.ndarray:
        """P from its parts; ``ref_nodes`` (4, N): X_r, Y_r, cos, sin of psi_bar_r at t_k + j dt, j = 1..N."""
        P = np.empty(self.size)
        s = self.slices()
        P[s["has_prev"]], P[s["dt"]] = float(has_prev), dt
        P[s["p"]], P[s["d"]], P[s["weights"]] = p, d, weights
        P[s["ref"]] = np.asarray(ref_nodes, float).T.ravel()  # node-major: [X, Y, c, s] per node
        return P


def n_decision(horizon: int) -> int:
    return STRIDE * horizon + NZ


def tail_index(horizon: int) -> np.ndarray:
    """Indices of a_0..a_{N-1} in w, shape (N, 2)."""
    return np.array([[STRIDE * j + NZ, STRIDE * j + NZ + 1] for j in range(horizon)])


def stage_index(horizon: int) -> np.ndarray:
    """Indices of z_0..z_N = (x_j, b_j) in w, shape (N + 1, 8)."""
    return np.array([np.arange(STRIDE * j, STRIDE * j + NZ) for j in range(horizon + 1)])


@dataclass(frozen=True)
class OCP:
    """Symbolic problem (MX): w, P, cost f, equality constraints g, least-squares residual r (f = |r|^2 / 2)."""

    horizon: int
    n_rk4: int
    w: ca.MX
    P: ca.MX
    f: ca.MX
    g: ca.MX
    r: ca.MX
    layout: ParamLayout


def _flow(x, a, span, p, n_rk4: int):
    """The averaged model over ``span`` s with tail ``a`` held: n_rk4 generated RK4 steps, u = tail_map(a)."""
    rk4 = G.casadi_function("averaged_rk4")
    u = G.casadi_function("tail_map")(a)
    for _ in range(n_rk4):
        x = rk4(x, u, p, span / n_rk4)
    return x


@lru_cache(maxsize=8)
def initial_stage(n_rk4: int = 1) -> ca.Function:
    """z_0 = (Phi(x_hat, a_prev, lag) + lag / dt d, a_prev): the estimate moved forward by its lag (s)."""
    x_hat, a_prev, d = ca.SX.sym("x_hat", NX), ca.SX.sym("a_prev", NA), ca.SX.sym("d", NX)
    lag, dt, p = ca.SX.sym("lag"), ca.SX.sym("dt"), ca.SX.sym("p", len(G.PARAM_NAMES))
    x0 = _flow(x_hat, a_prev, lag, p, n_rk4) + lag / dt * d
    return ca.Function("robofish_nmpc_initial_stage", [x_hat, a_prev, lag, dt, p, d], [ca.vertcat(x0, a_prev)],
                       ["x_hat", "a_prev", "lag", "dt", "p", "d"], ["z0"])


@lru_cache(maxsize=8)
def disturbance_update(n_rk4: int = 1) -> ca.Function:
    """The observer of the additive model error d (6, per hold): d_next = d + gain mask (x_hat - x_pred), with
    x_pred the previous estimate x_prev (``lag_prev`` s old at its update) moved to the time of x_hat: a_before
    over lag_prev, then a_prev over dt - lag, plus d for that span; the heading difference wrapped to (-pi, pi]."""
    x_hat, x_prev, d, mask = (ca.SX.sym(n, NX) for n in ("x_hat", "x_prev", "d", "mask"))
    a_before, a_prev = ca.SX.sym("a_before", NA), ca.SX.sym("a_prev", NA)
    lag_prev, lag, dt, gain = ca.SX.sym("lag_prev"), ca.SX.sym("lag"), ca.SX.sym("dt"), ca.SX.sym("gain")
    p = ca.SX.sym("p", len(G.PARAM_NAMES))
    x = _flow(x_prev, a_before, lag_prev, p, n_rk4)
    x = _flow(x, a_prev, dt - lag, p, n_rk4) + (dt + lag_prev - lag) / dt * d
    e = x_hat - x
    e[2] = ca.atan2(ca.sin(e[2]), ca.cos(e[2]))
    names = ["x_hat", "x_prev", "a_before", "a_prev", "lag_prev", "lag", "dt", "p", "d", "gain", "mask"]
    ins = [x_hat, x_prev, a_before, a_prev, lag_prev, lag, dt, p, d, gain, mask]
    return ca.Function("robofish_nmpc_disturbance_update", ins, [d + gain * mask * e], names, ["d_next"])


def _stage_functions(n_rk4: int) -> tuple[ca.Function, ca.Function]:
    """SX building blocks, called once per stage (a loop in generated C): the stage map and the tracking residual."""
    z, a, d = ca.SX.sym("z", NZ), ca.SX.sym("a", NA), ca.SX.sym("d", NX)
    dt, p = ca.SX.sym("dt"), ca.SX.sym("p", len(G.PARAM_NAMES))
    z_next = ca.vertcat(_flow(z[:NX], a, dt, p, n_rk4) + d, a)
    step = ca.Function("robofish_nmpc_stage", [z, a, dt, p, d], [z_next], ["z", "a", "dt", "p", "d"], ["z_next"])
    x, node, q_pos, q_psi = ca.SX.sym("x", NZ), ca.SX.sym("node", 4), ca.SX.sym("q_pos"), ca.SX.sym("q_psi")
    res = ca.vertcat(ca.sqrt(q_pos) * (x[0:2] - node[0:2]),
                     ca.sqrt(q_psi) * ca.vertcat(ca.cos(x[2]) - node[2], ca.sin(x[2]) - node[3]))
    track = ca.Function("robofish_nmpc_tracking", [x, node, q_pos, q_psi], [res], ["z", "node", "q_pos", "q_psi"],
                        ["r"])
    return step, track


@lru_cache(maxsize=8)
def build_ocp(horizon: int, n_rk4: int = 1) -> OCP:
    """The problem of the module docstring from the generated ``averaged_rk4`` and ``tail_map`` (MX graph whose
    stages are calls of one mapped stage Function: compact generated C; nlpsol's ``expand`` gives SX)."""
    if isinstance(horizon, bool) or not (isinstance(horizon, int) and horizon >= 1):
        raise ValueError(f"NMPC horizon must be a positive integer (holds), got {horizon!r}")
    if isinstance(n_rk4, bool) or not (isinstance(n_rk4, int) and n_rk4 >= 1):
        raise ValueError(f"NMPC n_rk4 must be a positive integer (RK4 steps per hold), got {n_rk4!r}")
    N = horizon
    lay = ParamLayout(N)
    P = ca.MX.sym("P", lay.size)
    s = lay.slices()
    has_prev, dt, p, d = P[s["has_prev"]], P[s["dt"]], P[s["p"]], P[s["d"]]
    wts = P[s["weights"]]
    q_pos, q_psi, r_rate, terminal = wts[0], wts[1], wts[2], wts[3]
    ref = ca.reshape(P[s["ref"]], N_REF, N)
    w = ca.MX.sym("w", n_decision(N))
    stages = ca.reshape(w[: STRIDE * N], STRIDE, N)  # column j: (z_j, a_j)
    Z, A = stages[:NZ, :], stages[NZ:, :]
    Z_next = ca.horzcat(Z[:, 1:], w[STRIDE * N:])  # z_1 .. z_N
    step, track = _stage_functions(n_rk4)
    G_dyn = Z_next - step.map(N)(Z, A, dt, p, d)
    first = ca.horzcat(has_prev, ca.MX.ones(1, N - 1))  # the rate term of j = 0 only with a previous command
    R_rate = ca.sqrt(r_rate) * (A - Z[NX:, :]) * ca.repmat(first, NA, 1)
    scale = ca.horzcat(ca.MX.ones(1, N - 1), terminal)  # terminal weight on node N
    R_track = track.map(N)(Z_next, ref, q_pos * scale, q_psi * scale)
    r = ca.vertcat(ca.vec(R_rate), ca.vec(R_track))
    g = ca.vec(G_dyn)
    return OCP(N, n_rk4, w, P, 0.5 * ca.dot(r, r), g, r, lay)


RTI_NO_TOL = 1e20  # the RTI's "tolerance": any iterate after its one step is accepted
SQP_LINE_SEARCH = 10  # backtracking steps of the full SQP (3, the default, let the GN iterates zig-zag)
GN_REGULARISATION = 1e-6  # added to the Gauss-Newton Hessian's diagonal: a positive definite QP (regular KKT)


def gauss_newton_hessian(ocp: OCP) -> ca.Function:
    """hess_lag for nlpsol: sigma (J_r^T J_r + GN_REGULARISATION I); the constraints' curvature dropped."""
    sigma, lam_g = ca.MX.sym("lam_f"), ca.MX.sym("lam_g", ocp.g.shape[0])
    J = ca.jacobian(ocp.r, ocp.w)
    H = sigma * (ca.mtimes(J.T, J) + GN_REGULARISATION * ca.MX.eye(ocp.w.shape[0]))
    return ca.Function("nlp_hess_l", [ocp.w, ocp.P, sigma, lam_g], [H], ["x", "p", "lam_f", "lam_g"],
                       ["hess_gamma_x_x"])


def bounds(horizon: int, cfg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """lbx, ubx of w: tail parameters in [alpha0_min, alpha0_max] x [0, alpha_a_max] (cfg, rad), states free;
    the caller fixes z_0 (lbx = ubx = initial_stage) before each solve."""
    lbx = np.full(n_decision(horizon), -np.inf)
    ubx = np.full(n_decision(horizon), np.inf)
    idx = tail_index(horizon)
    lbx[idx[:, 0]], ubx[idx[:, 0]] = cfg[1], cfg[2]
    lbx[idx[:, 1]], ubx[idx[:, 1]] = 0.0, cfg[3]
    return lbx, ubx


# QP solver options: quiet, and no exception inside the QP (CasADi then prints the whole QP); sqpmethod
# itself raises on a failed QP (error_on_fail), which the controller counts as a failed solve.
_QUIET_QP: dict[str, dict[str, Any]] = {
    "qrqp": {"print_iter": False, "print_header": False, "print_info": False, "print_problem": False},
    "hpipm": {},
    "daqp": {},
    "osqp": {"osqp": {"verbose": False}},
}


def solver_options(solver: str, horizon: int, max_iter: int, tol: float, qpsol: str) -> dict:
    """nlpsol options of ``solver`` (quiet; GN Hessian for the SQP variants; structure for fatrop/hpipm)."""
    ng = NZ * horizon
    if solver == "ipopt":
        return {"print_time": False, "ipopt.print_level": 0, "ipopt.sb": "yes", "ipopt.max_iter": max_iter,
                "ipopt.tol": tol, "ipopt.warm_start_init_point": "yes", "ipopt.mu_init": 1e-3,
                "ipopt.bound_relax_factor": 0.0}
    if solver == "fatrop":
        return {"print_time": False, "structure_detection": "auto", "equality": [True] * ng,
                "fatrop.print_level": 0, "fatrop.max_iter": max_iter, "fatrop.tol": tol, "fatrop.mu_init": 1e-3}
    if solver in ("sqp", "rti"):
        qp_opts: dict[str, Any] = {**_QUIET_QP[qpsol], "error_on_fail": False}
        if qpsol == "hpipm":
            qp_opts.update(N=horizon, nx=[NZ] * (horizon + 1), nu=[NA] * horizon + [0], ng=[0] * (horizon + 1))
        opts = {"print_time": False, "print_header": False, "print_iteration": False, "print_status": False,
                "qpsol": qpsol, "qpsol_options": qp_opts, "error_on_fail": True}
        if solver == "rti":
            # exactly one full Gauss-Newton step: min_iter = max_iter = 1 and no tolerance, so that the step
            # counts as success; any failure inside (QP, evaluation) raises (error_on_fail)
            opts.update(min_iter=1, max_iter=1, tol_pr=RTI_NO_TOL, tol_du=RTI_NO_TOL, max_iter_ls=0)
        else:
            opts.update(max_iter=max_iter, tol_pr=tol, tol_du=tol, max_iter_ls=SQP_LINE_SEARCH)
        return opts
    raise ValueError(f"unknown NMPC solver {solver!r}; expected one of {SOLVERS}")


@lru_cache(maxsize=16)
def build_solver(horizon: int, n_rk4: int, solver: str, max_iter: int, tol: float, qpsol: str = "qrqp",
                 expand: bool = True) -> ca.Function:
    """The nlpsol Function of the problem (built once per process and option set; stateless between calls).

    ``expand``: evaluate as SX (fastest through CasADi's virtual machine; the runtime default); False keeps the
    MX graph with one stage Function called per stage (compact generated C, ``nmpc_c``)."""
    if solver not in SOLVERS:
        raise ValueError(f"unknown NMPC solver {solver!r}; expected one of {SOLVERS}")
    if qpsol not in QP_SOLVERS:
        raise ValueError(f"unknown NMPC QP solver {qpsol!r}; expected one of {QP_SOLVERS}")
    ocp = build_ocp(horizon, n_rk4)
    opts = solver_options(solver, horizon, max_iter, tol, qpsol)
    if solver in ("sqp", "rti"):
        hess = gauss_newton_hessian(ocp)
        opts["hess_lag"] = hess.expand() if expand else hess
    opts["expand"] = expand
    opts["calc_lam_p"] = False  # the multipliers of the parameters are not used (and sqrt(0 weight) has no gradient)
    plugin = "sqpmethod" if solver in ("sqp", "rti") else solver
    nlp = {"x": ocp.w, "p": ocp.P, "f": ocp.f, "g": ocp.g}
    return ca.nlpsol(f"robofish_nmpc_{solver}", plugin, nlp, opts)
