"""Nonlinear MPC baseline (controller ``nmpc``): the tail parameters from an optimal control problem on the
averaged model, re-solved every hold period (receding horizon). The problem: ``nmpc_ocp.py``.

Per update t_k: reference nodes at t_k + j dt (j = 1..N) from the ``Trajectory`` the controller is built with
(X_r, Y_r and the path heading psi_bar_r = atan2(Y_r', X_r')); warm start from the previous solution shifted by
one hold; one solver call (``NMPCOptions.solver``):

* ``rti``: real-time iteration, one SQP step (Gauss-Newton Hessian; QP solver ``qpsol``: hpipm, a Riccati-based
  interior-point QP, by default; qrqp, CasADi's own active-set QP, for the generated C) per hold;
* ``sqp``: the same SQP iterated to convergence (``max_iter``, ``tol``);
* ``ipopt``, ``fatrop``: interior point, full solve (exact Hessian), primal and dual warm start.

Delay compensation: the beat-mean estimate describes the state ``estimate_lag`` s before the update (half a
beat; ``Scenario`` passes the estimator's lag), so the first stage is the estimate moved forward by that lag
with the command already applied (``nmpc_ocp.initial_stage``). Optional disturbance observer
(``disturbance_gain`` > 0, default 0.05): an additive model-error estimate d per hold, d += gain (x_hat - its
prediction from the previous estimate; ``nmpc_ocp.disturbance_update``), added to every predicted stage (offset-free
tracking despite the averaged-vs-resolved model mismatch; the gain and its margin: docs/nmpc.md).

Failed solve: ``ipopt``/``fatrop``/``sqp`` not converged, the RTI's QP failed, or a non-finite / out-of-box
result. Then the controller applies the previous plan shifted by one hold (its second tail command; the cold
guess, a line-of-sight roll-out, if there is none yet), keeps that plan as the next warm start and records
``nmpc_failed = 1``.
``step``'s info: ``nmpc_failed``, ``nmpc_iter`` (solver iterations), ``nmpc_cost``, ``nmpc_solve_s`` (wall time of
the solver call, s). ``u`` = tail_map(tail) (eqs. 22-23); ``v`` = u (there is no pre-saturation command: the
tail parameters are the decision variables and respect the box by construction); ``saturated``: a box limit is
active (alpha_0 at a bound, alpha_a at 0 or its maximum, within ``SAT_TOL_RAD``).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields
from typing import Any

import numpy as np

from robofish import generated as G

from . import nmpc_ocp as O
from .actuation import TailLimits
from .control import ControlOutput
from .trajectories import Trajectory

SAT_TOL_RAD = 1e-4  # a tail parameter this close to a limit counts as saturated
BOX_TOL_RAD = 1e-6  # a solver result further outside the box than this counts as a failed solve
BACKENDS = ("casadi", "c", "c_f32")
COLD_LOS_GAIN = 2.0  # rad of alpha_0 per rad of line-of-sight heading error in the cold guess
COLD_GUESSES = ("los", "straight")
COLD_INTERIOR = 0.9


@dataclass(frozen=True)
class NMPCOptions:
    """Horizon, weights and solver of the NMPC (docs/nmpc.md justifies the defaults with measurements)."""

    horizon: int = O.DEFAULT_HORIZON  # N, holds (10 s at the study's hold of 0.667 s)
    solver: str = "rti"  # one of nmpc_ocp.SOLVERS
    qpsol: str = "hpipm"  # QP solver of rti / sqp (nmpc_ocp.QP_SOLVERS; the generated C needs "qrqp")
    q_pos: float = 2500.0  # 1/m^2, position error
    q_psi: float = 4.0  # heading residual |(cos, sin) psi - (cos, sin) psi_bar_r|^2
    r_rate: float = 25.0  # 1/rad^2, change of (alpha_0, alpha_a) from one hold to the next
    terminal: float = 5.0  # terminal node weight factor on the position and heading terms
    n_rk4: int = 1  # RK4 steps of the averaged model per hold
    max_iter: int = 100  # iteration limit of the full solvers (sqp, ipopt, fatrop)
    tol: float = 1e-6  # their tolerance
    delay_compensation: bool = True  # predict the estimate forward by its lag with the command already applied
    disturbance_gain: float = 0.05  # observer gain of the additive model-error estimate d per hold (0: off)
    disturbance_states: str = "all"  # the components of d estimated: "all" or "velocity"
    # "casadi": the CasADi solver; "c" / "c_f32": its generated C in double / float32 (nmpc_c.py)
    backend: str = "casadi"
    cold_guess: str = "los"  # first plan: "los" (line-of-sight roll-out) or "straight" (full amplitude, alpha_0 = 0)

    def __post_init__(self) -> None:
        if self.solver not in O.SOLVERS:
            raise ValueError(f"nmpc option solver must be one of {O.SOLVERS}, got {self.solver!r}")
        if self.qpsol not in O.QP_SOLVERS:
            raise ValueError(f"nmpc option qpsol must be one of {O.QP_SOLVERS}, got {self.qpsol!r}")
        for name in ("horizon", "n_rk4", "max_iter"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"nmpc option {name} must be a positive integer, got {v!r}")
        for name in ("q_pos", "q_psi", "r_rate", "terminal", "tol", "disturbance_gain"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
                raise ValueError(f"nmpc option {name} must be a finite number >= 0, got {v!r}")
        if self.q_pos <= 0 or self.tol <= 0:
            raise ValueError("nmpc options q_pos and tol must be > 0")
        if self.backend not in BACKENDS:
            raise ValueError(f"nmpc option backend must be one of {BACKENDS}, got {self.backend!r}")
        if self.backend != "casadi" and (self.solver not in ("rti", "sqp") or self.qpsol != "qrqp"):
            raise ValueError(f"nmpc backend {self.backend!r} (generated C) exists for the solvers rti and sqp with "
                             f"qpsol 'qrqp' (got solver {self.solver!r}, qpsol {self.qpsol!r})")
        if self.disturbance_states not in ("velocity", "all"):
            raise ValueError("nmpc option disturbance_states must be 'all' or 'velocity', got "
                             f"{self.disturbance_states!r}")
        if not self.disturbance_gain <= 1:
            raise ValueError(f"nmpc option disturbance_gain must be in [0, 1], got {self.disturbance_gain!r}")
        if self.cold_guess not in COLD_GUESSES:
            raise ValueError(f"nmpc option cold_guess must be one of {COLD_GUESSES}, got {self.cold_guess!r}")
        if not isinstance(self.delay_compensation, bool):
            raise ValueError(f"nmpc option delay_compensation must be true or false, got {self.delay_compensation!r}")

    @classmethod
    def from_dict(cls, options: dict) -> NMPCOptions:
        """From a dict (TOML, ``--gain``): unknown names raise ValueError listing the valid ones; integral floats
        (``--gain horizon=30`` parses as 30.0) are accepted for the integer fields."""
        valid = [f.name for f in fields(cls)]
        unknown = sorted(set(options) - set(valid))
        if unknown:
            raise ValueError(f"unknown nmpc option(s) {unknown}; valid names: {valid}")
        d = dict(options)
        for name in ("horizon", "n_rk4", "max_iter"):
            v = d.get(name)
            if isinstance(v, float) and v.is_integer():
                d[name] = int(v)
        return cls(**d)

    @property
    def weights(self) -> np.ndarray:
        return np.array([self.q_pos, self.q_psi, self.r_rate, self.terminal], dtype=float)


def reference_nodes(trajectory: Trajectory, t: float, dt: float, horizon: int) -> np.ndarray:
    """(4, N): X_r, Y_r, cos psi_bar_r, sin psi_bar_r at t + j dt, j = 1..N."""
    jets = trajectory.jets(t + dt * np.arange(1, horizon + 1))
    speed = np.hypot(jets[1], jets[5])
    if not np.all(speed > 0):
        raise ValueError(f"trajectory {trajectory.name!r}: path speed 0 inside the NMPC horizon after t = {t:.2f} s")
    return np.vstack([jets[0], jets[4], jets[1] / speed, jets[5] / speed])


class NMPCController:
    """Receding-horizon NMPC; memory: the last plan (warm start) and the last applied tail command."""

    name = "nmpc"

    def __init__(self, p: np.ndarray, trajectory: Trajectory, limits: TailLimits = TailLimits(),
                 options: NMPCOptions = NMPCOptions(), estimate_lag: float = 0.0) -> None:
        if not isinstance(trajectory, Trajectory):
            raise ValueError("the NMPC needs the Trajectory object (its reference over the horizon)")
        if not (math.isfinite(estimate_lag) and estimate_lag >= 0):
            raise ValueError(f"estimate_lag must be >= 0 s, got {estimate_lag!r}")
        self.p = np.ascontiguousarray(p, dtype=float)
        self.trajectory = trajectory
        self.limits = limits
        self.options = options
        self.estimate_lag = float(estimate_lag)
        o = options
        self.horizon = o.horizon
        if o.backend != "casadi":
            from .nmpc_c import NMPCCode, load_host, load_host_f32

            code = NMPCCode(o.horizon, o.solver, o.n_rk4, o.max_iter, float(o.tol))
            load: Callable[[NMPCCode], tuple[Any, Any, Any]] = load_host if o.backend == "c" else load_host_f32
            self._solver, self._initial_stage, self._disturbance = load(code)
        else:
            self._solver = O.build_solver(o.horizon, o.n_rk4, o.solver, o.max_iter, float(o.tol), o.qpsol)
            self._initial_stage = O.initial_stage(o.n_rk4)
            self._disturbance = O.disturbance_update(o.n_rk4)
        self._mask = np.array([0.0, 0.0, 0.0, 1.0, 1.0, 1.0]) if o.disturbance_states == "velocity" else np.ones(O.NX)
        self._layout = O.ParamLayout(o.horizon)
        self._ia = O.tail_index(o.horizon)
        self._iz = O.stage_index(o.horizon)
        self._rk4 = G.averaged_rk4.clone().fast
        self._tail_map = G.tail_map.clone().fast
        self._cfg_dt: float | None = None
        # dual warm start for the interior-point solvers; sqpmethod gets the primal plan only (its Gauss-Newton
        # Hessian does not use the multipliers, and with shifted multipliers CasADi 3.8.2's sqpmethod stopped
        # at iteration 0 reporting success: measured, docs/nmpc.md)
        self._dual_warm_start = o.solver in ("ipopt", "fatrop")
        self.reset()

    def reset(self) -> None:
        self._w: np.ndarray | None = None
        self._lam_g: np.ndarray | None = None
        self._lam_x: np.ndarray | None = None
        self._a_prev: np.ndarray | None = None
        self._a_prev2: np.ndarray | None = None
        self._x_hat_prev: np.ndarray | None = None
        self._lag_prev = 0.0
        self.d = np.zeros(O.NX)
        self.n_failed = 0
        self.n_steps = 0

    def internal_state(self) -> np.ndarray:
        """The last applied (alpha_0, alpha_a) (rad; 0 before the first update) and the failed-solve count."""
        a = np.zeros(2) if self._a_prev is None else self._a_prev
        return np.array([a[0], a[1], float(self.n_failed)])

    # ---- helpers --------------------------------------------------------------------------------------
    def _flow(self, x: np.ndarray, a: np.ndarray, span: float) -> np.ndarray:
        """The averaged model over ``span`` s with tail ``a`` held (the generated RK4, n_rk4 steps)."""
        if span <= 0:
            return np.array(x, dtype=float)
        (u,) = self._tail_map(a)
        u = u.copy()
        xk = np.array(x, dtype=float)
        n = self.options.n_rk4
        for _ in range(n):
            (xn,) = self._rk4(xk, u, self.p, span / n)
            xk = xn.copy()
        return xk

    def _cold_guess(self, x0: np.ndarray, a_prev: np.ndarray, dt: float, nodes: np.ndarray) -> np.ndarray:
        """A line-of-sight roll-out on the averaged model: alpha_a and alpha_0 = -COLD_LOS_GAIN x (heading error to
        the reference node) at 90 % of their limits (c9 < 0: a positive alpha_0 turns clockwise). Straight
        swimming as the cold guess let the first solve stop the fish (alpha_a -> 0, where u and its gradient
        vanish) in 5 of 20 starts ahead of the reference, and it stayed stopped (docs/nmpc.md)."""
        w = np.zeros(O.n_decision(self.horizon))
        x, b = np.asarray(x0, dtype=float), a_prev
        for j in range(self.horizon):
            e = math.atan2(nodes[1, j] - x[1], nodes[0, j] - x[0]) - x[2]
            e = math.atan2(math.sin(e), math.cos(e)) if self.options.cold_guess == "los" else 0.0
            # inside the box (COLD_INTERIOR of each limit): a guess on the bounds made qrqp's first QP fail
            a = COLD_INTERIOR * np.array([float(np.clip(-COLD_LOS_GAIN * e, self._cfg[1], self._cfg[2])), self._cfg[3]])
            w[self._iz[j]] = np.concatenate([x, b])
            w[self._ia[j]] = a
            x, b = self._flow(x, a, dt), a
        w[self._iz[self.horizon]] = np.concatenate([x, b])
        return w

    def _shift(self, w: np.ndarray, x0: np.ndarray, a_prev: np.ndarray, dt: float) -> np.ndarray:
        """The plan ``w`` moved one hold ahead: a_j <- a_{j+1} (last repeated), z_j <- z_{j+1}, z_0 = (x0, a_prev)."""
        ws = np.empty_like(w)
        ia, iz, N = self._ia, self._iz, self.horizon
        ws[ia[:-1].ravel()] = w[ia[1:].ravel()]
        ws[ia[-1]] = w[ia[-1]]
        ws[iz[:-1].ravel()] = w[iz[1:].ravel()]
        a_last = w[ia[-1]]
        ws[iz[N]] = np.concatenate([self._flow(w[iz[N][:O.NX]], a_last, dt), a_last])
        ws[iz[0]] = np.concatenate([x0, a_prev])
        return ws

    def _shift_duals(self, lam_g: np.ndarray, lam_x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Multipliers moved like the plan (dynamics blocks of 8 per stage, bound multipliers of a_j)."""
        blocks = lam_g.reshape(self.horizon, O.NZ)
        lg = np.vstack([blocks[1:], blocks[-1:]]).ravel()
        lx = lam_x.copy()
        ia = self._ia
        lx[ia[:-1].ravel()] = lam_x[ia[1:].ravel()]
        return lg, lx

    @staticmethod
    def _call(fn, *args) -> np.ndarray:
        """The single output of a CasADi Function (or of the float32 C wrapper) as a float64 vector."""
        out = fn(*args)
        if isinstance(out, dict):
            (out,) = out.values()
        return np.asarray(out, dtype=float).ravel()

    def _solve(self, w0: np.ndarray, lam_g0: np.ndarray, lam_x0: np.ndarray, P: np.ndarray) -> tuple[dict, dict]:
        """One solver call; (solution arrays, stats). Raises nothing for a failing solve: stats say so."""
        args = dict(x0=w0, p=P, lbx=self._lbx, ubx=self._ubx, lbg=0.0, ubg=0.0)
        if self._dual_warm_start:
            args.update(lam_x0=lam_x0, lam_g0=lam_g0)
        sol = self._solver(**args)
        out = {k: np.asarray(sol[k], dtype=float).ravel() for k in ("x", "f", "lam_g", "lam_x")}
        if self.options.backend != "casadi":  # the generated C has no stats: a failed solve returns an error (raises)
            return out, {"success": True, "iter_count": float("nan")}
        return out, dict(self._solver.stats())

    def _usable(self, out: dict, stats: dict) -> bool:
        """Converged (full solvers) or a completed QP step (rti), finite and inside the box."""
        ok = bool(stats.get("success", False))
        w = out["x"]
        if not (ok and np.all(np.isfinite(w)) and np.all(np.isfinite(out["lam_g"]))):
            return False
        a = w[self._ia]
        return bool(np.all(a >= self._lb_a - BOX_TOL_RAD) and np.all(a <= self._ub_a + BOX_TOL_RAD))

    def _update_disturbance(self, x_hat: np.ndarray, lag: float, dt: float) -> None:
        """d += gain (x_hat - prediction of x_hat from the previous estimate with the commands applied since)."""
        g = self.options.disturbance_gain
        if g <= 0 or self._x_hat_prev is None:
            return
        a_before = self._a_prev if self._a_prev2 is None else self._a_prev2
        self.d = self._call(self._disturbance, x_hat, self._x_hat_prev, a_before, self._a_prev, self._lag_prev, lag, dt,
                            self.p, self.d, g, self._mask)

    # ---- the controller step ------------------------------------------------------------------------
    def step(self, t: float, x_hat: np.ndarray, ref: np.ndarray, dt: float) -> ControlOutput:
        """Tail parameters for [t, t + dt) from the estimate ``x_hat`` (at t - estimate_lag after the first update)."""
        if dt != self._cfg_dt:
            self._cfg = self.limits.cfg(dt)
            self._cfg_dt = dt
            self._lbx, self._ubx = O.bounds(self.horizon, self._cfg)
            self._lb_a = np.array([self._cfg[1], 0.0])
            self._ub_a = np.array([self._cfg[2], self._cfg[3]])
        nodes = reference_nodes(self.trajectory, t, dt, self.horizon)
        first = self._a_prev is None
        lag = self.estimate_lag if (self.options.delay_compensation and not first) else 0.0
        a_prev = np.zeros(2) if self._a_prev is None else self._a_prev  # (None: first)
        self._update_disturbance(x_hat, lag, dt)
        z0 = self._call(self._initial_stage, x_hat, a_prev, lag, dt, self.p, self.d)
        x0 = z0[:O.NX]
        if self._w is None or self._lam_g is None or self._lam_x is None:  # (set together)
            guess = self._cold_guess(x0, a_prev, dt, nodes)
            lam_g0 = np.zeros(O.NZ * self.horizon)
            lam_x0 = np.zeros_like(guess)
        else:
            guess = self._shift(self._w, x0, a_prev, dt)
            lam_g0, lam_x0 = self._shift_duals(self._lam_g, self._lam_x)
        P = self._layout.pack(not first, dt, self.p, self.d, self.options.weights, nodes)
        self._lbx[self._iz[0]] = self._ubx[self._iz[0]] = z0
        t0 = time.perf_counter()
        try:
            out, stats = self._solve(guess, lam_g0, lam_x0, P)
            ok = self._usable(out, stats)
        except RuntimeError as exc:  # a solver that raises (e.g. a plugin error) is a failed solve too
            out, stats, ok = {}, {"return_status": f"error: {exc}"}, False
        solve_s = time.perf_counter() - t0
        if ok:
            self._w, self._lam_g, self._lam_x = out["x"], out["lam_g"], out["lam_x"]
            cost = float(out["f"][0])
        else:
            self.n_failed += 1
            self._w, self._lam_g, self._lam_x = guess, lam_g0, lam_x0  # the shifted previous plan
            cost = float("nan")
        self.n_steps += 1
        tail = np.clip(self._w[self._ia[0]], self._lb_a, self._ub_a)
        self._a_prev2 = self._a_prev
        self._a_prev = tail.copy()
        self._x_hat_prev, self._lag_prev = np.array(x_hat, dtype=float), lag
        (u,) = self._tail_map(tail)
        u = u.copy()
        sat = bool(np.any(tail <= self._lb_a + SAT_TOL_RAD) or np.any(tail >= self._ub_a - SAT_TOL_RAD))
        info = {"nmpc_failed": float(not ok), "nmpc_iter": float(stats.get("iter_count", float("nan"))),
                "nmpc_cost": cost, "nmpc_solve_s": solve_s}
        return ControlOutput(tail=tail, u=u, v=u.copy(), saturated=sat, info=info)


def build_nmpc(p: np.ndarray, trajectory: Trajectory, options: dict, limits: TailLimits = TailLimits(),
               estimate_lag: float = 0.0) -> tuple[NMPCController, dict]:
    """The controller from ``options`` (NMPCOptions fields) and the record of what it uses."""
    opts = NMPCOptions.from_dict(options)
    ctrl = NMPCController(p, trajectory, limits, opts, estimate_lag)
    return ctrl, {**asdict(opts), "estimate_lag": float(estimate_lag)}
