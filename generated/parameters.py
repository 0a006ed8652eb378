# GENERATED FILE -- DO NOT EDIT BY HAND. Regenerate with `make generate`.
# Rendered from templates/python/parameters.py.jinja by derivation/codegen/generate.py (CasADi 3.8.2, SymPy 1.14.0).

"""Model parameters p, gains k and controller configuration cfg: order, defaults, units, validation.

Defaults: Table I and Sec. IV of Castano & Tan. The gain conditions below were derived from the Lyapunov
analysis (derivation/lyapunov.py); the paper's own K_2 = 0.2 violates K_2 K_Ze > 1/4 (docs/errata.md).
"""

from __future__ import annotations

import operator
import warnings

import numpy as np

PARAM_NAMES = (
    "m_b", "m_ax", "m_ay", "J_bz", "J_az", "rho", "S", "C_D", "C_L", "K_D", "L", "d", "c", "K_f", "K_m", "omega_a",
)
PARAM_UNITS = (
    "kg", "kg", "kg", "kg m^2", "kg m^2", "kg/m^3", "m^2", "1", "1", "kg m^2", "m", "m", "m", "1", "1", "rad/s",
)
DEFAULT_PARAMS = np.array([
    0.725, -0.217, -0.7888, 0.00266, -0.000793, 1000.0, 0.03, 0.97, 3.9047, 0.0045, 0.071, 0.04, 0.105, 0.7, 0.45,
    9.42477796076938,
])
GAIN_NAMES = ("K_Xe", "K_Ze", "K_1", "K_2", "zeta_1", "zeta_2", "zeta_3", "zeta_4", "k_ze1", "k_ze2")
GAIN_UNITS = ("1/s", "1/s", "1/s", "1/s", "1/s", "1/s", "1/s", "1/s", "1", "s/m^2")
DEFAULT_GAINS = np.array([0.6, 0.7, 0.46, 0.2, 0.4, 0.8, 0.9, 0.9, 5.0, 63.3])
# Named gain sets: the paper's (Sec. IV) and the integral law's default (docs/derivation.md, "sampled-data map").
GAIN_PRESETS = {
    "paper": np.array([0.6, 0.7, 0.46, 0.2, 0.4, 0.8, 0.9, 0.9, 5.0, 63.3]),
    "sampled_data": np.array([0.37, 0.56, 0.15, 0.46, 0.4, 0.8, 0.9, 0.9, 4.2, 100.0]),
}
GAIN_PRESET_NOTES = {
    "paper": "the paper's gains (Sec. IV), as published (docs/errata.md)",
    "sampled_data": "chosen on the sampled-data map, the check that binds for the sampled loop (docs/derivation.md)",
}
# Gains of the integral law variant (controller_step_integral's ki; docs/derivation.md).
INTEGRAL_GAIN_NAMES = ("k_ix", "k_iy", "band_x", "band_y", "angle_max")
INTEGRAL_GAIN_UNITS = ("1/s", "rad/(m s)", "m", "m", "rad")
DEFAULT_INTEGRAL_GAINS = np.array([0.09, 0.23, 0.05, 0.05, 0.5])
# Desired-surge governor (reference_governor's gov; docs/derivation.md).
GOVERNOR_NAMES = ("rho_min", "g_min")
DEFAULT_GOVERNOR = np.array([0.4, 0.05])
DT_MAX = 5.0  # s, longest hold period accepted (cfg dt)
ZETA_DT_MAX = 16.0  # max(zeta_i) * dt for which the auxiliary update is exact
HALF_PI = 1.5707963267948966
CFG_NAMES = ("dt", "alpha0_min", "alpha0_max", "alpha_a_max")
CFG_UNITS = ("s", "rad", "rad", "rad")
DEFAULT_CFG = np.array([0.66, -0.8726646259971648, 0.8726646259971648, 0.5235987755982988])
# the gains of the hold rule (domain.HOLD)
_ZETA_INDEX = tuple(GAIN_NAMES.index(n) for n in ("zeta_1", "zeta_2", "zeta_3", "zeta_4"))
for _a in (DEFAULT_PARAMS, DEFAULT_GAINS, DEFAULT_INTEGRAL_GAINS, DEFAULT_GOVERNOR, DEFAULT_CFG,
           *GAIN_PRESETS.values()):
    _a.flags.writeable = False

