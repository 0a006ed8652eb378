"""Golden vectors of the integral law and the desired-surge governor (C API built with -DROBOFISH_WITH_INTEGRAL).

Expected outputs come from the Python runtime's generated callables ``robofish.generated.reference_governor``
(when the case uses the governor) followed by ``controller_step_integral`` (law 1) or ``controller_step`` (law 0:
the paper's law with the governor), the same composition as ``robofish_step_full``. States are real closed-loop
states: the runtime loop (resolved plant, beat-mean estimate, the reference at the estimate's time, runtime/loop.py)
with ``backstepping_integral`` on the paper's line and circle, from the study's starts and from starts ahead of the
reference (governed steps), the integral law without governor, the paper's law with the governor, and a perturbed
plant/controller with asymmetric limits; the controller's inputs (x_hat, ref, dt, lambda, xi) are recorded per
update. Plus edge cases (xi at and beyond its clamp, integration bands, governor at g_min, a governor that cannot
act, reference at rest, eta near 0) and rejected inputs (ki at init: ERR_GAIN; gov at set_governor: ERR_CFG;
non-finite xi in the struct: ERR_LAM; NaN x / ref, dt), each rejection cross-checked against the Python runtime.

Line format (whitespace separated, hex floats): ``name status dt law governor x[6] lam[4] xi[2] ref[11] p[16]
k[10] ki[5] gov[2] cfg[4] tail[2] u[2] v[2] lam_next[4] xi_next[2] eta g flags[3]``. law: 0 the paper's, 1 the
integral law; governor: 1 = set_governor(gov) after init. ``status`` as in golden.py, plus ROBOFISH_GOVERNED (0x8)
from the governor; ERR_GAIN / ERR_PARAM / ERR_CFG: init_integral (or, for governor rejections, set_governor) must
return exactly these bits. Safe output on error: golden.py's, plus xi_next = xi per finite element else 0,
eta = 0, g = 1. Compared with the golden metric (TOLERANCES): tail with the tail tolerance, every other output
(u, v, lam_next, xi_next, eta, g) with the "other" one.
"""

from __future__ import annotations

import pathlib
from typing import Any

import numpy as np

from golden import (COND_OTHER, COND_TAIL, ERR_CFG, ERR_DT, ERR_GAIN, ERR_LAM, ERR_PARAM, ERR_REF, ERR_X,
                    GV_ILL_CONDITIONED_F32, _T32, Backend, _c, _hex, _metric, _status, _with_speed, reference)

GOVERNED = 0x8
N_IN = (6, 4, 2, 11, 16, 10, 5, 2, 4)  # x lam xi ref p k ki gov cfg
N_OUT = (2, 2, 2, 4, 2, 1, 1, 3)  # tail u v lam_next xi_next eta g flags
OUT_NAMES = ("tail", "u", "v", "lam_next", "xi_next", "eta", "g", "flags")
FORMAT_VERSION = 1


def _r32(v) -> np.ndarray:
    return np.asarray(v, float).astype(np.float32).astype(float)


class IntegralBackend(Backend):
    """The generated callables of the integral law and the governor (double)."""

    def __init__(self) -> None:
        super().__init__()
        g = self._g
        self.k_sd = np.asarray(g.GAIN_PRESETS["sampled_data"], float)
        self.ki = np.asarray(g.DEFAULT_INTEGRAL_GAINS, float)
        self.gov = np.asarray(g.DEFAULT_GOVERNOR, float)

    def step_full(self, law: int, governor: int, x, lam, xi, ref, p, k, ki, gov, *, cfg) -> dict:
        """robofish_step_full's composition: [reference_governor ->] controller_step[_integral]; float64 arrays."""
        g_ = self._g
        gscale, governed = 1.0, False
        if governor:
            r = g_.reference_governor(x, ref, p, k, gov)
            ref = np.asarray(r.ref_gov, float)
            gscale, governed = float(r.g), bool(r.governed)
        if law:
            o = g_.controller_step_integral(x, lam, xi, ref, p, k, ki, cfg)
            xi_next = np.asarray(o.xi_next, float).ravel()
        else:
            o = g_.controller_step(x, lam, ref, p, k, cfg)
            xi_next = np.zeros(2)
        # float64 output arrays by name, and "status" (int)
        out: dict[str, Any] = {
            n: np.asarray(getattr(o, n), float).ravel() for n in ("tail", "u", "v", "lam_next", "flags")
        }
        out.update(xi_next=xi_next, eta=np.array([float(o.eta)]), g=np.array([gscale]))
        out["status"] = _status(out["flags"]) | (GOVERNED if governed else 0)
        return out

    def rejects(self, law, governor, x, lam, xi, ref, p, k, ki, gov, cfg) -> bool:
        """True when the Python runtime refuses these inputs (ValueError)."""
        try:
            self.step_full(law, governor, *(np.asarray(v, float) for v in (x, lam, xi, ref, p, k, ki, gov)),
                           cfg=np.asarray(cfg, float))
        except ValueError:
            return True
        return False


