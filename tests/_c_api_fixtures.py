"""Fixtures shared by the C API tests: a fresh rendering of templates/c next to the CasADi C files."""

from __future__ import annotations

import pathlib
import shutil
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
GEN_C = ROOT / "generated" / "c"
CASADI_FILES = ("robofish_controller_step.c", "robofish_controller_step.h",
                "robofish_controller_step_f32.c", "robofish_controller_step_f32.h")
sys.path.insert(0, str(ROOT / "embedded"))


def have_generated() -> bool:
    return all((GEN_C / f).exists() for f in CASADI_FILES)


def make_ctx():
    """The generator's own C-API context (what `make generate` renders the templates with)."""
    from robofish.derivation.codegen.generate import c_api_context

    return c_api_context()


def render_fresh(out: pathlib.Path) -> pathlib.Path:
    """CasADi files from generated/c + templates/c rendered now (the committed API files may be stale)."""
    from robofish.derivation.codegen.c_api import render_c_api
    from robofish.derivation.codegen.generate import environment

    out.mkdir(parents=True, exist_ok=True)
    for f in CASADI_FILES:
        shutil.copy(GEN_C / f, out / f)
    render_c_api(environment(), make_ctx(), out)
    return out