_PARAM_RULES = {
    "m_b": "positive",
    "m_ax": "any",
    "m_ay": "any",
    "J_bz": "positive",
    "J_az": "any",
    "rho": "positive",
    "S": "positive",
    "C_D": "nonnegative",
    "C_L": "nonnegative",
    "K_D": "nonnegative",
    "L": "positive",
    "d": "positive",
    "c": "positive",
    "K_f": "positive",
    "K_m": "positive",
    "omega_a": "positive",
}
_GAIN_RULES = {
    "K_Xe": "positive",
    "K_Ze": "positive",
    "K_1": "positive",
    "K_2": "positive",
    "zeta_1": "positive",
    "zeta_2": "positive",
    "zeta_3": "positive",
    "zeta_4": "positive",
    "k_ze1": "positive",
    "k_ze2": "positive",
}
# Element rules (robofish_first_bad in the C API); each test is false for NaN.
_RULE_TESTS = {
    "any": lambda a: True,
    "positive": lambda a: a > 0,
    "nonnegative": lambda a: a >= 0,
    "negative_or_zero": lambda a: a <= 0,
    "negative": lambda a: a < 0,
}
_RULE_TEXT = {"any": "finite", "positive": "> 0", "nonnegative": ">= 0", "negative_or_zero": "<= 0", "negative": "< 0"}
# (condition on the dict `p` of parameter values, message); the same expressions as robofish_check_params.
_PARAM_COMBINATIONS = (
    (lambda p: (-p['m_ax'] + p['m_b'] > 0), "m1 = m_b - m_ax must be positive"),
    (lambda p: (-p['m_ay'] + p['m_b'] > 0), "m2 = m_b - m_ay must be positive"),
    (lambda p: (-p['J_az'] + p['J_bz'] > 0), "J3 = J_bz - J_az must be positive"),
)
# (cfg element, comparisons that must all hold, message): derivation/codegen/domain.py, the table
# robofish_check_cfg is rendered from. Operands: cfg element names, guard names (leading "-": negated), numbers.
CFG_RULES = (
    ("dt", (("dt", ">", "0"), ("dt", "<=", "DT_MAX")), "cfg 'dt' must be in (0, {DT_MAX}] s"),
    ("alpha0_min", (("alpha0_min", ">=", "-HALF_PI"),), "cfg needs -pi/2 <= alpha0_min < alpha0_max <= pi/2 (rad)"),
    (
        "alpha0_max", (("alpha0_max", ">", "alpha0_min"), ("alpha0_max", "<=", "HALF_PI")),
        "cfg needs -pi/2 <= alpha0_min < alpha0_max <= pi/2 (rad)",
    ),
    (
        "alpha_a_max", (("alpha_a_max", ">", "0"), ("alpha_a_max", "<=", "HALF_PI")),
        "cfg 'alpha_a_max' must be in (0, pi/2] rad",
    ),
)
# The same for the desired-surge governor's settings (robofish_check_governor).
GOV_RULES = (
    ("rho_min", (("rho_min", ">", "0"), ("rho_min", "<", "1")), "governor 'rho_min' must be in (0, 1)"),
    ("g_min", (("g_min", ">", "0"), ("g_min", "<=", "1")), "governor 'g_min' must be in (0, 1]"),
)
_GUARD_VALUES = {"DT_MAX": DT_MAX, "ZETA_DT_MAX": ZETA_DT_MAX, "HALF_PI": HALF_PI}
_OPS = {">": operator.gt, ">=": operator.ge, "<": operator.lt, "<=": operator.le}
# Each expression of k must be > 0 (derived: derivation/lyapunov.py).
GAIN_CONDITIONS = (
    ("K_Xe > 0", "V2' < 0 needs the X_e/Z_1 block of Q positive (eq. 45/60)", lambda k: k[0]),
    (
        "K_1*K_Xe - 1/4 > 0",
        "V2' < 0 needs det of the X_e/Z_1 block of Q positive (eq. 45/60)",
        lambda k: k[0]*k[2] - 1/4,
    ),
    ("K_Ze > 0", "V2' < 0 needs the Z_e/Z_2 block of Q positive (eq. 45/60)", lambda k: k[1]),
    (
        "K_2*K_Ze - 1/4 > 0",
        "V2' < 0 needs det of the Z_e/Z_2 block of Q positive (eq. 45/60)",
        lambda k: k[1]*k[3] - 1/4,
    ),
    ("zeta_1 > 0", "auxiliary system (lambda) must be Hurwitz when u = v", lambda k: k[4]),
    ("zeta_2 > 0", "auxiliary system (lambda) must be Hurwitz when u = v", lambda k: k[5]),
    ("zeta_3 > 0", "auxiliary system (lambda) must be Hurwitz when u = v", lambda k: k[6]),
    ("zeta_4 > 0", "auxiliary system (lambda) must be Hurwitz when u = v", lambda k: k[7]),
    ("k_ze1 > 0", "eq. 25 takes k_ze1 > 0", lambda k: k[8]),
    ("k_ze2 > 0", "eq. 25 takes k_ze2 > 0", lambda k: k[9]),
)
# Further conditions of the integral law (derivation/lyapunov.py integral_gain_conditions: the linearised zero
# dynamics of its integral states), on k and ki.
INTEGRAL_GAIN_CONDITIONS = (
    ("k_ix > 0", "along-track integral (X_e, xi_x) decays on E_x = 0", lambda k, ki: ki[0]),
    ("k_ze1*k_ze2 > 0", "lateral (Y_e, xi_y) on Z_e = 0: trace < 0 (per unit V_r^2)", lambda k, ki: k[8]*k[9]),
    ("k_iy > 0", "lateral (Y_e, xi_y) on Z_e = 0: det > 0 (per unit V_r)", lambda k, ki: ki[1]),
)


