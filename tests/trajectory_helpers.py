"""Test helpers: an analytic reference jet and ODE integration of the averaged model with generated code."""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from robofish.generated import averaged_dynamics, aux_rhs, backstepping_law


def wavy_reference(t: float) -> np.ndarray:
    """A smooth reference exercising V_r', omega_bar_r, omega_bar_r' (V_r >= 0.01 m/s): X_r = 0.03 t + 0.1 sin(0.2 t),
    Y_r = 0.15 sin(0.1 t), u_r = 0.02 + 0.004 sin(0.3 t). Returns the 11-entry jet."""
    s, c = np.sin, np.cos
    x = [0.03 * t + 0.1 * s(0.2 * t), 0.03 + 0.02 * c(0.2 * t), -0.004 * s(0.2 * t), -0.0008 * c(0.2 * t)]
    y = [0.15 * s(0.1 * t), 0.015 * c(0.1 * t), -0.0015 * s(0.1 * t), -0.00015 * c(0.1 * t)]
    u = [0.02 + 0.004 * s(0.3 * t), 0.0012 * c(0.3 * t), -0.00036 * s(0.3 * t)]
    return np.array([*x, *y, *u])


def integrate(rhs, z0: np.ndarray, t_end: float, rtol: float = 1e-11, atol: float = 1e-13,
              **kw):
    """DOP853 with dense output."""
    sol = solve_ivp(rhs, (0.0, t_end), z0, method="DOP853", rtol=rtol, atol=atol, dense_output=True, **kw)
    assert sol.success, sol.message
    return sol


def open_loop_rhs(p: np.ndarray, k: np.ndarray, u_of_t, v_of_t, ref_of_t):
    """RHS of [x (6), lam (4)] with given input signals u(t) and nominal v(t)."""
    dyn, aux = averaged_dynamics.fast, aux_rhs.fast

    def rhs(t: float, z: np.ndarray) -> np.ndarray:
        x, lam = z[:6], z[6:]
        u, v, ref = u_of_t(t), v_of_t(t), ref_of_t(t)
        return np.concatenate([dyn(x, u, p)[0], aux(x, lam, ref, u, v, p, k)[0]])

    return rhs


def diagnostics(x: np.ndarray, lam: np.ndarray, ref: np.ndarray, p: np.ndarray, k: np.ndarray) -> dict[str, float]:
    """The law's diagnostics as a dict."""
    return backstepping_law(x, lam, ref, p, k).as_dict()
