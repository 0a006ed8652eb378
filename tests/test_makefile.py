"""The Makefile: `make help` lists every target (sub-makefiles too) with one line each; setup-system runs
apt-get only for Debian packages that are not installed (so `make test` after .ci/run runs none)."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.skipif(shutil.which("make") is None, reason="no make")


def _phony() -> set[str]:
    names = set()
    for mk in [REPO / "Makefile", *sorted((REPO / "mk").glob("*.mk"))]:
        for line in mk.read_text().splitlines():
            if line.startswith(".PHONY:"):
                names |= set(line.split(":", 1)[1].split())
    return names


def test_help_lists_every_target_once_with_a_line():
    out = subprocess.run(["make", "-s", "-C", str(REPO), "help"], capture_output=True, text=True, check=True).stdout
    listed = {}
    for line in out.splitlines()[1:]:
        m = re.match(r"^  ([a-zA-Z_-]+)\s{2,}(\S.*)$", line)
        assert m, f"not a 'target  description' line: {line!r}"
        assert m.group(1) not in listed, f"{m.group(1)} listed twice"
        listed[m.group(1)] = m.group(2)
    targets = _phony()
    assert {"c-test", "embedded", "fuzz", "bench-runtime", "reproduce", "test", "setup"} <= targets
    assert set(listed) == targets, (sorted(targets - set(listed)), sorted(set(listed) - targets))
    assert "PYTHONHASHSEED" not in out


@pytest.mark.skipif(not (hasattr(os, "getuid") and os.getuid() == 0 and shutil.which("dpkg-query")),
                    reason="the apt-get branch runs only as root on Debian")
def test_setup_system_runs_apt_get_only_for_missing_packages(tmp_path):
    log = tmp_path / "apt.log"
    fake = tmp_path / "bin"
    fake.mkdir()
    (fake / "apt-get").write_text(f"#!/bin/sh\necho \"$@\" >> {log}\n")
    (fake / "apt-get").chmod(0o755)
    env = dict(os.environ, PATH=f"{fake}:{os.environ['PATH']}")
    env.pop("ROBOFISH_NO_APT", None)
    installed = subprocess.run(["dpkg-query", "-W", "-f=${Package}\\n", "make"], capture_output=True,
                               text=True).stdout.split()
    if installed:  # every package of the list installed: no apt-get at all
        p = subprocess.run(["make", "-s", "-C", str(REPO), "setup-system", "APT_PACKAGES=make"], env=env,
                           capture_output=True, text=True)
        assert p.returncode == 0 and not log.exists(), (p.stdout, p.stderr)
    p = subprocess.run(["make", "-s", "-C", str(REPO), "setup-system", "APT_PACKAGES=make robofish-no-such-package"],
                       env=env, capture_output=True, text=True)
    assert p.returncode == 0 and "installing Debian packages: robofish-no-such-package" in p.stdout, p.stdout
    calls = log.read_text().splitlines()
    assert (calls[0].startswith("update") and calls[-1].endswith("robofish-no-such-package")
            and "make" not in calls[-1].split())
    log.unlink()
    env["ROBOFISH_NO_APT"] = "1"
    p = subprocess.run(["make", "-s", "-C", str(REPO), "setup-system", "APT_PACKAGES=robofish-no-such-package"],
                       env=env, capture_output=True, text=True)
    assert "note: missing robofish-no-such-package" in p.stdout and not log.exists()