def _quoted(names: list[str]) -> str:
    """'a', 'b': element names for a message (as the single-name messages quote them)."""
    return ", ".join(f"'{n}'" for n in names)


def _in_precision(v: np.ndarray, names: tuple[str, ...], what: str, dtype: type) -> np.ndarray:
    """``v`` as the generated code of precision ``dtype`` sees it; ValueError naming non-finite elements
    (including finite float64 values that overflow ``dtype``)."""
    if dtype is np.float64:
        q = v
    else:
        with np.errstate(over="ignore"):
            q = v.astype(dtype)
    if np.isfinite(q).all():
        return q
    bad = [n for n, x in zip(names, q) if not np.isfinite(x)]
    if bad:
        over = [n for n, a, x in zip(names, v, q) if np.isfinite(a) and not np.isfinite(x)]
        why = f" ({_quoted(over)} overflow {np.dtype(dtype).name})" if over else ""
        raise ValueError(f"{what} {_quoted(bad)} must be finite{why}")
    return q


def _rule_masks(names: tuple[str, ...], rules: dict[str, str]) -> dict[str, np.ndarray]:
    masks = {r: np.array([rules[n] == r for n in names]) for r in _RULE_TESTS if r != "any"}
    return {r: m for r, m in masks.items() if m.any()}


def _scalars(q: np.ndarray, dtype: type) -> list:
    """Elements for scalar rules: Python floats in double (no overflow warnings), numpy scalars otherwise."""
    return q.tolist() if dtype is np.float64 else list(q)


def _const(x: float, dtype: type):
    return float(x) if dtype is np.float64 else dtype(x)


_PARAM_MASKS = _rule_masks(PARAM_NAMES, _PARAM_RULES)
_GAIN_MASKS = _rule_masks(GAIN_NAMES, _GAIN_RULES)


def _check_elements(q: np.ndarray, v: np.ndarray, names: tuple[str, ...], rules: dict[str, str],
                    masks: dict[str, np.ndarray], what: str) -> None:
    if all(_RULE_TESTS[r](q[m]).all() for r, m in masks.items()):  # vectorised fast path
        return
    for i, n in enumerate(names):
        if not _RULE_TESTS[rules[n]](q[i]):
            raise ValueError(f"{what} '{n}' must be {_RULE_TEXT[rules[n]]}, got {v[i]}")


