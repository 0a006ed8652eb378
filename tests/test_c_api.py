"""Embedded C API: rendering (deterministic, marked generated, no paths) and host tests (strict + sanitizers)."""

from __future__ import annotations

import copy
import re
import shutil
import subprocess
import sys

import pytest

from _c_api_fixtures import ROOT, have_generated, include_flags, make_ctx, render_fresh

pytestmark = pytest.mark.skipif(not have_generated(), reason="generated/c not present (make generate)")


def _render(tmp, ctx):
    from robofish.derivation.codegen.c_api import render_c_api
    from robofish.derivation.codegen.generate import environment

    return render_c_api(environment(), ctx, tmp)


def test_render_is_deterministic_marked_and_relocatable(tmp_path):
    ctx = make_ctx()
    a = _render(tmp_path / "a", ctx)
    b = _render(tmp_path / "b", copy.deepcopy(ctx))
    assert [p.relative_to(tmp_path / "a") for p in a] == [p.relative_to(tmp_path / "b") for p in b]
    assert {"api/robofish.h", "api/robofish_config.h", "api/robofish.c", "test/robofish_test_harness.c",
            "test/robofish_fw_main.c", "test/robofish_startup.c", "test/robofish_mps2_an386.ld",
            "test/robofish_golden_check.h", "robofish.mk"} <= {str(p.relative_to(tmp_path / "a")) for p in a}
    from robofish.derivation.codegen.c_api import HAND_WRITTEN

    for pa, pb in zip(a, b):
        ta = pa.read_text()
        assert ta == pb.read_text(), pa.name
        head = "\n".join(ta.splitlines()[:3])
        if pa.name in {n for _, n in HAND_WRITTEN}:  # hand-written C copied from csrc/ (no template, nothing generated)
            assert ta.startswith(f"/* COPIED by `make generate` from csrc/{pa.name} ") and "{{" not in ta, pa.name
            assert "GENERATED FILE" not in ta and ta.endswith((ROOT / "csrc" / pa.name).read_text()), pa.name
        else:
            assert "GENERATED FILE - DO NOT EDIT" in head and "templates/c/" in head, pa.name
        assert str(tmp_path) not in ta and str(ROOT) not in ta, f"absolute path in {pa.name}"


def test_render_tolerates_extra_keys_but_not_missing_rules(tmp_path):
    ctx = make_ctx()
    ctx["something_new"] = {"x": 1}
    ctx["functions"]["other"] = {"c_name": "robofish_other"}
    for e in ctx["params"]:
        e["new_field"] = 3
    paths = _render(tmp_path, ctx)
    from robofish.derivation.codegen.c_api import TEMPLATES

    from robofish.derivation.codegen.c_api import HAND_WRITTEN

    assert len(paths) == len(TEMPLATES) + len(HAND_WRITTEN) == 11
    # no fallback: an entry without its rule is an error, not a rule looked up elsewhere
    ctx["params"][0].pop("rule")
    with pytest.raises(KeyError, match="rule"):
        _render(tmp_path / "b", ctx)


def test_render_rejects_reordered_interface(tmp_path):
    ctx = make_ctx()
    ins = ctx["functions"]["controller_step"]["inputs"]
    ins[0], ins[1] = ins[1], ins[0]
    with pytest.raises(ValueError, match="inputs"):
        _render(tmp_path, ctx)


