"""The anchors `make bench` compares the generated C with: the same law computed from the same SymPy expressions
by SymPy's own C printer (``sympy.cse`` + ``ccode``, with and without ``create_expand_pow_optimization``) and,
when installed (the ``bench`` extra), by SymForce (symengine backend, C++). Build-time only (imports the
derivation).

Every anchor computes, from (x, lam, ref, p, k), the outputs [v1, v2, X_e, Y_e, psi_bar_e, Z_e, mu, tau, eta,
delta, Zbar_1, Zbar_2, Vbar_2, B00, B01] of the paper's law: the derived expressions with the path quantities and
error coordinates substituted (``composed_law_outputs``), without the generated code's guards (so they do less
work than ``robofish_backstepping_law``), plus B's first row for the anchors' controller step (the law, then the
generated ``robofish_tail_inverse`` and ``robofish_aux_update``, the same stages as ``robofish_controller_step``).
"""

from __future__ import annotations

import re
from pathlib import Path

import sympy as sp

from robofish.derivation import symbols as S
from robofish.derivation.codegen.functions import composed_law_outputs
from robofish.derivation.functions import wrap_angle
from robofish.derivation.reference import path_quantities
from robofish.derivation.tracking import derive, error_definitions

OUTPUTS = ("v1", "v2", "Xe", "Ye", "psie", "Ze", "mu", "tau", "eta", "delta", "Z1", "Z2", "V2", "B00", "B01")
INPUTS = (("x", S.STATE), ("lam", S.LAM), ("ref", S.REF), ("p", S.P_VECTOR), ("k", S.K_VECTOR))
SIGNATURE = "const double *x, const double *lam, const double *ref, const double *p, const double *k, double *out"


def law_expressions() -> list[sp.Expr]:
    """The anchors' outputs (OUTPUTS) as SymPy expressions of x, lam, ref, p, k (wrap_angle as atan2)."""
    d = derive()
    pq = path_quantities()
    errs = [e.subs(S.psir, pq[S.psir]) for e in error_definitions()]
    sub = {**dict(zip(S.ERROR, errs)), **{s: pq[s] for s in S.PATH}}
    v1, v2, ze, mu, tau, eta, delta, z1, z2, v2l = composed_law_outputs(d)
    b00, b01 = (d.B[0, j].subs(sub) for j in (0, 1))
    out = [v1, v2, *errs, ze, mu, tau, eta, delta, z1, z2, v2l, b00, b01]
    return [e.replace(wrap_angle, lambda a: sp.atan2(sp.sin(a), sp.cos(a))) for e in out]


def _c_name(sym: sp.Symbol) -> str:
    return "in_" + re.sub(r"[^A-Za-z0-9_]", "_", str(sym))


def sympy_c(name: str, expand_pow: bool) -> str:
    """C source of the anchor ``name``: sympy.cse over all outputs, then ccode (optionally expand_pow first)."""
    exprs = law_expressions()
    if expand_pow:
        from sympy.codegen.rewriting import create_expand_pow_optimization

        opt = create_expand_pow_optimization(4)
        exprs = [opt(e) for e in exprs]
    reps, reduced = sp.cse(exprs)
    if expand_pow:
        reps = [(s, opt(e)) for s, e in reps]
        reduced = [opt(e) for e in reduced]
    rename = {sym: sp.Symbol(_c_name(sym)) for _n, vec in INPUTS for sym in vec}
    lines = ["#include <math.h>", "#ifndef M_PI", "#define M_PI 3.14159265358979323846", "#endif",
             f"void {name}({SIGNATURE})", "{"]
    for vname, vec in INPUTS:
        for i, sym in enumerate(vec):
            lines.append(f"    const double {_c_name(sym)} = {vname}[{i}];")
    for s_, e in reps:
        lines.append(f"    const double {s_} = {sp.ccode(e.xreplace(rename))};")
    for i, e in enumerate(reduced):
        lines.append(f"    out[{i}] = {sp.ccode(e.xreplace(rename))};")
    lines += ["}", ""]
    body = "\n".join(lines)
    return body.replace("(void)", "")


def symforce_cpp(name: str, out_dir: Path) -> str | None:
    """C++ source of the SymForce anchor (an extern "C" function ``name``), or None if SymForce is missing."""
    try:
        import symforce

        symforce.set_symbolic_api("symengine")
        symforce.set_epsilon_to_number()  # our expressions use no epsilon; this only silences SymForce's warning
        import symengine
        import symforce.symbolic as sf
        from symforce.codegen import Codegen, CppConfig
        from symforce.values import Values
    except Exception:  # noqa: BLE001 - not installed (the bench extra)
        return None
    exprs = [symengine.sympify(e) for e in law_expressions()]
    inputs = Values()
    for vname, vec in INPUTS:
        inputs[vname] = sf.Matrix([symengine.Symbol(str(s)) for s in vec])
    outputs = Values(out=sf.Matrix(exprs))
    cg = Codegen(inputs=inputs, outputs=outputs, config=CppConfig(), name="symforce_law", return_key=None)
    data = cg.generate_function(output_dir=out_dir, skip_directory_nesting=True)
    header = next(Path(p) for p in data.generated_files if str(p).endswith(".h"))
    sizes = [len(vec) for _n, vec in INPUTS]
    maps = "\n".join(f"    Eigen::Map<const Eigen::Matrix<double, {n}, 1>> m_{v}({v});"
                     for (v, _), n in zip(INPUTS, sizes))
    return (f'#include "{header.name}"\n#include <Eigen/Core>\nextern "C" void {name}({SIGNATURE})\n{{\n{maps}\n'
            f"    Eigen::Matrix<double, {len(OUTPUTS)}, 1> o;\n"
            f"    sym::SymforceLaw<double>({', '.join('m_' + v for v, _ in INPUTS)}, &o);\n"
            f"    for (int i = 0; i < {len(OUTPUTS)}; ++i) out[i] = o[i];\n}}\n")