def _vector(names: tuple[str, ...], defaults: np.ndarray, overrides: dict[str, float], what: str) -> np.ndarray:
    unknown = sorted(set(overrides) - set(names))
    if unknown:
        raise ValueError(f"unknown {what} {unknown}; expected names from {list(names)}")
    out = defaults.copy()
    for i, n in enumerate(names):
        if n in overrides:
            try:
                out[i] = float(overrides[n])
            except (TypeError, ValueError):
                raise ValueError(f"{what} '{n}' must be a number, got {overrides[n]!r}") from None
    bad = [n for n, x in zip(names, out) if not np.isfinite(x)]
    if bad:
        raise ValueError(f"{what} {_quoted(bad)} must be finite")
    return out


def validate_params(p: np.ndarray, dtype: type = np.float64) -> np.ndarray:
    """Check a parameter vector (order PARAM_NAMES); raise ValueError for non-physical values.

    The rules are those of robofish_check_params (element rules, combination rules), evaluated in ``dtype``
    (np.float32: as the float32 C API compares them)."""
    p = np.asarray(p, dtype=np.float64)
    if p.shape != (len(PARAM_NAMES),):
        raise ValueError(
            f"parameter vector must have shape ({len(PARAM_NAMES)},) in order {PARAM_NAMES}, got {p.shape}"
        )
    q = _in_precision(p, PARAM_NAMES, "parameters", dtype)
    _check_elements(q, p, PARAM_NAMES, _PARAM_RULES, _PARAM_MASKS, "parameter")
    values = dict(zip(PARAM_NAMES, _scalars(q, dtype)))
    with np.errstate(all="ignore"):  # float32 scalars may overflow (then compared as the C API does)
        for cond, msg in _PARAM_COMBINATIONS:
            if not cond(values):
                raise ValueError(f"non-physical parameters: {msg}")
    return p


def make_params(**overrides: float) -> np.ndarray:
    """Parameter vector p: Table I defaults with named overrides, validated."""
    return validate_params(_vector(PARAM_NAMES, DEFAULT_PARAMS, overrides, "parameter"))


def gain_violations(k: np.ndarray, ki: np.ndarray | None = None) -> list[tuple[str, float, str]]:
    """Violated continuous-time gain conditions as (condition, value, reason); empty: all hold. The conditions
    of the Lyapunov analysis and auxiliary system, and with ``ki`` also the integral law's."""
    k = np.asarray(k, dtype=np.float64)
    if k.shape != (len(GAIN_NAMES),):
        raise ValueError(f"gain vector must have shape ({len(GAIN_NAMES)},) in order {GAIN_NAMES}, got {k.shape}")
    out = []
    for text, why, fn in GAIN_CONDITIONS:
        value = float(fn(k))
        if not value > 0:
            out.append((text, value, why))
    if ki is not None:
        ki = np.asarray(ki, dtype=np.float64)
        for text, why, fn2 in INTEGRAL_GAIN_CONDITIONS:
            value = float(fn2(k, ki))
            if not value > 0:
                out.append((text, value, why))
    return out


def check_gains(k: np.ndarray, ki: np.ndarray | None = None) -> list[str]:
    """Violated continuous-time gain conditions as sentences (empty list: all hold); see ``gain_violations``.
    The sampled-data margin is robofish.runtime.sampled_data (``robofish gains``)."""
    return [f"{text} violated (value {value:.6g}): {why}" for text, value, why in gain_violations(k, ki)]


def preset_of(k: np.ndarray) -> str | None:
    """The GAIN_PRESETS name whose gains equal ``k`` exactly, else None."""
    k = np.asarray(k, dtype=np.float64)
    return next((name for name, g in GAIN_PRESETS.items() if k.shape == g.shape and np.array_equal(k, g)), None)


def _warn_gains(k: np.ndarray, what: str) -> None:
    """One GainConditionWarning for all violated conditions of ``k`` (none if all hold)."""
    bad = gain_violations(k)
    if bad:
        msg = (f"{what} violates " + "; ".join(f"{t} (value {v:.3g})" for t, v, _ in bad)
               + ": the continuous-time Lyapunov guarantee does not hold (" + "; ".join(w for _, _, w in bad) + ")")
        warnings.warn(GainConditionWarning(msg, what, tuple(t for t, _, _ in bad), tuple(v for _, v, _ in bad)),
                      stacklevel=3)


