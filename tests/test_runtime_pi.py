"""PI baseline: error signs, anti-windup (conditional integration + clamp), validation.

Most tests use a stand-in inversion; the last anti-windup test uses the generated tail_inverse."""

from __future__ import annotations

import numpy as np
import pytest

from robofish.runtime.actuation import TailCommand, TailLimits
from robofish.runtime.pi_controller import PIController, PIGains


def _clip_inverse(v, cfg):
    """Stand-in inversion: clip u1 to [-0.3, 0.3] and u2 to [-0.1, 0.1]."""
    u = np.array([np.clip(v[0], -0.3, 0.3), np.clip(v[1], -0.1, 0.1)])
    return TailCommand(np.array([0.0, 0.0]), u, bool(np.any(u != v)))


def _ctrl(**g):
    return PIController(np.zeros(16), PIGains(**g), TailLimits(), inverse=_clip_inverse, thrust_ff=0.0)


REF = np.array([1.0, 0.02, 0, 0, 0.0, 0.0, 0, 0, 0.02, 0, 0])  # reference at (1, 0) moving along +X


def test_error_signs():
    c = _ctrl()
    e1, e2 = c.errors(np.array([0.0, 0.0, 0.0, 0, 0, 0]), REF)
    assert e1 == pytest.approx(1.0) and abs(e2) < 1e-12  # behind, on the line, aligned
    e1, e2 = c.errors(np.array([1.0, 0.1, 0.0, 0, 0, 0]), REF)  # left of the path: turn right (e2 < 0)
    assert e2 < 0
    out = c.step(0.0, np.array([1.0, 0.1, 0.0, 0, 0, 0]), REF, 0.66)
    assert out.v[1] > 0  # c9 < 0: positive u2 turns clockwise


def test_anti_windup_freezes_integral_under_saturation():
    c = _ctrl()
    x = np.array([0.0, 0.0, 0.0, 0, 0, 0])  # 1 m behind: u1 command 3.5 >> 0.3 limit
    for _ in range(200):
        out = c.step(0.0, x, REF, 0.66)
    assert out.u[0] == pytest.approx(0.3) and out.saturated
    assert c.integral[0] == pytest.approx(0.0)  # never integrated while limited in the pushing direction
    # Error reverses (fish now ahead): the integrator is free again, and unwinds at once.
    ahead = np.array([1.02, 0.0, 0.0, 0, 0, 0])  # command -0.07: inside the limits
    c.step(0.0, ahead, REF, 0.66)
    assert c.integral[0] < 0


def test_without_conditional_integration_it_would_wind_up():
    """The same run with a wide-open stand-in (no saturation) integrates, so the freeze above is real."""
    c = PIController(np.zeros(16), PIGains(), TailLimits(),
                     inverse=lambda v, cfg: TailCommand(np.zeros(2), v.copy(), False),
                     thrust_ff=0.0)
    for _ in range(10):
        c.step(0.0, np.array([0.0, 0.0, 0.0, 0, 0, 0]), REF, 0.66)
    assert c.integral[0] == pytest.approx(6.6)


def test_integral_is_clamped_to_the_input_range():
    c = PIController(np.zeros(16), PIGains(), TailLimits(),
                     inverse=lambda v, cfg: TailCommand(np.zeros(2), v.copy(), False),
                     thrust_ff=0.0)
    for _ in range(20000):
        c.step(0.0, np.array([0.0, 0.0, 0.0, 0, 0, 0]), REF, 0.66)
    assert PIGains().K_I1 * c.integral[0] == pytest.approx(c.y_max[0])


def test_tail_output_variant_respects_limits():
    c = PIController(np.zeros(16), PIGains(outputs="tail"), TailLimits(), inverse=_clip_inverse, thrust_ff=0.0)
    out = c.step(0.0, np.array([0.0, 2.0, 0.0, 0, 0, 0]), REF, 0.66)
    assert 0.0 <= out.tail[1] <= np.radians(30) + 1e-12
    assert np.radians(-50) - 1e-12 <= out.tail[0] <= np.radians(50) + 1e-12
    a0, aa = out.tail
    np.testing.assert_allclose(out.u, [aa**2 * (3 - 1.5 * a0**2 - 0.375 * aa**2), aa**2 * a0])


@pytest.mark.parametrize("kw, match", [({"K_P1": -1}, "K_P1"), ({"lookahead": 0}, "lookahead"),
                                        ({"outputs": "x"}, "outputs"), ({"K_I2": float("nan")}, "K_I2")])
def test_bad_gains(kw, match):
    with pytest.raises(ValueError, match=match):
        PIGains(**kw)


def test_anti_windup_with_the_generated_inversion_and_real_parameters():
    """Real generated tail_inverse, Table I parameters, the thrust feed-forward. A small lag first charges the
    surge integral (unsaturated); a long saturation (fish 1 m behind, turned 90 deg away) then leaves the
    integrals bounded and unchanged; once it ends they unwind."""
    from robofish import generated as G

    c = PIController(G.DEFAULT_PARAMS.copy(), PIGains(), TailLimits())
    assert c.k_ff > 0
    lag = np.array([0.98, 0.0, 0.0, 0, 0, 0])  # 2 cm behind, on the path, aligned
    for _ in range(50):
        out = c.step(0.0, lag, REF, 0.66)
        assert not out.saturated
    charged = c.integral.copy()
    assert charged[0] == pytest.approx(50 * 0.02 * 0.66)
    far = np.array([0.0, 0.0, np.pi / 2, 0, 0, 0])
    bound = c.y_max / np.array([c.g.K_I1, c.g.K_I2])
    for _ in range(300):  # 200 s saturated
        out = c.step(0.0, far, REF, 0.66)
        assert np.all(np.abs(c.integral) <= bound + 1e-12)
    assert out.saturated and out.tail[1] == pytest.approx(np.radians(30))  # full amplitude
    assert abs(out.tail[0]) == pytest.approx(np.radians(50))  # full turn
    assert out.v[0] > 3 * out.u[0]  # nominal thrust far beyond the achievable one
    np.testing.assert_allclose(c.integral, charged, atol=1e-12)  # frozen while limited in the pushing direction
    # Saturation ends: the fish is on the path, aligned, 2 cm ahead of the reference point.
    ahead = np.array([1.02, 0.0, 0.0, 0, 0, 0])
    for i in range(1, 11):
        out = c.step(0.0, ahead, REF, 0.66)
        assert not out.saturated and out.u[0] == pytest.approx(out.v[0], abs=1e-9)
        assert c.integral[0] == pytest.approx(charged[0] - i * 0.02 * 0.66)  # unwinding at the error rate
