"""The sampled-data closed loop (paper Sec. IV: controller every t_s = 0.66 s, zero-order hold).

At each update time t_k = k * T_hold:

1. the estimator gives x_hat (``estimator.py``: on the resolved plant the mean over the last tail beat of the
   whole state, pose and velocities; the raw sample on the averaged plant);
2. the controller computes the tail parameters from x_hat and ref(t_k) (backstepping: the generated
   ``controller_step``, carrying lambda; PI: ``pi_controller.py``; NMPC: ``nmpc.py``, which holds the
   trajectory itself for its horizon); the wall time of the step goes into the diagnostics as ``step_s``;
3. the plant advances one hold period with those parameters held (``plants.py``); on the resolved plant
   T_hold = t_s rounded to whole tail beats, so new parameters take effect at a beat boundary.

A trial stops and is reported failed (time and cause) when the state, the command, the nominal input v or the
controller's internal state (lambda, PI integrals) is non-finite, when the controller, the plant or the
trajectory raises (ValueError, ArithmeticError, RuntimeError: e.g. the generated code rejecting its input),
or when it diverges (``DivergenceLimits``, checked at every plant sub-step, whatever the duration):
|C - P_r| > ``max_position_error`` (5 m), |C - P_r| more than ``max_error_growth`` (1 m) above its initial
value, |V| > ``max_speed`` (2 m/s), |omega_z| > ``max_yaw_rate`` (30 rad/s), or, for a controller that
reports eta (eq. 43) as ``info["eta"]``, more than ``max_eta_sign_changes`` (2) sign changes of eta (the law
crossed its singularity repeatedly; docs/runtime.md has the measurements behind both bounds). Only valid
samples are kept: the update times before the failure and, for a failure inside a hold period, the last valid
sub-step (``t`` set to its time); the fine series end before ``fail_time``.

Runs that would exhaust memory or time are refused before anything is allocated (``RunBudget``:
``check_budget`` raises ValueError stating the estimate).

Engines (``engine``): the Python loop below, or the same loop in C (``c_loop.py``, generated
``robofish_sim_loop.c``) for the built-in backstepping controllers on the resolved plant: ``"auto"`` (default)
takes the C loop when it applies, ``"python"`` never does, ``"c"`` requires it. They give bit-identical series.
The reference is evaluated once for the whole run (update times, estimate times and, for plants with a fixed
sub-step grid, every sub-step), the same arrays for both engines.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from .control import Controller
from .estimator import StateEstimator
from .result import Result
from .trajectories import Trajectory


@dataclass(frozen=True)
class DivergenceLimits:
    """Bounds beyond which a trial counts as diverged."""

    max_position_error: float = 5.0  # m
    max_speed: float = 2.0  # m/s
    max_yaw_rate: float = 30.0  # rad/s
    max_error_growth: float = 1.0  # m above the initial position error
    max_eta_sign_changes: int = 2  # sign changes of the controller's info["eta"] tolerated


@dataclass(frozen=True)
class RunBudget:
    """What one run may allocate and compute; larger runs are refused up front (``check_budget``)."""

    max_bytes: float = 2.0 * 2**30  # bytes of recorded series and per-hold buffers
    max_steps: float = 5e8  # plant integration (RK4) steps


# Fastest plant step measured (resolved_beat, 64 RK4 steps in one C call: ~0.15 us per step incl. its share of
# the loop; the Python-stepped plants take ~4 us): the time estimate of a refused run is a lower bound.
_SECONDS_PER_STEP_MIN = 1.5e-7


def hold_count(duration: float, hold: float) -> int:
    """Updates a run of ``duration`` s makes with holds of ``hold`` s: whole holds, rounded up, at least one."""
    return max(1, int(math.ceil(duration / hold - 1e-9)))


def estimate_run(plant, duration: float, t_s: float, fine_per_hold: int = 8) -> tuple[float, float, float]:
    """(hold periods, plant RK4 steps, bytes) a run of ``duration`` s would need (inf for a zero hold period).

    Bytes: per update the recorded series, the per-hold array objects and the fine samples (twice: the list
    and its concatenation), ~2.5 kB at 8 fine samples; plus the plant's sub-step buffers of one hold
    (~240 B per sub-step). Checked against tracemalloc's peak: 80 vs 72 MB for 30 000 updates, 6.0 vs 5.8 MB
    for a hold of 20 000 sub-steps."""
    hold = plant.hold_period(t_s)
    n = hold_count(duration, hold) if hold > 0 else math.inf
    m = float(getattr(plant, "steps_per_hold", lambda _t: 1)(t_s))
    per_update = 8 * (18 + 10 + 4 + 11 + 12) + 1 + 4 * 112 + 32 + 3 * 8 * 9 * min(fine_per_hold, m)
    return n, n * m, n * per_update + 3 * 8 * 10 * m


def check_budget(plant, duration: float, t_s: float, budget: RunBudget = RunBudget(), fine_per_hold: int = 8) -> None:
    """Raise ValueError, stating the estimate, if the run would exceed ``budget``."""
    n, steps, nbytes = estimate_run(plant, duration, t_s, fine_per_hold)
    what = f"duration {duration:g} s, t_s = {t_s:g} s (hold period {plant.hold_period(t_s):.4g} s), {plant.name} plant"
    detail = getattr(plant, "work_detail", None)
    if detail is not None:
        what += f": {detail(t_s)}"
    if not nbytes <= budget.max_bytes:
        raise ValueError(f"run refused: it needs ~{nbytes / 2**30:.3g} GiB (limit {budget.max_bytes / 2**30:.3g} GiB) "
                         f"for {n:.3g} controller updates and {steps:.3g} plant steps; {what}")
    if not steps <= budget.max_steps:
        raise ValueError(f"run refused: it needs {steps:.3g} plant RK4 steps (limit {budget.max_steps:.3g}), at least "
                         f"{steps * _SECONDS_PER_STEP_MIN:.3g} s of computing; {what}")


def _check(x_sub: np.ndarray, pos_err: np.ndarray, lim: DivergenceLimits, err0: float) -> tuple[str, int] | None:
    """(cause, index of the first offending sub-sample) or None; ``err0`` the initial position error (m)."""
    with np.errstate(invalid="ignore"):
        masks = (
            ~np.all(np.isfinite(x_sub), axis=0),
            pos_err > lim.max_position_error,
            pos_err > err0 + lim.max_error_growth,
            np.hypot(x_sub[3], x_sub[4]) > lim.max_speed,
            np.abs(x_sub[5]) > lim.max_yaw_rate,
        )
    for mask, cause in zip(masks, _CHECK_CAUSES(lim, err0)):
        if mask.any():
            return cause, int(np.argmax(mask))
    return None


def _fine_indices(m: int, fine_per_hold: int) -> np.ndarray:
    """Sub-steps of a hold kept in the fine series."""
    step = max(1, m // fine_per_hold)
    return np.arange(step - 1, m, step)


def _truncated(idx: np.ndarray, first: int) -> np.ndarray:
    """The fine samples of a hold that failed at sub-step ``first``: those before it and the last valid one."""
    idx = idx[idx < first - 1]
    return np.append(idx, first - 1) if first > 0 else idx


def _simulate_c(plant, controller, trajectory, x0, n, hold, t_grid, refs, refs_ctrl, positions, offsets, estimator,
                limits, fine_per_hold) -> Result:
    """The C engine and the Python loop's bookkeeping of its outputs (the same rules as ``simulate``)."""
    from . import c_loop

    err0 = float(np.hypot(x0[0] - refs[0, 0], x0[1] - refs[4, 0]))
    raw = c_loop.run(plant, controller, n, hold, t_grid, refs, refs_ctrl, positions, x0, err0, estimator, limits)
    n_u, fail, k_fail, first = raw["n_u"], raw["fail"], raw["fail_update"], raw["fail_sub"]
    T, X, REF = t_grid.copy(), raw["x"].T.copy(), refs.copy()
    status, fail_time, cause = "ok", None, None
    n_x = n + 1
    if fail in (c_loop.FAIL_COMMAND, c_loop.FAIL_STATE, c_loop.FAIL_ETA):
        status, fail_time, n_x = "failed", float(t_grid[k_fail]), k_fail + 1
        cause = {c_loop.FAIL_COMMAND: NONFINITE_COMMAND, c_loop.FAIL_STATE: NONFINITE_CTRL_STATE}.get(fail) or (
            _eta_cause(raw["eta_changes"], limits))
    idx = _fine_indices(raw["m"], fine_per_hold)
    t_sub_all = t_grid[:n, None] + offsets[None, :]
    # the holds' fine samples in one gather each (the failed hold of a sub-step failure: its truncated selection)
    full = k_fail if fail >= 4 else n_u
    t_fine = [np.array([0.0]), t_sub_all[:full, idx].ravel()]
    x_fine = [x0[:, None], raw["x_sub"][:full, idx].reshape(-1, 6).T]
    r_fine = [REF[[0, 4], :1], positions[:, :full, idx].reshape(2, -1)]
    if fail >= 4 and k_fail < n_u:
        sel = _truncated(idx, first)
        t_fine.append(t_sub_all[k_fail, sel])
        x_fine.append(raw["x_sub"][k_fail, sel].T)
        r_fine.append(positions[:, k_fail, sel])
    if fail >= 4:
        status, fail_time, cause = "failed", float(t_sub_all[k_fail, first]), _CHECK_CAUSES(limits, err0)[fail - 4]
        n_x = k_fail + 1
        if first > 0:
            n_x = _keep_last_valid(trajectory, T, X, REF, k_fail, float(t_sub_all[k_fail, first - 1]),
                                   raw["x_sub"][k_fail, first - 1])
    q = raw["q"]
    diag_names = c_loop.DIAG if q > 4 else tuple(d for d in c_loop.DIAG if not d.startswith("xi"))
    diag = {name: raw["diag"][:n_u, c_loop.DIAG.index(name)].copy() for name in diag_names}
    return Result(
        t=T[:n_x], x=X[:, :n_x], x_hat=raw["x_hat"][:n_u].T.copy(), ref=REF[:, :n_x], tail=raw["tail"][:n_u].T.copy(),
        u=raw["u"][:n_u].T.copy(), v=raw["v"][:n_u].T.copy(), saturated=raw["saturated"][:n_u].astype(bool),
        ctrl_state=raw["ctrl_state"][: n_u + 1].T.copy(), diagnostics=diag,
        t_fine=np.concatenate(t_fine), x_fine=np.concatenate(x_fine, axis=1), ref_fine=np.concatenate(r_fine, axis=1),
        status=status, fail_time=fail_time, fail_cause=cause,
    )