def case(be: IntegralBackend, name, x, lam, xi, ref, p, k, ki, gov, cfg, law=1, governor=1, dt=None) -> dict:
    """A valid case: expected outputs and status (with the float32 ill-conditioning mark, as golden.py)."""
    cfg = np.asarray(cfg, float).copy()
    dt = float(cfg[0]) if dt is None else float(dt)
    cfg_step = cfg.copy()
    cfg_step[0] = dt
    ins = [np.asarray(v, float) for v in (x, lam, xi, ref, p, k, ki, gov)]
    o = be.step_full(law, governor, *ins, cfg=cfg_step)
    outs = [o[n] for n in OUT_NAMES]
    if not all(np.all(np.isfinite(v)) for v in outs):
        raise RuntimeError(f"golden case {name}: the Python runtime returned non-finite outputs")
    status = o["status"]
    o32 = be.step_full(law, governor, *(_r32(v) for v in ins), cfg=_r32(cfg_step))
    if (_metric(o32["tail"], o["tail"], _T32["floor_tail"]) > COND_TAIL
            or max(_metric(o32[n], o[n], _T32["floor_other"]) for n in OUT_NAMES[1:7]) > COND_OTHER):
        status |= GV_ILL_CONDITIONED_F32
    return {"name": name, "status": status, "dt": dt, "law": law, "governor": governor,
            "inputs": [*ins, cfg], "outputs": outs}


def error_case(be: IntegralBackend, name, status, x, lam, xi, ref, p, k, ki, gov, cfg, dt, law=1, governor=1) -> dict:
    """A rejected input and its safe output; the Python runtime must reject it too (as golden._error_case)."""
    cfg = np.asarray(cfg, float)
    lam, xi = np.asarray(lam, float), np.asarray(xi, float)
    setup_err = status & (ERR_PARAM | ERR_GAIN | ERR_CFG)
    z6, z4, z2, z11 = np.zeros(6), np.zeros(4), np.zeros(2), np.zeros(11)
    if setup_err:
        assert be.rejects(law, governor, z6, z4, z2, z11, p, k, ki, gov, cfg), name
    elif status & ERR_DT and all(np.all(np.isfinite(v)) for v in (x, lam, xi, ref)):
        cs = cfg.copy()
        cs[0] = dt
        assert be.rejects(law, governor, x, lam, xi, ref, p, k, ki, gov, cs), name
        assert not be.rejects(law, governor, x, lam, xi, ref, p, k, ki, gov, cfg), name
    init_err = status & (ERR_PARAM | ERR_GAIN) or (status & ERR_CFG and not governor)
    a0 = 0.0 if init_err else min(max(0.0, cfg[1]), cfg[2])
    outs = [np.array([a0, 0.0]), np.zeros(2), np.zeros(2),
            np.zeros(4) if setup_err else np.where(np.isfinite(lam), lam, 0.0),
            np.zeros(2) if setup_err else np.where(np.isfinite(xi), xi, 0.0), np.zeros(1), np.ones(1), np.zeros(3)]
    return {"name": name, "status": status, "dt": float(dt), "law": law, "governor": governor,
            "inputs": [np.asarray(v, float) for v in (x, lam, xi, ref, p, k, ki, gov, cfg)], "outputs": outs}


class _Recorder:
    """Wraps a runtime BacksteppingController and records the inputs of every update."""

    def __init__(self, inner) -> None:
        self.inner, self.name = inner, inner.name
        self.ref_at_estimate_time = inner.ref_at_estimate_time
        self.rows: list[tuple] = []

    def reset(self) -> None:
        self.inner.reset()
        self.rows = []

    def internal_state(self) -> np.ndarray:
        return self.inner.internal_state()

    def step(self, t, x_hat, ref, dt):
        self.rows.append(
            (np.array(x_hat, float), self.inner.lam.copy(), self.inner.xi.copy(), np.array(ref, float), dt)
        )
        return self.inner.step(t, x_hat, ref, dt)


