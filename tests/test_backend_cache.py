"""The compiled-library cache: a corrupted, truncated or foreign cached .so is detected and rebuilt; if it
cannot be rebuilt, the callables fall back to the CasADi VM with a BackendWarning (before the fix, `import
robofish.generated` failed with "invalid ELF header" / "file too short")."""

from __future__ import annotations

import ctypes.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import robofish.generated as G
from robofish.generated import _backend

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None and shutil.which("cc") is None, reason="no C compiler")

SOURCE = "kernels/robofish_tail_map.c"  # one small generated file (of generated/c): rebuilt in a fraction of a second
DIGEST = "ab" * 32
TAIL = np.array([0.1, 0.4])


def _foreign_library() -> bytes:
    path = ctypes.util.find_library("m")
    for d in ("/lib/x86_64-linux-gnu", "/usr/lib/x86_64-linux-gnu", "/lib64", "/usr/lib64", "/lib", "/usr/lib"):
        if path and os.path.exists(os.path.join(d, path)):
            return open(os.path.join(d, path), "rb").read()
    pytest.skip("no libm found to play a foreign library")


def _use_compiler_wrapper(monkeypatch, path: Path, before_exec: str) -> None:
    """Set $CC to a shell script at ``path`` that runs ``before_exec`` and then the real compiler."""
    real = shutil.which("cc") or shutil.which("gcc")
    path.write_text(f'#!/bin/sh\n{before_exec}\nexec {real} "$@"\n')
    path.chmod(0o755)
    monkeypatch.setenv("CC", str(path))


@pytest.fixture
def private_cache(tmp_path, monkeypatch):
    """A cache holding only the tail_map library; no library loaded yet in this process for it."""
    monkeypatch.setattr(_backend, "_cache_dirs", lambda: [tmp_path])
    monkeypatch.setattr(_backend, "_LIBS", {})
    monkeypatch.setattr(_backend, "_WARNED", set())
    monkeypatch.setattr(_backend, "_FAILED", {})
    monkeypatch.setattr(_backend, "_CACHE_IN_USE", {})
    monkeypatch.setattr(_backend, "C_SOURCES", (SOURCE,))
    monkeypatch.setattr(_backend, "SOURCE_SHA256", DIGEST)
    return tmp_path / _backend._library_name("d", DIGEST)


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


def test_a_compiler_refusing_the_fast_flags_gets_the_base_flags(private_cache, monkeypatch, tmp_path):
    """A compiler that rejects CFLAGS_FAST still builds the library (with CFLAGS alone), and the cache name
    changes with the flags (a library built with other flags is never loaded for these)."""
    _use_compiler_wrapper(monkeypatch, tmp_path / "cc_no_fast",
                          'for a in "$@"; do case $a in -fno-semantic-interposition) exit 1;; esac; done')
    f = _backend.GeneratedFunction("tail_map")
    assert f.backend == "c" and private_cache.exists()
    np.testing.assert_array_equal(f(TAIL).u, G.load("tail_map", backend="vm")(TAIL).u)
    monkeypatch.setattr(_backend, "CFLAGS_FAST", ())
    assert _backend._library_name("d", DIGEST) != private_cache.name


def test_import_succeeds_with_a_corrupted_cache_file(tmp_path):
    """End to end, as reported: a truncated library in the cache no longer breaks the import."""
    name = _backend._library_name("d", _backend.SOURCE_SHA256)
    (tmp_path / name).write_bytes(b"\x7fELF")
    env = dict(os.environ, ROBOFISH_CACHE=str(tmp_path))
    code = "import robofish.generated as g; print(g.controller_step.backend, g.tail_map([0.1, 0.4]).u[0])"
    p = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    assert p.stdout.startswith("c "), p.stdout
    assert (tmp_path / name).read_bytes()[:4] == b"\x7fELF" and (tmp_path / name).stat().st_size > 10000


def test_unbuildable_library_warns_once_in_one_line_and_is_not_retried(private_cache, monkeypatch, recwarn):
    """Every later function falls back silently, and the compiler is not run again for each of them."""
    calls = []
    real_build = _backend._build

    def counting_build(sources, target):
        calls.append(target)
        return real_build(sources, target)

    monkeypatch.setattr(_backend, "_build", counting_build)
    monkeypatch.setenv("CC", shutil.which("false") or "/bin/false")
    fns = [_backend.GeneratedFunction(n) for n in ("tail_map", "tail_map", "tail_inverse")]
    assert [f.backend for f in fns] == ["vm"] * 3
    msgs = [str(w.message) for w in recwarn if issubclass(w.category, _backend.BackendWarning)]
    assert len(msgs) == 1 and "\n" not in msgs[0] and "CasADi VM" in msgs[0], msgs
    assert len(calls) == 1, calls  # one compile attempt (one cache folder), remembered for the other functions


