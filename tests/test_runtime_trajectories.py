"""Reference jets: derivatives against central finite differences, continuity, path speed, bad input."""

from __future__ import annotations

import numpy as np
import pytest

from robofish.runtime import trajectories as T

CASES = [
    T.line(),
    T.line(speed=0.03, heading=0.7, start=(1.0, -2.0)),
    T.circle(),
    T.circle(radius=0.3, rate=0.05, clockwise=False),
    T.lemniscate(),
    T.waypoints([[0, 0], [0.4, 0.2], [0.9, -0.1], [1.3, 0.3]], speed=0.02),
    T.from_callable(lambda t: ([np.cos(0.1 * t), -0.1 * np.sin(0.1 * t), -0.01 * np.cos(0.1 * t),
                                0.001 * np.sin(0.1 * t)],
                               [0.02 * t, 0.02, 0.0, 0.0]), name="user"),
]


@pytest.mark.parametrize("tr", CASES, ids=lambda t: t.name)
def test_derivatives_match_finite_differences(tr):
    t = np.linspace(0.5, 140.0, 97)
    h = 1e-3
    xy, xp, xm = tr.xy_jet(t), tr.xy_jet(t + h), tr.xy_jet(t - h)
    for d in range(3):
        fd = (xp[:, d] - xm[:, d]) / (2 * h)
        scale = np.max(np.abs(xy[:, d + 1])) + 1e-6
        np.testing.assert_allclose(fd, xy[:, d + 1], atol=1e-5 * scale + 1e-10, err_msg=f"{tr.name} d{d + 1}")
    ref, rp, rm = tr.jets(t), tr.jets(t + h), tr.jets(t - h)
    for d in range(2):  # u_r' and u_r'' vs finite differences of u_r and u_r'
        fd = (rp[8 + d] - rm[8 + d]) / (2 * h)
        np.testing.assert_allclose(fd, ref[9 + d], atol=1e-6, err_msg=f"{tr.name} u_r derivative {d + 1}")


def test_jet_layout_and_path_speed():
    tr = T.circle()
    ref = tr.jet(3.0)
    assert ref.shape == (11,)
    np.testing.assert_allclose(ref[8], np.hypot(ref[1], ref[5]))
    np.testing.assert_allclose(ref[8], 0.2 * 0.09)


def test_path_speed_is_the_generated_path_speed_jet_and_its_derivatives():
    """u_r = V_r = |P_r'| (the generated path_speed_jet, the single implementation), and u_r', u_r'' are
    its time derivatives (finite differences of the closed form |P_r'|)."""
    tr = T.lemniscate()
    t = np.linspace(1.0, 90.0, 13)
    ref = tr.jets(t)
    np.testing.assert_allclose(ref[8], np.hypot(ref[1], ref[5]), rtol=1e-12)
    h = 1e-3
    speed = lambda s: np.hypot(tr.xy_jet(s)[0, 1], tr.xy_jet(s)[1, 1])  # noqa: E731
    np.testing.assert_allclose(ref[9], (speed(t + h) - speed(t - h)) / (2 * h), rtol=0, atol=1e-9)
    np.testing.assert_allclose(ref[10], (speed(t + h) - 2 * speed(t) + speed(t - h)) / h**2, rtol=0, atol=1e-7)
    assert np.ptp(ref[9]) > 1e-4  # the lemniscate's speed does vary: the check is not vacuous


def test_circle_is_clockwise_as_printed():
    tr = T.circle()
    t = np.linspace(0, 10, 50)
    ref = tr.jets(t)
    heading = np.unwrap(np.arctan2(ref[5], ref[1]))
    assert np.all(np.diff(heading) < 0)  # omega_bar_r = -0.09 rad/s
    np.testing.assert_allclose(np.diff(heading) / np.diff(t), -0.09, rtol=1e-6)
    np.testing.assert_allclose(tr.positions(0.0)[:, 0], [0.0, 0.2])


def test_waypoints_pass_through_points_and_are_c3():
    pts = np.array([[0, 0], [0.5, 0.3], [1.0, 0.0], [1.4, 0.4]])
    tr = T.waypoints(pts, speed=0.025)
    chords = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    knots = np.concatenate([[0], np.cumsum(chords / 0.025)])
    np.testing.assert_allclose(tr.positions(knots).T, pts, atol=1e-12)
    eps = 1e-7
    left, right = tr.xy_jet(knots[1:-1] - eps), tr.xy_jet(knots[1:-1] + eps)
    np.testing.assert_allclose(left, right, atol=1e-6)
    tr.check(knots[-1] + 20)


@pytest.mark.parametrize(
    "make, match",
    [
        (lambda: T.line(speed=0), "line speed"),
        (lambda: T.circle(radius=-1), "circle radius"),
        (lambda: T.waypoints([[0, 0]]), "waypoints"),
        (lambda: T.waypoints([[0, 0], [0, 0], [1, 1]]), "consecutive waypoints"),
        (lambda: T.make("spiral"), "unknown trajectory"),
        (lambda: T.make("line", radius=2), "bad option"),
    ],
)
def test_bad_trajectories_raise(make, match):
    with pytest.raises(ValueError, match=match):
        make()


def test_bad_user_callables_are_named():
    bad_shape = T.from_callable(lambda t: [1.0, 2.0], name="mine")
    with pytest.raises(ValueError, match="'mine' at t = 0.000 s: must return 2 jets"):
        bad_shape.jet(0.0)
    nan = T.from_callable(lambda t: [[np.nan, 0, 0, 0], [0, 1, 0, 0]], name="nanny")
    with pytest.raises(ValueError, match="nanny.*non-finite"):
        nan.jet(1.0)
    still = T.from_callable(lambda t: [[0, 0, 0, 0], [0, 0, 0, 0]], name="still")
    with pytest.raises(ValueError, match="path speed V_r = 0"):
        still.check(10.0)
