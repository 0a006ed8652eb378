"""The cross-target table (docs/embedded.md) from the reports in a build directory.

Reads ``report_<target>.json`` (``make embedded TARGET=...``) and, where present, ``pil_<target>.json``
(``make pil TARGET=...``); writes ``targets.md`` and returns its text. ``python embedded/cross_target.py [BUILD]``.
"""

from __future__ import annotations

import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import targets as T  # noqa: E402
from _common import DEFAULT_BUILD  # noqa: E402


def _pil_cell(pil: dict | None, precision: str) -> str:
    if not pil or precision not in pil.get("precisions", {}):
        return "-"
    s = pil["precisions"][precision]["instructions"]
    return f"{s['mean']:.0f} ({s['max']})"


def rows(build: pathlib.Path) -> list[list[str]]:
    out = []
    for name, tg in T.TARGETS.items():
        f = build / f"report_{name}.json"
        if not f.exists():
            continue
        rep = json.loads(f.read_text())
        pf = build / f"pil_{name}.json"
        pil = json.loads(pf.read_text()) if pf.exists() else None
        for prec in ("float32", "double"):
            for opt in ("-O2", "-Os"):
                r = rep["results"][f"{prec} {opt}"]
                q, st = r["qemu"], r["qemu"].get("FW_STEP", {})
                g = q.get("FW_GOLDEN", {})
                lk, fp = r["linked_controller"], r["footprint"]
                stack = max(q.get("FW_STACK", {}).get("step_full_max_bytes", 0), r["stack_static"]["bytes"])
                golden = (f"{g.get('failures')} fail / {g.get('cases')}, err {g.get('max_err_tail'):.2g}"
                          if isinstance(g.get("max_err_tail"), float) else "?")
                out.append([name, prec, opt, f"{st.get('mean_instr')} ({st.get('max_instr')})",
                            _pil_cell(pil, prec) if opt == "-O2" else "",
                            str(lk["text"]), f"{lk['data']} / {lk['bss']}", f"{fp['text']} / {fp['data']} / {fp['bss']}",
                            str(stack), "0" if not fp["heap_linked"] else "LINKED", golden])
    return out


HEADER = ["target", "precision", "opt", "instr/step golden mean (max)", "instr/step in PIL loop mean (max)",
          "controller text B", "controller data / bss", "minimal firmware text / data / bss", "stack B", "heap",
          "golden on target"]


def write_table(build: pathlib.Path) -> str:
    """Markdown table of every target with a report in ``build``; also written to build/targets.md."""
    lines = ["| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    lines += ["| " + " | ".join(r) + " |" for r in rows(build)]
    text = "\n".join(lines)
    (build / "targets.md").write_text(text + "\n")
    return text


if __name__ == "__main__":
    print(write_table(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else DEFAULT_BUILD))
