"""Render context for the C API when the lead's generator is not available (development and tests).

``make_ctx(function=None)`` builds the same ctx dict the generator passes to
``robofish.derivation.codegen.c_api.render_c_api``: names/defaults from ``robofish.derivation.params``,
sizes from a CasADi Function (the real ``controller_step`` or a stand-in). Not used by ``make generate``.
"""

from __future__ import annotations

import math

CFG = (
    {"name": "dt", "default": 0.66, "unit": "s", "doc": "hold period of the lambda update (t_s)"},
    {"name": "alpha0_min", "default": -50 * math.pi / 180, "unit": "rad", "doc": "tail bias lower limit"},
    {"name": "alpha0_max", "default": 50 * math.pi / 180, "unit": "rad", "doc": "tail bias upper limit"},
    {"name": "alpha_a_max", "default": 30 * math.pi / 180, "unit": "rad", "doc": "tail amplitude upper limit"},
)
IN_DOC = {
    "x": "measured state X, Y, psi, V_cx, V_cy, omega_z",
    "lam": "auxiliary system state lambda_1..lambda_4",
    "ref": "reference jet X_r..X_r''', Y_r..Y_r''', u_r, u_r', u_r''",
    "p": "model parameters (Table I)",
    "k": "controller gains",
    "cfg": "dt, alpha0_min, alpha0_max, alpha_a_max",
}
OUT_DOC = {
    "tail": "alpha_0, alpha_a to apply",
    "u": "implementable u1, u2",
    "v": "nominal v1, v2",
    "lam_next": "lambda after the update over dt",
    "flags": "saturated, ref_slow, eta_singular (0/1)",
}


def make_ctx(function=None, casadi_version: str | None = None) -> dict:
    import casadi as ca

    from robofish.derivation import params as dp

    f = function
    sizes = {"x": 6, "lam": 4, "ref": 11, "p": 16, "k": 10, "cfg": 4}
    osz = {"tail": 2, "u": 2, "v": 2, "lam_next": 4, "flags": 3}
    fn = {
        "c_name": "robofish_controller_step",
        "c_name_f32": "robofish_controller_step_f32",
        "inputs": [{"name": n, "size": s, "doc": IN_DOC[n]} for n, s in sizes.items()],
        "outputs": [{"name": n, "size": s, "doc": OUT_DOC[n]} for n, s in osz.items()],
        "sz_arg": f.sz_arg() if f is not None else 6,
        "sz_res": f.sz_res() if f is not None else 5,
        "sz_iw": f.sz_iw() if f is not None else 0,
        "sz_w": f.sz_w() if f is not None else 0,
        "n_instructions": f.n_instructions() if f is not None else 0,
        "header": "robofish_controller_step.h",
        "header_f32": "robofish_controller_step_f32.h",
    }
    try:
        import robofish.generated as g

        conds = [{"text": c[0], "why": c[1]} for c in g.GAIN_CONDITIONS]
    except Exception:  # generated package absent or without conditions
        conds = []
    ent = lambda e: {"name": e.name, "default": e.default, "unit": e.unit, "doc": e.doc}  # noqa: E731
    return {
        "prefix": "robofish",
        "casadi_version": casadi_version or ca.__version__,
        "functions": {"controller_step": fn},
        "params": [ent(e) for e in dp.PARAMS],
        "gains": [ent(e) for e in dp.GAINS],
        "cfg": [dict(c) for c in CFG],
        "gain_conditions": conds,
    }
