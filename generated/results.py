# GENERATED FILE -- DO NOT EDIT BY HAND. Regenerate with `make generate`.
# Rendered from templates/python/results.py.jinja by derivation/codegen/generate.py (CasADi 3.8.2, SymPy 1.14.0).

"""Result types of the validated generated calls: one frozen dataclass per function, its outputs as real fields
(``dir()``, tab completion in notebooks, ``dataclasses.fields``), in output order.

Types: vectors and matrices are numpy float64 arrays (copies); scalars are floats; flags are bools, and the
``flags`` vectors of ``controller_step``/``controller_step_integral`` are numpy bool arrays
[saturated, ref_slow, eta_singular]. ``f.fast(...)`` returns the raw output buffers instead (float arrays, flags
0.0/1.0; docs/interfaces.md). A result unpacks in output order, like ``.fast``: ``tail, u, v, *rest = r``;
``r["tail"]`` and ``r.as_dict()`` also work.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from collections.abc import Iterator
from typing import Any

import numpy as np

# Outputs that are 0/1 flags (bool, or a bool array for a vector).
FLAG_OUTPUTS = frozenset({"ref_slow", "eta_singular", "saturated", "flags", "governed"})


class Result:
    """Base of the result types: ``as_dict()``, ``r["name"]``, unpacking in output order."""

    __slots__ = ()

    @property
    def fields(self) -> tuple[str, ...]:
        """The output names, in order."""
        # every result type is a dataclass, this base is not: mypy cannot see that self is one
        return tuple(f.name for f in dataclasses.fields(self))  # type: ignore[arg-type]

    def as_dict(self) -> dict[str, Any]:
        """All fields as a dict (the same objects, not copies)."""
        return {n: getattr(self, n) for n in self.fields}

    def __getitem__(self, name: str) -> Any:
        if name not in self.fields:
            raise KeyError(f"{type(self).__name__} has no field {name!r}; fields: {self.fields}")
        return getattr(self, name)

    def __iter__(self) -> Iterator[Any]:
        return iter([getattr(self, n) for n in self.fields])

    def __len__(self) -> int:
        return len(self.fields)


@dataclass(frozen=True, slots=True, eq=False)
class BacksteppingLawResult(Result):
    """Outputs of ``backstepping_law``: Constrained backstepping law (eqs. 48-59); with lam = 0 the unconstrained law of
    eq. 46.

    ``v`` (2,): [v1, v2] (rad^2, rad^3): nominal inputs (eq. 46 at lam = 0), eqs. 58-59
    ``Xe`` (scalar): X_e (m), eq. 16
    ``Ye`` (scalar): Y_e (m), eq. 16
    ``psie`` (scalar): psi_bar_e wrapped to (-pi, pi] (rad)
    ``Ze`` (scalar): Z_e (rad), eq. 24
    ``mu`` (scalar): mu (1), eq. 31
    ``tau`` (scalar): tau (1/s), eq. 30
    ``eta`` (scalar): eta incl. omega_a^2 (true value, before the floor), eq. 43
    ``delta`` (scalar): delta (corrected G) (1/s^2), eq. 40
    ``Z1`` (scalar): Zbar_1 (m/s), eq. 50
    ``Z2`` (scalar): Zbar_2 (rad/s), eq. 51
    ``V2`` (scalar): Vbar_2, eq. 56
    ``ref_slow`` (scalar): 1 if V_r < V_MIN (reference lifted) (0/1)
    ``eta_singular`` (scalar): 1 if |eta| below its floor (0/1)
    """

    v: np.ndarray
    Xe: float
    Ye: float
    psie: float
    Ze: float
    mu: float
    tau: float
    eta: float
    delta: float
    Z1: float
    Z2: float
    V2: float
    ref_slow: bool
    eta_singular: bool


@dataclass(frozen=True, slots=True, eq=False)
class AuxRhsResult(Result):
    """Outputs of ``aux_rhs``: Auxiliary system right-hand side (second eq. 38, corrected).

    ``lam_dot`` (4,): [lambda_1', lambda_2', lambda_3', lambda_4'] (m/s, m/s^2, rad/s, rad/s^2): auxiliary system rates
        (derived input terms; docs/errata.md), eq. 38
    """

    lam_dot: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class LawRatesResult(Result):
    """Outputs of ``law_rates``: Time derivatives used by the law, from the chain-rule operator (verification and
    diagnostics).

    ``rates`` (9,): [X_e', Y_e', psi_bar_e', Z_e', mu', tau', Zbar_1', Zbar_2', Vbar_2'] (m/s, m/s, rad/s, rad/s, 1/s,
        1/s^2, m/s^2, rad/s^2, ): along the averaged model with inputs u, nominal v
    """

    rates: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class TailMapResult(Result):
    """Outputs of ``tail_map``: Tail-beat map (alpha_0, alpha_a) -> (u1, u2).

    ``u`` (2,): [u1, u2] (rad^2, rad^3): inputs of the tail parameters (alpha_a^2 form), eqs. 22-23
    """

    u: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class TailMapJacobianResult(Result):
    """Outputs of ``tail_map_jacobian``: Jacobian of the tail-beat map.

    ``J`` (2x2): d(u1, u2)/d(alpha_0, alpha_a) (2 x 2)
    """

    J: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class TailInverseResult(Result):
    """Outputs of ``tail_inverse``: Invert eqs. 22-23 (consistent variant), saturate, and map back.      With A =
    alpha_a^2 and alpha_0 = v2/A, eq. 22 becomes g(A) = 0.375 A^3 - 3 A^2 + v1 A + 1.5 v2^2 = 0.     The thrust h(A) =
    3A - 0.375A^2 - 1.5 v2^2/A reached at amplitude A is increasing on (0, A_max], so     the root in (0, A_max] is
    unique when v1 < h(A_max); otherwise A = A_max. g is concave there and     decreasing at its root, so Newton from
    any A0 >= root converges monotonically from above; A0 is the     root of the quadratic upper bound -a A^2 + v1 A +
    1.5 v2^2 (a = 3 - 0.375 A_max), which is >= root.     Then alpha_0 = v2/A is clipped to [alpha0_min, alpha0_max]
    (alpha_0 = 0 if A = 0) and     alpha_a = sqrt(A) (<= alpha_a_max). u is recomputed from the clipped tail parameters.

    ``tail`` (2,): [alpha_0, alpha_a] (rad): feasible tail parameters, eqs. 22-23
    ``u`` (2,): [u1, u2] (rad^2, rad^3): implementable inputs (eqs. 22-23 of the saturated tail), eqs. 22-23
    ``saturated`` (scalar): 1 if u != v (0/1)
    """

    tail: np.ndarray
    u: np.ndarray
    saturated: bool


@dataclass(frozen=True, slots=True, eq=False)
class ControllerStepResult(Result):
    """Outputs of ``controller_step``: One controller period: law (eqs. 48-59) -> inversion of eqs. 22-23 -> saturation
    -> auxiliary update.

    ``tail`` (2,): [alpha_0, alpha_a] (rad): tail bias and amplitude to apply over the next period, eqs. 22-23
    ``u`` (2,): [u1, u2] (rad^2, rad^3): implementable inputs (eqs. 22-23 of the saturated tail), eqs. 22-23
    ``v`` (2,): [v1, v2] (rad^2, rad^3): nominal inputs, eqs. 58-59
    ``lam_next`` (4,): [lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): lambda after dt (exact
        zero-order-hold discretisation, x and u - v held), eqs. 48-51
    ``flags`` (3,): [saturated, ref_slow, eta_singular] (0/1): status flags
    ``eta`` (scalar): eta incl. omega_a^2 (true value, before the floor), eq. 43
    """

    tail: np.ndarray
    u: np.ndarray
    v: np.ndarray
    lam_next: np.ndarray
    flags: np.ndarray  # bool
    eta: float


@dataclass(frozen=True, slots=True, eq=False)
class AveragedDynamicsResult(Result):
    """Outputs of ``averaged_dynamics``: Averaged model (consistent variant).

    ``xdot`` (6,): [X', Y', psi', V_cx', V_cy', omega_z'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2): state derivative,
        eqs. 2-4, 11-13
    """

    xdot: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class AveragedDynamicsJacobianResult(Result):
    """Outputs of ``averaged_dynamics_jacobian``: Jacobians of the averaged model.

    ``A`` (6x6): d xdot / d x (6 x 6)
    ``B`` (6x2): d xdot / d u (6 x 2)
    """

    A: np.ndarray
    B: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class AveragedDynamicsPrintedResult(Result):
    """Outputs of ``averaged_dynamics_printed``: Averaged model exactly as printed (f3 without 1/J3); u still in the
    units of eqs. 22-23.

    ``xdot`` (6,): [X', Y', psi', V_cx', V_cy', omega_z'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2): state derivative
        exactly as printed, eqs. 2-4, 11-13
    """

    xdot: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class AveragedRk4Result(Result):
    """Outputs of ``averaged_rk4``: One classical RK4 step of the averaged model, u held.

    ``x_next`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one RK4 step
    """

    x_next: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class PathSpeedJetResult(Result):
    """Outputs of ``path_speed_jet``: Path speed and its derivatives, to use as u_r (V_r lifted to V_MIN if slower).

    ``ur`` (3,): [V_r, V_r', V_r''] (m/s, m/s^2, m/s^3): path speed and its derivatives
    """

    ur: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ResolvedDynamicsResult(Result):
    """Outputs of ``resolved_dynamics``: Tail-beat-resolved model (Lighthill tip force + tail added mass; default
    variant).

    ``xdot`` (6,): [X', Y', psi', V_cx', V_cy', omega_z'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2): state derivative
    """

    xdot: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ResolvedRk4Result(Result):
    """Outputs of ``resolved_rk4``: One RK4 step (Tail-beat-resolved model (Lighthill tip force + tail added mass;
    default variant)) with alpha(t) = alpha_0 + alpha_a sin(omega_a t).

    ``x_next`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one RK4 step
    """

    x_next: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ResolvedBeatResult(Result):
    """Outputs of ``resolved_beat``: One tail-beat period 2 pi/omega_a (Tail-beat-resolved model (Lighthill tip force +
    tail added mass; default variant)) from t0, 64 RK4 steps (a loop in C).

    ``x_end`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one beat
    ``x_sub`` (6x64): states after each of the 64 RK4 steps (6 x 64; units of x)
    ``x_mean`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): beat mean of the state (trapezoid)
    """

    x_end: np.ndarray
    x_sub: np.ndarray
    x_mean: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ResolvedBeatSensitivityResult(Result):
    """Outputs of ``resolved_beat_sensitivity``: One beat (Tail-beat-resolved model (Lighthill tip force + tail added
    mass; default variant)) as resolved_beat, with the exact Jacobians of x_end and x_mean (variational RK4).

    ``x_end`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one beat
    ``x_mean`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): beat mean of the state (trapezoid)
    ``J_end`` (6x8): d x_end / d(x, tail); columns X..omega_z, alpha_0, alpha_a (6 x 8)
    ``J_mean`` (6x8): d x_mean / d(x, tail) (6 x 8)
    """

    x_end: np.ndarray
    x_mean: np.ndarray
    J_end: np.ndarray
    J_mean: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ResolvedDynamicsTipResult(Result):
    """Outputs of ``resolved_dynamics_tip``: Tail-beat-resolved model, Lighthill tip force only (no tail added-mass
    term).

    ``xdot`` (6,): [X', Y', psi', V_cx', V_cy', omega_z'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2): state derivative
    """

    xdot: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ResolvedRk4TipResult(Result):
    """Outputs of ``resolved_rk4_tip``: One RK4 step (Tail-beat-resolved model, Lighthill tip force only (no tail
    added-mass term)) with alpha(t) = alpha_0 + alpha_a sin(omega_a t).

    ``x_next`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one RK4 step
    """

    x_next: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ResolvedBeatTipResult(Result):
    """Outputs of ``resolved_beat_tip``: One tail-beat period 2 pi/omega_a (Tail-beat-resolved model, Lighthill tip
    force only (no tail added-mass term)) from t0, 64 RK4 steps (a loop in C).

    ``x_end`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one beat
    ``x_sub`` (6x64): states after each of the 64 RK4 steps (6 x 64; units of x)
    ``x_mean`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): beat mean of the state (trapezoid)
    """

    x_end: np.ndarray
    x_sub: np.ndarray
    x_mean: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class BacksteppingLawIntegralResult(Result):
    """Outputs of ``backstepping_law_integral``: Integral backstepping law (beyond the paper, docs/derivation.md): the
    design of eqs. 48-59 on E_x = X_e + k_ix xi_x and Z_e = psi_bar_e + phi + k_iy xi_y, xi' = g(e; band), re-derived.

    ``v`` (2,): [v1, v2] (rad^2, rad^3): nominal inputs (eq. 46 at lam = 0), eqs. 58-59
    ``Xe`` (scalar): X_e (m), eq. 16
    ``Ye`` (scalar): Y_e (m), eq. 16
    ``psie`` (scalar): psi_bar_e wrapped to (-pi, pi] (rad)
    ``Ex`` (scalar): E_x = X_e + k_ix xi_x (m)
    ``Ze`` (scalar): Z_e + k_iy xi_y (rad), eq. 24
    ``mu`` (scalar): mu (1), eq. 31
    ``tau`` (scalar): tau + k_iy xi_y' (1/s), eq. 30
    ``eta`` (scalar): eta incl. omega_a^2 (true value, before the floor), eq. 43
    ``delta`` (scalar): delta (corrected G) (1/s^2), eq. 40
    ``Z1`` (scalar): Zbar_1 (m/s), eq. 50
    ``Z2`` (scalar): Zbar_2 (rad/s), eq. 51
    ``V2`` (scalar): Vbar_2, eq. 56
    ``xi_dot`` (2,): [xi_x', xi_y'] (m): integrands g(X_e; band_x), g(Y_e; band_y)
    ``ref_slow`` (scalar): 1 if V_r < V_MIN (reference lifted) (0/1)
    ``eta_singular`` (scalar): 1 if |eta| below its floor (0/1)
    """

    v: np.ndarray
    Xe: float
    Ye: float
    psie: float
    Ex: float
    Ze: float
    mu: float
    tau: float
    eta: float
    delta: float
    Z1: float
    Z2: float
    V2: float
    xi_dot: np.ndarray
    ref_slow: bool
    eta_singular: bool


@dataclass(frozen=True, slots=True, eq=False)
class LawRatesIntegralResult(Result):
    """Outputs of ``law_rates_integral``: Time derivatives used by the law, from the chain-rule operator (verification
    and diagnostics).

    ``rates`` (10,): [X_e', Y_e', psi_bar_e', Z_e', mu', tau', Zbar_1', Zbar_2', Vbar_2', E_x'] (m/s, m/s, rad/s, rad/s,
        1/s, 1/s^2, m/s^2, rad/s^2, , m/s): along the averaged model with inputs u, nominal v
    """

    rates: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ControllerStepIntegralResult(Result):
    """Outputs of ``controller_step_integral``: One controller period: integral law -> inversion of eqs. 22-23 ->
    saturation -> auxiliary update -> integral update.

    ``tail`` (2,): [alpha_0, alpha_a] (rad): tail bias and amplitude to apply over the next period, eqs. 22-23
    ``u`` (2,): [u1, u2] (rad^2, rad^3): implementable inputs (eqs. 22-23 of the saturated tail), eqs. 22-23
    ``v`` (2,): [v1, v2] (rad^2, rad^3): nominal inputs, eqs. 58-59
    ``lam_next`` (4,): [lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): lambda after dt (exact
        zero-order-hold discretisation, x and u - v held), eqs. 48-51
    ``xi_next`` (2,): [xi_x, xi_y] (m s): xi after dt: xi + dt g(e) (rectangle rule), frozen while saturated, clamped to
        |k_ix xi_x| <= band_x, |k_iy xi_y| <= angle_max
    ``flags`` (3,): [saturated, ref_slow, eta_singular] (0/1): status flags
    ``eta`` (scalar): eta incl. omega_a^2 (true value, before the floor), eq. 43
    """

    tail: np.ndarray
    u: np.ndarray
    v: np.ndarray
    lam_next: np.ndarray
    xi_next: np.ndarray
    flags: np.ndarray  # bool
    eta: float


@dataclass(frozen=True, slots=True, eq=False)
class ReferenceGovernorResult(Result):
    """Outputs of ``reference_governor``: Desired-surge governor: the reference jet with u_r, u_r', u_r'' scaled by g
    (docs/derivation.md).      eta (eq. 43) vanishes on a parabola X_e = 1/(k_ze1 k_ze2 u_r) + K_f c8/(K_m c9) + (k_ze2
    u_r/k_ze1) Y_e^2 inside     the operating range (fish ahead of its reference); beyond it eta changes sign and the
    law turns the fish     the wrong way. u_r enters the law only through phi, mu, tau (eqs. 25, 30-31) and eta; a
    smaller u_r moves the     parabola away (~1/u_r). g is the largest value in [g_min, 1] with rho(g) = eta(X_e, Y_e, g
    u_r) / eta(u_r = 0)     >= rho_min, found by bisection (eta(u_r = 0) = K_m c9 omega_a^2 < 0); g = 1 (the jet
    unchanged) whenever     rho(1) >= rho_min. The law itself is untouched; the path X_r, Y_r and its timing are
    unchanged.

    ``ref_gov`` (11,): [X_r, X_r', X_r'', X_r''', Y_r, Y_r', Y_r'', Y_r''', u_r, u_r', u_r''] (m, m/s, m/s^2, m/s^3, m,
        m/s, m/s^2, m/s^3, m/s, m/s^2, m/s^3): the reference jet with [u_r, u_r', u_r''] scaled by g
    ``g`` (scalar): scale of the desired surge u_r (1: unchanged) (1)
    ``rho`` (scalar): eta(X_e, Y_e, g u_r) / eta(u_r = 0) at the chosen g (eta = 0 at rho = 0) (1)
    ``rho_nominal`` (scalar): the same at g = 1 (the jet as given) (1)
    ``governed`` (scalar): 1 if g < 1 (0/1)
    """

    ref_gov: np.ndarray
    g: float
    rho: float
    rho_nominal: float
    governed: bool


@dataclass(frozen=True, slots=True, eq=False)
class AuxUpdateResult(Result):
    """Outputs of ``aux_update``: Exact zero-order-hold update of the auxiliary system over cfg[0] = dt with its input
    terms held (the last stage of controller_step).

    ``lam_next`` (4,): [lambda_1, lambda_2, lambda_3, lambda_4] (m, m/s, rad, rad/s): lambda after dt (the update
        controller_step applies), eqs. 48-51
    """

    lam_next: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class EkfPredictResult(Result):
    """Outputs of ``ekf_predict``: EKF prediction over one RK4 step h of the averaged model, u held: x_next, P_next = F
    P F^T + diag(q) h.

    ``x_next`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): predicted state (one RK4 step of the
        averaged model)
    ``cov_next`` (6x6): predicted covariance (6 x 6)
    ``F`` (6x6): d x_next / d x (6 x 6)
    """

    x_next: np.ndarray
    cov_next: np.ndarray
    F: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class EkfUpdateResult(Result):
    """Outputs of ``ekf_update``: EKF measurement update with the pose z = [X, Y, psi] (heading innovation wrapped).

    ``x_upd`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): updated state
    ``cov_upd`` (6x6): updated covariance (Joseph form) (6 x 6)
    ``innovation`` (3,): [y_X, y_Y, y_psi] (m, m, rad): z - [X, Y, psi] (heading wrapped)
    ``nis`` (scalar): normalised innovation squared (1)
    """

    x_upd: np.ndarray
    cov_upd: np.ndarray
    innovation: np.ndarray
    nis: float


@dataclass(frozen=True, slots=True, eq=False)
class ResolvedDynamicsCurrentResult(Result):
    """Outputs of ``resolved_dynamics_current``: Tail-beat-resolved model (Lighthill tip force + tail added mass;
    default variant) in a uniform water current.

    ``xdot`` (6,): [X', Y', psi', V_cx', V_cy', omega_z'] (m/s, m/s, rad/s, m/s^2, m/s^2, rad/s^2): state derivative
        (velocities relative to the water)
    """

    xdot: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ResolvedBeatCurrentResult(Result):
    """Outputs of ``resolved_beat_current``: One tail-beat period 2 pi/omega_a (Tail-beat-resolved model (Lighthill tip
    force + tail added mass; default variant) in a uniform water current) from t0, 64 RK4 steps (a loop in C), current
    w(t) = cur[0:2] + cur[2:4] (t - t0).

    ``x_end`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): state after one beat
    ``x_sub`` (6x64): states after each of the 64 RK4 steps (6 x 64; units of x)
    ``x_mean`` (6,): [X, Y, psi, V_cx, V_cy, omega_z] (m, m, rad, m/s, m/s, rad/s): beat mean of the state (trapezoid)
    """

    x_end: np.ndarray
    x_sub: np.ndarray
    x_mean: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ControllerStepJacobianResult(Result):
    """Outputs of ``controller_step_jacobian``: Jacobian of controller_step (sampled-data linearisation,
    robofish.runtime.sampled_data).

    ``J`` (8x10): d(tail, u, lam_next) / d(x, lam); x is the state the controller sees (8 x 10)
    """

    J: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class AveragedRk4JacobianResult(Result):
    """Outputs of ``averaged_rk4_jacobian``: Jacobian of one averaged_rk4 step (sampled-data linearisation).

    ``J`` (6x8): d x_next / d(x, u) (6 x 8)
    """

    J: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class ControllerStepIntegralJacobianResult(Result):
    """Outputs of ``controller_step_integral_jacobian``: Jacobian of controller_step_integral (sampled-data
    linearisation, robofish.runtime.sampled_data).

    ``J`` (10x12): d(tail, u, lam_next, xi_next) / d(x, lam, xi); x is the state the controller sees (10 x 12)
    """

    J: np.ndarray



# function name -> its result type
RESULT_TYPES: dict[str, type[Result]] = {
    "backstepping_law": BacksteppingLawResult,
    "aux_rhs": AuxRhsResult,
    "law_rates": LawRatesResult,
    "tail_map": TailMapResult,
    "tail_map_jacobian": TailMapJacobianResult,
    "tail_inverse": TailInverseResult,
    "controller_step": ControllerStepResult,
    "averaged_dynamics": AveragedDynamicsResult,
    "averaged_dynamics_jacobian": AveragedDynamicsJacobianResult,
    "averaged_dynamics_printed": AveragedDynamicsPrintedResult,
    "averaged_rk4": AveragedRk4Result,
    "path_speed_jet": PathSpeedJetResult,
    "resolved_dynamics": ResolvedDynamicsResult,
    "resolved_rk4": ResolvedRk4Result,
    "resolved_beat": ResolvedBeatResult,
    "resolved_beat_sensitivity": ResolvedBeatSensitivityResult,
    "resolved_dynamics_tip": ResolvedDynamicsTipResult,
    "resolved_rk4_tip": ResolvedRk4TipResult,
    "resolved_beat_tip": ResolvedBeatTipResult,
    "backstepping_law_integral": BacksteppingLawIntegralResult,
    "law_rates_integral": LawRatesIntegralResult,
    "controller_step_integral": ControllerStepIntegralResult,
    "reference_governor": ReferenceGovernorResult,
    "aux_update": AuxUpdateResult,
    "ekf_predict": EkfPredictResult,
    "ekf_update": EkfUpdateResult,
    "resolved_dynamics_current": ResolvedDynamicsCurrentResult,
    "resolved_beat_current": ResolvedBeatCurrentResult,
    "controller_step_jacobian": ControllerStepJacobianResult,
    "averaged_rk4_jacobian": AveragedRk4JacobianResult,
    "controller_step_integral_jacobian": ControllerStepIntegralJacobianResult,
}
