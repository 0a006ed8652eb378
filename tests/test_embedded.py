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


def test_make_embedded_report(tmp_path):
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
    assert not [s for s in f32["undefined"] if s.startswith("__aeabi_d")]
    assert f32["qemu"]["FW_STEP"]["max_instr"] <= 8000
    assert "instructions/step" in (build / "report.txt").read_text()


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
