"""Golden vectors for the C API: closed-loop runs on the averaged model plus edge and error cases.

Expected outputs come from the Python runtime's generated callable ``robofish.generated.controller_step``
(the same CasADi function the C code is generated from), the plant from ``averaged_rk4``.

Writes (deterministic, exact: every number as a C99/Python hex float):
- ``golden.txt``: one case per line, read by the host harness (``robofish_test_harness.c``);
- ``golden_vectors.c``: the same cases as a C array for the firmware (``robofish_fw_main.c``);
- ``golden_integral.txt`` / ``golden_integral_vectors.c``: the integral law's and the governor's cases
  (embedded/golden_integral.py, its own line format).

Line format (whitespace separated): ``name status dt x[6] lam[4] ref[11] p[16] k[10] cfg[4] tail[2] u[2] v[2]
lam_next[4] flags[3]``. ``status`` is the expected status bitmask (robofish.h): for valid inputs
saturated|ref_slow<<1|eta_singular<<2 from the Python flags, plus GV_ILL_CONDITIONED_F32 (0x10000) when the
outputs are not determined to float32 precision (float32 checks then test only the invariants); for rejected inputs
the error bit, and the expected outputs are the documented safe output (tail = (clip(0), 0), u = v = 0,
lam_next = lam per finite element else 0, flags 0). ERR_PARAM/ERR_GAIN/ERR_CFG mean init must reject the case's
p/k/cfg (then step returns ERR_NOT_INIT, tail (0, 0)); ERR_LAM means the case's non-finite lambda is written into
the struct directly.
Every rejection is cross-checked against the Python runtime (its controller_step must raise ValueError for the
same inputs, and accept the valid ones), so the C rules and the Python rules are the same.
Tolerances come from derivation/codegen/api_tables.py (TOLERANCES), the one source; sizes and status bits from the
generated spec (robofish.generated._spec); the paper's line and circle (eq. 61) from robofish.runtime.trajectories.
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys

import numpy as np

from robofish.derivation.codegen.c_api import TOLERANCES
from robofish.generated import _spec
from robofish.runtime import trajectories

_STEP = _spec.FUNCTIONS["controller_step"]
# Element counts of the line format, from the generated function's spec: inputs x lam ref p k cfg, outputs
# tail u v lam_next flags (eta is not compared).
GOLDEN_OUTPUTS = ("tail", "u", "v", "lam_next", "flags")
N_IN = tuple(rows * cols for _name, rows, cols, _doc, _els in _STEP["inputs"])
N_OUT = tuple(next(r * c for n, r, c, _d, _e in _STEP["outputs"] if n == name) for name in GOLDEN_OUTPUTS)
_BIT = {name: bit for name, (bit, _msg, _err) in _spec.STATUS.items()}
ST_SAT, ST_SLOW, ST_ETA = _BIT["SATURATED"], _BIT["REF_SLOW"], _BIT["ETA_SINGULAR"]
ERR_X, ERR_REF, ERR_DT, ERR_LAM = _BIT["ERR_X"], _BIT["ERR_REF"], _BIT["ERR_DT"], _BIT["ERR_LAM"]
ERR_PARAM, ERR_GAIN, ERR_CFG = _BIT["ERR_PARAM"], _BIT["ERR_GAIN"], _BIT["ERR_CFG"]
# Not a robofish status bit: marks a case whose outputs are not determined to float32 precision (the double
# result at float32-rounded inputs differs from the double result by more than half the float32
# tolerance, in the same metric, e.g. at the sign decision of the eta guard). float32 checks skip the numeric
# comparison for it (invariants only).
GV_ILL_CONDITIONED_F32 = 0x10000
_T32 = TOLERANCES["float32"]
COND_TAIL, COND_OTHER = _T32["tail"] / 2, _T32["other"] / 2


def _metric(a, b, floor: float) -> float:
    """max over elements of |a - b| / max(|b|, floor) (the metric of the C harness and firmware)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b) / np.maximum(np.abs(b), floor))) if a.size else 0.0


