"""``make embedded [TARGET=m4f|m3|rv32|all]``: cross-compile the controller, run the golden vectors under QEMU, report.

Targets (embedded/targets.py): m4f (Cortex-M4F, mps2-an386, the default), m3 (Cortex-M3 without FPU, mps2-an385),
rv32 (RISC-V rv32imafc, virt). Steps per target (double and float32, -O2 and -Os; each once as the paper's law
alone and once built with -DROBOFISH_WITH_INTEGRAL, the "integral" builds):
1. golden vectors from the Python runtime (embedded/golden.py) -> build/embedded/golden_vectors.c, and the integral
   law's (embedded/golden_integral.py) -> golden_integral_vectors.c (integral builds only);
2. controller objects (robofish.c + the CasADi file(s)) with the target's gcc, -O2 and -Os, strict
   warnings (-Wdouble-promotion for float32), -fstack-usage and -fcallgraph-info=su;
3. static checks on the controller objects: no heap/stdio/thread symbols, no mutable globals
   (data = bss = 0), float32 objects reference no software-double helper (Arm __aeabi_d* / *2d, RISC-V __*df*)
   and no double libm function (the same check on the example's main.o and linked ELF);
4. test firmware (robofish_fw_main.c; Arm: generated startup + linker script, newlib rdimon; RISC-V: picolibc
   crt0-semihost) run under QEMU ``-icount shift=0``: golden check, instruction counts (SysTick / minstret),
   stack high-water mark;
5. footprint of the minimal firmware (examples/firmware/main.c, no stdio, --gc-sections; the integral builds run
   the integral law with the governor there), which is also run;
6. report (stdout, build/embedded/report_<target>.txt, report_<target>.json) and targets: stack <= 1 KiB (max of
   the measured high-water mark, which includes libm, and the static chain, which excludes libm) and zero heap
   on every target; on m4f also float32 step <= 8000 instructions (max over the golden cases) and controller
   text <= 8 KiB (the paper's law, built without the integral law); on m3 the float32 step within 10 ms at 48 MHz
   at an assumed 3 cycles per instruction (QEMU counts instructions, not cycles), for the paper's law and for the
   integral law with the governor. Tool versions come from --version.
Exit status non-zero when any check or target fails.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import re
import sys
from typing import Any

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import targets as T  # noqa: E402
from _common import (  # noqa: E402
    API, DEFAULT_BUILD, DEFAULT_GEN, INTEGRAL_DEFS, ROOT, STRICT, TEST, VARIANTS, Timer, check_generated, golden,
    includes, log, parse_number, need_tool, run,
)

SECTIONS_FLAGS = ["-ffunction-sections", "-fdata-sections", "-fno-math-errno"]
OPT_LEVELS = ("-O2", "-Os")
FORBIDDEN = re.compile(r"^(malloc|calloc|realloc|free|_sbrk|_sbrk_r|_malloc_r|_free_r|printf|sprintf|snprintf|puts|"
                       r"fopen|fwrite|fputs|putchar|pthread_\w+|abort|exit|__errno|errno)$")
# math.h functions: in a float32 object only the f-suffixed forms are allowed (no double / long double libm).
LIBM = frozenset("""acos acosh asin asinh atan atan2 atanh cbrt ceil copysign cos cosh erf erfc exp exp2 expm1 fabs fdim
floor fma fmax fmin fmod frexp hypot ilogb ldexp lgamma llrint llround log log10 log1p log2 logb lrint lround modf nan
nearbyint nextafter pow remainder remquo rint round scalbln scalbn sin sinh sqrt tan tanh tgamma trunc""".split())


def double_symbols(symbols, soft_double: re.Pattern = T.ARM_SOFT_DOUBLE) -> list[str]:
    """Symbols that mean double arithmetic: software-double helpers and libm functions without the f suffix."""
    return sorted(s for s in symbols if soft_double.match(s) or s in LIBM or (s.endswith("l") and s[:-1] in LIBM))


def tool_version(tool: str) -> str:
    """First line of `tool --version` (e.g. 'QEMU emulator version 7.2.15 (Debian ...)')."""
    try:
        return run([tool, "--version"]).stdout.splitlines()[0].strip()
    except Exception as exc:  # noqa: BLE001 - report, do not fail the build on a version probe
        return f"{tool}: version unknown ({exc})"


CPI_ASSUMED = 3  # cycles per instruction assumed for the cycle budget of the soft-float core (not measured)
EXAMPLE = ROOT / "examples" / "firmware"


def sizes(tg: T.Target, objs) -> dict:
    out = run([tg.size, "-B", "-t", *objs]).stdout.strip().splitlines()
    per = {}
    for line in out[1:]:
        f = line.split()
        per[pathlib.Path(f[5]).name if f[5] != "(TOTALS)" else "total"] = {
            "text": int(f[0]),
            "data": int(f[1]),
            "bss": int(f[2]),
        }
    return per


def undefined_symbols(tg: T.Target, objs) -> list[str]:
    p = run([tg.nm, "-u", *objs])
    return sorted({ln.split()[-1] for ln in p.stdout.splitlines() if ln.strip() and not ln.endswith(":")})


def defined_data_symbols(tg: T.Target, objs) -> list[str]:
    p = run([tg.nm, *objs])
    bad = []
    for ln in p.stdout.splitlines():
        f = ln.split()
        if len(f) == 3 and f[1] in "DdBbCGgSs":
            bad.append(f"{f[2]} ({f[1]})")
    return bad


def map_contribution(map_file: pathlib.Path, objects: set[str]) -> dict:
    """Bytes the given object files contribute to the linked image (after --gc-sections), from a GNU ld map."""
    text = map_file.read_text().split("Linker script and memory map", 1)[-1]
    out = {"text": 0, "data": 0, "bss": 0}
    pending = None
    for line in text.splitlines():
        m = re.match(r"^ (\.\S+)\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S+)$", line)
        if not m:
            m2 = re.match(r"^\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+(\S+)$", line)
            if m2 and pending:
                name, size, obj = pending, m2.group(1), m2.group(2)
            else:
                pm = re.match(r"^ (\.\S+)$", line)
                pending = pm.group(1) if pm else None
                continue
        else:
            name, size, obj = m.group(1), m.group(2), m.group(3)
        pending = None
        if pathlib.Path(obj).name not in objects:
            continue
        kind = "bss" if name.startswith((".bss", "COMMON")) else "data" if name.startswith(".data") else \
            "text" if name.startswith((".text", ".rodata")) else None
        if kind:
            out[kind] += int(size, 16)
    return out


def parse_ci(files) -> tuple[dict, dict]:
    """Nodes (name -> bytes or None for external) and edges from GCC -fcallgraph-info=su files."""
    nodes: dict[str, int | None] = {}
    edges: dict[str, set[str]] = {}
    for f in files:
        text = pathlib.Path(f).read_text()
        for m in re.finditer(r'node: \{ title: "([^"]+)" label: "([^"]*)"', text):
            title, label = m.group(1), m.group(2)
            sm = re.search(r"(\d+) bytes \((static|dynamic[^)]*)\)", label)
            if sm:
                nodes[title] = int(sm.group(1))
            else:
                nodes.setdefault(title, None)
        for m in re.finditer(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"', text):
            edges.setdefault(m.group(1), set()).add(m.group(2))
    return nodes, edges


def worst_chain(nodes, edges, root: str) -> tuple[int, list[str], list[str]]:
    """Worst static stack along call chains from root (our code; external callees reported separately)."""
    externals: set[str] = set()

    def go(n, seen):
        if n in seen:
            raise RuntimeError(f"recursion through {n}")
        own = nodes.get(n)
        if own is None:
            externals.add(n)
            return 0, [n + " (external)"]
        best, chain = 0, []
        for c in sorted(edges.get(n, ())):
            s, ch = go(c, seen | {n})
            if s > best or not chain:
                best, chain = s, ch
        return own + best, [f"{n.split(':')[-1]} ({own} B)"] + chain

    total, chain = go(root, frozenset())
    return total, chain, sorted(externals)


def compile_controller(tg: T.Target, gen, out, v, opt, integral: bool = False) -> list[pathlib.Path]:
    """robofish.o and the generated objects (integral: -DROBOFISH_WITH_INTEGRAL and its two generated files)."""
    flags = [*tg.arch, *STRICT, *v.defs, *(INTEGRAL_DEFS if integral else []), opt, *SECTIONS_FLAGS, *includes(gen)]
    objs = []
    for src in (gen / API / "robofish.c", gen / v.casadi, *(gen / c for c in (v.integral_casadi if integral else ()))):
        obj = out / f"{src.stem}.o"
        run([tg.cc, *flags, "-fstack-usage", "-fcallgraph-info=su", "-c", src, "-o", obj], cwd=out)
        objs.append(obj)
    return objs


def qemu(tg: T.Target, elf, timeout) -> tuple[int, str]:
    import subprocess

    try:
        p = run(tg.qemu_cmd(elf), check=False, timeout=timeout)
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
        return 124, out + f"\nQEMU timeout after {timeout} s (hang: fault loop, missing semihosting?)"
    return p.returncode, p.stdout + p.stderr


def parse_fw(text: str) -> dict[str, Any]:
    """The firmware's ``FW_*`` lines: {key: {name: number or string}}, FW_RESULT: its first word."""
    out: dict[str, Any] = {}
    for line in text.splitlines():
        if line.startswith("FW_"):
            key, *kv = line.split()
            out[key] = {k: parse_number(v) for k, v in (x.split("=", 1) for x in kv if "=" in x)}
            if key == "FW_RESULT":
                out[key] = kv[0] if kv else "?"
    return out


