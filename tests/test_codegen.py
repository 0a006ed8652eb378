"""Generated tree: reproducible, current, self-describing, and strict-C99 clean (double and float32)."""

from __future__ import annotations

import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from robofish.derivation.codegen.generate import check, generate
from robofish.generated import FUNCTIONS

ROOT = Path(__file__).resolve().parents[1]
GEN = ROOT / "generated"
STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-c"]


def test_generated_tree_is_current(capsys):
    """Regenerates into a temporary folder and compares byte for byte (same as `make check-generated`)."""
    assert check(GEN) == 0, capsys.readouterr().err


def test_generation_is_deterministic(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    generate(a)
    generate(b)
    files_a = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    assert files_a == sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file())
    for rel in files_a:
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), rel
        text = (a / rel).read_text(errors="replace")
        assert str(ROOT) not in text and str(tmp_path) not in text, f"machine path in {rel}"


def _casadi_sources():
    return sorted(p for p in (GEN / "c").glob("*/robofish_*.c")
                  if p.stem.removesuffix("_f32") .removeprefix("robofish_") in FUNCTIONS)


def test_generated_c_is_laid_out_by_role():
    """generated/c: api/ (the C API), kernels/ (the functions of role KERNEL, both precisions), sim/ (role SIM and
    the host loops), test/ (harness and firmware); only robofish.mk at the top. The C API calls kernels only."""
    from robofish.derivation.codegen import c_api
    from robofish.derivation.codegen.functions import build_functions
    from robofish.derivation.codegen.spec import KERNEL, SIM

    c = GEN / "c"
    assert sorted(p.name for p in c.iterdir()) == ["api", "kernels", "robofish.mk", "sim", "test"]
    specs = {s.name: s for s in build_functions()}
    host_only = {"robofish_batch.c", "robofish_batch_f32.c", "robofish_batch_lanes.c", "robofish_sim_loop.c"}
    want = {KERNEL: set(), SIM: host_only}
    for s in specs.values():
        for sfx in ("" if p == "double" else "_f32" for p in s.precisions):
            want[s.role] |= {f"robofish_{s.name}{sfx}.c", f"robofish_{s.name}{sfx}.h"}
    for role, names in want.items():
        assert {p.name for p in (c / role).iterdir()} == names, role
    assert all(specs[n].role == KERNEL and "float32" in specs[n].precisions for n in c_api.KERNELS)
    assert {p.name for p in (c / c_api.API).iterdir()} == {"robofish.h", "robofish.c", "robofish_config.h"}
    assert {p.name for p in (c / c_api.TEST).iterdir()} == {n for d, n in c_api.HAND_WRITTEN if d == c_api.TEST} | {
        "robofish_golden_check.h"}
    with pytest.raises(ValueError, match="float32"):  # a kernel runs on the MCU: it needs its float32 variant
        specs["ekf_predict"].__class__(**{**specs["ekf_predict"].__dict__, "role": KERNEL})


def test_check_reports_and_generate_removes_a_stale_flat_file(tmp_path, capsys):
    """A file left in the old flat layout (generated/c/robofish_controller_step.c) is reported by check, and
    generate removes it."""
    out = tmp_path / "generated"
    shutil.copytree(GEN, out, ignore=shutil.ignore_patterns("_build", "__pycache__"))
    stale = out / "c" / "robofish_controller_step.c"
    stale.write_text("/* old layout */\n")
    assert check(out) == 1 and "stale extra file in" in capsys.readouterr().err
    generate(out)
    assert not stale.exists() and (out / "c" / "kernels" / stale.name).exists()


def test_every_c_file_says_generated_template_and_op_count():
    for src in _casadi_sources():
        head = src.read_text()[:3000]
        assert "GENERATED FILE -- DO NOT EDIT" in head, src.name
        assert "templates/codegen/c_banner.jinja" in head, src.name
        assert re.search(r"Op count: \d+ CasADi instructions", head), src.name


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
def test_c_compiles_strict(tmp_path):
    for src in _casadi_sources():
        flags = STRICT + (["-Wdouble-promotion"] if src.stem.endswith("_f32") else [])
        r = subprocess.run(["gcc", *flags, str(src), "-o", str(tmp_path / (src.stem + ".o"))], capture_output=True,
                           text=True)
        assert r.returncode == 0, f"{src.name}:\n{r.stderr}"


