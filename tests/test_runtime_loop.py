"""Sampled-data loop and plants: step-halving convergence, resolved-vs-averaged consistency, failures."""

from __future__ import annotations


import numpy as np
import pytest

from robofish import generated as G
from robofish.runtime import trajectories as T
from robofish.runtime.control import ControlOutput
from robofish.runtime.estimator import StateEstimator
from robofish.runtime.loop import DivergenceLimits, simulate
from robofish.runtime.plants import AveragedPlant, ResolvedPlant, Segment
from robofish.runtime.scenario import Scenario

POS_BOUND = 1e-5  # m: halving the integration step changes positions by less than this (stated in docs)


pytestmark = pytest.mark.usefixtures("quiet_warnings")  # the paper's K_2 violates a gain condition


def _open_loop(plant, tail, u, beats):
    x, t = np.zeros(6), 0.0
    for _ in range(beats):
        seg = plant.advance(x, t, tail, u, plant.hold_period(0.66))
        x, t = seg.x_end, seg.t_sub[-1]
    return x, seg


def test_resolved_step_halving_open_loop():
    p = G.DEFAULT_PARAMS.copy()
    tail = np.deg2rad([15.0, 25.0])
    x64, _ = _open_loop(ResolvedPlant(p, 64), tail, None, 45)  # 30 s
    x128, _ = _open_loop(ResolvedPlant(p, 128), tail, None, 45)
    assert np.max(np.abs(x64[:2] - x128[:2])) < POS_BOUND
    assert abs(x64[2] - x128[2]) < POS_BOUND
    x16, _ = _open_loop(ResolvedPlant(p, 16), tail, None, 45)  # a coarse step is visibly worse
    assert np.max(np.abs(x16[:2] - x128[:2])) > 10 * np.max(np.abs(x64[:2] - x128[:2]))


def test_averaged_step_halving_open_loop():
    p = G.DEFAULT_PARAMS.copy()
    u = np.array([0.2, 0.05])
    x8, _ = _open_loop(AveragedPlant(p, 8), None, u, 45)
    x16, _ = _open_loop(AveragedPlant(p, 16), None, u, 45)
    assert np.max(np.abs(x8[:3] - x16[:3])) < POS_BOUND


def test_closed_loop_step_halving():
    a = Scenario(trajectory="circle", duration=40, seed=3, n_sub=64).run()
    b = Scenario(trajectory="circle", duration=40, seed=3, n_sub=128).run()
    assert a.ok and b.ok
    assert np.max(np.abs(a.x[:2] - b.x[:2])) < POS_BOUND


@pytest.mark.parametrize("tail_deg", [(0.0, 30.0), (20.0, 25.0), (-30.0, 30.0)])
def test_resolved_beat_mean_velocity_close_to_averaged(tail_deg):
    """Open loop, same tail: the resolved model's beat-mean surge within 10 % of the averaged model's and the
    yaw rate of the same sign within 45 % (K_m is affine in alpha_0; docs/runtime.md)."""
    p = G.DEFAULT_PARAMS.copy()
    tail = np.deg2rad(tail_deg)
    u = G.tail_map(tail).u
    _, seg = _open_loop(ResolvedPlant(p), tail, None, 45)
    xa, _ = _open_loop(AveragedPlant(p), None, u, 45)
    xm = seg.x_mean_last_beat
    assert xm[3] == pytest.approx(xa[3], rel=0.10)
    if tail_deg[0] != 0:
        assert np.sign(xm[5]) == np.sign(xa[5])
        assert xm[5] == pytest.approx(xa[5], rel=0.45)


@pytest.mark.parametrize("trajectory, bound", [("line", 0.01), ("circle", 0.05)])
def test_backstepping_tracks_on_both_plants(trajectory, bound):
    for plant in ("averaged", "resolved"):
        r = Scenario(trajectory=trajectory, plant=plant, duration=90, seed=5).run()
        assert r.ok, r.fail_cause
        assert r.metrics()["final_error"] < bound, (plant, r.metrics())


def test_raw_samples_alias_on_resolved_plant():
    """The estimator matters (docs/model.md §8): raw samples track far worse than beat means."""
    good = Scenario(trajectory="line", duration=90, seed=1, estimator="beat_mean").run()
    raw = Scenario(trajectory="line", duration=90, seed=1, estimator="latest").run()
    assert good.metrics()["final_error"] < 0.01
    assert not raw.ok or raw.metrics()["final_error"] > 5 * good.metrics()["final_error"]