def _CHECK_CAUSES(lim: DivergenceLimits, err0: float) -> tuple[str, ...]:  # noqa: N802
    """The causes of loop._check's tests, in their order."""
    return ("non-finite state", f"diverged: position error > {lim.max_position_error} m",
            f"diverged: position error grew by more than {lim.max_error_growth} m above its initial {err0:.3g} m",
            f"diverged: speed > {lim.max_speed} m/s", f"diverged: |omega_z| > {lim.max_yaw_rate} rad/s")


# Errors a failing trial may raise (generated code: ValueError from validation, RuntimeError from .fast;
# numpy: ArithmeticError incl. FloatingPointError; user trajectories: wrapped into ValueError).
TRIAL_ERRORS = (ValueError, ArithmeticError, RuntimeError)

# Causes of the update-time checks, shared with the C engine (c_loop.FAIL_COMMAND, FAIL_STATE).
NONFINITE_COMMAND = "non-finite control command"
NONFINITE_CTRL_STATE = "non-finite nominal input / controller state"


def _eta_cause(changes: int, lim: DivergenceLimits) -> str:
    """Cause of a trial stopped because eta (eq. 43) changed sign ``changes`` times."""
    return (f"diverged: eta (eq. 43) changed sign {changes} times (more than "
            f"{lim.max_eta_sign_changes}): the law crossed its singularity repeatedly")


