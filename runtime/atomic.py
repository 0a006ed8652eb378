"""Atomic file output: write to a temporary file in the target folder, fsync, then ``os.replace``.

An interrupted run therefore leaves either the previous file or the complete new one, never half a file.
The file gets the usual mode of a new file, 0o666 & ~umask (``mkstemp`` creates 0o600, which ``os.replace``
would otherwise keep, leaving result files unreadable to others). ``check_writable_dir`` and
``check_output_file`` check a target before a run, so that a bad path fails before any work is done.
"""

from __future__ import annotations

import io
import os
import tempfile
from collections.abc import Callable
from pathlib import Path


def umask() -> int:
    """The process umask (reading it means setting it; restored at once)."""
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _target_mode() -> int:
    """Permission bits of a newly created file: 0o666 minus the process umask.

    Used for replaced files too (not their old mode), so that files written with mkstemp's 0o600 by an
    earlier version become readable again on the next run.
    """
    return 0o666 & ~umask()


def check_writable_dir(folder: str | os.PathLike, what: str) -> Path:
    """Raise ValueError (naming ``what``) unless files can be created in ``folder`` or, if it does not exist
    yet, in its nearest existing ancestor (a file there, or no write access, is an error). Probed by creating
    and removing a temporary folder: root ignores permission bits, a read-only file system does not."""
    folder = Path(folder)
    anc = folder
    while not anc.exists() and anc != anc.parent:
        anc = anc.parent
    if not anc.is_dir():
        raise ValueError(f"{what}: {anc} is a file, not a folder")
    try:
        os.rmdir(tempfile.mkdtemp(prefix=".robofish-probe-", dir=anc))
    except OSError as exc:
        raise ValueError(f"{what}: cannot write in {anc} ({exc.strerror or exc})") from None
    return folder


def check_output_file(path: str | os.PathLike, what: str) -> Path:
    """Raise ValueError unless ``path`` can be written as a file: not an existing folder, writable parent."""
    path = Path(path)
    if path.is_dir():
        raise ValueError(f"{what} {path} is a folder; give a file name")
    return check_writable_dir(path.parent, f"{what} {path}") / path.name


def _write_atomic(path: str | os.PathLike, write: Callable[[io.BufferedWriter], object]) -> Path:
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


def render_png(fig, dpi: float):
    """``fig`` drawn by Agg at ``dpi``: its pixels as a (height, width, 3) uint8 array when every pixel is opaque
    (the same pixels as ``savefig``'s RGBA PNG, a quarter less to encode), (height, width, 4) RGBA otherwise.
    Holds no reference to ``fig``."""
    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    old_dpi, old_canvas = fig.dpi, fig.canvas
    fig.set_dpi(dpi)
    try:
        canvas = FigureCanvasAgg(fig)
        canvas.draw()
        rgba = np.asarray(canvas.buffer_rgba())
        return np.ascontiguousarray(rgba[..., :3]) if np.all(rgba[..., 3] == 255) else rgba.copy()
    finally:
        fig.set_canvas(old_canvas)  # a pyplot / GUI figure keeps its own canvas and manager
        fig.set_dpi(old_dpi)


def png_bytes(pixels, compress_level: int = 1) -> bytes:
    """A PNG file of ``pixels`` ((h, w, 3) RGB or (h, w, 4) RGBA, uint8): 8-bit, not interlaced, every row with
    PNG filter 0 (none) and zlib at ``compress_level``. Lossless like any PNG; Pillow's writer has no choice of
    filter and spends most of its time choosing one per row (``make bench-runtime`` prints both for a study
    figure; the study's mostly flat figures come out smaller without filters)."""
    import struct
    import zlib

    import numpy as np

    a = np.asarray(pixels)
    if a.dtype != np.uint8 or a.ndim != 3 or a.shape[2] not in (3, 4) or min(a.shape[:2]) < 1:
        raise ValueError(f"PNG pixels must be a non-empty (h, w, 3 or 4) uint8 array, got {a.dtype} {a.shape}")
    h, w, c = a.shape
    rows = np.zeros((h, 1 + w * c), dtype=np.uint8)  # a filter-type byte (0) before each row
    rows[:, 1:] = a.reshape(h, w * c)

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", w, h, 8, 2 if c == 3 else 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
            + chunk(b"IDAT", zlib.compress(rows.tobytes(), compress_level)) + chunk(b"IEND", b""))


def write_png(path: str | os.PathLike, pixels, compress_level: int = 1) -> Path:
    """Atomically write ``pixels`` (``render_png``) as a PNG file (``png_bytes``; zlib level 1 by default)."""
    return write_bytes(path, png_bytes(pixels, compress_level))


def save_figure(path: str | os.PathLike, fig, **kwargs) -> Path:
    """Atomically save a matplotlib figure (format from the file suffix). A PNG with no option but ``dpi``, and
    matplotlib's default savefig.bbox / transparent / facecolor / edgecolor settings, is drawn and written like
    the study's figures (``render_png`` + ``write_png``: the pixels of ``savefig``, filter 0, zlib level 1);
    otherwise ``savefig`` writes it (PNG through Pillow at zlib level 1 unless ``pil_kwargs`` say otherwise)."""
    import matplotlib as mpl

    fmt = Path(path).suffix.lstrip(".") or "png"
    rc = mpl.rcParams
    plain_rc = (rc["savefig.bbox"] in (None, "standard") and not rc["savefig.transparent"]
                and rc["savefig.facecolor"] == "auto" and rc["savefig.edgecolor"] == "auto")
    if fmt == "png" and set(kwargs) <= {"dpi"} and plain_rc:
        dpi = kwargs.get("dpi") or rc["savefig.dpi"]
        return write_png(path, render_png(fig, fig.dpi if dpi == "figure" else float(dpi)))
    if fmt == "png":
        kwargs.setdefault("pil_kwargs", {"compress_level": 1})
    return _write_atomic(path, lambda fh: fig.savefig(fh, format=fmt, **kwargs))
