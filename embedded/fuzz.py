"""``make fuzz``: build embedded/fuzz.c against generated/c with ASan + UBSan and run it (both precisions).

Default 10^6 calls per precision (``-n``), built with -DROBOFISH_WITH_INTEGRAL: each call runs the paper's law or the
integral law, with or without the governor (embedded/fuzz.c). The golden vectors (build/embedded/golden.txt and
golden_integral.txt) seed the perturbation class (near-singular eta, saturation boundaries). Writes
build/embedded/fuzz.json.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from _common import (  # noqa: E402
    API, DEFAULT_BUILD, DEFAULT_GEN, EMBEDDED, INTEGRAL_DEFS, SANITIZE, STRICT, VARIANTS, Timer, check_generated,
    golden, includes, log, parse_number, run,
)

FUZZ_SANITIZE = SANITIZE + ["-fsanitize=float-cast-overflow"]


def build(gen: pathlib.Path, out: pathlib.Path, v) -> pathlib.Path:
    out.mkdir(parents=True, exist_ok=True)
    flags = [*STRICT, *v.defs, *INTEGRAL_DEFS, "-DROBOFISH_CHECK_LAYOUT", "-O1", *includes(gen), *FUZZ_SANITIZE]
    objs = []
    for src in (v.casadi, *v.integral_casadi):
        o = out / f"{pathlib.Path(src).stem}_{v.tag}.o"
        run(["gcc", *flags, "-c", gen / src, "-o", o])
        objs.append(o)
    exe = out / f"fuzz_{v.tag}"
    run(["gcc", *flags, gen / API / "robofish.c", EMBEDDED / "fuzz.c", *objs, "-lm", "-o", exe])
    return exe


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--gen", type=pathlib.Path, default=DEFAULT_GEN)
    ap.add_argument("--build", type=pathlib.Path, default=DEFAULT_BUILD)
    ap.add_argument("-n", type=int, default=1_000_000, help="calls per precision")
    ap.add_argument("--seed", type=int, default=20261213)
    ap.add_argument("--precision", choices=["float32", "double", "both"], default="both")
    a = ap.parse_args(argv)
    gen, bdir = a.gen.resolve(), a.build.resolve()
    check_generated(gen)
    if not (bdir / "golden.txt").exists() or not (bdir / "golden_integral.txt").exists():
        golden(bdir)
    results, ok = {}, True
    for v in VARIANTS:
        if a.precision not in ("both", v.name):
            continue
        exe = build(gen, bdir / "fuzz", v)
        with Timer() as t:
            p = run(
                [exe, str(a.n), str(a.seed), bdir / "golden.txt", bdir / "golden_integral.txt"],
                check=False,
                timeout=600,
            )
        line = next((ln for ln in p.stdout.splitlines() if ln.startswith("FUZZ ")), "")
        log(line or p.stdout.strip())
        if p.returncode != 0:
            ok = False
            log(p.stderr.strip()[-3000:])
        r = {k: parse_number(val) for k, val in re.findall(r"(\w+)=(\S+)", line)}
        r.update(rc=p.returncode, wall_seconds=round(t.s, 2))
        results[v.name] = r
    (bdir / "fuzz.json").write_text(json.dumps(results, indent=1, sort_keys=True) + "\n")
    log(f"fuzz: {'PASSED' if ok else 'FAILED'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