FORMAT_VERSION = 1


class Backend:
    """The generated Python callables the golden vectors come from (the code the C is generated from)."""

    name = "robofish.generated"

    def __init__(self) -> None:
        import robofish.generated as g  # noqa: PLC0415

        self._g = g
        self.p = np.asarray(g.DEFAULT_PARAMS, float)
        self.k = np.asarray(g.DEFAULT_GAINS, float)
        self.cfg = np.asarray(g.DEFAULT_CFG, float)

    def step(self, x, lam, ref, p, k, cfg) -> dict:
        """controller_step outputs as float64 arrays."""
        o = self._g.controller_step(x, lam, ref, p, k, cfg)
        return {n: np.asarray(getattr(o, n), float).ravel() for n in ("tail", "u", "v", "lam_next", "flags")}

    def rk4(self, x, u, p, h) -> np.ndarray:
        return np.asarray(self._g.averaged_rk4(x, u, p, np.float64(h)).x_next, float)

    def eta(self, x, lam, ref, p, k) -> float:
        return float(self._g.backstepping_law(x, lam, ref, p, k).eta)

    def path_speed(self, ref) -> np.ndarray:
        return np.asarray(self._g.path_speed_jet(ref).ur, float)


def reference(kind: str, t: float) -> np.ndarray:
    """Reference jet at time t (X, Y jets up to the 3rd derivative; u_r filled by _with_speed).

    line and circle are the paper's eq. 61 (u_r = 0.02 m/s; R1 = 0.2 m, omega_r = 0.09 rad/s); sine and fast are
    extra paths (a weave, and a 0.05 m/s line that keeps the controller saturated); rest is a parked reference."""
    if kind in ("line", "circle"):  # eq. 61 with the paper's values (runtime.trajectories' defaults)
        ref = trajectories.make(kind).jet(t)
        ref[8:11] = 0.0
        return ref
    if kind == "sine":
        V, A, w = 0.02, 0.05, 0.05
        s, c = math.sin(w * t), math.cos(w * t)
        X = [V * t, V, 0.0, 0.0]
        Y = [A * s, A * w * c, -A * w * w * s, -A * w**3 * c]
    elif kind == "fast":
        V = 0.05
        X = [V * t, V, 0.0, 0.0]
        Y = [0.1, 0.0, 0.0, 0.0]
    elif kind == "rest":
        X = [0.3, 0.0, 0.0, 0.0]
        Y = [-0.2, 0.0, 0.0, 0.0]
    else:
        raise ValueError(kind)
    return np.array(X + Y + [0.0, 0.0, 0.0])


def _with_speed(be: Backend, ref: np.ndarray) -> np.ndarray:
    ref = ref.copy()
    ref[8:11] = be.path_speed(ref)
    return ref


def _status(flags: np.ndarray) -> int:
    return (ST_SAT if flags[0] > 0.5 else 0) | (ST_SLOW if flags[1] > 0.5 else 0) | (ST_ETA if flags[2] > 0.5 else 0)


def _case(be: Backend, name, x, lam, ref, p, k, cfg, dt=None):
    cfg = np.asarray(cfg, float).copy()
    dt = float(cfg[0]) if dt is None else float(dt)
    cfg_step = cfg.copy()
    cfg_step[0] = dt
    o = be.step(np.asarray(x, float), np.asarray(lam, float), np.asarray(ref, float), p, k, cfg_step)
    outs = [o["tail"], o["u"], o["v"], o["lam_next"], o["flags"]]
    if not all(np.all(np.isfinite(v)) for v in outs):
        raise RuntimeError(f"golden case {name}: Python controller_step returned non-finite outputs")
    status = _status(o["flags"])
    r32 = lambda v: np.asarray(v, float).astype(np.float32).astype(float)  # noqa: E731
    cfg32 = r32(cfg_step)
    o32 = be.step(r32(x), r32(lam), r32(ref), r32(p), r32(k), cfg32)
    if (_metric(o32["tail"], o["tail"], _T32["floor_tail"]) > COND_TAIL
            or max(_metric(o32[n], o[n], _T32["floor_other"]) for n in ("u", "v", "lam_next")) > COND_OTHER):
        status |= GV_ILL_CONDITIONED_F32
    return {"name": name, "status": status, "dt": dt,
            "inputs": [np.asarray(v, float) for v in (x, lam, ref, p, k, cfg)], "outputs": outs}


