# GENERATED FILE -- DO NOT EDIT BY HAND. Regenerate with `make generate`.
# Rendered from templates/python/init.py.jinja by derivation/codegen/generate.py (CasADi 3.8.2, SymPy 1.14.0).

"""Generated code of robofish: callables, defaults and parameter handling (no SymPy at run time).

>>> from robofish.generated import backstepping_law, DEFAULT_PARAMS, DEFAULT_GAINS
>>> r = backstepping_law(x, lam, ref, DEFAULT_PARAMS, DEFAULT_GAINS); r.v, r.eta

Functions (docs/interfaces.md has the vector orders):
- ``backstepping_law(x, lam, ref, p, k)`` -> v, Xe, Ye, psie, Ze, mu, tau, eta, delta, Z1, Z2, V2, ref_slow,
  eta_singular
- ``aux_rhs(x, lam, ref, u, v, p, k)`` -> lam_dot
- ``law_rates(x, lam, ref, u, v, p, k)`` -> rates
- ``tail_map(tail)`` -> u
- ``tail_map_jacobian(tail)`` -> J
- ``tail_inverse(v, cfg)`` -> tail, u, saturated
- ``controller_step(x, lam, ref, p, k, cfg)`` -> tail, u, v, lam_next, flags, eta
- ``averaged_dynamics(x, u, p)`` -> xdot
- ``averaged_dynamics_jacobian(x, u, p)`` -> A, B
- ``averaged_dynamics_printed(x, u, p)`` -> xdot
- ``averaged_rk4(x, u, p, h)`` -> x_next
- ``path_speed_jet(ref)`` -> ur
- ``resolved_dynamics(x, alpha_jet, p)`` -> xdot
- ``resolved_rk4(x, t, h, tail, p)`` -> x_next
- ``resolved_beat(x, t0, tail, p)`` -> x_end, x_sub, x_mean
- ``resolved_beat_sensitivity(x, t0, tail, p)`` -> x_end, x_mean, J_end, J_mean
- ``resolved_dynamics_tip(x, alpha_jet, p)`` -> xdot
- ``resolved_rk4_tip(x, t, h, tail, p)`` -> x_next
- ``resolved_beat_tip(x, t0, tail, p)`` -> x_end, x_sub, x_mean
- ``backstepping_law_integral(x, lam, xi, ref, p, k, ki)`` -> v, Xe, Ye, psie, Ex, Ze, mu, tau, eta, delta, Z1, Z2, V2,
  xi_dot, ref_slow, eta_singular
- ``law_rates_integral(x, lam, xi, ref, u, v, p, k, ki)`` -> rates
- ``controller_step_integral(x, lam, xi, ref, p, k, ki, cfg)`` -> tail, u, v, lam_next, xi_next, flags, eta
- ``reference_governor(x, ref, p, k, gov)`` -> ref_gov, g, rho, rho_nominal, governed
- ``aux_update(lam, delta, k, cfg)`` -> lam_next
- ``ekf_predict(x, cov, u, p, h, q)`` -> x_next, cov_next, F
- ``ekf_update(x, cov, z, r)`` -> x_upd, cov_upd, innovation, nis
- ``resolved_dynamics_current(x, alpha_jet, p, w)`` -> xdot
- ``resolved_beat_current(x, t0, tail, p, cur)`` -> x_end, x_sub, x_mean
- ``controller_step_jacobian(x, lam, ref, p, k, cfg)`` -> J
- ``averaged_rk4_jacobian(x, u, p, h)`` -> J
- ``controller_step_integral_jacobian(x, lam, xi, ref, p, k, ki, cfg)`` -> J
"""

import threading
from typing import TYPE_CHECKING

from . import results
from ._backend import BackendError, BackendWarning, GeneratedFunction, Result, casadi_function, library, load
from ._spec import FUNCTIONS
from .parameters import (
    CFG_NAMES,
    DEFAULT_CFG,
    DEFAULT_GAINS,
    DEFAULT_GOVERNOR,
    DEFAULT_INTEGRAL_GAINS,
    DEFAULT_PARAMS,
    GAIN_CONDITIONS,
    GAIN_NAMES,
    GAIN_PRESET_NOTES,
    GAIN_PRESETS,
    GOVERNOR_NAMES,
    INTEGRAL_GAIN_NAMES,
    PARAM_NAMES,
    GainConditionWarning,
    check_gains,
    check_hold,
    gain_violations,
    make_cfg,
    make_gains,
    make_governor,
    make_integral_gains,
    make_params,
    preset_of,
    validate_cfg,
    validate_gains,
    validate_governor,
    validate_integral_gains,
    validate_params,
)

# The callables are created on first use (PEP 562): importing this package compiles nothing; the C library is
# built (or taken from the cache) when the first function is used. ``dir()`` lists them.
FUNCTION_NAMES = (
    "backstepping_law", "aux_rhs", "law_rates", "tail_map", "tail_map_jacobian", "tail_inverse", "controller_step",
    "averaged_dynamics", "averaged_dynamics_jacobian", "averaged_dynamics_printed", "averaged_rk4", "path_speed_jet",
    "resolved_dynamics", "resolved_rk4", "resolved_beat", "resolved_beat_sensitivity", "resolved_dynamics_tip",
    "resolved_rk4_tip", "resolved_beat_tip", "backstepping_law_integral", "law_rates_integral",
    "controller_step_integral", "reference_governor", "aux_update", "ekf_predict", "ekf_update",
    "resolved_dynamics_current", "resolved_beat_current", "controller_step_jacobian", "averaged_rk4_jacobian",
    "controller_step_integral_jacobian",
)
_LOAD_LOCK = threading.Lock()

