"""Atomic file output: write to a temporary file in the target folder, fsync, then ``os.replace``.

An interrupted run therefore leaves either the previous file or the complete new one, never half a file.
The file gets the usual mode of a new file, 0o666 & ~umask (``mkstemp`` creates 0o600, which ``os.replace``
would otherwise keep, leaving result files unreadable to others).
"""

from __future__ import annotations

import io
import os
import tempfile
from pathlib import Path
from typing import Callable


def _target_mode() -> int:
    """Permission bits of a newly created file: 0o666 minus the process umask.

    Used for replaced files too (not their old mode), so that files written with mkstemp's 0o600 by an
    earlier version become readable again on the next run.
    """
    umask = os.umask(0)  # reading the umask means setting it; restore at once
    os.umask(umask)
    return 0o666 & ~umask


def _write_atomic(path: str | os.PathLike, write: Callable[[io.BufferedWriter], None]) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            write(fh)
            fh.flush()
            os.fchmod(fh.fileno(), _target_mode())
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    return path


def write_bytes(path: str | os.PathLike, data: bytes) -> Path:
    """Atomically write ``data`` to ``path``."""
    return _write_atomic(path, lambda fh: fh.write(data))


def write_text(path: str | os.PathLike, text: str) -> Path:
    """Atomically write UTF-8 ``text`` to ``path``."""
    return write_bytes(path, text.encode("utf-8"))


def save_npz(path: str | os.PathLike, **arrays) -> Path:
    """Atomically write a compressed NPZ archive of ``arrays``."""
    import numpy as np

    return _write_atomic(path, lambda fh: np.savez_compressed(fh, **arrays))


def save_figure(path: str | os.PathLike, fig, **kwargs) -> Path:
    """Atomically save a matplotlib figure (format from the file suffix)."""
    fmt = Path(path).suffix.lstrip(".") or "png"
    return _write_atomic(path, lambda fh: fig.savefig(fh, format=fmt, **kwargs))
