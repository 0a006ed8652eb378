"""Host C tests of the generated API (``make c-test``).

For double and float32: compile ``generated/c`` + the rendered harness with
``-std=c99 -Wall -Wextra -Werror -pedantic`` (float32 also ``-Wdouble-promotion``), once with
AddressSanitizer + UndefinedBehaviorSanitizer (``-fno-sanitize-recover=all``) and run the API checks
and golden vectors; once at -O2 without sanitizers for the ns/step benchmark. Also checks that
``robofish.h`` compiles as C++ (``extern "C"``). Exit status non-zero on any failure.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import re
import shutil
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from _common import DEFAULT_BUILD, DEFAULT_GEN, SANITIZE, STRICT, VARIANTS, Timer, check_generated, golden, log, run  # noqa: E402


def build_host(gen: pathlib.Path, out: pathlib.Path, v, *, sanitize: bool, opt: str = "-O1", cc: str = "gcc") -> pathlib.Path:
    out.mkdir(parents=True, exist_ok=True)
    tag = f"{v.tag}{'_san' if sanitize else ''}"
    flags = STRICT + v.defs + ["-DROBOFISH_CHECK_LAYOUT", opt, f"-I{gen}"] + (SANITIZE if sanitize else [])
    cs_obj = out / f"casadi_{tag}.o"
    run([cc, *flags, "-c", gen / v.casadi, "-o", cs_obj])
    exe = out / f"harness_{tag}"
    run([cc, *flags, gen / "robofish.c", gen / "robofish_test_harness.c", cs_obj, "-lm", "-o", exe])
    return exe


def cxx_header_check(gen: pathlib.Path, out: pathlib.Path) -> str:
    cxx = shutil.which("g++")
    if not cxx:
        return "skipped (no g++)"
    out.mkdir(parents=True, exist_ok=True)
    src = out / "cxx_check.cpp"
    src.write_text('#include "robofish.h"\nint main() { robofish_ctrl c; (void)c; return ROBOFISH_OK; }\n')
    for d in ([], ["-DROBOFISH_FLOAT32"]):
        run([cxx, "-std=c++11", "-Wall", "-Wextra", "-Werror", "-pedantic", *d, f"-I{gen}", "-fsyntax-only", src])
    return "ok"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gen", type=pathlib.Path, default=DEFAULT_GEN)
    ap.add_argument("--build", type=pathlib.Path, default=DEFAULT_BUILD)
    ap.add_argument("--bench", type=int, default=300, help="benchmark passes over the golden cases (0: skip)")
    ap.add_argument("--no-golden", action="store_true", help="reuse build/golden.txt")
    a = ap.parse_args(argv)
    gen, build = a.gen.resolve(), a.build.resolve()
    check_generated(gen)
    if not a.no_golden or not (build / "golden.txt").exists():
        golden(build)
    gtxt = build / "golden.txt"
    host = build / "host"
    results: dict = {"cxx_header": cxx_header_check(gen, host)}
    ok = True
    for v in VARIANTS:
        with Timer() as t:
            exe = build_host(gen, host, v, sanitize=True)
            p = run([exe, gtxt], check=False, timeout=120)
        log(p.stdout.strip())
        if p.returncode != 0:
            ok = False
            log(p.stderr.strip())
        m = re.search(r"max err tail (\S+) .*?u/v/lam_next (\S+) .*?flag differences (\d+), failures (\d+)", p.stdout)
        r = {"rc": p.returncode, "seconds": round(t.s, 2)}
        if m:
            r.update(max_err_tail=float(m.group(1)), max_err_other=float(m.group(2)), flag_diff=int(m.group(3)),
                     failures=int(m.group(4)))
        if a.bench > 0:
            exe = build_host(gen, host, v, sanitize=False, opt="-O2")
            p = run([exe, gtxt, "--bench", str(a.bench)], timeout=120, check=False)
            m = re.search(r"(\d+) steps, ([\d.]+) ns/step", p.stdout)
            if m:
                r["ns_per_step"] = float(m.group(2))
                log(f"host -O2 [{v.name}]: {m.group(2)} ns/step over {m.group(1)} steps")
            ok &= p.returncode == 0
        results[v.name] = r
    (build / "c_test.json").write_text(json.dumps(results, indent=1, sort_keys=True) + "\n")
    log(f"c-test: {'PASSED' if ok else 'FAILED'} (C++ header: {results['cxx_header']})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
