"""The cross-target table (docs/embedded.md) from the reports in a build directory.

Reads ``report_<target>.json`` (``make embedded TARGET=...``) and, where present, ``pil_<target>.json``
(``make pil TARGET=...``); writes ``targets.md`` and returns its text: one table of the paper's law (built without
the integral law) and one of the integral law with the governor (built with -DROBOFISH_WITH_INTEGRAL).
``python embedded/cross_target.py [BUILD]``.
"""

from __future__ import annotations

import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import targets as T  # noqa: E402
from _common import DEFAULT_BUILD  # noqa: E402


def _pil_cell(pil: dict | None, precision: str, controller: str = "backstepping") -> str:
    run = (pil or {}).get("controllers", {}).get(controller)
    if not run or precision not in run.get("precisions", {}):
        return "-"
    s = run["precisions"][precision]["instructions"]
    return f"{s['mean']:.0f} ({s['max']})"


def _golden_cell(g: dict) -> str:
    return (f"{g.get('failures')} fail / {g.get('cases')}, err {g.get('max_err_tail'):.2g}"
            if isinstance(g.get("max_err_tail"), float) else "?")


def rows(build: pathlib.Path) -> list[list[str]]:
    out = []
    for name in T.TARGETS:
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
                golden = _golden_cell(g)
                out.append(
                    [
                        name,
                        prec,
                        opt,
                        f"{st.get('mean_instr')} ({st.get('max_instr')})",
                        _pil_cell(pil, prec) if opt == "-O2" else "",
                        str(lk["text"]),
                        f"{lk['data']} / {lk['bss']}",
                        f"{fp['text']} / {fp['data']} / {fp['bss']}",
                        str(stack),
                        "0" if not fp["heap_linked"] else "LINKED",
                        golden,
                    ]
                )
    return out


def rows_integral(build: pathlib.Path) -> list[list[str]]:
    """The integral builds: the integral law with the governor per step, its linked text, stack, golden vectors."""
    out = []
    for name in T.TARGETS:
        f = build / f"report_{name}.json"
        if not f.exists():
            continue
        rep = json.loads(f.read_text())
        pf = build / f"pil_{name}.json"
        pil = json.loads(pf.read_text()) if pf.exists() else None
        for prec in ("float32", "double"):
            for opt in ("-O2", "-Os"):
                r = rep["results"].get(f"{prec} {opt} integral")
                if r is None:
                    continue
                q = r["qemu"]
                si, sp = q.get("FW_STEP_INTEGRAL", {}), q.get("FW_STEP", {})
                lk, fp = r["linked_controller"], r["footprint"]
                stack = max(q.get("FW_STACK", {}).get("step_full_max_bytes", 0),
                            q.get("FW_STACK_INTEGRAL", {}).get("step_full_max_bytes", 0), r["stack_static"]["bytes"])
                out.append([name, prec, opt, f"{si.get('mean_instr')} ({si.get('max_instr')})",
                            _pil_cell(pil, prec, "backstepping_integral") if opt == "-O2" else "",
                            f"{sp.get('mean_instr')} ({sp.get('max_instr')})", str(lk["text"]),
                            f"{fp['text']} / {fp['data']} / {fp['bss']}", str(stack),
                            "0" if not fp["heap_linked"] else "LINKED", _golden_cell(q.get("FW_GOLDEN_INTEGRAL", {}))])
    return out


HEADER_INTEGRAL = ["target", "precision", "opt", "instr/step integral law + governor, golden mean (max)",
                   "instr/step in PIL loop mean (max)", "paper's law in this build, golden mean (max)",
                   "controller text B", "minimal firmware text / data / bss", "stack B", "heap",
                   "integral golden on target"]

HEADER = ["target", "precision", "opt", "instr/step golden mean (max)", "instr/step in PIL loop mean (max)",
          "controller text B", "controller data / bss", "minimal firmware text / data / bss", "stack B", "heap",
          "golden on target"]


def write_table(build: pathlib.Path) -> str:
    """Markdown table of every target with a report in ``build``; also written to build/targets.md."""
    lines = ["The paper's law (built without the integral law):", "",
             "| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    lines += ["| " + " | ".join(r) + " |" for r in rows(build)]
    ri = rows_integral(build)
    if ri:
        lines += [
            "",
            "The integral law with the governor (built with -DROBOFISH_WITH_INTEGRAL; the minimal firmware runs it):",
            "",
            "| " + " | ".join(HEADER_INTEGRAL) + " |",
            "|" + "---|" * len(HEADER_INTEGRAL),
        ]
        lines += ["| " + " | ".join(r) + " |" for r in ri]
    text = "\n".join(lines)
    (build / "targets.md").write_text(text + "\n")
    return text


if __name__ == "__main__":
    print(write_table(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else DEFAULT_BUILD))
