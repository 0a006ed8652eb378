"""The lint set-up checks the package as it is installed: .mypy-path/robofish mirrors pyproject's package-dir."""

from __future__ import annotations

import os
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LINKS = ROOT / ".mypy-path" / "robofish"


def _package_dir() -> dict[str, str]:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-dir"]


def test_link_tree_mirrors_the_package_dir_mapping():
    """Every sub-package with Python files is linked at its import path, every module of robofish/ too, and
    nothing else: a package added to package-dir without a link would go unchecked by mypy."""
    mapping = _package_dir()
    assert mapping["robofish"] == "robofish"
    expected = {f.name: ROOT / "robofish" / f.name for f in (ROOT / "robofish").glob("*.py")}
    for name, folder in mapping.items():
        parts = name.split(".")
        if len(parts) == 2 and any((ROOT / folder).glob("*.py")):
            expected[parts[1]] = ROOT / folder
    found = {p.name: p for p in LINKS.iterdir() if p.name != "__pycache__"}
    assert sorted(found) == sorted(expected)
    for name, link in found.items():
        assert link.is_symlink(), f"{link} should be a symlink (a checkout without symlink support?)"
        assert not os.path.isabs(os.readlink(link)), f"{link} must be relative, to work in any clone"
        assert link.resolve() == expected[name].resolve()


def test_nested_packages_follow_their_parents_folder():
    """robofish.A.B must live in A's folder/B, so the link of robofish.A covers it."""
    mapping = _package_dir()
    for name, folder in mapping.items():
        parts = name.split(".")
        if len(parts) > 2:
            parent = mapping[".".join(parts[:-1])]
            assert Path(folder) == Path(parent) / parts[-1], name
