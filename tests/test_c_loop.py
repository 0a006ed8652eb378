"""The closed loop in C (runtime/c_loop.py, generated robofish_sim_loop.c) against the Python loop: bit-identical
series for the built-in backstepping controllers, failures included, and the engine selection."""

from __future__ import annotations

import numpy as np
import pytest

from robofish.runtime import c_loop
from robofish.runtime.backstepping import build_backstepping
from robofish.runtime.estimator import StateEstimator
from robofish.runtime.loop import DivergenceLimits, simulate
from robofish.runtime.plants import make_plant
from robofish.runtime import trajectories as trj
from robofish.runtime.scenario import InitialConditionSpec, random_initial_condition
from robofish import generated as G

pytestmark = pytest.mark.usefixtures("quiet_warnings")
SERIES = ("t", "x", "x_hat", "ref", "tail", "u", "v", "saturated", "ctrl_state", "t_fine", "x_fine", "ref_fine")
AHEAD = InitialConditionSpec(along_min=0.0, along_max=0.6, heading_deg=180)


def _pair(name, options, traj, plant="resolved", estimator="beat_mean", seed=3, spec=InitialConditionSpec(),
          duration=120.0, limits=DivergenceLimits(), t_s=0.66, p_plant=G.DEFAULT_PARAMS):
    tr = trj.make(traj) if isinstance(traj, str) else traj
    x0 = random_initial_condition(tr, seed, spec)
    out = []
    for engine in ("python", "c"):
        ctrl, _ = build_backstepping(name, G.DEFAULT_PARAMS, dict(options))
        out.append(simulate(make_plant(plant, p_plant), ctrl, tr, x0, duration, t_s, StateEstimator(estimator), limits,
                            engine=engine))
    return out


def _assert_identical(a, b):
    assert (a.status, a.fail_time, a.fail_cause) == (b.status, b.fail_time, b.fail_cause)
    for s in SERIES:
        x, y = np.asarray(getattr(a, s)), np.asarray(getattr(b, s))
        assert x.shape == y.shape and x.tobytes() == y.tobytes(), s
    assert a.diagnostics.keys() == b.diagnostics.keys()
    for k in a.diagnostics:
        if k == "step_s":  # wall time of each controller step: measured, so only its shape and validity compare
            x, y = a.diagnostics[k], b.diagnostics[k]
            assert x.shape == y.shape and np.all(np.isfinite(x) == np.isfinite(y)), k
            assert np.all(x[np.isfinite(x)] >= 0) and np.all(y[np.isfinite(y)] >= 0), k
            continue
        assert a.diagnostics[k].tobytes() == b.diagnostics[k].tobytes(), k


@pytest.mark.parametrize("name,options,traj,plant,estimator,spec,t_s", [
    ("backstepping", {}, "circle", "resolved", "beat_mean", InitialConditionSpec(), 0.66),
    ("backstepping", {"governor": True, "ref_at_estimate_time": True}, "line", "resolved", "beat_mean", AHEAD, 0.66),
    ("backstepping_integral", {}, "circle", "resolved", "beat_mean", AHEAD, 0.66),
    ("backstepping_integral", {"governor": False}, "lemniscate", "resolved_tip", "latest",
     InitialConditionSpec(), 0.66),
    ("backstepping_integral", {}, "line", "resolved", "beat_mean", InitialConditionSpec(), 1.33),  # two beats per hold
])
def test_c_loop_is_bit_identical_to_the_python_loop(name, options, traj, plant, estimator, spec, t_s):
    a, b = _pair(name, options, traj, plant, estimator, spec=spec, t_s=t_s)
    assert a.t.size > 20  # (the raw "latest" sample on the resolved plant may end in a divergence: still identical)
    _assert_identical(a, b)


def test_c_loop_plant_mismatch_is_bit_identical():
    """The plant's own parameters (Scenario.plant_params) reach the C loop's plant, the controller's its law."""
    a, b = _pair("backstepping_integral", {}, "circle", p_plant=G.make_params(K_f=0.56, C_D=1.2))
    ref, _ = _pair("backstepping_integral", {}, "circle")
    assert a.ok and not np.array_equal(a.x, ref.x)
    _assert_identical(a, b)


@pytest.mark.parametrize("limits,expect", [
    (DivergenceLimits(max_position_error=0.1), "position error >"),
    (DivergenceLimits(max_error_growth=0.01), "grew by more than"),
    (DivergenceLimits(max_speed=0.01), "speed >"),
    (DivergenceLimits(max_yaw_rate=0.05), "|omega_z| >"),
    (DivergenceLimits(max_eta_sign_changes=0), "eta (eq. 43) changed sign"),
])
def test_c_loop_fails_like_the_python_loop(limits, expect):
    spec = AHEAD if "eta" in expect else InitialConditionSpec()
    a, b = _pair("backstepping", {}, "line", seed=5, spec=spec, limits=limits)
    assert a.status == "failed" and expect in a.fail_cause
    _assert_identical(a, b)


def test_engine_selection():
    ctrl, _ = build_backstepping("backstepping", G.DEFAULT_PARAMS, {})
    assert c_loop.eligible(make_plant("resolved", G.DEFAULT_PARAMS), ctrl, StateEstimator("beat_mean"))
    assert not c_loop.eligible(make_plant("averaged", G.DEFAULT_PARAMS), ctrl, StateEstimator("latest"))
    with pytest.raises(ValueError, match="engine='c'"):
        simulate(make_plant("averaged", G.DEFAULT_PARAMS), ctrl, trj.line(), np.zeros(6), 5.0, engine="c")
    with pytest.raises(ValueError, match="engine must be"):
        simulate(make_plant("resolved", G.DEFAULT_PARAMS), ctrl, trj.line(), np.zeros(6), 5.0, engine="fortran")


@pytest.mark.parametrize("perturbation,estimator", [
    ({"position_noise": 0.002}, "beat_mean"),  # a sensed estimator with mode "beat_mean"
    ({}, "ekf"),
    ({"current_speed": 0.01}, "beat_mean"),  # the plant in a current (a ResolvedPlant subclass)
    ({"alpha_a_max_deg": 20.0}, "beat_mean"),  # the actuator wrapper
])
def test_perturbed_runs_take_the_python_loop(perturbation, estimator):
    """The C loop runs only the unperturbed plant and the paper's estimator; anything else stays in Python."""
    from robofish.runtime.scenario import Scenario

    plant, ctrl, _traj, _x0, est, _cfg = Scenario(trajectory="line", duration=4.0, perturbation=perturbation,
                                                  estimator=estimator).build()
    assert not c_loop.eligible(plant, ctrl, est)
    plant, ctrl, _traj, _x0, est, _cfg = Scenario(trajectory="line", duration=4.0).build()
    assert c_loop.eligible(plant, ctrl, est)