def validate_gains(k: np.ndarray, warn: bool = True, dtype: type = np.float64) -> np.ndarray:
    """Check a gain vector: non-finite gains or gains violating their rule (> 0) raise (robofish_check_gains,
    evaluated in ``dtype``); Lyapunov violations warn (one GainConditionWarning)."""
    k = np.asarray(k, dtype=np.float64)
    if k.shape != (len(GAIN_NAMES),):
        raise ValueError(f"gain vector must have shape ({len(GAIN_NAMES)},) in order {GAIN_NAMES}, got {k.shape}")
    q = _in_precision(k, GAIN_NAMES, "gains", dtype)
    _check_elements(q, k, GAIN_NAMES, _GAIN_RULES, _GAIN_MASKS, "gain")
    if warn:
        name = preset_of(k)
        _warn_gains(k, f"gain preset {name!r}" if name else "the gain set")
    return k


def make_gains(warn: bool = True, preset: str = "paper", **overrides: float) -> np.ndarray:
    """Gain vector k: the named ``preset`` (GAIN_PRESETS) with named overrides; warns (one
    GainConditionWarning naming the preset) for violated conditions."""
    if preset not in GAIN_PRESETS:
        raise ValueError(f"unknown gain preset {preset!r}; expected one of {sorted(GAIN_PRESETS)}")
    k = validate_gains(_vector(GAIN_NAMES, GAIN_PRESETS[preset], overrides, "gain"), warn=False)
    if warn:
        changed = sorted(n for n in overrides if n in GAIN_NAMES)
        _warn_gains(k, f"gain preset {preset!r}" + (f" with {', '.join(changed)} changed" if changed else ""))
    return k


def validate_integral_gains(ki: np.ndarray, dtype: type = np.float64) -> np.ndarray:
    """Check the integral law's gains ki (order INTEGRAL_GAIN_NAMES): finite and > 0 (in ``dtype``), else ValueError."""
    ki = np.asarray(ki, dtype=np.float64)
    if ki.shape != (len(INTEGRAL_GAIN_NAMES),):
        raise ValueError(
            f"integral gain vector must have shape ({len(INTEGRAL_GAIN_NAMES)},) in order {INTEGRAL_GAIN_NAMES}, "
            f"got {ki.shape}"
        )
    q = _scalars(_in_precision(ki, INTEGRAL_GAIN_NAMES, "integral gains", dtype), dtype)
    bad = [n for n, x in zip(INTEGRAL_GAIN_NAMES, q) if not x > 0]
    if bad:
        raise ValueError(f"integral gains {_quoted(bad)} must be finite and > 0")
    return ki


def make_integral_gains(**overrides: float) -> np.ndarray:
    """Integral-law gain vector ki: the defaults with named overrides, validated."""
    return validate_integral_gains(_vector(INTEGRAL_GAIN_NAMES, DEFAULT_INTEGRAL_GAINS, overrides, "integral gain"))


def validate_governor(gov: np.ndarray, dtype: type = np.float64) -> np.ndarray:
    """Check the governor settings [rho_min, g_min]: 0 < rho_min < 1, 0 < g_min <= 1 (GOV_RULES, the table
    robofish_check_governor is rendered from; evaluated in ``dtype``), else ValueError."""
    gov = np.asarray(gov, dtype=np.float64)
    if gov.shape != (len(GOVERNOR_NAMES),):
        raise ValueError(
            f"governor vector must have shape ({len(GOVERNOR_NAMES)},) in order {GOVERNOR_NAMES}, got {gov.shape}"
        )
    q = _scalars(_in_precision(gov, GOVERNOR_NAMES, "governor settings", dtype), dtype)
    _apply_rules(q, gov, GOVERNOR_NAMES, GOV_RULES, dtype)
    return gov


def make_governor(**overrides: float) -> np.ndarray:
    """Governor settings [rho_min, g_min]: the defaults with named overrides, validated."""
    return validate_governor(_vector(GOVERNOR_NAMES, DEFAULT_GOVERNOR, overrides, "governor setting"))


