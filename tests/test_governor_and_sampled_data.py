"""The desired-surge governor (generated reference_governor), the sampled-data gain check
(robofish.runtime.sampled_data) and the study-level targets of the integral variant (docs/derivation.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robofish import generated as G
from robofish.runtime import trajectories as trj
from robofish.runtime.backstepping import BacksteppingController, build_backstepping
from robofish.runtime.experiments import transient_metrics
from robofish.runtime.sampled_data import OneHoldMap, gain_report, path_symmetry, spectral_radius
from robofish.runtime.scenario import Scenario

pytestmark = pytest.mark.usefixtures("quiet_warnings")
P, GOV = G.DEFAULT_PARAMS, G.DEFAULT_GOVERNOR
LINE = np.array([0.0, 0.02, 0, 0, 0, 0, 0, 0, 0.02, 0, 0])


def _rho(x, ref, g):
    r = ref.copy()
    r[8:11] *= g
    return G.reference_governor(x, r, P, G.DEFAULT_GAINS, GOV).rho_nominal


def test_eta_vanishes_on_the_parabola_ahead_of_the_reference():
    """eta (eq. 43) = 0 on X_e = 1/(k1 k2 u_r) + K_f c8/(K_m c9) + (k2 u_r/k1) Y_e^2 (erratum 9):
    ~0.124 + 0.253 Y_e^2."""
    for ye in (0.0, 0.1, -0.2):
        xe = 0.1242 + 0.2532 * ye**2
        lo = G.backstepping_law(np.array([xe - 0.002, ye, 0, 0.02, 0, 0]), np.zeros(4), LINE, P, G.DEFAULT_GAINS).eta
        hi = G.backstepping_law(np.array([xe + 0.002, ye, 0, 0.02, 0, 0]), np.zeros(4), LINE, P, G.DEFAULT_GAINS).eta
        assert lo < 0 < hi, (ye, lo, hi)


def test_governor_leaves_the_jet_alone_when_eta_is_safe():
    for x in (np.array([-0.2, 0.1, 0.5, 0, 0, 0]), np.array([0.0, 0.0, 0.0, 0.02, 0, 0])):
        r = G.reference_governor(x, LINE, P, G.DEFAULT_GAINS, GOV)
        assert r.g == 1.0 and not r.governed and r.rho >= GOV[0]
        np.testing.assert_array_equal(r.ref_gov, LINE)


def test_governor_picks_the_largest_admissible_scale():
    rng = np.random.default_rng(3)
    n_gov = 0
    for _ in range(200):
        x = np.array([rng.uniform(-0.1, 1.0), rng.uniform(-0.4, 0.4), rng.uniform(-3, 3), 0.01, 0, 0])
        ref = LINE.copy()
        ref[8:11] = [rng.uniform(0.01, 0.04), rng.normal(0, 1e-3), rng.normal(0, 1e-4)]
        r = G.reference_governor(x, ref, P, G.DEFAULT_GAINS, GOV)
        np.testing.assert_array_equal(np.delete(r.ref_gov, [8, 9, 10]), np.delete(ref, [8, 9, 10]))
        np.testing.assert_allclose(r.ref_gov[8:11], r.g * ref[8:11], rtol=1e-15)
        assert GOV[1] <= r.g <= 1.0
        if r.governed:
            n_gov += 1
            if r.g > GOV[1]:
                assert r.rho >= GOV[0] - 1e-12
                step = (1 - GOV[1]) / 2**G.GUARDS["GOVERNOR_BISECTIONS"]
                assert _rho(x, ref, r.g + 2 * step) < GOV[0] or r.g + 2 * step > 1
    assert n_gov >= 40, "the sample must exercise the governor"


def test_path_symmetry_maps_the_reference_onto_itself():
    for tr in (trj.line(speed=0.03, heading=0.4), trj.circle(),
               trj.circle(radius=0.3, rate=0.05, clockwise=False, center=(1, 2))):
        sym = path_symmetry(tr)
        for t, tau in ((0.0, 0.667), (3.0, 5.0)):
            a, b = tr.jet(t), tr.jet(t + tau)
            pose = np.array([a[0], a[4], math.atan2(a[5], a[1]), 0, 0, 0])
            moved = sym.shift(pose, tau)
            np.testing.assert_allclose(moved[:2], [b[0], b[4]], atol=1e-12)
            assert math.isclose(math.remainder(moved[2] - math.atan2(b[5], b[1]), 2 * math.pi), 0, abs_tol=1e-12)
    with pytest.raises(ValueError, match="symmetry"):
        path_symmetry(trj.lemniscate())


@pytest.mark.parametrize("name,plant",
                         [("backstepping", "resolved"), ("backstepping_integral", "resolved"),
                          ("backstepping_integral", "averaged")])
def test_one_hold_jacobian_matches_finite_differences(name, plant):
    ctrl, _ = build_backstepping(name, P, {})
    m = OneHoldMap(ctrl, plant, P, trj.circle(), 0.66)
    margin = spectral_radius(ctrl, "circle", plant)
    assert margin.converged and not margin.saturated and not margin.governed
    z = margin.fixed_point
    np.testing.assert_allclose(m(z), z, atol=1e-10)
    _, M, _ = m.step(z)
    fd = np.zeros_like(M)
    for i in range(m.n):
        h = 1e-6 * max(1.0, abs(z[i]))
        e = np.zeros(m.n)
        e[i] = h
        fd[:, i] = (m(z + e) - m(z - e)) / (2 * h)
    assert np.max(np.abs(M - fd)) < 1e-7 * max(1.0, np.max(np.abs(M)))


def test_spectral_radius_tells_chattering_gains_apart():
    """The paper's gains: stable sampled loop, no beat-to-beat alternation. K_2 = 0.37 and 0.6 (meeting
    K_2 K_Ze > 1/4): spectral radius > 1 on the line and alpha_0 alternating by tens of degrees."""
    paper = spectral_radius(BacksteppingController(P, G.DEFAULT_GAINS), "line")
    assert paper.spectral_radius < 1 and math.degrees(paper.alternation) < 0.1
    for k2 in (0.37, 0.6):
        m = spectral_radius(BacksteppingController(P, G.make_gains(warn=False, K_2=k2)), "line")
        assert m.spectral_radius > 1 and math.degrees(m.alternation) > 20, (k2, m.spectral_radius, m.alternation)


def test_gain_report_and_the_variants_default_gains():
    rep = gain_report("backstepping_integral")
    assert rep.sampled_stable and all(m.spectral_radius < 0.99 for m in rep.sampled.values())
    assert any("K_1*K_Xe" in v for v in rep.continuous_violations)
    text = str(rep)
    assert "sampled-data margin" in text and "line:" in text and "circle:" in text
    assert not gain_report("backstepping", {"K_2": 0.5}).sampled_stable


def _trials(controller: str, traj: str, initial: dict | None = None, n: int = 10) -> list:
    return [Scenario(trajectory=traj, controller=controller, duration=150.0, seed=2019 + i,
                     initial=dict(initial or {})).run()
            for i in range(n)]


@pytest.mark.parametrize("traj,bound_cm", [("line", 0.3), ("circle", 0.5)])
def test_variant_meets_its_targets_on_the_study(traj, bound_cm):
    """Issue targets: final error <= 0.3 cm (line) / 0.5 cm (circle), no trial diverged, time to 5 cm no worse
    than the paper's law (resolved plant, the study's 10 seeded trials)."""
    var, paper = _trials("backstepping_integral", traj), _trials("backstepping", traj)
    assert all(r.ok for r in var)
    fe = [r.metrics()["final_error"] for r in var]
    assert max(fe) * 100 <= bound_cm
    assert np.mean([r.metrics()["t_converge"] for r in var]) <= np.mean([r.metrics()["t_converge"] for r in paper])


def test_variant_from_starts_ahead_settles_within_60_s():
    ahead = {"along_min": 0.0, "along_max": 0.4, "lateral": 0.15, "heading_deg": 180.0}
    for traj in ("line", "circle"):
        for r in _trials("backstepping_integral", traj, ahead):
            tm = transient_metrics(r, 0.05, float(GOV[0]))
            assert r.ok and tm["last_away"] < 60 and tm["last_saturated"] < 60, (traj, tm)