if TYPE_CHECKING:  # each callable with its own result type (the attributes themselves come from __getattr__)
    backstepping_law: GeneratedFunction[results.BacksteppingLawResult]
    aux_rhs: GeneratedFunction[results.AuxRhsResult]
    law_rates: GeneratedFunction[results.LawRatesResult]
    tail_map: GeneratedFunction[results.TailMapResult]
    tail_map_jacobian: GeneratedFunction[results.TailMapJacobianResult]
    tail_inverse: GeneratedFunction[results.TailInverseResult]
    controller_step: GeneratedFunction[results.ControllerStepResult]
    averaged_dynamics: GeneratedFunction[results.AveragedDynamicsResult]
    averaged_dynamics_jacobian: GeneratedFunction[results.AveragedDynamicsJacobianResult]
    averaged_dynamics_printed: GeneratedFunction[results.AveragedDynamicsPrintedResult]
    averaged_rk4: GeneratedFunction[results.AveragedRk4Result]
    path_speed_jet: GeneratedFunction[results.PathSpeedJetResult]
    resolved_dynamics: GeneratedFunction[results.ResolvedDynamicsResult]
    resolved_rk4: GeneratedFunction[results.ResolvedRk4Result]
    resolved_beat: GeneratedFunction[results.ResolvedBeatResult]
    resolved_beat_sensitivity: GeneratedFunction[results.ResolvedBeatSensitivityResult]
    resolved_dynamics_tip: GeneratedFunction[results.ResolvedDynamicsTipResult]
    resolved_rk4_tip: GeneratedFunction[results.ResolvedRk4TipResult]
    resolved_beat_tip: GeneratedFunction[results.ResolvedBeatTipResult]
    backstepping_law_integral: GeneratedFunction[results.BacksteppingLawIntegralResult]
    law_rates_integral: GeneratedFunction[results.LawRatesIntegralResult]
    controller_step_integral: GeneratedFunction[results.ControllerStepIntegralResult]
    reference_governor: GeneratedFunction[results.ReferenceGovernorResult]
    aux_update: GeneratedFunction[results.AuxUpdateResult]
    ekf_predict: GeneratedFunction[results.EkfPredictResult]
    ekf_update: GeneratedFunction[results.EkfUpdateResult]
    resolved_dynamics_current: GeneratedFunction[results.ResolvedDynamicsCurrentResult]
    resolved_beat_current: GeneratedFunction[results.ResolvedBeatCurrentResult]
    controller_step_jacobian: GeneratedFunction[results.ControllerStepJacobianResult]
    averaged_rk4_jacobian: GeneratedFunction[results.AveragedRk4JacobianResult]
    controller_step_integral_jacobian: GeneratedFunction[results.ControllerStepIntegralJacobianResult]



def __getattr__(name: str) -> GeneratedFunction:
    if name not in FUNCTION_NAMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    with _LOAD_LOCK:
        if name not in globals():
            globals()[name] = load(name)
    return globals()[name]


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(FUNCTION_NAMES))


GUARDS = {
    "V_MIN": 0.0001, "ETA_FLOOR_REL": 0.001, "NEWTON_ITERATIONS": 6, "GOVERNOR_BISECTIONS": 10, "EXPM_DEGREE": 8,
    "EXPM_SQUARINGS": 5, "ZETA_DT_MAX": 16.0, "DT_MAX": 5.0, "SAT_TOL": 1e-05, "N_SUB_BEAT": 64,
    "HALF_PI": 1.5707963267948966,
}

__all__ = [
    "BackendError", "BackendWarning", "GeneratedFunction", "Result", "casadi_function", "library", "load", "FUNCTIONS",
    "CFG_NAMES", "DEFAULT_CFG", "DEFAULT_GAINS", "DEFAULT_GOVERNOR", "DEFAULT_INTEGRAL_GAINS", "DEFAULT_PARAMS",
    "GAIN_CONDITIONS", "GAIN_NAMES", "GAIN_PRESETS", "GAIN_PRESET_NOTES", "GOVERNOR_NAMES", "INTEGRAL_GAIN_NAMES",
    "PARAM_NAMES", "GainConditionWarning", "check_gains", "check_hold", "gain_violations", "make_cfg", "make_gains",
    "make_governor", "make_integral_gains", "make_params", "preset_of", "validate_cfg", "validate_gains",
    "validate_governor", "validate_integral_gains", "validate_params", "GUARDS", "FUNCTION_NAMES", "results",
    "backstepping_law",
    "aux_rhs",
    "law_rates",
    "tail_map",
    "tail_map_jacobian",
    "tail_inverse",
    "controller_step",
    "averaged_dynamics",
    "averaged_dynamics_jacobian",
    "averaged_dynamics_printed",
    "averaged_rk4",
    "path_speed_jet",
    "resolved_dynamics",
    "resolved_rk4",
    "resolved_beat",
    "resolved_beat_sensitivity",
    "resolved_dynamics_tip",
    "resolved_rk4_tip",
    "resolved_beat_tip",
    "backstepping_law_integral",
    "law_rates_integral",
    "controller_step_integral",
    "reference_governor",
    "aux_update",
    "ekf_predict",
    "ekf_update",
    "resolved_dynamics_current",
    "resolved_beat_current",
    "controller_step_jacobian",
    "averaged_rk4_jacobian",
    "controller_step_integral_jacobian",
]