def build_variant(gen, build, gv_dir, v, timeout, opt, fw_extra=(), tg: T.Target = T.TARGETS["m4f"],
                  integral: bool = False) -> dict:
    out = build / f"{tg.name}_{v.tag}_{opt.lstrip('-')}{'_integral' if integral else ''}"
    out.mkdir(parents=True, exist_ok=True)
    res: dict = {"target": tg.name, "precision": v.name, "opt": opt, "integral": integral, "checks": {}}
    idefs = INTEGRAL_DEFS if integral else []
    objs = compile_controller(tg, gen, out, v, opt, integral)
    res["objects"] = sizes(tg, objs)
    und = undefined_symbols(tg, objs)
    res["undefined"] = und
    forbidden = [s for s in und if FORBIDDEN.match(s)]
    res["checks"]["no heap/stdio/threads/exit in controller objects"] = (not forbidden, ", ".join(forbidden) or "none")
    gl = defined_data_symbols(tg, objs)
    tot = res["objects"]["total"]
    res["checks"]["no mutable globals (data = bss = 0)"] = (tot["data"] == 0 and tot["bss"] == 0 and not gl,
                                                          f"data {tot['data']} bss {tot['bss']} {' '.join(gl)}")
    if v.f32:
        dbl = double_symbols(und, tg.soft_double)
        res["checks"]["float32 controller objects: no software-double helper, no double libm"] = (
            not dbl,
            ", ".join(dbl) or "none",
        )
    nodes, edges = parse_ci(sorted(out.glob("*.ci")))
    root = "robofish_f32_step" if v.f32 else "robofish_step"
    total, chain, ext = worst_chain(nodes, edges, root)
    # static chain of our code only: external callees (libm, __aeabi_* helpers) count 0 here; the measured
    # high-water mark includes them, and the stack target uses max(measured, static)
    res["stack_static"] = {
        "bytes": total,
        "chain": chain,
        "external": ext,
        "excludes": "libm and other external callees",
    }
    # test firmware
    fw_flags = [*tg.arch, *STRICT, *v.defs, *idefs, opt, *SECTIONS_FLAGS, *includes(gen), f"-I{gv_dir}", *fw_extra]
    # the test firmware links its own robofish.o with the optional layout check enabled
    api_chk = out / "robofish_layoutcheck.o"
    run([tg.cc, *tg.arch, *STRICT, *v.defs, *idefs, opt, *SECTIONS_FLAGS, *includes(gen), "-DROBOFISH_CHECK_LAYOUT",
         "-c", gen / API / "robofish.c", "-o", api_chk])
    fobjs = [api_chk, *objs[1:]]
    vectors = [gv_dir / "golden_vectors.c", *([gv_dir / "golden_integral_vectors.c"] if integral else [])]
    for src in (gen / TEST / "robofish_fw_main.c", *vectors):
        o = out / f"{src.stem}.o"
        run([tg.cc, *fw_flags, "-c", src, "-o", o])
        fobjs.append(o)
    st = tg.startup_objects(run, gen, out, opt, stdio=True)
    elf = out / f"robofish_test_{v.tag}.elf"
    run([tg.cc, *tg.link_flags(gen, stdio=True), *fobjs, *st, "-lm", "-o", elf])
    with Timer() as t:
        rc, text = qemu(tg, elf, timeout)
    (out / "qemu.log").write_text(text)
    fw = parse_fw(text)
    res["qemu"] = {"rc": rc, "seconds": round(t.s, 2), **fw}
    for line in text.splitlines():
        if line.startswith("FAIL"):
            log(f"  [{v.name}] {line}")
    res["checks"]["QEMU golden vectors"] = (rc == 0 and fw.get("FW_RESULT") == "PASS",
                                            f"rc {rc}, {fw.get('FW_GOLDEN', {})}")
    if integral:
        gi = fw.get("FW_GOLDEN_INTEGRAL", {})
        res["checks"]["QEMU golden vectors of the integral law and the governor"] = (
            rc == 0 and gi.get("failures") == 0 and gi.get("governed", 0) > 0, f"{gi or 'no FW_GOLDEN_INTEGRAL line'}")
    else:
        nb = fw.get("FW_NOT_BUILT", {})
        res["checks"]["without -DROBOFISH_WITH_INTEGRAL: init_integral and set_governor return ERR_NOT_BUILT"] = (
            nb.get("init_integral") == "0x8000" and nb.get("set_governor") == "0x8000",
            f"{nb or 'no FW_NOT_BUILT line'}",
        )
    # minimal firmware (the example): real footprint with --gc-sections, nano + nosys, no semihosting stdio
    ex = out / "example"
    ex.mkdir(exist_ok=True)
    ex_objs = list(objs)
    o = ex / "main.o"
    run([tg.cc, *fw_flags, "-c", EXAMPLE / "main.c", "-o", o])
    ex_objs.append(o)
    ex_objs += tg.startup_objects(run, gen, ex, opt, stdio=False)
    ex_elf = ex / f"example_{v.tag}.elf"
    run([tg.cc, *tg.link_flags(gen, stdio=False), f"-Wl,-Map={ex / 'example.map'}", *ex_objs, "-lm", "-o", ex_elf])
    fp = sizes(tg, [ex_elf])[ex_elf.name]
    elf_syms = {ln.split()[-1] for ln in run([tg.nm, ex_elf]).stdout.splitlines() if ln.strip()}
    heap = bool(elf_syms & T.HEAP_SYMBOLS)
    res["footprint"] = {**fp, "heap_linked": heap}
    if v.f32:  # the example itself must be float32 too (ROBOFISH_R(0.01) * (robofish_real)n, not 0.01 * n)
        dbl_main = double_symbols(undefined_symbols(tg, [ex / "main.o"]), tg.soft_double)
        dbl_elf = double_symbols(elf_syms, tg.soft_double)
        res["checks"]["float32 example: main.o and ELF free of software double and double libm"] = (
            not dbl_main and not dbl_elf,
            f"main.o: {', '.join(dbl_main) or 'none'}; ELF: {', '.join(dbl_elf) or 'none'}",
        )
    res["linked_controller"] = map_contribution(ex / "example.map", {o.name for o in objs})
    rc2, text2 = qemu(tg, ex_elf, timeout)
    res["checks"]["example firmware runs (semihosting exit 0)"] = (rc2 == 0, f"rc {rc2} {text2.strip()[:120]}")
    res["checks"]["zero heap (no malloc/_sbrk linked in the example)"] = (
        not heap,
        "malloc/_sbrk present" if heap else "none",
    )
    return res


