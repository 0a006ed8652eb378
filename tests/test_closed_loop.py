"""Closed loop on the averaged model with the continuous-time law (generated code only).

Unsaturated: Z1(t) = Z1(0) e^{-K1 t}, Z2(t) = Z2(0) e^{-K2 t} and V2 non-increasing (for gains that meet the
Lyapunov conditions), to integrator tolerance. Saturated, with the auxiliary system: the same for the
compensated errors Zbar_1, Zbar_2 and Vbar_2. The paper's own gains violate K_2 K_Ze > 1/4, and a state
where V2 increases under them is exhibited.
"""

from __future__ import annotations

import numpy as np
import pytest
from trajectory_helpers import integrate, wavy_reference

from robofish.generated import (
    DEFAULT_CFG,
    DEFAULT_GAINS,
    DEFAULT_PARAMS,
    GAIN_NAMES,
    averaged_dynamics,
    aux_rhs,
    backstepping_law,
    law_rates,
    make_gains,
    tail_inverse,
)

P = DEFAULT_PARAMS
GOOD_GAINS = make_gains(K_2=0.6)  # K_2 K_Ze = 0.42 > 1/4


def line_reference(t: float) -> np.ndarray:
    """The paper's line (eq. 61): X_r = 0.02 t, Y_r = 0, u_r = 0.02 m/s."""
    return np.array([0.02 * t, 0.02, 0, 0, 0, 0, 0, 0, 0.02, 0, 0])


def _rhs(k: np.ndarray, ref_of_t, saturate: bool):
    law, dyn, aux, inv = backstepping_law.fast, averaged_dynamics.fast, aux_rhs.fast, tail_inverse.fast

    def rhs(t: float, z: np.ndarray) -> np.ndarray:
        x, lam, ref = z[:6], z[6:], ref_of_t(t)
        v = law(x, lam, ref, P, k)[0].copy()
        u = inv(v, DEFAULT_CFG)[1].copy() if saturate else v
        lam_dot = aux(x, lam, ref, u, v, P, k)[0] if saturate else np.zeros(4)
        return np.concatenate([dyn(x, u, P)[0], lam_dot])

    return rhs


def _errors(sol, ts, k, ref_of_t):
    out = []
    for t in ts:
        z = sol.sol(t)
        r = backstepping_law(z[:6], z[6:], ref_of_t(t), P, k)
        out.append((r.Z1, r.Z2, r.V2, r.v.copy(), r.eta_singular, r.ref_slow))
    return out


@pytest.mark.parametrize("ref_of_t", [line_reference, wavy_reference], ids=["line", "wavy"])
def test_unsaturated_virtual_errors_decay_exactly(ref_of_t):
    k = GOOD_GAINS
    x0 = np.array([-0.03, 0.02, 0.2, 0.01, 0.0, 0.0])
    sol = integrate(_rhs(k, ref_of_t, saturate=False), np.concatenate([x0, np.zeros(4)]), 20.0)
    ts = np.linspace(0, 20, 81)
    errs = _errors(sol, ts, k, ref_of_t)
    z1_0, z2_0 = errs[0][0], errs[0][1]
    assert abs(z1_0) > 1e-3 and abs(z2_0) > 1e-3
    k1, k2 = k[GAIN_NAMES.index("K_1")], k[GAIN_NAMES.index("K_2")]
    for t, (z1, z2, _v2, _v, sing, slow) in zip(ts, errs):
        assert not sing and not slow
        assert abs(z1 - z1_0 * np.exp(-k1 * t)) <= 1e-7 * abs(z1_0), f"Z1 at t={t}"
        assert abs(z2 - z2_0 * np.exp(-k2 * t)) <= 1e-7 * abs(z2_0), f"Z2 at t={t}"
    v2 = np.array([e[2] for e in errs])
    assert np.all(np.diff(v2) <= 1e-12 * v2[0]), "V2 must not increase"
    assert v2[-1] < 0.5 * v2[0]


def test_saturated_compensated_errors_decay_exactly():
    """Large initial error: the tail limits are active; with the auxiliary system Zbar decays as designed."""
    k = GOOD_GAINS
    x0 = np.array([-0.3, 0.25, 1.2, 0.0, 0.0, 0.0])
    sol = integrate(_rhs(k, line_reference, saturate=True), np.concatenate([x0, np.zeros(4)]), 30.0, rtol=1e-10,
                    atol=1e-12)
    ts = np.linspace(0, 30, 121)
    errs = _errors(sol, ts, k, line_reference)
    saturated = [tail_inverse(e[3], DEFAULT_CFG).saturated for e in errs]
    assert sum(saturated) >= 10, "the test must exercise saturation"
    z1_0, z2_0 = errs[0][0], errs[0][1]
    k1, k2 = k[GAIN_NAMES.index("K_1")], k[GAIN_NAMES.index("K_2")]
    for t, (z1, z2, *_rest) in zip(ts, errs):
        assert abs(z1 - z1_0 * np.exp(-k1 * t)) <= 1e-6 * abs(z1_0), f"Zbar1 at t={t}"
        assert abs(z2 - z2_0 * np.exp(-k2 * t)) <= 1e-6 * abs(z2_0), f"Zbar2 at t={t}"
    v2 = np.array([e[2] for e in errs])
    assert np.all(np.diff(v2) <= 1e-10 * v2[0]), "Vbar2 must not increase"


def test_paper_gains_allow_V2_to_increase():
    """K_2 = 0.2 < 1/(4 K_Ze): at Xbar_e = Zbar_1 = 0, Zbar_e = Zbar_2/(2 K_Ze) the rate V2' is positive."""
    k = DEFAULT_GAINS
    ref = line_reference(0.0)
    kze = k[GAIN_NAMES.index("K_Ze")]

    def state(wz: float, vcx: float) -> np.ndarray:
        return np.array([0.0, 0.001, 0.0, vcx, 0.0, wz])

    # choose omega_z so that Zbar_e = Zbar_2/(2 K_Ze), then V_cx so that Zbar_1 = 0 (X_e = 0 already)
    from scipy.optimize import brentq

    wz = brentq(lambda w: backstepping_law(state(w, 0.02), np.zeros(4), ref, P, k).Ze
                - backstepping_law(state(w, 0.02), np.zeros(4), ref, P, k).Z2 / (2 * kze), -2, 2)
    vcx = brentq(lambda s: backstepping_law(state(wz, s), np.zeros(4), ref, P, k).Z1, -1, 1)
    x = state(wz, vcx)
    r = backstepping_law(x, np.zeros(4), ref, P, k)
    assert abs(r.Z1) < 1e-12 and abs(r.Ze - r.Z2 / (2 * kze)) < 1e-9
    rate = law_rates(x, np.zeros(4), ref, r.v, r.v, P, k).rates[8]
    assert rate > 0, "with the paper's gains V2 can increase"
    assert rate == pytest.approx(r.Z2**2 * (1 / (4 * kze) - k[GAIN_NAMES.index("K_2")]), rel=1e-8)
