"""The generated plant models and the tail map: against a SymPy evaluation of the derivation they were built from,
and the integrators against the dynamics they integrate.

The law (tests/test_generated_vs_sympy.py) and the resolved model in a current
(tests/test_current_and_ekf_generated.py) have their own comparisons; these are the functions that had none:
averaged_dynamics (eqs. 2-13, default variant), averaged_dynamics_printed (as printed), resolved_dynamics and
resolved_dynamics_tip (the tail-beat-resolved model, both variants), tail_map (eqs. 22-23); averaged_rk4,
resolved_rk4[_tip], resolved_beat[_tip] and resolved_beat_sensitivity's state outputs.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from robofish import generated as G
from robofish.derivation.functions import NUMPY_FUNCTIONS
from robofish.derivation.model import averaged_model
from robofish.derivation.resolved_model import resolved_dynamics
from robofish.derivation.symbols import ALPHA_JET, P_VECTOR, STATE, TAIL, U
from robofish.runtime.plants import N_SUB_BEAT

# numpy evaluates both branches of the model's regularised Piecewise (V_cx guard): harmless 1/0 warnings.
pytestmark = pytest.mark.filterwarnings("ignore:divide by zero:RuntimeWarning")
N = 200
RNG = np.random.default_rng(13)
X = np.column_stack([RNG.uniform(-1, 1, (N, 2)), RNG.uniform(-np.pi, np.pi, N), RNG.uniform(-0.02, 0.1, N),
                     RNG.uniform(-0.03, 0.03, N), RNG.uniform(-1, 1, N)])
P = np.asarray(G.DEFAULT_PARAMS) * RNG.uniform(0.8, 1.2, (N, len(G.DEFAULT_PARAMS)))


def _lambdify(args, exprs):
    f = sp.lambdify(args, list(exprs), modules=[NUMPY_FUNCTIONS, "numpy"], cse=True)
    return lambda *a: np.array(f(*a), dtype=float)


def _compare(name, reference, second):
    fn = getattr(G, name)
    for i in range(N):
        want = reference(X[i], second[i], P[i])
        got = fn(X[i], second[i], P[i])
        np.testing.assert_allclose(got.xdot, want, rtol=1e-11, atol=1e-14, err_msg=f"{name} at point {i}")


@pytest.mark.parametrize("variant,name",
                         [("consistent", "averaged_dynamics"), ("printed", "averaged_dynamics_printed")])
def test_averaged_dynamics_is_the_derived_model(variant, name):
    m = averaged_model(variant)
    v = m.velocity_rates
    reference = _lambdify([STATE, U, P_VECTOR], [*m.kinematics(), *(v[s] for s in STATE[3:])])
    u = np.column_stack([RNG.uniform(0, 0.8, N), RNG.uniform(-0.2, 0.2, N)])
    _compare(name, reference, u)


@pytest.mark.parametrize("variant,name", [("added_mass", "resolved_dynamics"), ("tip", "resolved_dynamics_tip")])
def test_resolved_dynamics_is_the_derived_model(variant, name):
    reference = _lambdify([STATE, ALPHA_JET, P_VECTOR], resolved_dynamics(variant))
    jet = RNG.uniform(-1, 1, (N, 3)) * [0.9, 5.0, 40.0]  # alpha, alpha', alpha'' of eq. 1's range
    _compare(name, reference, jet)


def test_tail_map_is_eqs_22_23():
    m = averaged_model("consistent")
    reference = _lambdify([TAIL], [m.u1_of_tail, m.u2_of_tail])
    for tail in RNG.uniform([-0.9, 0.0], [0.9, 0.55], (N, 2)):
        np.testing.assert_allclose(G.tail_map(tail).u, reference(tail), rtol=1e-14, atol=1e-16)


def _rk4(f, x, t, h):
    k1 = f(x, t)
    k2 = f(x + h / 2 * k1, t + h / 2)
    k3 = f(x + h / 2 * k2, t + h / 2)
    k4 = f(x + h * k3, t + h)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def test_averaged_rk4_is_one_rk4_step_of_averaged_dynamics():
    for i in range(20):
        u, h = np.array([0.3, -0.1]), 0.0825
        want = _rk4(lambda xx, _t, u=u, p=P[i]: G.averaged_dynamics(xx, u, p).xdot, X[i], 0.0, h)
        np.testing.assert_allclose(G.averaged_rk4(X[i], u, P[i], h).x_next, want, rtol=1e-13, atol=1e-16)


@pytest.mark.parametrize("suffix", ["", "_tip"])
def test_resolved_beat_is_64_rk4_steps_of_eq1(suffix):
    """resolved_beat[_tip]: N_SUB_BEAT steps of resolved_rk4[_tip] over one beat 2 pi/omega_a, x_mean their trapezoid;
    resolved_beat_sensitivity (default variant) steps the same states."""
    rk4, beat = getattr(G, f"resolved_rk4{suffix}"), getattr(G, f"resolved_beat{suffix}")
    p, tail, t0 = np.asarray(G.DEFAULT_PARAMS), np.array([0.25, 0.45]), 1.3
    h = 2 * np.pi / p[-1] / N_SUB_BEAT
    x, subs = X[0].copy(), []
    for j in range(N_SUB_BEAT):
        x = rk4(x, t0 + j * h, h, tail, p).x_next
        subs.append(x)
    subs = np.array(subs).T
    out = beat(X[0], t0, tail, p)
    np.testing.assert_allclose(out.x_sub, subs, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(out.x_end, subs[:, -1], rtol=1e-12, atol=1e-15)
    trapezoid = (subs.sum(axis=1) - subs[:, -1] / 2 + X[0] / 2) / N_SUB_BEAT
    np.testing.assert_allclose(out.x_mean, trapezoid, rtol=1e-12, atol=1e-15)
    if not suffix:
        sens = G.resolved_beat_sensitivity(X[0], t0, tail, p)
        np.testing.assert_allclose(sens.x_end, out.x_end, rtol=1e-13, atol=1e-16)
        np.testing.assert_allclose(sens.x_mean, out.x_mean, rtol=1e-13, atol=1e-16)