def check_targets(results, tg: T.Target = T.TARGETS["m4f"]) -> dict:
    """Targets on the float32 build (tg.limits): stack and zero heap everywhere; m4f: instructions at both levels and
    text of the -Os (size) build of the paper's law (built without the integral law); m3: the 10 ms / 48 MHz budget
    at CPI_ASSUMED cycles per instruction, for the paper's law and for the integral law with the governor (the
    integral builds' FW_STEP_INTEGRAL); stack also for the integral builds."""
    lim = tg.limits
    t = {}
    for opt in OPT_LEVELS:
        st = results[f"float32 {opt}"]["qemu"].get("FW_STEP", {})
        mx = st.get("max_instr")
        sti = results.get(f"float32 {opt} integral", {}).get("qemu", {}).get("FW_STEP_INTEGRAL", {})
        mxi = sti.get("max_instr")
        if "budget_cycles" in lim and f"float32 {opt} integral" in results:
            t[f"float32 {opt} integral law + governor step within 10 ms at 48 MHz ({lim['budget_cycles']} cycles) at "
              f"{CPI_ASSUMED} cycles/instruction"] = (
                mxi is not None and mxi * CPI_ASSUMED <= lim["budget_cycles"],
                f"max {mxi} instructions: fits while CPI <= {lim['budget_cycles'] / mxi:.1f}" if mxi else "no count")
        if "f32_instr_per_step" in lim:
            t[f"float32 {opt} step <= {lim['f32_instr_per_step']} instructions (max over golden cases)"] = (
                mx is not None and mx <= lim["f32_instr_per_step"], f"max {mx}, mean {st.get('mean_instr')}")
        if "budget_cycles" in lim:
            name = (f"float32 {opt} step within 10 ms at 48 MHz ({lim['budget_cycles']} cycles) at {CPI_ASSUMED} "
                    "cycles/instruction")
            fits = f"max {mx} instructions: fits while CPI <= {lim['budget_cycles'] / mx:.1f}" if mx else "no count"
            t[name] = (mx is not None and mx * CPI_ASSUMED <= lim["budget_cycles"], fits)
    if "controller_text_bytes" in lim:
        r = results["float32 -Os"]
        lk = r["linked_controller"]["text"]
        name = (f"float32 -Os controller text <= {lim['controller_text_bytes']} B (linked into the minimal firmware, "
                "--gc-sections)")
        t[name] = (lk <= lim["controller_text_bytes"], f"{lk} B linked; object files {r['objects']['total']['text']} B")
    for key in (f"float32 {opt}{i}" for i in ("", " integral") for opt in OPT_LEVELS):
        if key not in results:
            continue
        r = results[key]
        q = r["qemu"]
        measured = max(q.get("FW_STACK", {}).get("step_full_max_bytes", 10**9),
                       q.get("FW_STACK_INTEGRAL", {}).get("step_full_max_bytes", 0) if r.get("integral") else 0)
        stk = max(measured, r["stack_static"]["bytes"])
        t[f"{key} stack <= {lim['stack_bytes']} B (max of measured incl. libm and static excl. libm)"] = (
            stk <= lim["stack_bytes"], f"{stk} B")
    heap = any(r["footprint"]["heap_linked"] for r in results.values())
    t["zero heap"] = (not heap, "no malloc/sbrk in the minimal firmware" if not heap else "heap linked")
    return t