def _python_rejects(be: Backend, x, lam, ref, p, k, cfg) -> bool:
    """True when the Python runtime's controller_step refuses these inputs (ValueError)."""
    try:
        be.step(np.asarray(x, float), np.asarray(lam, float), np.asarray(ref, float), np.asarray(p, float),
                np.asarray(k, float), np.asarray(cfg, float))
    except ValueError:
        return True
    return False


def _error_case(name, status, x, lam, ref, p, k, cfg, dt, be: Backend | None = None):
    """A rejected input: the expected safe output. With be, the Python runtime must reject it too (the same
    domain rules): for ERR_DT with the per-call dt in cfg, for init errors with the case's cfg, and for
    ERR_DT the cfg itself must be accepted (init succeeds in C)."""
    cfg = np.asarray(cfg, float)
    lam = np.asarray(lam, float)
    init_err = status & (ERR_PARAM | ERR_GAIN | ERR_CFG)
    if be is not None:
        cfg_step = cfg.copy()
        cfg_step[0] = dt
        finite = all(np.all(np.isfinite(v)) for v in (x, lam, ref))
        if init_err:
            assert _python_rejects(be, np.zeros(6), np.zeros(4), np.zeros(11), p, k, cfg), name
        elif status & ERR_DT and finite:
            assert _python_rejects(be, x, lam, ref, p, k, cfg_step), name
            assert not _python_rejects(be, x, lam, ref, p, k, cfg), name
    a0 = 0.0 if init_err else min(max(0.0, cfg[1]), cfg[2])
    outs = [np.array([a0, 0.0]), np.zeros(2), np.zeros(2),
            np.zeros(4) if init_err else np.where(np.isfinite(lam), lam, 0.0), np.zeros(3)]
    return {"name": name, "status": status, "dt": float(dt),
            "inputs": [np.asarray(v, float) for v in (x, lam, ref, p, k, cfg)], "outputs": outs}


def closed_loop(be: Backend, kind: str, x0, n_steps: int, n_sub: int = 4, p=None, k=None, cfg=None, tag=None):
    """Run the controller on the averaged model (ZOH of u over dt, n_sub RK4 steps); one case per step.
    p, k, cfg default to the generated defaults (the plant uses the same p as the controller)."""
    p = be.p if p is None else np.asarray(p, float)
    k = be.k if k is None else np.asarray(k, float)
    cfg = be.cfg if cfg is None else np.asarray(cfg, float)
    tag = tag or kind
    dt = float(cfg[0])
    x = np.asarray(x0, float)
    lam = np.zeros(4)
    cases = []
    for i in range(n_steps):
        ref = _with_speed(be, reference(kind, i * dt))
        c = _case(be, f"{tag}_{i:03d}", x, lam, ref, p, k, cfg)
        cases.append(c)
        u = c["outputs"][1]
        for _ in range(n_sub):
            x = be.rk4(x, u, p, dt / n_sub)
        if not np.all(np.isfinite(x)):
            raise RuntimeError(f"closed loop {tag} diverged at step {i}")
        lam = c["outputs"][3]
    return cases


