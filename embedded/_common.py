"""Shared helpers of the embedded/C drivers (c_test.py, run_embedded.py, fuzz.py). Build-time only."""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys
import time
from collections.abc import Sequence

ROOT = pathlib.Path(__file__).resolve().parents[1]
EMBEDDED = ROOT / "embedded"
DEFAULT_GEN = ROOT / "generated" / "c"
# generated/c by role (derivation/codegen/c_api.py): api/ (robofish.h/.c, robofish_config.h), kernels/ (the CasADi C
# of the controller), test/ (harness, golden check, firmware mains, startup, port, linker script); sim/ is host only.
API, KERNELS, TEST = "api", "kernels", "test"


def includes(gen: pathlib.Path) -> list[str]:
    """The -I flags of a build against ``gen`` (generated/c): its files include each other by name only."""
    return [f"-I{gen / d}" for d in (API, KERNELS, TEST)]

DEFAULT_BUILD = ROOT / "build" / "embedded"

STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]
SANITIZE = ["-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer", "-g"]


class Variant:
    """One precision of the C API: compile definitions and the CasADi file(s) it links."""

    def __init__(self, name: str):
        self.name = name
        self.f32 = name == "float32"
        self.tag = "f32" if self.f32 else "f64"
        self.defs = ["-DROBOFISH_FLOAT32", "-Wdouble-promotion"] if self.f32 else []
        sfx = "_f32" if self.f32 else ""
        self.casadi = f"{KERNELS}/robofish_controller_step{sfx}.c"  # relative to generated/c
        # -DROBOFISH_WITH_INTEGRAL builds: the integral law's and the governor's generated files (robofish.mk)
        self.integral_casadi = (f"{KERNELS}/robofish_controller_step_integral{sfx}.c",
                                f"{KERNELS}/robofish_reference_governor{sfx}.c")


INTEGRAL_DEFS = ["-DROBOFISH_WITH_INTEGRAL"]


VARIANTS = (Variant("float32"), Variant("double"))


def log(msg: str) -> None:
    print(msg, flush=True)


def parse_number(s: str) -> int | float | str:
    """``key=value`` report values: int, else float, else the string itself."""
    try:
        return int(s)
    except ValueError:
        try:
            return float(s)
        except ValueError:
            return s


def run(cmd: Sequence[str | os.PathLike[str]], *, cwd=None, timeout: float | None = None, check: bool = True,
        env=None) -> subprocess.CompletedProcess:
    """Run a command (str or path arguments), capture output; on failure raise with the command line and its output."""
    argv = [str(c) for c in cmd]
    p = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, timeout=timeout, env=env)
    if check and p.returncode != 0:
        raise RuntimeError(f"command failed ({p.returncode}): {' '.join(argv)}\n{p.stdout}\n{p.stderr}")
    return p


def need_tool(name: str, package: str) -> str:
    path = shutil.which(name)
    if not path:
        raise SystemExit(f"{name} not found: apt-get install {package} (listed in .ci/apt-packages.txt)")
    return path


def check_generated(gen: pathlib.Path) -> None:
    needed = [
        *(f"{API}/{n}" for n in ("robofish.h", "robofish_config.h", "robofish.c")),
        *(x for v in VARIANTS for x in (v.casadi, *v.integral_casadi)),
        *(f"{TEST}/{n}" for n in ("robofish_test_harness.c", "robofish_golden_check.h", "robofish_fw_main.c",
                                  "robofish_fw_port.h", "robofish_pil_main.c", "robofish_startup.c",
                                  "robofish_mps2_an386.ld")),
    ]
    missing = [n for n in needed if not (gen / n).exists()]
    if missing:
        raise SystemExit(f"{gen}: missing {', '.join(missing)}; run `make generate` first")


def golden(build: pathlib.Path, steps: int = 40) -> pathlib.Path:
    """Write the golden vectors into build/ (golden.txt, golden_vectors.c/.h and the integral law's
    golden_integral.txt, golden_integral_vectors.c/.h); return the directory."""
    build.mkdir(parents=True, exist_ok=True)
    cmd = [sys.executable, str(EMBEDDED / "golden.py"), "--out", str(build), "--steps", str(steps)]
    p = run(cmd)
    log(p.stdout.strip())
    return build


class Timer:
    def __enter__(self):
        self.t0 = time.perf_counter()
        return self

    def __exit__(self, *exc):
        self.s = time.perf_counter() - self.t0


