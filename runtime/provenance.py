"""Provenance of an output file: which robofish, which libraries, which command, which machine."""

from __future__ import annotations

import datetime
import platform
import shlex
import subprocess
import sys
from importlib import metadata
from pathlib import Path


def _version(dist: str) -> str | None:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return None


def git_commit() -> dict | None:
    """{"commit", "dirty"} of the source checkout robofish runs from; None if it is not one (an installed
    wheel) or git is unavailable. Only the checkout holding robofish's own pyproject.toml counts."""
    import robofish

    root = Path(robofish.__file__).resolve().parents[1]
    if not (root / ".git").exists() or not (root / "pyproject.toml").is_file():
        return None
    try:
        head = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True, timeout=10)
        status = subprocess.run(["git", "-C", str(root), "status", "--porcelain", "--untracked-files=no"],
                                capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    if head.returncode != 0:
        return None
    return {"commit": head.stdout.strip(), "dirty": bool(status.stdout.strip())}


def provenance(command: list[str] | None = None) -> dict:
    """Package version, git commit (in a checkout), library versions, the command line, platform, the
    generated backend in use and the time (UTC)."""
    import robofish
    from robofish.generated import _backend

    return {
        "robofish": robofish.__version__,
        "git": git_commit(),
        "versions": {d: _version(d) for d in ("numpy", "casadi", "matplotlib", "tqdm")},
        "python": platform.python_version(),
        "platform": platform.platform(),
        "command": shlex.join(command if command is not None else sys.argv),
        "backend": {p: ("c" if p in _backend._LIBS else "vm" if p in _backend._FAILED else "not loaded")
                    for p in ("double", "float32")}
        | {"cache": str(_backend.cache_dir() or "")},
        "created_utc": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
    }
