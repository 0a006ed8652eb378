"""Estimator modes: what the controller sees from one hold period."""

from __future__ import annotations

import numpy as np
import pytest

from robofish.runtime.estimator import StateEstimator, resolve_mode
from robofish.runtime.plants import Segment


def _seg():
    t = np.linspace(0, 2 * np.pi, 65)[1:]
    xs = np.vstack([0.01 * t, np.sin(t), 0.1 + 0 * t, 0.02 + 0.01 * np.cos(t), 0 * t, 0.3 * np.sin(t)])
    return Segment(xs[:, -1].copy(), t, xs, xs.mean(axis=1))


def test_beat_mean_and_latest():
    seg = _seg()
    est = StateEstimator("beat_mean")
    est.reset(np.zeros(6))
    np.testing.assert_array_equal(est.estimate(), np.zeros(6))
    est.update(seg)
    np.testing.assert_allclose(est.estimate(), seg.x_mean_last_beat)
    assert abs(est.estimate()[5]) < 1e-12  # yaw-rate oscillation averaged out, not aliased
    raw = StateEstimator("latest")
    raw.reset(np.zeros(6))
    raw.update(seg)
    np.testing.assert_array_equal(raw.estimate(), seg.x_end)


def test_modes():
    assert resolve_mode("auto", "resolved") == "beat_mean"
    assert resolve_mode("auto", "averaged") == "latest"
    with pytest.raises(ValueError, match="unknown estimator"):
        resolve_mode("kalman", "resolved")
    with pytest.raises(RuntimeError, match="reset"):
        StateEstimator().estimate()
