"""The sampled-data loop in C (generated ``robofish_sim_loop.c``) for the built-in backstepping controllers.

``loop.simulate`` hands a run here when ``eligible``: a ``BacksteppingController`` (the paper's law or the
integral law, with or without the governor) on the ``ResolvedPlant`` (64 RK4 steps per beat, either variant)
with the beat-mean or latest estimate, the compiled C backend, and every reference value precomputable. Python
sets up (the same grids and reference arrays the Python loop uses) and assembles the ``Result`` with the Python
loop's rules (failure truncation, fine samples); the C loop performs the updates in the same order with the same
generated functions, so the two engines give bit-identical series (tests/test_c_loop.py).
"""

from __future__ import annotations

import ctypes

import numpy as np

from robofish import generated as G

from .backstepping import BacksteppingController
from .estimator import StateEstimator
from .plants import N_SUB_BEAT, ResolvedPlant

# rows of the diagnostics array (robofish_sim_loop.c SIM_D_*) and the Python controller's info names
DIAG = ("g", "governed", "rho", "xi_x", "xi_y", "ref_slow", "eta_singular", "eta", "step_s")
FAIL_COMMAND, FAIL_STATE, FAIL_ETA = 1, 2, 3  # robofish_sim_loop.c SIM_FAIL_*; 4..8: loop._check's tests in order


class _Setup(ctypes.Structure):
    _fields_ = [
        ("n", ctypes.c_long), ("law", ctypes.c_int), ("use_governor", ctypes.c_int), ("tip", ctypes.c_int),
        ("beat_mean", ctypes.c_int), ("beats_per_hold", ctypes.c_int), ("t_beat", ctypes.c_double),
        ("hold", ctypes.c_double), ("x0", ctypes.c_void_p), ("p", ctypes.c_void_p), ("k", ctypes.c_void_p),
        ("ki", ctypes.c_void_p), ("gov", ctypes.c_void_p), ("cfg", ctypes.c_void_p), ("p_plant", ctypes.c_void_p),
        ("t_grid", ctypes.c_void_p),
        ("ref", ctypes.c_void_p), ("ref_ctrl", ctypes.c_void_p), ("pos", ctypes.c_void_p), ("err0", ctypes.c_double),
        ("max_position_error", ctypes.c_double), ("max_error_growth", ctypes.c_double), ("max_speed", ctypes.c_double),
        ("max_yaw_rate", ctypes.c_double), ("max_eta_sign_changes", ctypes.c_int),
    ]


class _Out(ctypes.Structure):
    _fields_ = [
        ("x", ctypes.c_void_p), ("x_hat", ctypes.c_void_p), ("tail", ctypes.c_void_p), ("u", ctypes.c_void_p),
        ("v", ctypes.c_void_p), ("saturated", ctypes.c_void_p), ("ctrl_state", ctypes.c_void_p),
        ("diag", ctypes.c_void_p),
        ("x_sub", ctypes.c_void_p), ("fail_update", ctypes.c_long), ("fail_sub", ctypes.c_long), ("fail", ctypes.c_int),
        ("eta_changes", ctypes.c_int),
    ]


_FN = None


def _function():
    global _FN
    if _FN is None:
        fn = G.library("double").robofish_sim_loop
        fn.argtypes = [ctypes.POINTER(_Setup), ctypes.POINTER(_Out)]
        fn.restype = ctypes.c_long
        _FN = fn
    return _FN


def eligible(plant, controller, estimator: StateEstimator) -> bool:
    """True when the C loop runs exactly what the Python loop would run for these objects."""
    return (
        type(controller) is BacksteppingController
        and type(plant) is ResolvedPlant
        and plant.n_sub == N_SUB_BEAT
        and type(estimator) is StateEstimator  # not a sensed (noisy, delayed) estimator or the EKF
        and estimator.mode in ("beat_mean", "latest")
        and G.controller_step.backend == "c"
    )


def _c(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64)


def run(plant: ResolvedPlant, controller: BacksteppingController, n: int, hold: float, t_grid: np.ndarray,
        refs: np.ndarray, refs_ctrl: np.ndarray, positions: np.ndarray, x0: np.ndarray, err0: float,
        estimator: StateEstimator, limits) -> dict:
    """Run the C loop. ``refs`` (11, n + 1), ``refs_ctrl`` (11, n), ``positions`` (2, n, m). Returns the raw
    arrays (update-major) and the failure: n_u, fail code, its update and sub-step, eta sign changes."""
    m = plant.beats_per_hold(hold) * plant.n_sub
    q = controller.internal_state().size
    cfg = G.validate_cfg(controller.limits.cfg(hold))
    G.check_hold(controller.k, hold)
    keep = {
        "x0": _c(x0), "p": _c(controller.p), "k": _c(controller.k), "cfg": _c(cfg), "p_plant": _c(plant.p),
        "t_grid": _c(t_grid),
        "ki": _c(controller.ki if controller.ki is not None else G.DEFAULT_INTEGRAL_GAINS),
        "gov": _c(controller.governor if controller.governor is not None else G.DEFAULT_GOVERNOR),
        "ref": _c(refs.T), "ref_ctrl": _c(refs_ctrl.T), "pos": _c(np.transpose(positions, (1, 2, 0))),
    }
    out = {
        "x": np.full((n + 1, 6), np.nan), "x_hat": np.full((n, 6), np.nan), "tail": np.full((n, 2), np.nan),
        "u": np.full((n, 2), np.nan), "v": np.full((n, 2), np.nan), "saturated": np.zeros(n, dtype=np.uint8),
        "ctrl_state": np.full((n + 1, q), np.nan), "diag": np.full((n, len(DIAG)), np.nan),
        "x_sub": np.empty((n, m, 6)),  # read only where the C loop wrote it (holds done, a failed one's start)
    }
    setup = _Setup(
        n=n, law=int(controller.ki is not None), use_governor=int(controller.governor is not None),
        tip=int(plant.variant == "tip"), beat_mean=int(estimator.mode == "beat_mean"),
        beats_per_hold=plant.beats_per_hold(hold), t_beat=plant.t_beat, hold=hold,
        **{name: arr.ctypes.data for name, arr in keep.items()}, err0=err0,
        max_position_error=limits.max_position_error, max_error_growth=limits.max_error_growth,
        max_speed=limits.max_speed, max_yaw_rate=limits.max_yaw_rate, max_eta_sign_changes=limits.max_eta_sign_changes,
    )
    o = _Out(**{name: arr.ctypes.data for name, arr in out.items()})
    n_u = int(_function()(ctypes.byref(setup), ctypes.byref(o)))
    if o.fail == 9:
        raise RuntimeError("generated C returned an error in the C loop")
    last = out["ctrl_state"][n_u]  # the controller object ends with the last recorded state
    if np.all(np.isfinite(last)):
        controller.lam = last[:4].copy()
        if q > 4:
            controller.xi = last[4:6].copy()
    return {**out, "n_u": n_u, "fail": int(o.fail), "fail_update": int(o.fail_update), "fail_sub": int(o.fail_sub),
            "eta_changes": int(o.eta_changes), "m": m, "q": q}

