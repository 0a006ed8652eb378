"""The example notebooks (examples/notebooks/) run from top to bottom in a fresh kernel, so they never rot; and
they are the ones make_notebooks.py writes (outputs cleared)."""

from __future__ import annotations

import importlib.util
import sys
import time
from pathlib import Path

import pytest

HERE = Path(__file__).resolve().parents[1] / "examples" / "notebooks"
NOTEBOOKS = sorted(p.name for p in HERE.glob("*.ipynb"))
pytestmark = pytest.mark.skipif(importlib.util.find_spec("nbclient") is None
                                or importlib.util.find_spec("ipykernel") is None,
                                reason="nbclient/ipykernel not installed (pip install 'robofish[test]')")


def test_the_four_notebooks_are_there_and_current():
    sys.path.insert(0, str(HERE))
    try:
        import make_notebooks
    finally:
        sys.path.remove(str(HERE))
    assert set(NOTEBOOKS) == set(make_notebooks.NOTEBOOKS) and len(NOTEBOOKS) == 4
    for name in NOTEBOOKS:
        assert (HERE / name).read_text() == make_notebooks.text(name), (
            f"{name}: run examples/notebooks/make_notebooks.py")


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_runs(name, tmp_path, monkeypatch):
    import nbformat
    from nbclient import NotebookClient

    monkeypatch.setenv("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    nb = nbformat.read(HERE / name, as_version=4)
    t0 = time.perf_counter()
    NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    errors = [o for c in nb.cells if c.cell_type == "code"
              for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert not errors, errors
    assert any(o.get("output_type") in ("stream", "display_data", "execute_result")
               for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert list(tmp_path.iterdir()) == []  # the notebooks write no files
    print(f"{name}: {time.perf_counter() - t0:.1f} s")