class _TrialFailed(Exception):
    """A trial stops: ``cause`` (Result.fail_cause) at ``time`` (s; None: the update time)."""

    def __init__(self, cause: str, time: float | None = None) -> None:
        super().__init__(cause)
        self.cause, self.time = cause, time


class _FailAs:
    """Context: a TRIAL_ERRORS exception in the block stops the trial with cause ``"<what>: <exception>"``."""

    def __init__(self, what: str) -> None:
        self.what = what

    def __enter__(self) -> None:
        return None

    def __exit__(self, typ, exc, tb) -> None:
        if typ is not None and issubclass(typ, TRIAL_ERRORS):
            raise _TrialFailed(f"{self.what}: {exc}") from exc


_TRAJECTORY_ERROR, _CONTROLLER_ERROR, _PLANT_ERROR = (_FailAs(w) for w in ("trajectory error", "controller error",
                                                                            "plant error"))


def _keep_last_valid(trajectory: Trajectory, T: np.ndarray, X: np.ndarray, REF: np.ndarray, k: int, t_last: float,
                     x_last: np.ndarray) -> int:
    """After a divergence inside hold ``k``: record its last valid sub-step (time ``t_last``, state ``x_last``)
    as column k + 1 and return the valid column count, k + 2 (k + 1 if the reference fails there)."""
    try:
        REF[:, k + 1] = trajectory.jet(t_last)
    except TRIAL_ERRORS:
        return k + 1
    T[k + 1], X[:, k + 1] = t_last, x_last
    return k + 2


