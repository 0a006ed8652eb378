"""Fuzz the host C step under ASan/UBSan (a short run here; `make fuzz` runs 10^6 calls per precision)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest

from _c_api_fixtures import ROOT, have_generated, render_fresh

pytestmark = [pytest.mark.skipif(not have_generated(), reason="generated/c not present (make generate)"),
              pytest.mark.skipif(shutil.which("gcc") is None, reason="no host gcc")]


def test_fuzz_short(tmp_path):
    gen = render_fresh(tmp_path / "gen")
    build = tmp_path / "build"
    p = subprocess.run([sys.executable, str(ROOT / "embedded" / "fuzz.py"), "--gen", str(gen), "--build", str(build),
                        "-n", "100000"], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    r = json.loads((build / "fuzz.json").read_text())
    for prec in ("double", "float32"):
        assert r[prec]["failures"] == 0 and r[prec]["calls"] == 100000
        # every rejection class was exercised and attributed
        for key in ("err_x", "err_ref", "err_dt", "err_lam", "saturated", "ref_slow", "eta_singular"):
            assert r[prec].get(key, 0) > 0, (prec, key)