def edge_cases(be: Backend):
    p, k, cfg = be.p, be.k, be.cfg
    cases = []
    ref_line = _with_speed(be, reference("line", 10.0))
    ref_circ = _with_speed(be, reference("circle", 7.0))
    x_near = np.array([0.45, 0.12, 0.05, 0.03, 0.0, 0.01])
    lam0 = np.zeros(4)
    cases.append(_case(be, "zeros", np.zeros(6), lam0, np.zeros(11), p, k, cfg))
    cases.append(_case(be, "ref_at_rest", x_near, lam0, reference("rest", 0.0), p, k, cfg))
    cases.append(_case(be, "ref_at_rest_moving", np.array([0.3, -0.1, 1.0, 0.05, 0.01, 0.2]), lam0,
                       reference("rest", 0.0), p, k, cfg))
    r = ref_line.copy()
    r[1] = 1e-9
    r[5] = 0.0
    r[8:11] = [1e-9, 0, 0]
    cases.append(_case(be, "ref_speed_1e-9", x_near, lam0, r, p, k, cfg))
    cases.append(
        _case(be, "large_error_saturates", np.array([-3.0, 2.0, 2.5, 0.0, 0.0, 0.0]), lam0, ref_line, p, k, cfg)
    )
    cases.append(_case(be, "behind_reference", np.array([2.0, 0.0, 3.0, 0.0, 0.0, 0.0]), lam0, ref_line, p, k, cfg))
    cases.append(_case(be, "psi_wrapped", np.array([0.45, 0.12, 0.05 + 8 * math.pi, 0.03, 0.0, 0.01]), lam0,
                       ref_line, p, k, cfg))
    cases.append(_case(be, "large_lambda", x_near, np.array([0.5, -0.2, 0.3, 0.1]), ref_circ, p, k, cfg))
    cases.append(_case(be, "fast_yaw", np.array([0.4, 0.1, 0.2, 0.08, 0.02, 2.0]), lam0, ref_circ, p, k, cfg))
    cases.append(_case(be, "far_away_1e3", np.array([1e3, -1e3, 0.3, 0.05, 0.0, 0.0]), lam0, ref_line, p, k, cfg))
    cases.append(_case(be, "short_dt", x_near, np.array([0.01, 0.0, -0.02, 0.0]), ref_line, p, k, cfg, dt=1e-3))
    cases.append(_case(be, "long_dt", x_near, np.array([0.01, 0.0, -0.02, 0.0]), ref_line, p, k, cfg, dt=5.0))
    # near-singular eta: bisection along a few state directions for a sign change of the law's eta
    found = False
    for axis, lo_, hi_ in ((0, -0.2, 0.2), (1, -0.2, 0.2), (3, -1.0, 1.0), (2, -3.0, 3.0)):
        if found:
            break
        xs = x_near.copy()
        grid = np.linspace(lo_, hi_, 401) + xs[axis]
        vals = []
        for g_ in grid:
            xs[axis] = g_
            vals.append(be.eta(xs, lam0, ref_line, p, k))
        for i in range(len(grid) - 1):
            if np.sign(vals[i]) != np.sign(vals[i + 1]) and np.isfinite(vals[i]) and np.isfinite(vals[i + 1]):
                lo, hi = grid[i], grid[i + 1]
                for _ in range(80):
                    mid = 0.5 * (lo + hi)
                    xs[axis] = mid
                    if np.sign(be.eta(xs, lam0, ref_line, p, k)) == np.sign(vals[i]):
                        lo = mid
                    else:
                        hi = mid
                for tag, off in (("eta_near_zero", 0.0), ("eta_near_zero_1e-9", 1e-9), ("eta_near_zero_1e-6", 1e-6),
                                 ("eta_near_zero_1e-3", 1e-3)):
                    xs[axis] = lo + off
                    cases.append(_case(be, tag, xs.copy(), lam0, ref_line, p, k, cfg))
                found = True
                break
    # rejected inputs: expected safe output and the error bit
    nan, inf = float("nan"), float("inf")
    xb = x_near.copy()
    xb[2] = nan
    cases.append(_error_case("x_nan", ERR_X, xb, lam0, ref_line, p, k, cfg, cfg[0]))
    xb = x_near.copy()
    xb[0] = -inf
    cases.append(_error_case("x_minus_inf", ERR_X, xb, lam0, ref_line, p, k, cfg, cfg[0]))
    rb = ref_line.copy()
    rb[6] = inf
    cases.append(_error_case("ref_inf", ERR_REF, x_near, lam0, rb, p, k, cfg, cfg[0]))
    cases.append(_error_case("dt_zero", ERR_DT, x_near, lam0, ref_line, p, k, cfg, 0.0))
    cases.append(_error_case("dt_negative", ERR_DT, x_near, lam0, ref_line, p, k, cfg, -0.1))
    cases.append(_error_case("dt_nan", ERR_DT, x_near, lam0, ref_line, p, k, cfg, nan))
    xb = x_near.copy()
    xb[5] = nan
    rb = ref_line.copy()
    rb[0] = nan
    cases.append(_error_case("x_and_ref_nan", ERR_X | ERR_REF, xb, lam0, rb, p, k, cfg, cfg[0]))
    cases += domain_cases(be, x_near, ref_line)
    return cases


