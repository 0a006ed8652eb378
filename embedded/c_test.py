"""Host C tests of the generated API (``make c-test``).

For double and float32, without and with ``-DROBOFISH_WITH_INTEGRAL`` (the integral law and the governor): compile
``generated/c`` (api/, kernels/, test/: the API, its CasADi files and the copied harness) with ``-std=c99 -Wall
-Wextra -Werror -pedantic`` (float32 also ``-Wdouble-promotion``), once with AddressSanitizer +
UndefinedBehaviorSanitizer (``-fno-sanitize-recover=all``) and run the API checks and golden vectors (the integral
build also the integral law's golden vectors; the plain build checks ERR_NOT_BUILT); once at -O2 without sanitizers
for the ns/step benchmark. Also compiles a C++11 file calling ``robofish_init``/``robofish_step`` and links it against
the C-compiled API and CasADi objects (both precisions; proves the ``extern "C"`` guards). Exit status non-zero on any
failure.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import re
import shutil
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from _common import (  # noqa: E402
    API, DEFAULT_BUILD, DEFAULT_GEN, INTEGRAL_DEFS, SANITIZE, STRICT, TEST, VARIANTS, Timer, check_generated, golden,
    includes, log, run,
)


def build_host(gen: pathlib.Path, out: pathlib.Path, v, *, sanitize: bool, opt: str = "-O1", cc: str = "gcc",
               integral: bool = False) -> pathlib.Path:
    out.mkdir(parents=True, exist_ok=True)
    tag = f"{v.tag}{'_int' if integral else ''}{'_san' if sanitize else ''}"
    flags = (STRICT + v.defs + (INTEGRAL_DEFS if integral else []) + ["-DROBOFISH_CHECK_LAYOUT", opt, *includes(gen)]
             + (SANITIZE if sanitize else []))
    objs = []
    for src in (v.casadi, *(v.integral_casadi if integral else ())):
        o = out / f"{pathlib.Path(src).stem}_{tag}.o"
        run([cc, *flags, "-c", gen / src, "-o", o])
        objs.append(o)
    exe = out / f"harness_{tag}"
    run([cc, *flags, gen / API / "robofish.c", gen / TEST / "robofish_test_harness.c", *objs, "-lm", "-o", exe])
    return exe


CXX_MAIN = r"""// C++ consumer of robofish.h: calls the C API; linked against the C-compiled objects (extern "C" check).
#include "robofish.h"
#include <cstdio>
int main()
{
    robofish_ctrl c;
    robofish_real p[ROBOFISH_NP], k[ROBOFISH_NK], cfg[ROBOFISH_NCFG], x[ROBOFISH_NX] = {}, ref[ROBOFISH_NREF] = {};
    robofish_real tail[ROBOFISH_NTAIL];
    robofish_default_params(p);
    robofish_default_gains(k);
    robofish_default_cfg(cfg);
    if (robofish_init(&c, p, k, cfg) != ROBOFISH_OK) return 1;
    x[ROBOFISH_X_V_CX] = static_cast<robofish_real>(0.03);
    ref[ROBOFISH_REF_X_R1] = static_cast<robofish_real>(0.05);
    ref[ROBOFISH_REF_U_R] = static_cast<robofish_real>(0.05);
    int st = robofish_step(&c, x, ref, cfg[ROBOFISH_CFG_DT], tail);
    std::printf("cxx [%s]: status 0x%x (%s) tail %g %g\n", ROBOFISH_PRECISION, static_cast<unsigned>(st),
                robofish_status_str(st),
                static_cast<double>(tail[0]), static_cast<double>(tail[1]));
    return (st & ROBOFISH_ERR_MASK) ? 2 : 0;
}
"""


def cxx_link_check(gen: pathlib.Path, out: pathlib.Path) -> str:
    """Compile a C++ file that calls robofish_init/robofish_step (strict C++11) and link it against robofish.o and
    the CasADi object compiled as C, both precisions, then run it: the link only succeeds if extern "C" works."""
    cxx = shutil.which("g++")
    if not cxx:
        return "skipped (no g++)"
    out.mkdir(parents=True, exist_ok=True)
    src = out / "cxx_main.cpp"
    src.write_text(CXX_MAIN)
    for v in VARIANTS:
        objs = []
        for c_src in (gen / API / "robofish.c", gen / v.casadi):
            o = out / f"cxx_{v.tag}_{c_src.stem}.o"
            run(["gcc", *STRICT, *v.defs, "-O1", *includes(gen), "-c", c_src, "-o", o])
            objs.append(o)
        main_o = out / f"cxx_{v.tag}_main.o"
        run(
            [
                cxx,
                "-std=c++11",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                *v.defs,
                *includes(gen),
                "-c",
                src,
                "-o",
                main_o,
            ]
        )
        exe = out / f"cxx_{v.tag}"
        run([cxx, main_o, *objs, "-lm", "-o", exe])
        log(run([exe]).stdout.strip())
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
    results: dict = {"cxx_link": cxx_link_check(gen, host)}
    ok = True
    gint = build / "golden_integral.txt"
    for v in VARIANTS:
        r: dict = {}
        for integral in (False, True):
            args = [gtxt, *(["--integral", gint] if integral else [])]
            with Timer() as t:
                exe = build_host(gen, host, v, sanitize=True, integral=integral)
                p = run([exe, *args], check=False, timeout=120)
            log(p.stdout.strip())
            if p.returncode != 0:
                ok = False
                log(p.stderr.strip())
            rr = r.setdefault("integral build", {}) if integral else r
            m = re.search(
                r"max err tail (\S+) .*?u/v/lam_next (\S+) .*?flag differences (\d+), failures (\d+)", p.stdout
            )
            rr.update(rc=p.returncode, seconds=round(t.s, 2))
            if m:
                rr.update(max_err_tail=float(m.group(1)), max_err_other=float(m.group(2)), flag_diff=int(m.group(3)),
                          failures=int(m.group(4)))
            m = re.search(r"golden integral .*?max err tail (\S+) .*?xi_next/eta/g (\S+) .*?flag differences (\d+), "
                          r"failures (\d+).*?governed (\d+)", p.stdout)
            if integral and m:
                rr["integral"] = dict(max_err_tail=float(m.group(1)), max_err_other=float(m.group(2)),
                                      flag_diff=int(m.group(3)), failures=int(m.group(4)), governed=int(m.group(5)))
            elif integral:
                ok = False  # the integral build must run the integral law's cases
            if a.bench > 0:
                exe = build_host(gen, host, v, sanitize=False, opt="-O2", integral=integral)
                p = run([exe, *args, "--bench", str(a.bench)], timeout=120, check=False)
                for label, key, pat in (("", "ns_per_step", r"bench \[\S+\]: (\d+) steps, ([\d.]+) ns/step"),
                                        (" integral law + governor", "ns_per_step_integral",
                                         r"bench integral \[\S+\]: (\d+) steps, ([\d.]+) ns/step")):
                    m = re.search(pat, p.stdout)
                    if m:
                        rr[key] = float(m.group(2))
                        log(f"host -O2 [{v.name}{', integral build' if integral else ''}]{label}: {m.group(2)} ns/step "
                            f"over {m.group(1)} steps")
                ok &= p.returncode == 0
        results[v.name] = r
    (build / "c_test.json").write_text(json.dumps(results, indent=1, sort_keys=True) + "\n")
    log(f"c-test: {'PASSED' if ok else 'FAILED'} (C++ link against the C objects: {results['cxx_link']})")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
