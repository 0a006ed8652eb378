"""Fuzz the host C step under ASan/UBSan: 10^6 calls per precision (the same run as `make fuzz`, ~1.2 s each)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest

from _c_api_fixtures import ROOT, have_generated, render_fresh

N = 1_000_000
pytestmark = [pytest.mark.skipif(not have_generated(), reason="generated/c not present (make generate)"),
              pytest.mark.skipif(shutil.which("gcc") is None, reason="no host gcc")]


def test_fuzz_one_million_per_precision(tmp_path):
    gen = render_fresh(tmp_path / "gen")
    build = tmp_path / "build"
    p = subprocess.run([sys.executable, str(ROOT / "embedded" / "fuzz.py"), "--gen", str(gen), "--build", str(build),
                        "-n", str(N)], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    r = json.loads((build / "fuzz.json").read_text())
    for prec in ("double", "float32"):
        assert r[prec]["failures"] == 0 and r[prec]["calls"] == N
        # every rejection class was exercised and attributed
        for key in ("err_x", "err_ref", "err_dt", "err_lam", "saturated", "ref_slow", "eta_singular"):
            assert r[prec].get(key, 0) > 0, (prec, key)
