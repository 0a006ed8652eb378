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
    """``fig`` drawn by Agg at ``dpi`` into a PIL image: RGB when every pixel is opaque (a quarter less to
    encode; the same pixels as ``savefig``'s RGBA PNG), RGBA otherwise. Holds no reference to ``fig``, so the
    image can be encoded in another thread while the caller draws the next figure (``write_png``)."""
    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from PIL import Image

    old_dpi = fig.dpi
    fig.set_dpi(dpi)
    try:
        canvas = FigureCanvasAgg(fig)
        canvas.draw()
        rgba = np.array(canvas.buffer_rgba())  # a copy: the canvas' buffer goes with the figure
    finally:
        fig.set_dpi(old_dpi)
    if np.all(rgba[..., 3] == 255):
        return Image.fromarray(np.ascontiguousarray(rgba[..., :3]), "RGB")
    return Image.fromarray(rgba, "RGBA")


def write_png(path: str | os.PathLike, image, compress_level: int = 1) -> Path:
    """Atomically write a PIL image as PNG (zlib level 1 by default: lossless, several times faster to encode
    than level 6, files 5-20 % larger)."""
    return _write_atomic(path, lambda fh: image.save(fh, format="png", compress_level=compress_level))


def save_figure(path: str | os.PathLike, fig, **kwargs) -> Path:
    """Atomically save a matplotlib figure (format from the file suffix)."""
    fmt = Path(path).suffix.lstrip(".") or "png"
    if fmt == "png":
        kwargs.setdefault("pil_kwargs", {"compress_level": 1})
    return _write_atomic(path, lambda fh: fig.savefig(fh, format=fmt, **kwargs))
