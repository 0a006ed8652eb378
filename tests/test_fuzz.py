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
        for key in ("err_x", "err_ref", "err_dt", "err_lam", "err_not_init", "saturated", "ref_slow", "eta_singular"):
            assert r[prec].get(key, 0) > 0, (prec, key)
        # classes 0 typical, 2 zeros, 4 perturbed golden seeds, 5 zero speed, 6 reference at rest, 7 special dt:
        # ordinary magnitudes, so ERR_NUMERIC there is a failure (fuzz.c fails on it; checked here as well)
        numeric = [int(v) for v in str(r[prec]["numeric_by_class"]).split(",")]
        assert len(numeric) == 10
        assert all(numeric[c] == 0 for c in (0, 2, 4, 5, 6, 7)), (prec, numeric)
        # the REF_SLOW cross-check at rest and the class-9 carry-over actually ran
        assert r[prec]["rest_checked"] > 0 and r[prec]["carried"] > 0 and r[prec]["seeds"] > 0
        # the integral law and the governor (built with -DROBOFISH_WITH_INTEGRAL): run, governed, rules exercised
        for key in ("integral_calls", "governor_calls", "governed", "ki_rejected", "gov_rejected", "seeds_integral"):
            assert r[prec][key] > 0, (prec, key)
        assert 0.3 * N < r[prec]["integral_calls"] < 0.7 * N