def closed_loop(be: IntegralBackend, tag: str, traj: str, seed: int, n_steps: int, *, ahead=False, law="integral",
                governor=True, p=None, k=None, ki=None, gov=None, limits=None) -> list[dict]:
    """The runtime loop (resolved plant, beat-mean estimate) for n_steps updates; one case per update."""
    from robofish.runtime import trajectories as trj
    from robofish.runtime.actuation import TailLimits
    from robofish.runtime.backstepping import BacksteppingController
    from robofish.runtime.estimator import StateEstimator
    from robofish.runtime.loop import simulate
    from robofish.runtime.plants import make_plant
    from robofish.runtime.scenario import InitialConditionSpec, random_initial_condition

    p = be.p if p is None else np.asarray(p, float)
    k = be.k_sd if k is None else np.asarray(k, float)
    ki = be.ki if ki is None else np.asarray(ki, float)
    gov_v = be.gov if gov is None else np.asarray(gov, float)
    limits = limits or TailLimits()
    tr = trj.make(traj)
    spec = InitialConditionSpec(along_min=0.0, along_max=0.4, heading_deg=180.0) if ahead else InitialConditionSpec()
    x0 = random_initial_condition(tr, seed, spec)
    ctrl = _Recorder(BacksteppingController(p, k, limits, law=law, ki=ki if law == "integral" else None,
                                            ref_at_estimate_time=True, governor=gov_v if governor else None))
    plant = make_plant("resolved", p)
    hold = plant.hold_period(0.66)
    res = simulate(plant, ctrl, tr, x0, n_steps * hold, 0.66, StateEstimator("beat_mean"))
    if not res.ok or len(ctrl.rows) != n_steps:
        raise RuntimeError(f"closed loop {tag}: {res.status} {res.fail_cause} after {len(ctrl.rows)} updates")
    cfg = limits.cfg(hold)
    lw = 1 if law == "integral" else 0
    return [case(be, f"{tag}_{i:03d}", x, lam, xi, ref, p, k, ki, gov_v, cfg, law=lw, governor=int(governor), dt=dt)
            for i, (x, lam, xi, ref, dt) in enumerate(ctrl.rows)]