def test_header_documents_layout_and_status(tmp_path):
    import re

    _render(tmp_path, make_ctx())
    h = (tmp_path / "api" / "robofish.h").read_text() + (tmp_path / "api" / "robofish_config.h").read_text()
    for token in ("ROBOFISH_NX 6", "ROBOFISH_NREF 11", "ROBOFISH_NFLAGS 3", "ROBOFISH_P_M_B 0", "ROBOFISH_K_K_XE 0",
                  "ROBOFISH_CFG_ALPHA_A_MAX 3", "ROBOFISH_ERR_X", "ROBOFISH_REF_SLOW", "ROBOFISH_ETA_SINGULAR",
                  "ROBOFISH_SATURATED", "ROBOFISH_ERR_NULL", "robofish_step(", "#ifdef ROBOFISH_FLOAT32", "Rules"):
        assert token in h, token
    # one set of dimension macros; the safe output is described per element, without a non-existent flags field
    assert not re.search(r"#define ROBOFISH_N_[A-Z]", h)
    assert "flags = 0" not in h and "lam_next[i] = lambda[i] if that" in h
    # extern "C" opens and closes under __cplusplus (that it works is proven by the C++ link test in c-test)
    assert (re.search(r'#ifdef __cplusplus\nextern "C" \{\n#endif', h)
            and re.search(r'#ifdef __cplusplus\n\} /\* extern "C" \*/\n#endif', h))
    c = (tmp_path / "api" / "robofish.c").read_text()
    assert "malloc(" not in c and "<stdio.h>" not in c
    # the static asserts are real declarations (negative array size), one per work size
    assert re.search(r"#define ROBOFISH_STATIC_ASSERT\(cond, tag\) typedef char robofish_static_assert_##tag\[\(cond\) "
                     r"\? 1 : -1\]", c)
    for w in ("ARG", "RES", "IW", "W"):
        assert f"ROBOFISH_STATIC_ASSERT(ROBOFISH_GEN_SZ_{w} <= ROBOFISH_SZ_{w}_BOUND" in c, w
    # parameter combination rules and gain conditions are printed by SymPy's C printer (printers.py), numbers wrapped,
    # into robofish_config.h's X-macro tables, which the hand-written robofish.c expands
    cfg = (tmp_path / "api" / "robofish_config.h").read_text()
    assert "X(0, (-p[ROBOFISH_P_M_AX] + p[ROBOFISH_P_M_B] > ROBOFISH_R(0)))" in cfg
    assert "X(1, (k[ROBOFISH_K_K_1]*k[ROBOFISH_K_K_XE] - ROBOFISH_R(1)/ROBOFISH_R(4) > ROBOFISH_R(0)))" in cfg
    for table in ("PARAM_COMBINATION_RULES", "GAIN_CONDITIONS", "CFG_RULES", "GOV_RULES", "STATUS_MESSAGES"):
        assert f"#define ROBOFISH_{table}(X)" in cfg and f"ROBOFISH_{table}(ROBOFISH_" in c, table
    assert '#include "robofish_config.h"' in h


def test_guards_rendered_from_ctx(tmp_path):
    """DT_MAX, ZETA_DT_MAX and HALF_PI come from the generator's guards (exact hex literals)."""
    import math

    ctx = make_ctx()
    ctx["guards"] = dict(ctx["guards"], ZETA_DT_MAX=12.5, DT_MAX=3.0)
    _render(tmp_path, ctx)
    h = (tmp_path / "api" / "robofish_config.h").read_text()
    assert f"#define ROBOFISH_ZETA_DT_MAX ROBOFISH_R({(12.5).hex()})" in h
    assert f"#define ROBOFISH_DT_MAX ROBOFISH_R({(3.0).hex()})" in h
    assert f"#define ROBOFISH_HALF_PI ROBOFISH_R({(math.pi / 2).hex()})" in h
    from robofish.derivation.codegen.generate import GUARDS

    _render(tmp_path / "d", make_ctx())
    h = (tmp_path / "d" / "api" / "robofish_config.h").read_text()
    for name in ("DT_MAX", "ZETA_DT_MAX", "HALF_PI"):
        assert f"#define ROBOFISH_{name} ROBOFISH_R({float(GUARDS[name]).hex()})" in h, name