def domain_cases(be: Backend, x_near, ref_line):
    """Perturbed p/k/cfg edge cases and the accepted-domain rejections (each checked against Python)."""
    p, k, cfg = be.p, be.k, be.cfg
    lam0 = np.zeros(4)
    nan, inf = float("nan"), float("inf")
    dt_max, zeta_dt_max, half_pi = (float(be._g.parameters.DT_MAX), float(be._g.parameters.ZETA_DT_MAX),
                                    float(be._g.parameters.HALF_PI))
    iz = [list(be._g.GAIN_NAMES).index(n) for n in ("zeta_1", "zeta_2", "zeta_3", "zeta_4")]
    cases = []
    # valid edge cases with non-default limits
    c_small = cfg.copy()
    c_small[3] = 0.05
    cases.append(
        _case(be, "small_alpha_a_max", np.array([-3.0, 2.0, 2.5, 0.0, 0.0, 0.0]), lam0, ref_line, p, k, c_small)
    )
    c_asym = cfg.copy()
    c_asym[1:4] = [-0.15, 1.2, 0.3]
    cases.append(
        _case(be, "asym_alpha0_sat_low", np.array([0.45, 0.5, -1.0, 0.03, 0.0, 0.0]), lam0, ref_line, p, k, c_asym)
    )
    cases.append(
        _case(be, "asym_alpha0_sat_high", np.array([0.45, -0.5, 1.0, 0.03, 0.0, 0.0]), lam0, ref_line, p, k, c_asym)
    )
    c_pos = cfg.copy()
    c_pos[1:3] = [0.1, 0.4]
    cases.append(_case(be, "alpha0_range_positive", x_near, lam0, ref_line, p, k, c_pos))
    h32 = float(np.nextafter(np.float32(half_pi), np.float32(0)))  # <= pi/2 also after rounding to float32
    c_full = cfg.copy()
    c_full[1:4] = [-h32, h32, h32]
    cases.append(
        _case(be, "limits_at_half_pi", np.array([-3.0, 2.0, 2.5, 0.0, 0.0, 0.0]), lam0, ref_line, p, k, c_full)
    )
    k_edge = k.copy()
    k_edge[iz[1]] = zeta_dt_max / 4.0  # max(zeta) * dt == ZETA_DT_MAX exactly (accepted; exact in float32)
    cases.append(
        _case(be, "zeta_dt_at_bound", x_near, np.array([0.01, 0.0, -0.02, 0.0]), ref_line, p, k_edge, cfg, dt=4.0)
    )
    # rejected by step: per-call dt
    cases.append(_error_case("dt_above_max", ERR_DT, x_near, lam0, ref_line, p, k, cfg, dt_max * 1.001, be))
    cases.append(_error_case("dt_inf", ERR_DT, x_near, lam0, ref_line, p, k, cfg, inf, be))
    k_big = k.copy()
    k_big[iz[2]] = 30.0  # 30 * 0.66 = 19.8 > 16: init rejects the default cfg dt
    c_short = cfg.copy()
    c_short[0] = 0.4  # 30 * 0.4 = 12 <= 16: init accepts
    cases.append(_error_case("zeta_dt_step", ERR_DT, x_near, lam0, ref_line, p, k_big, c_short, 0.66, be))
    cases.append(_case(be, "zeta_dt_step_ok", x_near, lam0, ref_line, p, k_big, c_short, dt=0.5))
    # rejected by step: non-finite lambda in the struct
    cases.append(
        _error_case("lam_nan", ERR_LAM, x_near, np.array([0.01, nan, -0.02, 0.0]), ref_line, p, k, cfg, cfg[0])
    )
    cases.append(_error_case("lam_inf_and_x_nan", ERR_LAM | ERR_X, np.where(np.arange(6) == 1, nan, x_near),
                             np.array([inf, 0.0, -inf, 0.1]), ref_line, p, k, cfg, cfg[0]))
    # rejected by init (ERR_CFG): cfg rules and the cross rule at cfg[dt]
    cases.append(_error_case("init_zeta_dt", ERR_CFG, x_near, lam0, ref_line, p, k_big, cfg, cfg[0], be))
    for name, idx, val in (
        ("init_dt_above_max", 0, dt_max * 1.001),
        ("init_dt_zero", 0, 0.0),
        ("init_alpha0_equal", 2, cfg[1]),
        ("init_alpha0_min_below", 1, -half_pi * 1.001),
        ("init_alpha0_max_above", 2, half_pi * 1.001),
        ("init_alpha_a_max_above", 3, half_pi * 1.001),
        ("init_alpha_a_max_zero", 3, 0.0),
    ):
        cb = cfg.copy()
        cb[idx] = val
        cases.append(_error_case(name, ERR_CFG, x_near, lam0, ref_line, p, k, cb, cfg[0], be))
    return cases