def edge_cases(be: IntegralBackend) -> list[dict]:
    p, k, ki, gov, cfg = be.p, be.k_sd, be.ki, be.gov, be.cfg
    iki = {n: i for i, n in enumerate(be._g.INTEGRAL_GAIN_NAMES)}
    ref_line = _with_speed(be, reference("line", 10.0))
    ref_circ = _with_speed(be, reference("circle", 7.0))
    x_near = np.array([0.19, 0.02, 0.05, 0.03, 0.0, 0.01])  # 1 cm behind, 2 cm off the line at t = 10 s
    lam0, xi0 = np.zeros(4), np.zeros(2)
    xi_max = ki[iki["angle_max"]] / ki[iki["k_iy"]]  # |k_iy xi_y| <= angle_max
    c = []
    c.append(case(be, "int_zeros", np.zeros(6), lam0, xi0, np.zeros(11), p, k, ki, gov, cfg))
    c.append(case(be, "int_near_line", x_near, lam0, xi0, ref_line, p, k, ki, gov, cfg))
    c.append(case(be, "int_near_line_no_governor", x_near, lam0, xi0, ref_line, p, k, ki, gov, cfg, governor=0))
    c.append(case(be, "int_xi_at_clamp", x_near, lam0, np.array([0.01, xi_max]), ref_line, p, k, ki, gov, cfg))
    c.append(case(be, "int_xi_beyond_clamp", x_near, lam0, np.array([-0.8, -3 * xi_max]), ref_circ, p, k, ki, gov, cfg))
    for tag, ye in (("inside", 0.5), ("at", 1.0), ("outside", 2.0)):  # lateral error vs the integration band
        xb = np.array([0.2, ye * ki[iki["band_y"]], 0.0, 0.02, 0.0, 0.0])
        c.append(case(be, f"int_band_y_{tag}", xb, lam0, np.array([0.02, 0.3]), ref_line, p, k, ki, gov, cfg))
    c.append(case(be, "int_large_error_saturates", np.array([-3.0, 2.0, 2.5, 0.0, 0.0, 0.0]), lam0,
                  np.array([0.1, 0.5]), ref_line, p, k, ki, gov, cfg))
    c.append(case(be, "int_large_lambda", x_near, np.array([0.5, -0.2, 0.3, 0.1]), np.array([0.05, -0.4]), ref_circ,
                  p, k, ki, gov, cfg))
    # ahead of the reference: governed; far ahead: g at g_min; a governor that cannot act (g_min = 1)
    c.append(case(be, "gov_ahead_0.35", np.array([0.35, 0.0, 0.0, 0.0, 0.0, 0.0]), lam0, xi0, reference("line", 0.0) +
                  np.eye(11)[8] * 0.02, p, k, ki, gov, cfg))
    x_far = np.array([ref_line[0] + 2.0, 0.05, 0.1, 0.02, 0.0, 0.0])
    c.append(case(be, "gov_far_ahead_g_min", x_far, lam0, xi0, ref_line, p, k, ki, gov, cfg))
    c.append(case(be, "gov_far_ahead_paper_law", x_far, lam0, xi0, ref_line, p, be.k, ki, gov, cfg, law=0))
    c.append(case(be, "gov_cannot_act", x_far, lam0, xi0, ref_line, p, k, ki, np.array([0.99, 1.0]), cfg))
    c.append(case(be, "gov_rho_min_small", np.array([0.35, 0.0, 0.0, 0.0, 0.0, 0.0]), lam0, xi0, ref_line, p, k, ki,
                  np.array([1e-3, 0.05]), cfg))
    c.append(case(be, "gov_ref_at_rest", x_near, lam0, xi0, reference("rest", 0.0), p, k, ki, gov, cfg))
    c.append(case(be, "int_short_dt", x_near, np.array([0.01, 0.0, -0.02, 0.0]), np.array([0.01, 0.1]), ref_line,
                  p, k, ki, gov, cfg, dt=1e-3))
    c.append(case(be, "int_long_dt", x_near, np.array([0.01, 0.0, -0.02, 0.0]), np.array([0.01, 0.1]), ref_line,
                  p, k, ki, gov, cfg, dt=5.0))
    c += _eta_root(be, x_near, ref_line)
    c += _rejections(be, x_near, ref_line)
    return c


def _eta_root(be: IntegralBackend, x_near, ref_line) -> list[dict]:
    """The integral law without governor at eta ~ 0 (bisection along X, where the parabola crosses the path)."""
    p, k, ki, gov, cfg = be.p, be.k_sd, be.ki, be.gov, be.cfg
    lam0, xi0 = np.zeros(4), np.zeros(2)

    def eta(xv):
        return float(be.step_full(1, 0, xv, lam0, xi0, ref_line, p, k, ki, gov, cfg=cfg)["eta"][0])

    xs = x_near.copy()
    grid = ref_line[0] + np.linspace(-0.1, 1.0, 221)
    vals = []
    for g_ in grid:
        xs[0] = g_
        vals.append(eta(xs))
    for i in range(len(grid) - 1):
        if np.sign(vals[i]) != np.sign(vals[i + 1]):
            lo, hi = grid[i], grid[i + 1]
            for _ in range(80):
                xs[0] = 0.5 * (lo + hi)
                lo, hi = (xs[0], hi) if np.sign(eta(xs)) == np.sign(vals[i]) else (lo, xs[0])
            out = []
            for tag, off in (("", 0.0), ("_1e-6", 1e-6), ("_1e-3", 1e-3)):
                xs[0] = lo + off
                out.append(case(be, f"int_eta_near_zero{tag}", xs.copy(), lam0, xi0, ref_line, p, k, ki, gov, cfg,
                                governor=0))
            xs[0] = lo
            out.append(case(be, "gov_at_eta_root", xs.copy(), lam0, xi0, ref_line, p, k, ki, gov, cfg))
            return out
    raise RuntimeError("golden_integral: no sign change of eta found ahead of the line reference")


