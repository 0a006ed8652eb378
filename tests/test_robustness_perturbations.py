"""Perturbations of the loop (runtime/perturbations.py, sensing.py, ekf.py): each does what it says, and none
changes anything when it is off."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robofish import generated as G
from robofish.runtime import trajectories as T
from robofish.runtime.control import ControlOutput
from robofish.runtime.ekf import EKFEstimator
from robofish.runtime.estimator import StateEstimator
from robofish.runtime.loop import simulate
from robofish.runtime.perturbations import (ActuatedPlant, CurrentResolvedPlant, UniformCurrent, mismatch_params)
from robofish.runtime.plants import AveragedPlant, ResolvedPlant
from robofish.runtime.scenario import Scenario
from robofish.runtime.sensing import PoseSensor, SensedEstimator

P = np.array(G.DEFAULT_PARAMS)
# the paper's gains (erratum 6)
pytestmark = pytest.mark.filterwarnings("ignore::robofish.generated.GainConditionWarning")


class FixedTail:
    """Open-loop controller: tail[k] of a schedule (so that plant runs do not depend on the estimate)."""

    name = "fixed"

    def __init__(self, tails):
        self.tails, self.k, self.seen = tails, 0, []

    def reset(self):
        self.k, self.seen = 0, []

    def internal_state(self):
        return np.zeros(1)

    def step(self, t, x_hat, ref, dt):
        self.seen.append(np.array(x_hat))
        tail = np.array(self.tails[min(self.k, len(self.tails) - 1)], dtype=float)
        self.k += 1
        u = G.tail_map(tail).u
        return ControlOutput(tail=tail, u=u, v=u, saturated=False)


X0 = np.array([0.0, 0.0, 0.0, 0.02, 0.0, 0.0])
TAILS = [(0.1 * math.sin(0.3 * k), 0.45) for k in range(60)]


def _run(plant, est, tails=TAILS, duration=30.0):
    ctrl = FixedTail(tails)
    res = simulate(plant, ctrl, T.line(), X0, duration, 0.66, est)
    return res, np.array(ctrl.seen)


def test_perturbation_off_changes_nothing():
    sc = Scenario(trajectory="circle", controller="backstepping", duration=40, seed=3)
    a, b = sc.run(), Scenario(**{**sc.__dict__, "perturbation": {}}).run()
    assert np.array_equal(a.x, b.x) and b.config["perturbation_used"]["position_noise"] == 0
    # the sensed beat mean without noise, at every sub-step and true velocities, is the paper's beat mean
    ref, seen_ref = _run(ResolvedPlant(P), StateEstimator("beat_mean"))
    sensed = SensedEstimator("beat_mean", PoseSensor(0.0, 0.0, 0, np.random.default_rng(0)))
    got, seen = _run(ResolvedPlant(P), sensed)
    assert np.allclose(seen, seen_ref, rtol=0, atol=1e-12)


def test_noise_has_the_stated_spread_and_is_seeded():
    rng = np.random.default_rng(1)
    s = PoseSensor(0.003, math.radians(2.0), 8, rng)
    z = s.noisy(np.zeros((3, 20000)))
    assert np.std(z[0]) == pytest.approx(0.003, rel=0.03) and np.std(z[2]) == pytest.approx(math.radians(2), rel=0.03)
    run = lambda seed: Scenario(trajectory="line", controller="backstepping", duration=20, seed=seed,  # noqa: E731
                                perturbation={"position_noise": 0.003, "samples_per_hold": 8}).run()
    a, b, c = run(4), run(4), run(5)
    assert np.array_equal(a.x_hat, b.x_hat) and not np.array_equal(a.x_hat, c.x_hat)
    # the beat mean of 8 noisy samples: error ~ 3 mm / sqrt(8) about the noiseless estimate
    quiet = Scenario(trajectory="line", controller="backstepping", duration=20, seed=4,
                     perturbation={"samples_per_hold": 8}).run()
    assert np.max(np.abs(a.x_hat[:2, :5] - quiet.x_hat[:2, :5])) < 5 * 0.003 / math.sqrt(8)
    assert np.max(np.abs(a.x_hat[:2, :5] - quiet.x_hat[:2, :5])) > 0


def test_delays_shift_by_one_hold():
    _, seen = _run(ResolvedPlant(P), StateEstimator("beat_mean"))
    delayed = SensedEstimator("beat_mean", PoseSensor(0.0, 0.0, 0, np.random.default_rng(0)), delay=1)
    _, seen_d = _run(ResolvedPlant(P), delayed)
    assert np.array_equal(seen_d[0], X0) and np.allclose(seen_d[2:], seen[1:-1], rtol=0, atol=1e-12)
    # actuation: the first hold is a straight tail, then the commands one hold late, clipped to the real limits
    plant = ActuatedPlant(ResolvedPlant(P), math.radians(20.0), math.radians(5.0), delay=1)
    res, _ = _run(plant, StateEstimator("beat_mean"), duration=10.0)
    free = ResolvedPlant(P)
    x = X0.copy()
    for k, tail in enumerate([(0.0, 0.0)] + TAILS[:14]):
        real = np.array([np.clip(tail[0], -math.radians(5), math.radians(5)), min(tail[1], math.radians(20))])
        x = free.advance(x, k * free.t_beat, real, G.tail_map(real).u, free.t_beat).x_end
        assert np.allclose(res.x[:, k + 1], x, rtol=0, atol=1e-14)


def test_current_shifts_the_open_loop_path_by_its_integral():
    cur = UniformCurrent(0.015, math.radians(30.0))
    a, _ = _run(ResolvedPlant(P), StateEstimator("beat_mean"))
    b, _ = _run(CurrentResolvedPlant(P, cur), StateEstimator("beat_mean"))
    shift = cur.velocity(0.0)[:, None] * a.t[None, :]
    assert np.allclose(b.x[:2] - a.x[:2], shift, rtol=0, atol=1e-12)
    assert np.array_equal(a.x[2:], b.x[2:])
    turning = UniformCurrent(0.02, 0.0, period=40.0)  # w(t) turns: the shift is its integral
    c, _ = _run(CurrentResolvedPlant(P, turning), StateEstimator("beat_mean"))
    th = 2 * math.pi * c.t / 40.0
    integral = 0.02 * 40.0 / (2 * math.pi) * np.array([np.sin(th), 1 - np.cos(th)])
    chord = (2 * math.pi * (2 * math.pi / P[-1]) / 40.0) ** 2 / 8  # linear interpolation per beat: chord vs arc
    assert np.allclose(c.x[:2] - a.x[:2], integral, rtol=0, atol=chord * 0.02 * c.t[-1])
    assert not np.allclose(c.x[:2] - a.x[:2], integral, rtol=0, atol=chord * 0.02 * c.t[-1] / 4)


def test_differentiated_velocities_follow_the_true_ones():
    est = SensedEstimator("beat_mean", PoseSensor(0.0, 0.0, 0, np.random.default_rng(0)), velocity="differentiated")
    res, seen = _run(ResolvedPlant(P), est, tails=[(0.0, 0.45)] * 60, duration=60.0)  # straight swim, steady
    true = res.x_hat  # the estimator's own record equals seen; compare with the beat-mean velocities
    _, ref = _run(ResolvedPlant(P), StateEstimator("beat_mean"), tails=[(0.0, 0.45)] * 60, duration=60.0)
    assert np.allclose(seen[40:, 3], ref[40:, 3], rtol=0.02)  # surge within 2 % once steady
    assert np.all(np.abs(seen[40:, 4:]) < 1e-3)
    assert true.shape[1] == seen.shape[0]


def test_ekf_tracks_the_averaged_plant_from_noisy_poses():
    est = EKFEstimator(P, PoseSensor(0.002, math.radians(2.0), 8, np.random.default_rng(2)))
    res, seen = _run(AveragedPlant(P), est, duration=60.0)
    err = seen[10:] - res.x[:, 10:seen.shape[0]].T
    assert np.sqrt(np.mean(err[:, :2] ** 2)) < 0.002  # better than one raw measurement
    assert np.sqrt(np.mean(err[:, 3] ** 2)) < 0.003  # surge from poses only (m/s)
    assert 0.5 < np.mean(est.nis[100:]) < 6  # innovations consistent with the stated noise (chi^2, 3 dof)


def test_mismatch_and_settings_checks():
    params, plant = mismatch_params({"C_D": 0.2, "K_m": -0.1, "m_ax": 0.3})
    assert plant["C_D"] == pytest.approx(0.97 * 1.2) and plant["m_ax"] == pytest.approx(-0.217 * 1.3)
    assert params == {"K_m": pytest.approx(0.45 / 0.9)}  # the resolved plant has no K_m: the controller's is off
    assert mismatch_params({"K_m": -0.1}, "averaged")[1] == {"K_m": pytest.approx(0.405)}
    for bad, match in (({"position_noise": -1.0}, "position_noise must be >= 0"),
                       ({"velocity": "gps"}, "velocity must be"),
                       ({"sensor_delay": 1.5}, "sensor_delay must be an integer"), ({"current_speed": 5.0}, "<= 1 m/s"),
                       ({"wind": 1.0}, "unknown perturbation key")):
        with pytest.raises(ValueError, match=match):
            Scenario(perturbation=bad).build()
    with pytest.raises(ValueError, match="current is modelled on the resolved plant"):
        Scenario(plant="averaged", perturbation={"current_speed": 0.01}).build()
    with pytest.raises(ValueError, match="mismatch of C_D"):
        mismatch_params({"C_D": math.nan})