# ---- stand-ins (no generated code): failure handling --------------------------------------------------
class _Hold:
    name = "hold"

    def __init__(self, fail=None):
        self.fail = fail
        self.state = np.zeros(1)

    def reset(self):
        pass

    def internal_state(self):
        return self.state.copy()

    def step(self, t, x_hat, ref, dt):
        if self.fail == "raise" and t > 3:
            raise ValueError("eta crossed zero")
        if self.fail == "runtime" and t > 3:
            raise RuntimeError("controller_step: generated C returned an error")
        if self.fail == "nan" and t > 3:
            return ControlOutput(np.array([np.nan, 0.1]), np.zeros(2), np.zeros(2), False)
        if self.fail == "nan_v" and t > 3:  # finite (clamped) command from a NaN nominal input
            return ControlOutput(np.array([0.0, 0.3]), np.array([0.2, 0.0]), np.array([np.nan, 0.0]), False)
        if self.fail == "nan_state" and t > 3:
            self.state = np.array([np.nan])
        return ControlOutput(np.array([0.0, 0.3]), np.array([0.2, 0.0]), np.array([0.2, 0.0]), False)


class _Kinematic:
    """x' = (u1/10, 0, 0, ...) with a NaN injected from t_nan on."""

    name = "stand-in"

    def __init__(self, t_nan=None, n=8):
        self.t_nan, self.n = t_nan, n

    def hold_period(self, t_s):
        return t_s

    def advance(self, x, t, tail, u, period):
        ts = t + period * np.arange(1, self.n + 1) / self.n
        xs = np.repeat(x[:, None], self.n, axis=1)
        xs[0] += 0.02 * (ts - t)
        xs[3] = 0.02
        if self.t_nan is not None:
            xs[:, ts >= self.t_nan] = np.nan
        return Segment(xs[:, -1].copy(), ts, xs, xs.mean(axis=1))


def _only_valid_samples(r):
    assert np.all(np.isfinite(r.x)) and np.all(np.isfinite(r.ref)) and np.all(np.isfinite(r.x_fine))
    assert r.t.size == r.x.shape[1] == r.ref.shape[1]
    assert r.t_fine.size == r.x_fine.shape[1] == r.ref_fine.shape[1]
    assert r.t[-1] <= r.fail_time and r.t_fine[-1] <= r.fail_time
    assert np.all(np.diff(r.t) > 0) and np.all(np.diff(r.t_fine) > 0)


def test_non_finite_state_stops_trial_with_time_and_cause():
    r = simulate(_Kinematic(t_nan=5.1), _Hold(), T.line(), np.zeros(6), 20.0, 0.5, StateEstimator("latest"))
    assert r.status == "failed"
    assert r.fail_cause == "non-finite state"
    assert r.fail_time == pytest.approx(5.125)  # first sub-step at or after 5.1 s (h = 0.0625 s)
    _only_valid_samples(r)
    assert r.t[-1] < r.fail_time and r.t_fine[-1] < r.fail_time  # failed inside the hold
    # the last column is the last valid sub-step inside the failing hold, not a NaN column at t_k + hold
    assert r.t[-1] == pytest.approx(5.0625) and r.t_fine[-1] == pytest.approx(5.0625)
    np.testing.assert_allclose(r.x[:, -1], r.x_fine[:, -1])
    assert r.tail.shape[1] == r.x.shape[1] - 1  # the commands, ten full holds and the failing one
    assert np.isnan(r.metrics()["final_error"])


def test_failure_at_the_first_sub_step_keeps_the_update_time_state():
    r = simulate(_Kinematic(t_nan=5.01), _Hold(), T.line(), np.zeros(6), 20.0, 0.5, StateEstimator("latest"))
    assert r.fail_cause == "non-finite state" and r.fail_time == pytest.approx(5.0 + 0.0625)
    _only_valid_samples(r)
    assert r.t[-1] == pytest.approx(5.0) and r.t_fine[-1] == pytest.approx(5.0)
    assert r.tail.shape[1] == r.x.shape[1]  # the command of the failing hold is kept


def test_divergence_and_controller_errors_are_reported():
    r = simulate(_Kinematic(), _Hold(), T.line(speed=0.05), np.array([0.0, 0.2, 0, 0, 0, 0]), 20.0, 0.5,
                 limits=DivergenceLimits(max_position_error=0.25))
    assert r.status == "failed" and r.fail_cause.startswith("diverged: position error")
    r = simulate(_Kinematic(), _Hold("raise"), T.line(), np.zeros(6), 20.0, 0.5)
    assert r.status == "failed" and "eta crossed zero" in r.fail_cause and r.fail_time == pytest.approx(3.5)
    r = simulate(_Kinematic(), _Hold("nan"), T.line(), np.zeros(6), 20.0, 0.5)
    assert r.fail_cause == "non-finite control command"
    r = simulate(_Kinematic(), _Hold("runtime"), T.line(), np.zeros(6), 20.0, 0.5)
    assert r.status == "failed" and "generated C returned an error" in r.fail_cause
    assert r.fail_time == pytest.approx(3.5)
    ok = simulate(_Kinematic(), _Hold(), T.line(), np.zeros(6), 20.0, 0.5)
    assert ok.ok and ok.t[-1] == pytest.approx(20.0) and ok.tail.shape == (2, 40)