def test_golden_tolerances_have_one_source(tmp_path):
    from robofish.derivation.codegen.c_api import TOLERANCES

    _render(tmp_path, make_ctx())
    t = (tmp_path / "test" / "robofish_golden_check.h").read_text()
    for prec in ("float32", "double"):
        for key in ("tail", "other", "floor_tail", "floor_other"):
            assert str(TOLERANCES[prec][key]) in t, (prec, key)
    for f in ("robofish_test_harness.c", "robofish_fw_main.c"):  # one metric, included by both
        src = (tmp_path / "test" / f).read_text()
        assert '#include "robofish_golden_check.h"' in src and "rel_err(double c" not in src, f
    import golden

    assert golden.TOLERANCES is TOLERANCES


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no host gcc")
def test_host_harness_strict_sanitized_golden(tmp_path):
    gen = render_fresh(tmp_path / "gen")
    p = subprocess.run([sys.executable, str(ROOT / "embedded" / "c_test.py"), "--gen", str(gen), "--build",
                        str(tmp_path / "build"), "--bench", "20"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "golden [double]" in p.stdout and "golden [float32]" in p.stdout
    import json

    r = json.loads((tmp_path / "build" / "c_test.json").read_text())
    assert r["double"]["max_err_tail"] <= 1e-12 and r["double"]["max_err_other"] <= 1e-12
    assert r["float32"]["max_err_tail"] <= 1e-4 and r["float32"]["max_err_other"] <= 1e-4
    assert r["double"]["ns_per_step"] > 0
    # a C++ translation unit calling robofish_init/robofish_step linked against the C objects (extern "C")
    assert r["cxx_link"] == "ok"
    assert "cxx [float32]" in p.stdout and "cxx [double]" in p.stdout
    # the accepted-domain rejections and the init rejections of the golden set were exercised
    assert re.search(r"init rejections [1-9]", p.stdout)
    # the integral law's golden vectors ran in the -DROBOFISH_WITH_INTEGRAL builds, bit for bit in double
    for prec, tol in (("double", 1e-12), ("float32", 1e-4)):
        gi = r[prec]["integral build"]["integral"]
        assert gi["failures"] == 0 and gi["governed"] > 10 and gi["max_err_tail"] <= tol and gi["max_err_other"] <= tol
    assert re.search(r"golden integral \[double\]: \d+ cases, max err tail 0 ", p.stdout)


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no host gcc")
def test_static_assert_catches_undersized_buffers(tmp_path):
    """Rendering with a work size smaller than CasADi's header must not compile (C99 negative-array assert)."""
    gen = render_fresh(tmp_path / "gen")
    ctx = make_ctx()
    ctx["functions"]["controller_step"]["sz_arg"] = 2
    _render(gen, ctx)
    p = subprocess.run(["gcc", "-std=c99", *include_flags(gen), "-c", str(gen / "api" / "robofish.c"), "-o",
                        str(tmp_path / "x.o")],
                       capture_output=True, text=True)
    assert p.returncode != 0 and "static_assert_sz_arg_fits" in p.stderr


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no host gcc")
def test_gain_conditions_match_python(tmp_path):
    """robofish_check_gain_conditions flags the same conditions as the Python GAIN_CONDITIONS."""
    import numpy as np
    import robofish.generated as g

    gen = render_fresh(tmp_path / "gen")
    rng = np.random.default_rng(0)
    gains = [np.asarray(g.DEFAULT_GAINS, float)] + [np.asarray(g.DEFAULT_GAINS) * rng.uniform(0.1, 3.0, 10)
                                                    for _ in range(20)]
    src = tmp_path / "gc.c"
    rows = ",\n".join("{" + ", ".join(float(v).hex() for v in k) + "}" for k in gains)
    src.write_text('#include <stdio.h>\n#include "robofish.h"\nstatic const double K[][ROBOFISH_NK] = {' + rows + '};\n'
                   'int main(void) { unsigned i; for (i = 0; i < sizeof K / sizeof K[0]; ++i) '
                   'printf("%d\\n", robofish_check_gain_conditions(K[i])); return 0; }\n')
    exe = tmp_path / "gc"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", *include_flags(gen), str(src),
                    str(gen / "api" / "robofish.c"), str(gen / "kernels" / "robofish_controller_step.c"), "-lm", "-o",
                    str(exe)], check=True)
    got = [int(v) for v in subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split()]
    names = list(g.GAIN_NAMES)
    for k, mask in zip(gains, got):
        env = dict(zip(names, k))
        want = sum(1 << i for i, c in enumerate(g.GAIN_CONDITIONS) if not eval(c[0], {}, env))
        assert mask == want, (k, mask, want)


