"""The resolved plant's two generated variants: with (default) and without the tail added-mass term."""

from __future__ import annotations

import numpy as np
import pytest

from robofish.generated import DEFAULT_PARAMS
from robofish.runtime.plants import make_plant


def _mean_surge(name: str, tail: np.ndarray, beats: int = 90) -> float:
    plant = make_plant(name, DEFAULT_PARAMS)
    x, t, means = np.zeros(6), 0.0, []
    for _ in range(beats):
        seg = plant.advance(x, t, tail, np.zeros(2), plant.hold_period(0.66))
        x, t = seg.x_end, t + plant.hold_period(0.66)
        means.append(seg.x_mean_last_beat[3])
    return float(np.mean(means[-20:]))


def test_tip_variant_is_faster_than_added_mass_variant():
    """docs/model.md §6: at alpha_a = 30 deg the tip-only model swims ~0.052 m/s, with added mass ~0.040 m/s."""
    tail = np.array([0.0, np.deg2rad(30)])
    v_am, v_tip = _mean_surge("resolved", tail), _mean_surge("resolved_tip", tail)
    assert v_am == pytest.approx(0.0397, rel=0.03)
    assert v_tip == pytest.approx(0.0515, rel=0.03)


def test_unknown_plant_rejected():
    with pytest.raises(ValueError, match="resolved_tip"):
        make_plant("original", DEFAULT_PARAMS)