class _RaisingPlant(_Kinematic):
    """The stand-in plant raising ``exc`` in the hold that starts after ``t_raise``."""

    def __init__(self, t_raise, exc):
        super().__init__()
        self.t_raise, self.exc = t_raise, exc

    def advance(self, x, t, tail, u, period):
        if t > self.t_raise:
            raise self.exc
        return super().advance(x, t, tail, u, period)


@pytest.mark.parametrize("exc", [ValueError("bad tail"), FloatingPointError("overflow"), RuntimeError("work")])
def test_errors_raised_by_the_controller_or_the_plant_name_their_source(exc):
    """A trial error (ValueError, ArithmeticError, RuntimeError) stops the trial at the update time, its cause
    "<source> error: <message>"; the samples up to that update are kept."""
    r = simulate(_RaisingPlant(2.2, exc), _Hold(), T.line(), np.zeros(6), 20.0, 0.5)
    assert (r.status, r.fail_cause, r.fail_time) == ("failed", f"plant error: {exc}", 2.5)
    assert r.t[-1] == 2.5 and r.tail.shape[1] == 5  # the holds before the failing one
    _only_valid_samples(r)
    r = simulate(_Kinematic(), _Hold("raise"), T.line(), np.zeros(6), 20.0, 0.5)
    assert (r.fail_cause, r.fail_time) == ("controller error: eta crossed zero", 3.5)
    with pytest.raises(KeyError):  # anything else is a bug, not a failed trial: it propagates
        simulate(_RaisingPlant(2.2, KeyError("bug")), _Hold(), T.line(), np.zeros(6), 20.0, 0.5)


def test_loop_rejects_bad_arguments():
    with pytest.raises(ValueError, match="x0"):
        simulate(_Kinematic(), _Hold(), T.line(), np.zeros(5), 10.0)
    with pytest.raises(ValueError, match="duration"):
        simulate(_Kinematic(), _Hold(), T.line(), np.zeros(6), -1.0)
    with pytest.raises(ValueError, match="t_s"):
        simulate(_Kinematic(), _Hold(), T.line(), np.zeros(6), 10.0, t_s=0.0)


@pytest.mark.parametrize("fail", ["nan_v", "nan_state"])
def test_nan_nominal_input_or_controller_state_fails(fail):
    """The generated inversion clamps a NaN v into a finite tail: the loop must still stop the trial."""
    r = simulate(_Kinematic(), _Hold(fail), T.line(), np.zeros(6), 20.0, 0.5)
    assert r.status == "failed"
    assert r.fail_cause == "non-finite nominal input / controller state"
    assert r.fail_time == pytest.approx(3.5)
    assert np.all(np.isfinite(r.v)) and np.all(np.isfinite(r.ctrl_state))


def test_generated_inversion_clamps_nan_v_to_a_finite_tail():
    """Why the check above is needed: tail_inverse.fast(NaN v) returns finite numbers."""
    tail, u, _ = G.tail_inverse.fast(np.array([np.nan, 0.0]), np.array([0.66, -0.87, 0.87, 0.52]))
    assert np.all(np.isfinite(tail)) and np.all(np.isfinite(u))


def _raising_line(t_bad):
    def fn(t):
        if t > t_bad:
            raise RuntimeError("reference lookup failed")
        return [[0.02 * t, 0.02, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]]

    return T.from_callable(fn, name="raising")


def test_trajectory_raising_inside_the_run_fails_that_trial_with_time_and_cause():
    r = simulate(_Kinematic(), _Hold(), _raising_line(4.2), np.zeros(6), 20.0, 0.5)
    assert r.status == "failed" and "reference lookup failed" in r.fail_cause
    assert r.fail_cause.startswith("trajectory error")
    assert r.fail_time == pytest.approx(4.0)  # the hold [4.0, 4.5) needs P_r past 4.2 s
    _only_valid_samples(r)