def report(results, targets, seconds, versions, tg: T.Target = T.TARGETS["m4f"]) -> str:
    L = [f"robofish embedded report: {tg.title} under QEMU ({' '.join(tg.qemu[:3])}, -icount shift=0)",
         f"  {versions['qemu']}", f"  {versions['gcc']}", ""]
    for key, r in results.items():
        o = r["objects"]
        q = r["qemu"]
        st = q.get("FW_STEP", {})
        rj = q.get("FW_STEP_REJECT", {})
        g = q.get("FW_GOLDEN", {})
        L.append(f"[{key}]")
        for fn, s in o.items():
            L.append(f"  object {fn:<36} text {s['text']:6d}  data {s['data']:4d}  bss {s['bss']:4d}")
        lk = r["linked_controller"]
        L.append(
            f"  controller linked into the minimal firmware (--gc-sections): text {lk['text']} data {lk['data']} bss "
            f"{lk['bss']}"
        )
        fp = r["footprint"]
        L.append(f"  minimal firmware total (examples/firmware, no stdio, incl. libm + startup): text {fp['text']} "
                 f"data {fp['data']} bss {fp['bss']}")
        cal = q.get("FW_CAL", {})
        L.append(
            f"  instructions/step ({cal.get('counter')}, -icount shift=0, {cal.get('instr_per_tick')} instr/tick): "
            f"mean {st.get('mean_instr')} min {st.get('min_instr')} max {st.get('max_instr')} over {st.get('calls')} "
            "calls;"
            f" rejected-input path mean {rj.get('mean_instr')}"
        )
        L.append(
            f"  stack: measured high-water {q.get('FW_STACK', {}).get('step_full_max_bytes')} B (painting, incl. "
            "libm); "
            f"static (excluding libm) {r['stack_static']['bytes']} B: {' -> '.join(r['stack_static']['chain'])}"
        )
        if r.get("integral"):
            si, gi = q.get("FW_STEP_INTEGRAL", {}), q.get("FW_GOLDEN_INTEGRAL", {})
            L.append(
                f"  integral law + governor: instructions/step mean {si.get('mean_instr')} min {si.get('min_instr')} "
                "max "
                f"{si.get('max_instr')} over {si.get('calls')} calls; stack measured "
                f"{q.get('FW_STACK_INTEGRAL', {}).get('step_full_max_bytes')} B"
            )
            L.append(
                f"  golden (integral law) on target: {gi.get('cases')} cases, failures {gi.get('failures')}, max err "
                "tail "
                f"{gi.get('max_err_tail')}, other {gi.get('max_err_other')}, flag diffs {gi.get('flag_diff')}, "
                f"ill-conditioned skipped {gi.get('ill_conditioned_skipped')}, governed {gi.get('governed')}, "
                f"setup rejections {gi.get('setup_rejected')}"
            )
        L.append(
            f"  golden on target: {g.get('cases')} cases, failures {g.get('failures')}, max err tail "
            f"{g.get('max_err_tail')}, "
            f"u/v/lam {g.get('max_err_other')}, flag diffs {g.get('flag_diff')}, ill-conditioned skipped "
            f"{g.get('ill_conditioned_skipped')}, init rejections {g.get('init_rejected')} (tol tail "
            f"{g.get('tol_tail')} floor "
            f"{g.get('floor_tail')} rad / other {g.get('tol')} floor {g.get('floor')}); QEMU {q.get('seconds')} s"
        )
        for k, (ok, d) in r["checks"].items():
            L.append(f"  {'PASS' if ok else 'FAIL'}  {k}: {d if len(str(d)) < 100 else str(d)[:100] + '...'}")
        L.append("")
    L.append("targets:")
    for k, (ok, d) in targets.items():
        L.append(f"  {'PASS' if ok else 'FAIL'}  {k}: {d}")
    L.append(f"\nwall time {seconds:.1f} s")
    return "\n".join(L)