def validate_cfg(cfg: np.ndarray, dtype: type = np.float64) -> np.ndarray:
    """Check cfg = [dt, alpha0_min, alpha0_max, alpha_a_max] (s, rad): 0 < dt <= DT_MAX,
    -pi/2 <= alpha0_min < alpha0_max <= pi/2, 0 < alpha_a_max <= pi/2 (CFG_RULES, the table robofish_check_cfg
    is rendered from; evaluated in ``dtype``)."""
    c = np.asarray(cfg, dtype=np.float64)
    if c.shape != (len(CFG_NAMES),):
        raise ValueError(f"cfg must have shape ({len(CFG_NAMES)},) in order {CFG_NAMES}, got {c.shape}")
    q = _scalars(_in_precision(c, CFG_NAMES, "cfg entries", dtype), dtype)
    _apply_rules(q, c, CFG_NAMES, CFG_RULES, dtype)
    return c


_COMPILED: dict[tuple[tuple[str, ...], type], list] = {}


def _apply_rules(q: list, values: np.ndarray, names: tuple[str, ...], rules: tuple, dtype: type) -> None:
    """Raise ValueError with the message of the first rule of ``rules`` that the scalars ``q`` fail."""
    for comparisons, msg, used in _compiled_rules(names, rules, dtype):
        if not all(op(q[a] if ca else a, q[b] if cb else b) for ca, a, op, cb, b in comparisons):
            got = ", ".join(f"{n} = {values[names.index(n)]}" for n in used)
            raise ValueError(f"{msg.format(**_GUARD_VALUES)}, got {got}")


def _compiled_rules(names: tuple[str, ...], rules: tuple, dtype: type) -> list:
    """``rules`` with each operand resolved once per precision: (is_element_index, index or constant) pairs."""
    key = (names, dtype)
    if key not in _COMPILED:

        def operand(tok: str) -> tuple[bool, object]:
            neg, name = (tok[0] == "-", tok.lstrip("-"))
            if name in names:
                if neg:
                    raise ValueError(f"negated operand {tok!r} is not supported")
                return True, names.index(name)
            x = _const(_GUARD_VALUES[name] if name in _GUARD_VALUES else float(name), dtype)
            return False, -x if neg else x

        compiled = []
        for _element, comparisons, msg in rules:
            cmps = [(*operand(a), _OPS[op], *operand(b)) for a, op, b in comparisons]
            used = tuple(dict.fromkeys(t for cmp in comparisons for t in (cmp[0], cmp[2]) if t in names))
            compiled.append((cmps, msg, used))
        _COMPILED[key] = compiled
    return _COMPILED[key]


def check_hold(k: np.ndarray, dt: float, dtype: type = np.float64) -> None:
    """The auxiliary update is exact only for max(zeta_i) * dt <= ZETA_DT_MAX; raise ValueError otherwise
    (robofish_dt_ok's cross rule, the product evaluated in ``dtype``)."""
    zetas = _scalars(np.asarray(k, dtype=np.float64)[list(_ZETA_INDEX)].astype(dtype), dtype)
    zeta_max = max(zetas)
    with np.errstate(all="ignore"):  # float32 product may overflow (then compared as the C API does)
        ok = zeta_max * _const(dt, dtype) <= _const(ZETA_DT_MAX, dtype)
    if not ok:
        name = GAIN_NAMES[_ZETA_INDEX[zetas.index(zeta_max)]]
        raise ValueError(
            f"max(zeta_i) * dt = {name} * dt = {float(zeta_max):g} * {float(dt):g} exceeds {ZETA_DT_MAX:g}: the "
            "auxiliary update would not be exact; shorten dt or lower the zeta gains"
        )


def make_cfg(**overrides: float) -> np.ndarray:
    """Controller configuration cfg = [dt, alpha0_min, alpha0_max, alpha_a_max] (s, rad), validated."""
    return validate_cfg(_vector(CFG_NAMES, DEFAULT_CFG, overrides, "cfg entry"))


class GainConditionWarning(UserWarning):
    """A gain set violates a condition of the Lyapunov analysis (the guarantee is lost, the law still runs).

    ``gains`` names the set (e.g. "gain preset 'paper'"), ``conditions`` the violated conditions and ``values``
    their values (each must be > 0)."""

    def __init__(self, message: str, gains: str = "", conditions: tuple[str, ...] = (), values: tuple[float, ...] = ()):
        super().__init__(message)
        self.gains, self.conditions, self.values = gains, conditions, values