# ---- divergence bounds that do not depend on the duration; refused runs -------------------------------
def test_error_growing_past_the_bound_is_diverged_before_the_absolute_limit():
    """The stand-in fish swims at 0.02 m/s behind a 0.05 m/s reference: the error grows 3 cm/s and passes
    its initial value + 1 m at t = 33.3 s, far below the 5 m limit (before: "ok" at 50 s with 1.5 m)."""
    r = simulate(_Kinematic(), _Hold(), T.line(speed=0.05), np.zeros(6), 50.0, 0.5)
    assert r.status == "failed" and r.fail_cause.startswith("diverged: position error grew by more than 1.0 m")
    assert r.fail_time == pytest.approx(1.0 / 0.03, abs=0.1)
    assert simulate(_Kinematic(), _Hold(), T.line(speed=0.05), np.zeros(6), 50.0, 0.5,
                    limits=DivergenceLimits(max_error_growth=2.0)).ok


def test_start_ahead_running_away_is_reported_diverged(quiet_warnings):
    """A start 0.9 m ahead of the line reference facing away whose error grows to 2.4 m at 150 s (was "ok")."""
    sc = Scenario(trajectory="line", duration=150, seed=25,
                  initial={"along_min": 0.5, "along_max": 2.0, "lateral": 0.5, "heading_deg": 180})
    r = sc.run()
    assert r.status == "failed" and "grew by more than 1.0 m" in r.fail_cause, (r.status, r.fail_cause)
    e = r.position_error()
    assert e.max() - e[0] <= 1.0 + 1e-9 and r.fail_time < 150


class _EtaController(_Hold):
    """Reports a scripted eta (eq. 43) in info, as the backstepping controllers do."""

    def __init__(self, etas):
        super().__init__()
        self.etas = list(etas)
        self.k = 0

    def step(self, t, x_hat, ref, dt):
        out = super().step(t, x_hat, ref, dt)
        eta = self.etas[min(self.k, len(self.etas) - 1)]
        self.k += 1
        return ControlOutput(out.tail, out.u, out.v, out.saturated, {"eta": eta})


@pytest.mark.parametrize("etas, changes", [([1.0, -1.0, 1.0, -1.0, 1.0], 3), ([2, 0.0, -1, 0.0, 1, 0.0, -1], 3)])
def test_eta_changing_sign_repeatedly_is_diverged(etas, changes):
    r = simulate(_Kinematic(), _EtaController(etas), T.line(), np.zeros(6), 20.0, 0.5)
    assert r.status == "failed"
    assert r.fail_cause.startswith(f"diverged: eta (eq. 43) changed sign {changes} times (more than 2)")
    assert r.fail_time == pytest.approx(0.5 * (len(etas) - 2 if 0.0 not in etas else 6))


@pytest.mark.parametrize("etas",
                         [[1.0], [1.0, -1.0], [1.0, -1.0, -2.0, 1.0, 3.0], [float("nan"), 1.0, float("nan"), -1.0]])
def test_eta_crossing_at_most_twice_or_absent_is_not_diverged(etas):
    assert simulate(_Kinematic(), _EtaController(etas), T.line(), np.zeros(6), 20.0, 0.5).ok
    assert simulate(_Kinematic(), _Hold(), T.line(), np.zeros(6), 20.0, 0.5).ok  # no eta reported


def test_runs_over_the_budget_are_refused_up_front_with_the_estimate(quiet_warnings):
    from robofish.runtime.loop import RunBudget

    with pytest.raises(ValueError, match=r"run refused: it needs ~.* GiB \(limit 2 GiB\).*t_s = 1e-09 s"):
        Scenario(plant="averaged", t_s=1e-9, duration=150).run()  # was a MemoryError (37 GiB)
    with pytest.raises(ValueError, match=r"run refused: it needs .* GiB .*duration 1e\+12 s"):
        Scenario(duration=1e12).run()
    with pytest.raises(ValueError, match=r"run refused: .*1.53e\+10 plant steps.*omega_a = 1e\+07 rad/s"):
        Scenario(params={"omega_a": 1e7}, duration=150).run()  # was > 120 s at 3.3 GB
    with pytest.raises(ValueError, match=r"needs 1.53e\+09 plant RK4 steps \(limit 5e\+08\), at least 229 s"):
        Scenario(params={"omega_a": 1e5}, duration=1500).run()
    with pytest.raises(ValueError, match="run refused"):
        simulate(_Kinematic(), _Hold(), T.line(), np.zeros(6), 20.0, 0.5, budget=RunBudget(max_steps=10))
    assert simulate(_Kinematic(), _Hold(), T.line(), np.zeros(6), 20.0, 0.5, budget=RunBudget(max_steps=40)).ok