def test_float32_sources_are_really_float32():
    double_calls = re.compile(r"(?<![\w.])(sin|cos|tan|atan|atan2|sqrt|exp|log|fabs|fmax|fmin|pow)\(")
    double_literal = re.compile(r"(?<![\w.])\d+\.\d*(?:[eE][+-]?\d+)?(?![\w.])")
    for src in (GEN / "c").glob("*/robofish_*_f32.c"):
        text = src.read_text()
        body = text[text.index("#define casadi_real float") if "#define casadi_real float" in text else 0 :]
        assert not double_calls.search(body), f"double libm call in {src.name}: {double_calls.search(body).group(0)}"
        assert not double_literal.search(body), f"double literal in {src.name}: {double_literal.search(body).group(0)}"


def test_ports_are_dense_and_documented():
    from robofish.derivation.codegen.functions import build_functions

    for spec in build_functions():
        f = spec.function
        assert all(f.sparsity_in(i).is_dense() for i in range(f.n_in())), spec.name
        assert all(f.sparsity_out(i).is_dense() for i in range(f.n_out())), spec.name
        assert all(p.doc for p in (*spec.inputs, *spec.outputs)), spec.name


def test_runtime_and_generated_need_no_sympy(tmp_path):
    """Import and run robofish.generated and every robofish.runtime module with SymPy and the derivation blocked."""
    code = r"""
import sys, importlib, pkgutil
class Block:
    def find_spec(self, name, path=None, target=None):
        if name == "sympy" or name.startswith("sympy.") or name.startswith("robofish.derivation"):
            raise ImportError(f"blocked import: {name}")
sys.meta_path.insert(0, Block())
import numpy as np
import robofish.generated as g
r = g.backstepping_law(np.array([0, 0.01, 0, 0.02, 0, 0.]), np.zeros(4),
                       np.array([0, 0.02, 0, 0, 0, 0, 0, 0, 0.02, 0, 0]), g.DEFAULT_PARAMS, g.DEFAULT_GAINS)
assert np.all(np.isfinite(r.v))
import robofish.runtime as rt
for m in pkgutil.iter_modules(rt.__path__):
    importlib.import_module("robofish.runtime." + m.name)
assert "sympy" not in sys.modules
print("ok", len(list(pkgutil.iter_modules(rt.__path__))))
"""
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0 and r.stdout.startswith("ok"), r.stdout + r.stderr


def test_fmax_fmin_helpers_are_written_out_or_generation_fails():
    """emit_c._fixed_minmax: CasADi 3.8.2's helper becomes C99 fmax with y on a +0/-0 tie; any other helper text,
    a direct fmax/fmin call or a builtin left in the source stops generation (the sign of a clamped zero would
    depend on the compiler again)."""
    import re

    from robofish.derivation.codegen.emit_c import _fixed_minmax

    helper = ("casadi_real casadi_fmax(casadi_real x, casadi_real y) {\n/* Pre-c99 compatibility */\n"
              "#if __STDC_VERSION__ < 199901L\n  return x>y ? x : y;\n#else\n  return fmax(x, y);\n#endif\n}\n")
    use = "  a0=casadi_fmax(a1,a2);\n"
    out = _fixed_minmax(helper + use)
    assert "return (x > y || y != y) ? x : y;" in out and use in out
    assert not re.search(r"\bfmax\(", out)
    for bad in (helper.replace("fmax(x, y)", "fmaxf(x, y)"),
                "casadi_real casadi_fmax(casadi_real x, casadi_real y) { return x>y ? x : y; }\n",
                helper + "  a0=fmax(a1,a2);\n",
                helper.replace("fmax(x, y)", "__builtin_fmax(x, y)")):
        with pytest.raises(RuntimeError, match="fmax/fmin"):
            _fixed_minmax(bad + use)