def simulate(
    plant,
    controller: Controller,
    trajectory: Trajectory,
    x0: np.ndarray,
    duration: float,
    t_s: float = 0.66,
    estimator: StateEstimator | None = None,
    limits: DivergenceLimits = DivergenceLimits(),
    fine_per_hold: int = 8,
    progress: bool = False,
    config: dict | None = None,
    budget: RunBudget = RunBudget(),
    engine: str = "auto",
) -> Result:
    """Run the closed loop from ``x0`` (6) for ``duration`` s; never raises for a failing trial (ValueError for
    invalid arguments and for runs over ``budget``, before anything runs). ``engine``: see the module doc."""
    if engine not in ("auto", "python", "c"):
        raise ValueError(f"engine must be 'auto', 'python' or 'c', got {engine!r}")
    x0 = np.asarray(x0, dtype=float)
    if x0.shape != (6,) or not np.all(np.isfinite(x0)):
        raise ValueError(f"initial condition x0 must be 6 finite numbers (X, Y, psi, V_cx, V_cy, omega_z), got {x0}")
    if not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"duration must be positive (s), got {duration!r}")
    if not (math.isfinite(t_s) and t_s > 0):
        raise ValueError(f"sampling interval t_s must be positive (s), got {t_s!r}")
    check_budget(plant, duration, t_s, budget, fine_per_hold)
    wall0 = time.perf_counter()
    hold = plant.hold_period(t_s)
    n = hold_count(duration, hold)
    t_grid = hold * np.arange(n + 1)
    estimator = estimator or StateEstimator("latest")
    estimator.reset(x0)
    controller.reset()
    command = getattr(estimator, "command", None)  # estimators that predict with the input (runtime/ekf.py)
    try:  # all update-time references at once; if that raises, per step below (reports the failure time)
        refs = trajectory.jets(t_grid)
    except TRIAL_ERRORS:
        refs = None
    # the reference at the estimate's time (update time minus the estimator's lag; x0 is exact at t = 0)
    lag = estimator.lag(plant, hold) if getattr(controller, "ref_at_estimate_time", False) else 0.0
    t_ctrl = np.concatenate([[0.0], t_grid[1:] - lag])
    refs_ctrl = refs
    if lag and refs is not None:
        try:
            refs_ctrl = trajectory.jets(t_ctrl)
        except TRIAL_ERRORS:
            refs_ctrl = None
    # the reference position at every sub-step, for plants with a fixed sub-step grid (else per hold below)
    offsets = plant.sub_step_offsets(hold) if hasattr(plant, "sub_step_offsets") else None
    positions = None
    if offsets is not None and refs is not None:
        try:
            positions = trajectory.positions((t_grid[:n, None] + offsets[None, :]).ravel()).reshape(2, n, offsets.size)
        except TRIAL_ERRORS:
            positions = None
    from . import c_loop

    use_c = (c_loop.eligible(plant, controller, estimator) and refs is not None and refs_ctrl is not None
             and positions is not None and engine != "python")
    if engine == "c" and not use_c:
        raise ValueError("engine='c' needs a built-in backstepping controller on the resolved plant (64 steps per "
                         "beat), the compiled backend and a reference that evaluates on the whole run")
    if use_c:
        res = _simulate_c(plant, controller, trajectory, x0, n, hold, t_grid, refs, refs_ctrl, positions, offsets,
                          estimator, limits, fine_per_hold)
        res.config = dict(config or {})
        res.wall_time = time.perf_counter() - wall0
        return res

    T = t_grid.copy()
    X = np.full((6, n + 1), np.nan)
    REF = np.full((11, n + 1), np.nan)
    XH = np.full((6, n), np.nan)
    TAIL = np.full((2, n), np.nan)
    U = np.full((2, n), np.nan)
    V = np.full((2, n), np.nan)
    SAT = np.zeros(n, dtype=bool)
    DIAG: dict[str, np.ndarray] = {}
    CS = [controller.internal_state()]
    t_fine, x_fine, r_fine = [], [], []
    X[:, 0] = x0
    x = x0.copy()
    status, fail_time, cause = "ok", None, None
    err0 = math.inf  # initial position error, set at k = 0
    eta_sign, eta_changes = 0.0, 0
    it = range(n + 1)
    if progress:
        from tqdm import tqdm

        it = tqdm(it, desc="simulate", unit="hold", leave=False)
    n_x = 0  # valid columns of T / X / REF
    n_u = 0  # commands applied
    for k in it:
        t = float(t_grid[k])
        try:
            with _TRAJECTORY_ERROR:
                REF[:, k] = trajectory.jet(t) if refs is None else refs[:, k]
            n_x = k + 1
            if k == 0:
                err0 = float(np.hypot(x0[0] - REF[0, 0], x0[1] - REF[4, 0]))
                t_fine.append(np.array([0.0]))
                x_fine.append(x0[:, None])
                r_fine.append(REF[[0, 4], :1])
            if k == n:
                break
            x_hat = estimator.estimate()
            with _CONTROLLER_ERROR:
                ref_k = (REF[:, k] if not lag
                         else trajectory.jet(float(t_ctrl[k])) if refs_ctrl is None else refs_ctrl[:, k])
                t_step = time.perf_counter()
                out = controller.step(t, x_hat, ref_k, hold)
                t_step = time.perf_counter() - t_step
            cs = controller.internal_state()
            if not (np.all(np.isfinite(out.tail)) and np.all(np.isfinite(out.u))):
                raise _TrialFailed(NONFINITE_COMMAND)
            if not (np.all(np.isfinite(out.v)) and np.all(np.isfinite(cs))):
                raise _TrialFailed(NONFINITE_CTRL_STATE)
            eta = out.info.get("eta")
            if eta is not None and math.isfinite(eta) and eta != 0:
                if eta_sign and math.copysign(1.0, eta) != eta_sign:
                    eta_changes += 1
                eta_sign = math.copysign(1.0, eta)
                if eta_changes > limits.max_eta_sign_changes:
                    raise _TrialFailed(_eta_cause(eta_changes, limits))
            if command is not None:
                command(out.u)
            with _PLANT_ERROR:
                seg = plant.advance(x, t, out.tail, out.u, hold)
            with _TRAJECTORY_ERROR:
                pr_all = positions[:, k] if positions is not None else trajectory.positions(seg.t_sub)
            XH[:, k], TAIL[:, k], U[:, k], V[:, k], SAT[k] = x_hat, out.tail, out.u, out.v, out.saturated
            for name, val in out.info.items():
                DIAG.setdefault(name, np.full(n, np.nan))[k] = val
            DIAG.setdefault("step_s", np.full(n, np.nan))[k] = t_step  # wall time of the controller's step (s)
            CS.append(cs)
            n_u = k + 1
            err_all = np.hypot(seg.x_sub[0] - pr_all[0], seg.x_sub[1] - pr_all[1])
            bad = _check(seg.x_sub, err_all, limits, err0)
            idx = _fine_indices(seg.x_sub.shape[1], fine_per_hold)
            if bad is not None:  # keep only the valid sub-steps: the fine samples before it and the last valid one
                idx = _truncated(idx, bad[1])
                if bad[1] > 0:
                    n_x = _keep_last_valid(trajectory, T, X, REF, k, float(seg.t_sub[bad[1] - 1]),
                                           seg.x_sub[:, bad[1] - 1])
            t_fine.append(seg.t_sub[idx])
            x_fine.append(seg.x_sub[:, idx])
            r_fine.append(pr_all[:, idx])
            if bad is not None:
                raise _TrialFailed(bad[0], float(seg.t_sub[bad[1]]))
            x = seg.x_end
            X[:, k + 1] = x
            estimator.update(seg)
        except _TrialFailed as failure:
            status, fail_time, cause = "failed", (t if failure.time is None else failure.time), failure.cause
            break
    empty = (np.zeros(0), np.zeros((6, 0)), np.zeros((2, 0)))
    res = Result(
        t=T[:n_x],
        x=X[:, :n_x],
        x_hat=XH[:, :n_u],
        ref=REF[:, :n_x],
        tail=TAIL[:, :n_u],
        u=U[:, :n_u],
        v=V[:, :n_u],
        saturated=SAT[:n_u],
        ctrl_state=np.array(CS).T,
        diagnostics={name: vals[:n_u] for name, vals in DIAG.items()},
        t_fine=np.concatenate(t_fine) if t_fine else empty[0],
        x_fine=np.concatenate(x_fine, axis=1) if x_fine else empty[1],
        ref_fine=np.concatenate(r_fine, axis=1) if r_fine else empty[2],
        status=status,
        fail_time=fail_time,
        fail_cause=cause,
        config=dict(config or {}),
        wall_time=time.perf_counter() - wall0,
    )
    return res