def all_cases(be: Backend, n_steps: int = 40):
    cases = []
    cases += closed_loop(be, "line", [0.0, -0.1, 0.2, 0.0, 0.0, 0.0], n_steps)
    cases += closed_loop(be, "circle", [0.0, 0.15, 0.0, 0.0, 0.0, 0.0], n_steps)
    cases += closed_loop(be, "sine", [-0.05, 0.05, 0.1, 0.01, 0.0, 0.0], n_steps)
    cases += closed_loop(be, "fast", [0.0, -0.15, 0.3, 0.0, 0.0, 0.0], n_steps // 2)
    # perturbed parameters and gains (plant and controller share p), asymmetric limits, small amplitude limit
    rng = np.random.default_rng(4)
    p_pert = be.p * rng.uniform(0.8, 1.25, be.p.size)
    k_pert = be.k * rng.uniform(0.5, 2.0, be.k.size)
    cfg_pert = np.array([0.5, -0.3, 0.6, 0.2])
    cases += closed_loop(be, "circle", [0.0, 0.15, 0.0, 0.0, 0.0, 0.0], n_steps // 2, p=p_pert, k=k_pert, cfg=cfg_pert,
                         tag="pert_circle")
    cases += closed_loop(be, "sine", [-0.05, 0.05, 0.1, 0.01, 0.0, 0.0], n_steps // 2, cfg=[0.66, -0.2, 0.9, 0.35],
                         tag="asym_sine")
    cases += edge_cases(be)
    return cases


def _hex(v: float) -> str:
    v = float(v)
    if math.isnan(v):
        return "nan"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return v.hex()


def _c(v: float) -> str:
    v = float(v)
    if math.isnan(v):
        return "GV_NAN"
    if math.isinf(v):
        return "GV_INF" if v > 0 else "(-GV_INF)"
    return f"GV({v.hex()})"


def write(cases, out_dir: pathlib.Path, source: str) -> list[pathlib.Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    n_in, n_out = sum(N_IN), sum(N_OUT)
    txt = [
        f"# robofish golden vectors v{FORMAT_VERSION} ({len(cases)} cases) from {source}; written by "
        "embedded/golden.py",
        "# name status dt x[6] lam[4] ref[11] p[16] k[10] cfg[4] tail[2] u[2] v[2] lam_next[4] flags[3] (hex floats)",
    ]
    c = ["/* GENERATED by embedded/golden.py - DO NOT EDIT. Golden vectors for robofish_fw_main.c. */",
         '#include "golden_vectors.h"', "",
         "const gv_case gv_cases[GV_N_CASES] = {"]
    for cs in cases:
        ins = np.concatenate(cs["inputs"])
        outs = np.concatenate(cs["outputs"])
        assert ins.size == n_in and outs.size == n_out, cs["name"]
        txt.append(
            " ".join([cs["name"], str(cs["status"]), _hex(cs["dt"])] + [_hex(v) for v in ins] + [_hex(v) for v in outs])
        )
        c.append(f'  {{"{cs["name"]}", {cs["status"]}, {_c(cs["dt"])},\n'
                 f'   {{{", ".join(_c(v) for v in ins)}}},\n   {{{", ".join(_c(v) for v in outs)}}}}},')
    c.append("};")
    h = [
        "/* GENERATED by embedded/golden.py - DO NOT EDIT. */",
        "#ifndef GOLDEN_VECTORS_H",
        "#define GOLDEN_VECTORS_H",
        "#include <math.h>",
        "#if defined(GV_FLOAT32) || defined(ROBOFISH_FLOAT32)",
        "typedef float gv_real;",
        "#define GV(x) ((float)(x))",
        "#define GV_NAN ((float)NAN)",
        "#define GV_INF ((float)INFINITY)",
        "#else",
        "typedef double gv_real;",
        "#define GV(x) (x)",
        "#define GV_NAN ((double)NAN)",
        "#define GV_INF ((double)INFINITY)",
        "#endif",
        f"#define GV_N_CASES {len(cases)}",
        f"#define GV_ILL_CONDITIONED_F32 {GV_ILL_CONDITIONED_F32:#x}",
        f"#define GV_N_IN {n_in}",
        f"#define GV_N_OUT {n_out}",
        "typedef struct { const char *name; int status; gv_real dt; gv_real in[GV_N_IN]; gv_real out[GV_N_OUT]; } "
        "gv_case;",
        "extern const gv_case gv_cases[GV_N_CASES];",
        "#endif",
        "",
    ]
    paths = [out_dir / "golden.txt", out_dir / "golden_vectors.c", out_dir / "golden_vectors.h"]
    paths[0].write_text("\n".join(txt) + "\n")
    paths[1].write_text("\n".join(c) + "\n")
    paths[2].write_text("\n".join(h))
    return paths


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default="build/embedded", help="output directory")
    ap.add_argument("--steps", type=int, default=40, help="closed-loop steps per scenario")
    a = ap.parse_args(argv)
    be = Backend()
    cases = all_cases(be, a.steps)
    paths = write(cases, pathlib.Path(a.out), be.name)
    n_sat = sum(1 for c in cases if c["status"] & ST_SAT)
    n_err = sum(1 for c in cases if c["status"] & 0xFFF0)
    n_init = sum(1 for c in cases if c["status"] & (ERR_PARAM | ERR_GAIN | ERR_CFG))
    n_ill = sum(1 for c in cases if c["status"] & GV_ILL_CONDITIONED_F32)
    print(
        f"golden: {len(cases)} cases ({n_sat} saturated, {n_err} rejected ({n_init} by init), {n_ill} ill-conditioned "
        "in float32)"
        f" from {be.name} -> {paths[0].parent}"
    )
    import golden_integral  # noqa: PLC0415 - the integral law's set (golden_integral.txt, golden_integral_vectors.c)

    bi = golden_integral.IntegralBackend()
    icases = golden_integral.all_cases(bi, a.steps)
    golden_integral.write(icases, pathlib.Path(a.out), bi.name)
    print(golden_integral.summary(icases))
    return 0


if __name__ == "__main__":
    sys.exit(main())
