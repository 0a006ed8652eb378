"""The wheel works alone: built from a copy of the source, installed into a fresh venv, run from another folder.

The wheel is built offline (``pip wheel --no-build-isolation --no-index`` with this venv's setuptools and
wheel) and installed with ``--no-deps --no-index``; its dependencies come from this venv's site-packages
through a ``.pth`` path entry placed after the fresh venv's own site-packages, so ``robofish`` itself is
imported from the wheel (checked), never from the checkout. The test skips, saying why, where no offline
build is possible. It checks:

* ``python -m robofish.derivation.codegen.generate --out DIR`` (templates are package data) reproduces the
  committed generated/ byte for byte;
* ``robofish simulate`` and ``robofish reproduce`` run from an unrelated folder; the compiled library goes to
  the user cache ($XDG_CACHE_HOME/robofish), nothing into site-packages or the current folder;
* the metadata: run-time ranges, exact pins only in the ``derive`` extra, matplotlib in the ``plot`` extra.
"""

from __future__ import annotations

import email
import importlib.util
import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
IGNORE = shutil.ignore_patterns(".git", ".venv", "build", "dist", "results", "_build", "__pycache__", "*.egg-info",
                                ".pytest_cache", "build-*", "*.so", "*.o", "*.elf")


def _offline_build_possible() -> str | None:
    # versions from the metadata: importing setuptools here would clash with a distutils another test imported
    from importlib import metadata

    try:
        setuptools = metadata.version("setuptools")
    except metadata.PackageNotFoundError:
        return "setuptools is not installed in this venv"
    if int(setuptools.split(".")[0]) < 70 and importlib.util.find_spec("wheel") is None:
        return f"setuptools {setuptools} needs the wheel package for bdist_wheel"
    if shutil.which("cc") is None and shutil.which("gcc") is None:
        return "no C compiler"
    return None


def _run(cmd, **kw) -> subprocess.CompletedProcess:
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=600, **kw)
    assert p.returncode == 0, f"{cmd}\nstdout: {p.stdout[-3000:]}\nstderr: {p.stderr[-3000:]}"
    return p


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(venv python, venv bin, env, work folder, wheel path) of a fresh venv holding only the robofish wheel."""
    why = _offline_build_possible()
    if why:
        pytest.skip(f"no offline wheel build: {why}")
    root = tmp_path_factory.mktemp("wheel")
    src = root / "src"
    shutil.copytree(REPO, src, ignore=IGNORE)  # a clean copy: no stale build/lib leaking into the wheel
    env = {k: v for k, v in os.environ.items() if not k.startswith(("ROBOFISH_", "PYTHON", "VIRTUAL_ENV"))}
    env.update(PIP_NO_INDEX="1", PIP_DISABLE_PIP_VERSION_CHECK="1", PYTHONHASHSEED="0")
    build = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index",
                            "-q", "-w", str(root / "dist"), str(src)], capture_output=True, text=True, timeout=600,
                           env=env)
    if build.returncode != 0:
        pytest.skip(f"no offline wheel build: {build.stderr.strip().splitlines()[-1:]}")
    wheel = next((root / "dist").glob("robofish-*.whl"))
    venv = root / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", venv])
    py = venv / "bin" / "python"
    _run([sys.executable, "-m", "pip", "--python", py, "install", "--no-deps", "--no-index", "-q", wheel], env=env)
    fresh_site = Path(_run([py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"]).stdout.strip())
    (fresh_site / "zz_robofish_test_deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    work = root / "work"
    work.mkdir()
    env.update(HOME=str(root / "home"), XDG_CACHE_HOME=str(root / "cache"), MPLBACKEND="Agg")
    where = _run([py, "-c", "import robofish, robofish.runtime.cli as c; print(robofish.__file__)"], cwd=work, env=env)
    assert Path(where.stdout.strip()).is_relative_to(fresh_site), where.stdout  # the wheel, not the checkout
    return py, venv / "bin", env, work, wheel, fresh_site


def test_metadata_ranges_and_extras(installed):
    wheel = installed[4]
    with zipfile.ZipFile(wheel) as z:
        meta = email.message_from_bytes(z.read(next(n for n in z.namelist() if n.endswith(".dist-info/METADATA"))))
        names = z.namelist()
    reqs = meta.get_all("Requires-Dist")
    runtime = [r for r in reqs if "extra ==" not in r]
    assert runtime and not any("==" in r for r in runtime), runtime  # ranges at run time
    assert not any(r.startswith("matplotlib") for r in runtime)
    assert any(r.startswith("matplotlib") and 'extra == "plot"' in r for r in reqs)
    assert {r.split(";")[0].strip() for r in reqs if 'extra == "derive"' in r} >= {"sympy==1.14.0", "casadi==3.8.2",
                                                                                 "jinja2==3.1.6"}
    templates = {str(p.relative_to(REPO)) for p in (REPO / "templates").rglob("*.jinja")}
    assert {f"robofish/{t}" for t in templates} <= set(names)
    # the hand-written C that generate copies
    csrc = {str(p.relative_to(REPO)) for p in (REPO / "csrc").iterdir() if p.is_file()}
    assert csrc and {f"robofish/{c}" for c in csrc} <= set(names)


def test_installed_generate_reproduces_generated(installed):
    py, _bin, env, work, _wheel, _site = installed
    out = work / "gen"
    _run([py, "-m", "robofish.derivation.codegen.generate", "--out", out], cwd=work, env=env)

    def tree(root: Path) -> dict[str, bytes]:
        return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*"))
                if p.is_file() and "_build" not in p.parts and "__pycache__" not in p.parts}

    fresh, committed = tree(out), tree(REPO / "generated")
    assert sorted(fresh) == sorted(committed)
    assert [n for n in fresh if fresh[n] != committed[n]] == []


def test_installed_simulate_and_reproduce_from_another_folder(installed):
    py, bin_, env, work, _wheel, site = installed
    run_dir = work / "elsewhere"
    run_dir.mkdir()
    p = _run([bin_ / "robofish", "simulate", "--duration", "6", "--output", "sim.png"], cwd=run_dir, env=env)
    assert "backstepping / line / resolved: ok" in p.stdout and "final error" in p.stdout
    assert p.stderr.count("gain condition") <= 1 and "Warning:" not in p.stderr, p.stderr
    (work / "small.toml").write_text('trajectories = ["line"]\nahead_trials = 1\n')  # seconds, not minutes
    p = _run([py, "-m", "robofish", "reproduce", "--config", work / "small.toml", "--trials", "1", "--duration", "8",
              "--out", "study"], cwd=run_dir, env=env)
    assert "wrote" in p.stdout
    files = {f.name for f in (run_dir / "study").iterdir()}
    assert {"summary.csv", "summary.md", "config.json", "fig2_line_trajectories.png"} <= files
    assert sorted(f.name for f in run_dir.iterdir()) == ["sim.png", "study"]  # nothing else in the folder
    assert list((Path(env["XDG_CACHE_HOME"]) / "robofish").glob("librobofish_d_*.so"))  # the user cache
    assert not list(site.rglob("*.so")) and not (site / "robofish" / "generated" / "_build").exists()
    p = _run([bin_ / "robofish", "--version"], cwd=run_dir, env=env)
    assert p.stdout.startswith("robofish 0.1.0")
