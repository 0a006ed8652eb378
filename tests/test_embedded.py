"""Cortex-M4F build under QEMU (skipped when the Debian toolchain from .ci/apt-packages.txt is missing)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest

from _c_api_fixtures import ROOT, have_generated, render_fresh

TOOLS = ("arm-none-eabi-gcc", "arm-none-eabi-nm", "arm-none-eabi-size", "qemu-system-arm")
pytestmark = [
    pytest.mark.skipif(not have_generated(), reason="generated/c not present (make generate)"),
    pytest.mark.skipif(any(shutil.which(t) is None for t in TOOLS), reason="ARM toolchain / QEMU not installed"),
]


def test_double_symbol_check():
    """The software-double / double-libm detector (regex and libm names without the f suffix)."""
    sys.path.insert(0, str(ROOT / "embedded"))
    import run_embedded as re_

    syms = ["__aeabi_dmul", "__aeabi_i2d", "__aeabi_f2d", "__aeabi_d2f", "__aeabi_fmul", "__aeabi_f2iz", "sinf",
            "atan2f", "sqrt", "cos", "expl", "memset", "floorf", "ldexp"]
    assert re_.double_symbols(syms) == sorted(["__aeabi_dmul", "__aeabi_i2d", "__aeabi_f2d", "__aeabi_d2f", "sqrt", "cos",
                                               "expl", "ldexp"])


def test_make_embedded_report(tmp_path):
    sys.path.insert(0, str(ROOT / "embedded"))
    import run_embedded as re_

    gen = render_fresh(tmp_path / "gen")
    build = tmp_path / "build"
    p = subprocess.run([sys.executable, str(ROOT / "embedded" / "run_embedded.py"), "--gen", str(gen), "--build",
                        str(build)], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout[-4000:] + p.stderr[-2000:]
    rep = json.loads((build / "report.json").read_text())
    for key, r in rep["results"].items():
        assert r["qemu"]["FW_RESULT"] == "PASS", key
        assert all(ok for ok, _ in r["checks"].values()), (key, r["checks"])
        assert r["objects"]["total"]["data"] == 0 and r["objects"]["total"]["bss"] == 0
    f32 = rep["results"]["float32 -O2"]
    assert not re_.double_symbols(f32["undefined"])
    for opt in ("-O2", "-Os"):
        checks = rep["results"][f"float32 {opt}"]["checks"]
        assert any(k.startswith("float32 example: main.o and ELF") and ok for k, (ok, _) in checks.items()), checks
    assert f32["qemu"]["FW_STEP"]["max_instr"] <= 8000
    text = (build / "report.txt").read_text()
    assert "instructions/step" in text and "static (excluding libm)" in text
    assert "QEMU emulator version" in text and rep["versions"]["qemu"].startswith("QEMU")


def test_firmware_failure_propagates_to_exit_code(tmp_path):
    """A firmware whose golden check fails must make QEMU exit non-zero (so CI fails)."""
    sys.path.insert(0, str(ROOT / "embedded"))
    import _common
    import run_embedded as re_

    gen = render_fresh(tmp_path / "gen")
    build = tmp_path / "build"
    gv = _common.golden(build)
    v = _common.VARIANTS[0]
    r = re_.build_variant(gen, build, gv, v, 60, "-O2", fw_extra=("-DROBOFISH_TOL_TAIL=-1.0f",))
    assert r["qemu"]["rc"] != 0 and r["qemu"]["FW_RESULT"] == "FAIL"
    assert not r["checks"]["QEMU golden vectors"][0]