def run_target(tg: T.Target, gen: pathlib.Path, build: pathlib.Path, timeout: float) -> dict:
    """Every build of one target; writes report_<target>.txt/.json into build; returns the report dict."""
    for tool, pkg in tg.tools():
        need_tool(tool, pkg)
    with Timer() as t:
        gv = golden(build)
        results = {
            f"{v.name} {opt}{' integral' if integral else ''}": build_variant(
                gen, build, gv, v, timeout, opt, tg=tg, integral=integral
            )
            for integral in (False, True)
            for v in VARIANTS
            for opt in OPT_LEVELS
        }
        targets = check_targets(results, tg)
    versions = {"qemu": tool_version(tg.qemu[0]), "gcc": tool_version(tg.cc)}
    text = report(results, targets, t.s, versions, tg)
    extra = []
    for name, label in (("c_test.json", "host C (make c-test)"), ("fuzz.json", "fuzz (make fuzz)")):
        f = build / name
        if f.exists():
            d = json.loads(f.read_text())
            for prec in ("float32", "double"):
                r = d.get(prec, {})
                if name == "c_test.json" and "ns_per_step" in r:
                    extra.append(f"  {label} [{prec}]: {r['ns_per_step']} ns/step (-O2, x86-64), golden max err tail "
                                 f"{r.get('max_err_tail')} other {r.get('max_err_other')}")
                elif name == "fuzz.json" and "calls" in r:
                    extra.append(
                        f"  {label} [{prec}]: {r['calls']} calls in {r.get('seconds')} s, failures {r.get('failures')}"
                    )
    if extra:
        text += "\n\nfrom earlier runs in this build directory:\n" + "\n".join(extra)
    log(text)
    rep = {"target": tg.name, "title": tg.title, "results": results, "targets": targets, "versions": versions}
    (build / f"report_{tg.name}.txt").write_text(text + "\n")
    (build / f"report_{tg.name}.json").write_text(json.dumps(rep, indent=1, sort_keys=True, default=str) + "\n")
    return rep


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gen", type=pathlib.Path, default=DEFAULT_GEN)
    ap.add_argument("--build", type=pathlib.Path, default=DEFAULT_BUILD)
    ap.add_argument(
        "--target", default="m4f", help=f"one of {', '.join(T.TARGETS)}, or all (then also the cross-target table)"
    )
    ap.add_argument("--timeout", type=float, default=120.0, help="seconds per QEMU run")
    ap.add_argument("--no-targets", action="store_true", help="report the performance targets but do not fail on them")
    a = ap.parse_args(argv)
    names = list(T.TARGETS) if a.target == "all" else [T.get(a.target).name]
    gen, build = a.gen.resolve(), a.build.resolve()
    check_generated(gen)
    ok = True
    for name in names:
        rep = run_target(T.TARGETS[name], gen, build, a.timeout)
        checks_ok = all(ok for r in rep["results"].values() for ok, _ in r["checks"].values())
        targets_ok = all(ok for ok, _ in rep["targets"].values())
        log(
            f"embedded [{name}]: checks {'PASSED' if checks_ok else 'FAILED'}, targets "
            f"{'PASSED' if targets_ok else 'FAILED'}"
        )
        ok &= checks_ok and (targets_ok or a.no_targets)
    if a.target == "all":
        import cross_target

        log(cross_target.write_table(build))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
