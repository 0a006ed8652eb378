"""Embedded C API: rendering (deterministic, marked generated, no paths) and host tests (strict + sanitizers)."""

from __future__ import annotations

import copy
import shutil
import subprocess
import sys

import pytest

from _c_api_fixtures import ROOT, have_generated, make_ctx, render_fresh

pytestmark = pytest.mark.skipif(not have_generated(), reason="generated/c not present (make generate)")


def _render(tmp, ctx):
    from robofish.derivation.codegen.c_api import default_environment, render_c_api

    return render_c_api(default_environment(), ctx, tmp)


def test_render_is_deterministic_marked_and_relocatable(tmp_path):
    ctx = make_ctx()
    a = _render(tmp_path / "a", ctx)
    b = _render(tmp_path / "b", copy.deepcopy(ctx))
    assert [p.name for p in a] == [p.name for p in b]
    assert {"robofish.h", "robofish.c", "robofish_test_harness.c", "robofish_fw_main.c", "robofish_startup.c",
            "robofish_mps2_an386.ld", "robofish.mk"} <= {p.name for p in a}
    for pa, pb in zip(a, b):
        ta = pa.read_text()
        assert ta == pb.read_text(), pa.name
        head = "\n".join(ta.splitlines()[:3])
        assert "GENERATED FILE - DO NOT EDIT" in head and "templates/c/" in head, pa.name
        assert str(tmp_path) not in ta and str(ROOT) not in ta, f"absolute path in {pa.name}"


def test_render_tolerates_extra_keys_and_missing_rules(tmp_path):
    ctx = make_ctx()
    ctx["something_new"] = {"x": 1}
    ctx["functions"]["other"] = {"c_name": "robofish_other"}
    for e in ctx["params"]:
        e.pop("rule", None)
        e["new_field"] = 3
    paths = _render(tmp_path, ctx)
    h = (tmp_path / "robofish.c").read_text()
    import re

    m = re.search(r"robofish_p_rule\[ROBOFISH_NP\] = \{ ([0-9, ]+) \}", h)
    assert m and m.group(1).split(", ")[0] == "1"  # m_b positive: rule recovered from derivation.params
    assert len(paths) == 7


def test_render_rejects_reordered_interface(tmp_path):
    ctx = make_ctx()
    ins = ctx["functions"]["controller_step"]["inputs"]
    ins[0], ins[1] = ins[1], ins[0]
    with pytest.raises(ValueError, match="inputs"):
        _render(tmp_path, ctx)


def test_header_documents_layout_and_status(tmp_path):
    _render(tmp_path, make_ctx())
    h = (tmp_path / "robofish.h").read_text()
    for token in ("extern \"C\"", "ROBOFISH_NX 6", "ROBOFISH_NREF 11", "ROBOFISH_P_M_B 0", "ROBOFISH_K_K_XE 0",
                  "ROBOFISH_CFG_ALPHA_A_MAX 3", "ROBOFISH_ERR_X", "ROBOFISH_REF_SLOW", "ROBOFISH_ETA_SINGULAR",
                  "ROBOFISH_SATURATED", "ROBOFISH_ERR_NULL", "robofish_step(", "#ifdef ROBOFISH_FLOAT32"):
        assert token in h, token
    c = (tmp_path / "robofish.c").read_text()
    assert "malloc(" not in c and "<stdio.h>" not in c and "static_assert" in c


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
    assert r["float32"]["max_err_tail"] <= 1e-4
    assert r["double"]["ns_per_step"] > 0


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no host gcc")
def test_static_assert_catches_undersized_buffers(tmp_path):
    """Rendering with a work size smaller than CasADi's header must not compile (C99 negative-array assert)."""
    gen = render_fresh(tmp_path / "gen")
    ctx = make_ctx()
    ctx["functions"]["controller_step"]["sz_arg"] = 2
    _render(gen, ctx)
    p = subprocess.run(["gcc", "-std=c99", "-c", str(gen / "robofish.c"), "-o", str(tmp_path / "x.o")],
                       capture_output=True, text=True)
    assert p.returncode != 0 and "static_assert_sz_arg_fits" in p.stderr


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no host gcc")
def test_gain_conditions_match_python(tmp_path):
    """robofish_check_gain_conditions flags the same conditions as the Python GAIN_CONDITIONS."""
    import numpy as np
    import robofish.generated as g

    gen = render_fresh(tmp_path / "gen")
    rng = np.random.default_rng(0)
    gains = [np.asarray(g.DEFAULT_GAINS, float)] + [np.asarray(g.DEFAULT_GAINS) * rng.uniform(0.1, 3.0, 10) for _ in range(20)]
    src = tmp_path / "gc.c"
    rows = ",\n".join("{" + ", ".join(float(v).hex() for v in k) + "}" for k in gains)
    src.write_text('#include <stdio.h>\n#include "robofish.h"\nstatic const double K[][ROBOFISH_NK] = {' + rows + '};\n'
                   'int main(void) { unsigned i; for (i = 0; i < sizeof K / sizeof K[0]; ++i) '
                   'printf("%d\\n", robofish_check_gain_conditions(K[i])); return 0; }\n')
    exe = tmp_path / "gc"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Werror", f"-I{gen}", str(src), str(gen / "robofish.c"),
                    str(gen / "robofish_controller_step.c"), "-lm", "-o", str(exe)], check=True)
    got = [int(v) for v in subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split()]
    names = list(g.GAIN_NAMES)
    for k, mask in zip(gains, got):
        env = dict(zip(names, k))
        want = sum(1 << i for i, c in enumerate(g.GAIN_CONDITIONS) if not eval(c[0], {}, env))
        assert mask == want, (k, mask, want)
