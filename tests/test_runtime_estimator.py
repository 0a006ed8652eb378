"""Estimator modes on a real resolved-plant segment: the beat mean removes the tail-beat oscillation."""

from __future__ import annotations

import numpy as np
import pytest

from robofish import generated as G
from robofish.runtime.estimator import StateEstimator, resolve_mode
from robofish.runtime.plants import AveragedPlant, ResolvedPlant, trapezoid_mean

TAIL = np.deg2rad([0.0, 30.0])  # alpha_0 = 0: straight swimming, mean yaw rate zero


def _steady_segment(plant, beats=20):
    """(x at the start of the last beat, last beat's Segment) of an open-loop run at TAIL, gliding start."""
    x, t = np.array([0.0, 0.0, 0.0, 0.03, 0.0, 0.0]), 0.0
    for _ in range(beats):
        x_start = x
        seg = plant.advance(x, t, TAIL, None, plant.t_beat)
        x, t = seg.x_end, seg.t_sub[-1]
    return x_start, seg


def test_beat_mean_removes_the_yaw_oscillation_latest_keeps_it():
    _, seg = _steady_segment(ResolvedPlant(G.DEFAULT_PARAMS.copy()))
    # the raw yaw rate swings by tenths of rad/s within the beat and at its end...
    assert np.ptp(seg.x_sub[5]) > 0.5 and abs(seg.x_end[5]) > 0.1
    est = StateEstimator("beat_mean")
    est.reset(np.zeros(6))
    np.testing.assert_array_equal(est.estimate(), np.zeros(6))
    est.update(seg)
    # ...while its beat mean is ~0 (alpha_0 = 0: no mean turning), and the mean surge is the steady one
    assert abs(est.estimate()[5]) < 1e-3 < abs(seg.x_end[5]) / 100
    assert est.estimate()[3] == pytest.approx(0.0397, rel=0.05)  # docs/runtime.md table, alpha_a = 30 deg
    raw = StateEstimator("latest")
    raw.reset(np.zeros(6))
    raw.update(seg)
    np.testing.assert_array_equal(raw.estimate(), seg.x_end)


def test_generated_beat_mean_is_the_python_trapezoid():
    """resolved_beat's x_mean equals plants.trapezoid_mean over x(t0) and its 64 sub-steps (the rule the
    n_sub != 64 path and the averaged plant use), and a 128-step plant gives nearly the same mean."""
    p = G.DEFAULT_PARAMS.copy()
    x0, seg = _steady_segment(ResolvedPlant(p, 64))
    np.testing.assert_allclose(seg.x_mean_last_beat, trapezoid_mean(x0, seg.x_sub), rtol=1e-12, atol=1e-15)
    assert not np.allclose(seg.x_mean_last_beat, seg.x_sub.mean(axis=1), rtol=1e-9, atol=0)  # not a plain mean
    x0_128, seg128 = _steady_segment(ResolvedPlant(p, 128))
    np.testing.assert_allclose(seg128.x_mean_last_beat, trapezoid_mean(x0_128, seg128.x_sub), rtol=1e-12)
    np.testing.assert_allclose(seg128.x_mean_last_beat, seg.x_mean_last_beat, rtol=0, atol=1e-5)


def test_averaged_plant_mean_is_the_trapezoid_over_the_hold():
    p = G.DEFAULT_PARAMS.copy()
    x0 = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    seg = AveragedPlant(p, 8).advance(x0, 0.0, None, np.array([0.2, 0.05]), 0.66)
    np.testing.assert_allclose(seg.x_mean_last_beat, trapezoid_mean(x0, seg.x_sub), rtol=1e-14)
    # the trapezoid includes x(t_k) with weight 1/2: it differs from the plain mean of the sub-steps
    assert not np.allclose(seg.x_mean_last_beat, seg.x_sub.mean(axis=1))


def test_modes():
    assert resolve_mode("auto", "resolved") == "beat_mean"
    assert resolve_mode("auto", "averaged") == "latest"
    with pytest.raises(ValueError, match="unknown estimator"):
        resolve_mode("kalman", "resolved")
    with pytest.raises(RuntimeError, match="reset"):
        StateEstimator().estimate()