def test_golden_covers_domain_rules_and_perturbed_settings(tmp_path):
    """Golden cases with perturbed p/k/cfg and every accepted-domain rejection (golden.py asserts that the Python
    runtime rejects the same inputs)."""
    import golden

    subprocess.run([sys.executable, str(ROOT / "embedded" / "golden.py"), "--out", str(tmp_path), "--steps", "10"],
                   check=True, capture_output=True, text=True)
    rows = [ln.split() for ln in (tmp_path / "golden.txt").read_text().splitlines() if not ln.startswith("#")]
    status = {r[0]: int(r[1]) for r in rows}
    expect = {"dt_above_max": golden.ERR_DT, "dt_inf": golden.ERR_DT, "zeta_dt_step": golden.ERR_DT,
              "lam_nan": golden.ERR_LAM, "lam_inf_and_x_nan": golden.ERR_LAM | golden.ERR_X,
              "init_zeta_dt": golden.ERR_CFG, "init_dt_above_max": golden.ERR_CFG, "init_alpha0_equal": golden.ERR_CFG,
              "init_alpha0_min_below": golden.ERR_CFG, "init_alpha0_max_above": golden.ERR_CFG,
              "init_alpha_a_max_above": golden.ERR_CFG}
    for name, bits in expect.items():
        assert status[name] & 0xFFF0 == bits, name
    for name in ("zeta_dt_at_bound", "zeta_dt_step_ok", "small_alpha_a_max", "asym_alpha0_sat_low",
                 "limits_at_half_pi"):
        assert status[name] & 0xFFF0 == 0, name
    assert any(n.startswith("pert_circle_") for n in status) and any(n.startswith("asym_sine_") for n in status)
    # perturbed cases really use non-default p and k
    n_in = sum(golden.N_IN)
    defaults = next(r for r in rows if r[0] == "line_000")[3 + 21:3 + 21 + 26]
    pert = next(r for r in rows if r[0] == "pert_circle_000")[3 + 21:3 + 21 + 26]
    assert defaults != pert and len(rows[0]) == 3 + n_in + sum(golden.N_OUT)


@pytest.mark.skipif(shutil.which("make") is None, reason="no make")
def test_makefile_fragment_dir_fixed_at_include_time(tmp_path):
    """ROBOFISH_DIR defaults to the fragment's directory even after later includes; no per-file CasADi flags."""
    gen = tmp_path / "gen"
    _render(gen, make_ctx())
    mk = (gen / "robofish.mk").read_text()
    assert "ROBOFISH_GEN_CFLAGS" not in mk and "-Wno-unused-parameter" not in mk
    (tmp_path / "other.mk").write_text("OTHER := 1\n")
    (tmp_path / "Makefile").write_text(f"include {gen}/robofish.mk\ninclude other.mk\n"
                                       "show:\n\t@echo $(ROBOFISH_DIR) $(ROBOFISH_API_SRC)\n")
    out = subprocess.run(["make", "-s", "-C", str(tmp_path), "show"], capture_output=True, text=True,
                         check=True).stdout.split()
    assert out == [str(gen), f"{gen}/api/robofish.c"]
    out = subprocess.run(["make", "-s", "-C", str(tmp_path), "show", "ROBOFISH_DIR=/x"], capture_output=True, text=True,
                         check=True).stdout.split()
    assert out == ["/x", "/x/api/robofish.c"]