@pytest.mark.parametrize("xdg, expect", [(None, "home"), ("", "home"), ("relative/cache", "home"), ("ABS", "abs")])
def test_user_cache_follows_the_xdg_rules_never_the_cwd(tmp_path, monkeypatch, xdg, expect):
    """An empty or relative XDG_CACHE_HOME is ignored (the XDG spec), never turned into ./robofish."""
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    monkeypatch.chdir(tmp_path)
    if xdg is None:
        monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    else:
        monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "abs") if xdg == "ABS" else xdg)
    monkeypatch.delenv("ROBOFISH_CACHE", raising=False)
    got = _backend.user_cache_dir()
    assert got == (tmp_path / "home" / ".cache" / "robofish" if expect == "home" else tmp_path / "abs" / "robofish")
    if sys.platform.startswith("linux") and xdg != "relative/cache":  # platformdirs (vendored by pip) agrees
        platformdirs = pytest.importorskip("pip._vendor.platformdirs")
        assert got == Path(platformdirs.user_cache_dir("robofish", appauthor=False))
    dirs = _backend._cache_dirs()
    package = Path(_backend.__file__).resolve().parent
    assert all(d.is_absolute() and package not in (d, *d.parents) and d != Path.cwd() for d in dirs), dirs
    assert dirs[-1].name.startswith("robofish-cache-")  # last resort: a private temporary folder


def test_robofish_cache_comes_first(tmp_path, monkeypatch):
    monkeypatch.setenv("ROBOFISH_CACHE", str(tmp_path / "mine"))
    assert _backend._cache_dirs()[0] == tmp_path / "mine"
    monkeypatch.setenv("ROBOFISH_CACHE", "")
    assert _backend._cache_dirs()[0] == _backend.user_cache_dir()


def test_library_is_built_one_object_per_source_and_linked_in_source_order(private_cache, monkeypatch, tmp_path):
    """Each source compiled on its own (``_compile_jobs()`` at once, so a 2-core machine builds about twice as
    fast), the objects linked once, in the order of the sources (the same library whatever finishes first)."""
    sources = (SOURCE, "kernels/robofish_tail_inverse.c", "kernels/robofish_tail_map_jacobian.c")
    monkeypatch.setattr(_backend, "C_SOURCES", sources)
    log = tmp_path / "cc.log"
    _use_compiler_wrapper(monkeypatch, tmp_path / "cc_logging", f'echo "$*" >> {log}')
    assert _backend._compile_jobs() >= 1
    f = _backend.GeneratedFunction("tail_inverse")
    assert f.backend == "c"
    np.testing.assert_array_equal(f.fast(np.array([0.3, 0.1]), G.DEFAULT_CFG)[0],
                                  G.load("tail_inverse", backend="vm").fast(np.array([0.3, 0.1]), G.DEFAULT_CFG)[0])
    calls = log.read_text().splitlines()
    compiles = [c for c in calls if " -c " in c]
    links = [c for c in calls if " -c " not in c]
    assert sorted(c.split(" -c ")[1].split()[0].rsplit("/c/", 1)[1] for c in compiles) == sorted(sources)
    assert len(links) == 1
    objects = [a for a in links[0].split() if a.endswith(".o")]
    assert [Path(o).name.split("_", 1)[1] for o in objects] == [Path(s).stem + ".o" for s in sources]


def test_library_builds_at_interpreter_shutdown(tmp_path):
    """An atexit handler may be the first to need the library: no new threads then, so the compilers run one
    at a time instead of failing."""
    code = (
        "import atexit, pathlib\n"
        "from robofish.generated import _backend\n"
        "def late():\n"
        f"    t = pathlib.Path({str(tmp_path)!r}) / 'lib.so'\n"
        f"    _backend._build(({SOURCE!r}, 'kernels/robofish_tail_inverse.c'), t)\n"
        "    print('built', t.stat().st_size > 1000)\n"
        "atexit.register(late)\n"
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0 and "built True" in p.stdout, p.stderr[-2000:]