def _rejections(be: IntegralBackend, x_near, ref_line) -> list[dict]:
    p, k, ki, gov, cfg = be.p, be.k_sd, be.ki, be.gov, be.cfg
    lam0, xi0 = np.zeros(4), np.zeros(2)
    nan, inf = float("nan"), float("inf")
    c = []
    for i, n in enumerate(be._g.INTEGRAL_GAIN_NAMES):  # init_integral: ki rules (ERR_GAIN)
        for tag, v in (("zero", 0.0), ("negative", -0.1), ("nan", nan), ("inf", inf)):
            if (i + len(tag)) % 2 and tag not in ("nan", "zero"):
                continue  # every element sees NaN and 0, alternating elements the others (keeps the set small)
            kb = ki.copy()
            kb[i] = v
            c.append(error_case(be, f"init_ki_{n}_{tag}", ERR_GAIN, x_near, lam0, xi0, ref_line, p, k, kb, gov, cfg,
                                cfg[0]))
    kb = k.copy()
    kb[0] = -1.0
    c.append(error_case(be, "init_integral_bad_k", ERR_GAIN, x_near, lam0, xi0, ref_line, p, kb, ki, gov, cfg, cfg[0]))
    pb = p.copy()
    pb[0] = nan
    c.append(error_case(be, "init_integral_bad_p", ERR_PARAM, x_near, lam0, xi0, ref_line, pb, k, ki, gov, cfg, cfg[0]))
    cb = cfg.copy()
    cb[3] = 0.0
    c.append(error_case(be, "init_integral_bad_cfg", ERR_CFG, x_near, lam0, xi0, ref_line, p, k, ki, gov, cb, cfg[0],
                        governor=0))
    for tag, g in (("rho_min_0", [0.0, 0.05]), ("rho_min_1", [1.0, 0.05]), ("g_min_0", [0.4, 0.0]),
                   ("g_min_above_1", [0.4, 1.5]), ("rho_min_nan", [nan, 0.05]), ("g_min_inf", [0.4, inf])):
        c.append(error_case(be, f"set_governor_{tag}", ERR_CFG, x_near, lam0, xi0, ref_line, p, k, ki, np.array(g),
                            cfg, cfg[0]))
        if tag == "rho_min_1":  # the paper's law with a bad governor: the same rule
            c.append(error_case(be, f"set_governor_{tag}_paper_law", ERR_CFG, x_near, lam0, xi0, ref_line, p, be.k, ki,
                                np.array(g), cfg, cfg[0], law=0))
    # step rejections with the governor on (the governor must not run on bad input)
    xb = x_near.copy()
    xb[1] = nan
    c.append(error_case(be, "int_x_nan", ERR_X, xb, lam0, np.array([0.01, 0.2]), ref_line, p, k, ki, gov, cfg, cfg[0]))
    rb = ref_line.copy()
    rb[8] = inf
    c.append(error_case(be, "int_ref_u_r_inf", ERR_REF, x_near, lam0, xi0, rb, p, k, ki, gov, cfg, cfg[0]))
    c.append(error_case(be, "int_dt_zero", ERR_DT, x_near, lam0, xi0, ref_line, p, k, ki, gov, cfg, 0.0))
    c.append(error_case(be, "int_dt_above_max", ERR_DT, x_near, lam0, xi0, ref_line, p, k, ki, gov, cfg, 5.0 * 1.001))
    c.append(error_case(be, "int_xi_nan", ERR_LAM, x_near, np.array([0.01, 0.0, -0.02, 0.0]), np.array([nan, 0.3]),
                        ref_line, p, k, ki, gov, cfg, cfg[0]))
    c.append(error_case(be, "int_xi_inf_lam_nan", ERR_LAM, x_near, np.array([0.01, nan, -0.02, 0.0]),
                        np.array([0.2, -inf]), ref_line, p, k, ki, gov, cfg, cfg[0]))
    c.append(error_case(be, "paper_gov_x_inf", ERR_X, np.where(np.arange(6) == 0, inf, x_near), lam0, xi0, ref_line,
                        p, be.k, ki, gov, cfg, cfg[0], law=0))
    return c


