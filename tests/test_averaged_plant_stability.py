"""The averaged plant stays finite and accurate from every start inside the accepted limits (|V| <= 2 m/s,
|omega_z| <= 30 rad/s, DivergenceLimits): sub-stepping from the stability bound h * rho <= 1. Before, the
fixed 8 RK4 steps per 0.66 s hold went to NaN within 3.3 s from V_cy = 0.5 m/s or omega_z = 25 rad/s."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import robofish.generated as G
from robofish.runtime.loop import DivergenceLimits
from robofish.runtime.plants import AveragedPlant
from robofish.runtime.scenario import Scenario

LIM = DivergenceLimits()
NO_ETA_BOUND = DivergenceLimits(max_eta_sign_changes=10**9)
HOLD = 0.66
U_CASES = (np.zeros(2), np.array([0.8, 0.0]), np.array([0.3, 0.12]), np.array([0.3, -0.12]))


def box_grid(n_v: int, n_w: int) -> list[np.ndarray]:
    """Starts on a grid over the accepted box: V_cx, V_cy in [-2, 2] with |V| <= 2, omega_z in [-30, 30]."""
    v = np.linspace(-LIM.max_speed, LIM.max_speed, n_v)
    w = np.linspace(-LIM.max_yaw_rate, LIM.max_yaw_rate, n_w)
    return [np.array([0.1, -0.05, 0.3, a, b, c]) for a, b, c in itertools.product(v, v, w)
            if np.hypot(a, b) <= LIM.max_speed]


def _reference(x: np.ndarray, u: np.ndarray, holds: int, n: int = 512) -> np.ndarray:
    rk4 = G.averaged_rk4.fast
    for _ in range(holds * n):
        (x,) = rk4(x, u, G.DEFAULT_PARAMS, HOLD / n)
        x = x.copy()
    return x


def test_every_start_in_the_accepted_box_stays_finite_and_accurate():
    plant = AveragedPlant(G.DEFAULT_PARAMS)
    grid = box_grid(9, 7)
    assert len(grid) > 300
    worst, checked = 0.0, 0
    for j, (x0, u) in enumerate(itertools.product(grid, U_CASES)):
        x = x0
        for k in range(5):  # 3.3 s
            seg = plant.advance(x, k * HOLD, np.zeros(2), u, HOLD)
            assert np.all(np.isfinite(seg.x_sub)), (x0, u, k)
            x = seg.x_end
        if j % 11 == 0:  # accuracy against 512 steps per hold on a spread subset
            worst = max(worst, float(np.max(np.abs(x - _reference(x0.copy(), u, 5)))))
            checked += 1
    assert checked > 100
    assert worst < 5e-3, worst


@pytest.mark.parametrize("x0", [[0, 0, 0, 0, 0.5, 0], [0, 0, 0, 0, 1.0, 0], [0, 0, 0, 0.5, 0.5, 0],
                                [0, 0, 0, -1.5, 0.5, 0], [0, 0, 0, 0, 0, 25]])
def test_issue_starts_run_ok_in_the_closed_loop(x0, quiet_warnings):
    # these violent starts make eta change sign 3-5 times (measured offline): the eta bound is not under test
    r = Scenario(plant="averaged", x0=x0, duration=10.0).run(divergence=NO_ETA_BOUND)
    assert r.ok, r.fail_cause
    assert np.all(np.isfinite(r.x_fine))


def test_closed_loop_grid_over_the_box(quiet_warnings):
    """Backstepping on the averaged plant from a coarse grid of the box: no run goes non-finite or is refused
    by the plant (starts on the box's edge may leave it: that is the speed limit, reported as diverged)."""
    causes = {}
    for x0 in box_grid(5, 5):
        r = Scenario(plant="averaged", x0=list(x0), duration=3.3).run(divergence=NO_ETA_BOUND)
        causes[r.fail_cause] = causes.get(r.fail_cause, 0) + 1
    assert set(causes) <= {None, f"diverged: speed > {LIM.max_speed} m/s"}, causes
    assert causes[None] > 50, causes


def test_study_speeds_keep_the_default_step():
    """At the study's speeds the bound asks for fewer than 8 steps: the default runs are unchanged."""
    plant = AveragedPlant(G.DEFAULT_PARAMS)
    assert plant.steps_for(np.array([0, 0, 0, 0.02, 0.001, 0.05]), np.array([0.2, 0.01]), HOLD) == 8
    assert plant.steps_for(np.array([0, 0, 0, 0, 2.0, 0]), np.zeros(2), HOLD) > 100
