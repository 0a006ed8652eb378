"""generated/c/robofish.mk: ROBOFISH_CFLAGS carries what code including robofish.h needs and none of robofish's
own warning flags, so a user's -Werror build with a plain printf("%g", tail[0]) compiles; robofish's sources
still build under its own strictness (ROBOFISH_WARN_CFLAGS). ROBOFISH_INTEGRAL / ROBOFISH_SRCS as before."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

GEN = Path(__file__).resolve().parents[1] / "generated" / "c"
CC = shutil.which("cc") or shutil.which("gcc")
pytestmark = pytest.mark.skipif(CC is None or shutil.which("make") is None, reason="needs a C compiler and make")

USER_MAIN = r"""#include <stdio.h>
#include "robofish.h"
int main(void)
{
    robofish_ctrl c;
    robofish_real p[ROBOFISH_NP], k[ROBOFISH_NK], cfg[ROBOFISH_NCFG], x[ROBOFISH_NX] = {0}, ref[ROBOFISH_NREF] = {0};
    robofish_real tail[ROBOFISH_NTAIL];
    int st;
    robofish_default_params(p);
    robofish_default_gains(k);
    robofish_default_cfg(cfg);
    if (robofish_init(&c, p, k, cfg) != ROBOFISH_OK) return 1;
    ref[ROBOFISH_REF_U_R] = 0.05f;
    st = robofish_step(&c, x, ref, cfg[ROBOFISH_CFG_DT], tail);
    printf("%g %g\n", tail[0], tail[1]); /* float promoted to double: fine in the user's code */
    return (st & ROBOFISH_ERR_MASK) ? 2 : 0;
}
"""

MAKEFILE = """ROBOFISH_DIR := {gen}
ROBOFISH_PRECISION := {precision}
ROBOFISH_INTEGRAL := {integral}
include $(ROBOFISH_DIR)/robofish.mk
CFLAGS := -std=c99 -Wall -Wextra -Werror -O1 $(ROBOFISH_CFLAGS)
OBJS := main.o $(patsubst %.c,%.o,$(notdir $(ROBOFISH_SRCS)))
app: $(OBJS)
\t$(CC) $^ $(ROBOFISH_LDLIBS) -o $@
main.o: main.c
\t$(CC) $(CFLAGS) -c $< -o $@
vpath %.c $(sort $(dir $(ROBOFISH_SRCS)))
%.o: %.c
\t$(CC) $(CFLAGS) $(ROBOFISH_SRC_CFLAGS) $(ROBOFISH_WARN_CFLAGS) -c $< -o $@
vars:
\t@echo "CFLAGS=$(ROBOFISH_CFLAGS)"
\t@echo "WARN=$(ROBOFISH_WARN_CFLAGS)"
\t@echo "SRCS=$(notdir $(ROBOFISH_SRCS))"
"""


def _project(tmp_path: Path, precision: str, integral: int) -> Path:
    (tmp_path / "main.c").write_text(USER_MAIN)
    (tmp_path / "Makefile").write_text(MAKEFILE.format(gen=GEN, precision=precision, integral=integral))
    return tmp_path


def _vars(d: Path) -> dict[str, str]:
    out = subprocess.run(["make", "-s", "vars", f"CC={CC}"], cwd=d, capture_output=True, text=True, check=True).stdout
    return dict(line.split("=", 1) for line in out.splitlines())


@pytest.mark.parametrize("integral", [0, 1])
def test_fragment_flags_and_sources(tmp_path, integral):
    v = _vars(_project(tmp_path, "float32", integral))
    assert "-W" not in v["CFLAGS"] and "-DROBOFISH_FLOAT32" in v["CFLAGS"]
    assert f"-I{GEN}/api" in v["CFLAGS"].split() and f"-I{GEN}/kernels" in v["CFLAGS"].split()  # files include by name
    assert ("-DROBOFISH_WITH_INTEGRAL" in v["CFLAGS"]) == bool(integral)
    assert "-Wdouble-promotion" in v["WARN"] and "-Werror" in v["WARN"]
    srcs = v["SRCS"].split()
    assert srcs[0] == "robofish.c" and "robofish_controller_step_f32.c" in srcs
    assert any("integral" in s for s in srcs) == bool(integral)


def test_user_build_with_werror_and_float_printf(tmp_path):
    """The issue's case: float32, -Werror in the user's CFLAGS, printf("%g", tail[0]) in main.c."""
    d = _project(tmp_path, "float32", 0)
    p = subprocess.run(["make", "-s", f"CC={CC}", "-j2"], cwd=d, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-3000:]
    run = subprocess.run([str(d / "app")], capture_output=True, text=True, timeout=30)
    assert run.returncode == 0 and len(run.stdout.split()) == 2, (run.returncode, run.stdout, run.stderr)
    # the same main.c under robofish's own strictness fails: the flag was rightly kept out of ROBOFISH_CFLAGS
    strict = subprocess.run([CC, "-std=c99", "-Wall", "-Werror", "-Wdouble-promotion", "-DROBOFISH_FLOAT32",
                             f"-I{GEN}/api", "-c", "main.c", "-o", "strict.o"], cwd=d, capture_output=True, text=True)
    assert strict.returncode != 0 and "double-promotion" in strict.stderr
