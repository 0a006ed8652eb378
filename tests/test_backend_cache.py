"""The compiled-library cache: a corrupted, truncated or foreign cached .so is detected and rebuilt; if it
cannot be rebuilt, the callables fall back to the CasADi VM with a BackendWarning (before the fix, `import
robofish.generated` failed with "invalid ELF header" / "file too short")."""

from __future__ import annotations

import ctypes.util
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

import robofish.generated as G
from robofish.generated import _backend

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None and shutil.which("cc") is None, reason="no C compiler")

SOURCE = "robofish_tail_map.c"  # one small generated file: a rebuild takes a fraction of a second
DIGEST = "ab" * 32
TAIL = np.array([0.1, 0.4])


def _foreign_library() -> bytes:
    path = ctypes.util.find_library("m")
    for d in ("/lib/x86_64-linux-gnu", "/usr/lib/x86_64-linux-gnu", "/lib64", "/usr/lib64", "/lib", "/usr/lib"):
        if path and os.path.exists(os.path.join(d, path)):
            return open(os.path.join(d, path), "rb").read()
    pytest.skip("no libm found to play a foreign library")


@pytest.fixture
def private_cache(tmp_path, monkeypatch):
    """A cache holding only the tail_map library; no library loaded yet in this process for it."""
    monkeypatch.setattr(_backend, "_cache_dirs", lambda: [tmp_path])
    monkeypatch.setattr(_backend, "_LIBS", {})
    monkeypatch.setattr(_backend, "_WARNED", set())
    monkeypatch.setattr(_backend, "C_SOURCES", (SOURCE,))
    monkeypatch.setattr(_backend, "SOURCE_SHA256", DIGEST)
    return tmp_path / f"librobofish_d_{DIGEST[:16]}.so"


@pytest.mark.parametrize("content", [b"this is not an ELF file at all" * 10, b"\x7fELF\x02", "foreign"])
def test_corrupted_cached_library_is_rebuilt(private_cache, content):
    private_cache.write_bytes(_foreign_library() if content == "foreign" else content)
    f = _backend.GeneratedFunction("tail_map")
    assert f.backend == "c"
    np.testing.assert_array_equal(f(TAIL).u, G.load("tail_map", backend="vm")(TAIL).u)
    assert private_cache.read_bytes()[:4] == b"\x7fELF" and private_cache.stat().st_size > 1000


def test_unbuildable_library_falls_back_to_the_vm_with_a_warning(private_cache, monkeypatch):
    private_cache.write_bytes(b"garbage")
    monkeypatch.setenv("CC", shutil.which("false") or "/bin/false")
    with pytest.warns(_backend.BackendWarning, match="CasADi VM"):
        f = _backend.GeneratedFunction("tail_map")
    assert f.backend == "vm"
    np.testing.assert_allclose(f(TAIL).u, G.tail_map(TAIL).u, rtol=1e-15)
    with pytest.raises(_backend.BackendError, match="could not build or load"):
        _backend.GeneratedFunction("tail_map", backend="c")


def test_import_succeeds_with_a_corrupted_cache_file(tmp_path):
    """End to end, as reported: a truncated library in the cache no longer breaks the import."""
    name = f"librobofish_d_{_backend.SOURCE_SHA256[:16]}.so"
    (tmp_path / name).write_bytes(b"\x7fELF")
    env = dict(os.environ, ROBOFISH_CACHE=str(tmp_path))
    code = "import robofish.generated as g; print(g.controller_step.backend, g.tail_map([0.1, 0.4]).u[0])"
    p = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    assert p.stdout.startswith("c "), p.stdout
    assert (tmp_path / name).read_bytes()[:4] == b"\x7fELF" and (tmp_path / name).stat().st_size > 10000