def all_cases(be: IntegralBackend, n_steps: int = 40) -> list[dict]:
    from robofish.runtime.actuation import TailLimits

    cases = []
    cases += closed_loop(be, "int_line", "line", 2019, n_steps)
    cases += closed_loop(be, "int_circle", "circle", 2019, n_steps)
    cases += closed_loop(be, "int_line_ahead", "line", 2020, n_steps, ahead=True)
    cases += closed_loop(be, "int_circle_ahead", "circle", 2021, n_steps, ahead=True)
    cases += closed_loop(be, "int_nogov_line_ahead", "line", 2022, n_steps // 2, ahead=True, governor=False)
    cases += closed_loop(be, "paper_gov_line_ahead", "line", 2020, n_steps // 2, ahead=True, law="paper", k=be.k)
    rng = np.random.default_rng(7)
    p_pert = be.p * rng.uniform(0.8, 1.25, be.p.size)
    k_pert = be.k_sd * rng.uniform(0.7, 1.4, be.k_sd.size)
    ki_pert = be.ki * rng.uniform(0.5, 2.0, be.ki.size)
    cases += closed_loop(be, "int_pert_circle_ahead", "circle", 2023, n_steps // 2, ahead=True, p=p_pert, k=k_pert,
                         ki=ki_pert, gov=np.array([0.6, 0.1]),
                         limits=TailLimits(alpha0_min_deg=-20.0, alpha0_max_deg=40.0, alpha_a_max_deg=15.0))
    cases += edge_cases(be)
    return cases


def write(cases: list[dict], out_dir: pathlib.Path, source: str) -> list[pathlib.Path]:
    """golden_integral.txt (host harness) and golden_integral_vectors.c/.h (firmware, under ROBOFISH_WITH_INTEGRAL)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    n_in, n_out = sum(N_IN), sum(N_OUT)
    txt = [f"# robofish golden vectors of the integral law v{FORMAT_VERSION} ({len(cases)} cases) from {source}; "
           "written by embedded/golden_integral.py",
           "# name status dt law governor x[6] lam[4] xi[2] ref[11] p[16] k[10] ki[5] gov[2] cfg[4] tail[2] u[2] v[2] "
           "lam_next[4] xi_next[2] eta g flags[3] (hex floats)"]
    c = ["/* GENERATED by embedded/golden_integral.py - DO NOT EDIT. Golden vectors of the integral law. */",
         '#include "golden_integral_vectors.h"', "", "const gvi_case gvi_cases[GVI_N_CASES] = {"]
    for cs in cases:
        ins, outs = np.concatenate(cs["inputs"]), np.concatenate(cs["outputs"])
        assert ins.size == n_in and outs.size == n_out, cs["name"]
        txt.append(" ".join([cs["name"], str(cs["status"]), _hex(cs["dt"]), str(cs["law"]), str(cs["governor"])]
                            + [_hex(v) for v in ins] + [_hex(v) for v in outs]))
        c.append(f'  {{"{cs["name"]}", {cs["status"]}, {_c(cs["dt"])}, {cs["law"]}, {cs["governor"]},\n'
                 f'   {{{", ".join(_c(v) for v in ins)}}},\n   {{{", ".join(_c(v) for v in outs)}}}}},')
    c.append("};")
    h = ["/* GENERATED by embedded/golden_integral.py - DO NOT EDIT. */", "#ifndef GOLDEN_INTEGRAL_VECTORS_H",
         "#define GOLDEN_INTEGRAL_VECTORS_H", '#include "golden_vectors.h"',
         f"#define GVI_N_CASES {len(cases)}", f"#define GVI_N_IN {n_in}", f"#define GVI_N_OUT {n_out}",
         "typedef struct { const char *name; int status; gv_real dt; int law; int governor; gv_real in[GVI_N_IN]; "
         "gv_real out[GVI_N_OUT]; } gvi_case;",
         "extern const gvi_case gvi_cases[GVI_N_CASES];", "#endif", ""]
    paths = [
        out_dir / "golden_integral.txt",
        out_dir / "golden_integral_vectors.c",
        out_dir / "golden_integral_vectors.h",
    ]
    paths[0].write_text("\n".join(txt) + "\n")
    paths[1].write_text("\n".join(c) + "\n")
    paths[2].write_text("\n".join(h))
    return paths


def summary(cases: list[dict]) -> str:
    n = len(cases)
    gov = sum(1 for c in cases if c["status"] & GOVERNED)
    sat = sum(1 for c in cases if c["status"] & 0x1)
    err = sum(1 for c in cases if c["status"] & 0xFFF0)
    ill = sum(1 for c in cases if c["status"] & GV_ILL_CONDITIONED_F32)
    return (f"golden (integral law): {n} cases ({gov} governed, {sat} saturated, {err} rejected, {ill} ill-conditioned "
            f"in float32)")
