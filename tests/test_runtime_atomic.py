"""Atomic writes: an interrupted write leaves the old file (or none) and no temporary file."""

from __future__ import annotations

import numpy as np
import pytest

from robofish.runtime import atomic


class _Boom(Exception):
    pass


class _HalfFigure:
    """savefig writes some bytes and then fails, like an interrupted run (an SVG: save_figure streams savefig's
    output into the temporary file; a PNG of only dpi is rendered first and written in one piece)."""

    def savefig(self, fh, **kw):
        fh.write(b"partial-svg-bytes")
        raise _Boom("interrupted")


def test_interrupted_write_keeps_old_file_and_leaves_no_temp(tmp_path):
    target = tmp_path / "fig.svg"
    target.write_bytes(b"old")
    with pytest.raises(_Boom):
        atomic.save_figure(target, _HalfFigure())
    assert target.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig.svg"]


def test_interrupted_first_write_creates_nothing(tmp_path):
    with pytest.raises(_Boom):
        atomic.save_figure(tmp_path / "new.svg", _HalfFigure())
    assert list(tmp_path.iterdir()) == []


def test_failed_png_render_keeps_old_file(tmp_path):
    target = tmp_path / "fig.png"
    target.write_bytes(b"old")
    with pytest.raises(AttributeError):  # not a matplotlib figure: render_png fails before anything is written
        atomic.save_figure(target, _HalfFigure(), dpi=80)
    assert target.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig.png"]


def test_complete_writes(tmp_path):
    atomic.write_text(tmp_path / "sub" / "a.txt", "hello")
    assert (tmp_path / "sub" / "a.txt").read_text() == "hello"
    atomic.save_npz(tmp_path / "b.npz", x=np.arange(3))
    np.testing.assert_array_equal(np.load(tmp_path / "b.npz")["x"], np.arange(3))
    assert not [p for p in tmp_path.rglob("*.tmp")]


def test_file_mode_follows_the_umask_not_mkstemp(tmp_path):
    import os
    import stat

    old = os.umask(0o022)
    try:
        atomic.write_text(tmp_path / "new.txt", "x")
        assert stat.S_IMODE(os.stat(tmp_path / "new.txt").st_mode) == 0o644  # not mkstemp's 0o600
        target = tmp_path / "old.npz"  # a file left 0o600 by an earlier version becomes readable again
        target.write_bytes(b"old")
        os.chmod(target, 0o600)
        atomic.save_npz(target, x=np.arange(2))
        assert stat.S_IMODE(os.stat(target).st_mode) == 0o644
        os.umask(0o077)
        atomic.write_text(tmp_path / "private.txt", "x")
        assert stat.S_IMODE(os.stat(tmp_path / "private.txt").st_mode) == 0o600
    finally:
        os.umask(old)
