"""Embedded builds under QEMU: Cortex-M4F, Cortex-M3 (soft float), RISC-V rv32imafc (each skipped when its Debian
toolchain from .ci/apt-packages.txt is missing)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import pytest

from _c_api_fixtures import ROOT, have_generated, render_fresh

TOOLS = ("arm-none-eabi-gcc", "arm-none-eabi-nm", "arm-none-eabi-size", "qemu-system-arm")
RV_TOOLS = ("riscv64-unknown-elf-gcc", "riscv64-unknown-elf-nm", "riscv64-unknown-elf-size", "qemu-system-riscv32")
pytestmark = [
    pytest.mark.skipif(not have_generated(), reason="generated/c not present (make generate)"),
    pytest.mark.skipif(any(shutil.which(t) is None for t in TOOLS), reason="ARM toolchain / QEMU not installed"),
]


def test_double_symbol_check():
    """The software-double / double-libm detector (regex and libm names without the f suffix)."""
    sys.path.insert(0, str(ROOT / "embedded"))
    import run_embedded as re_

    syms = ["__aeabi_dmul", "__aeabi_i2d", "__aeabi_f2d", "__aeabi_d2f", "__aeabi_fmul", "__aeabi_f2iz", "sinf",
            "atan2f", "sqrt", "cos", "expl", "memset", "floorf", "ldexp"]
    assert re_.double_symbols(syms) == sorted(["__aeabi_dmul", "__aeabi_i2d", "__aeabi_f2d", "__aeabi_d2f",
                                               "sqrt", "cos", "expl", "ldexp"])


def test_make_embedded_report(tmp_path):
    sys.path.insert(0, str(ROOT / "embedded"))
    import run_embedded as re_

    gen = render_fresh(tmp_path / "gen")
    build = tmp_path / "build"
    p = subprocess.run([sys.executable, str(ROOT / "embedded" / "run_embedded.py"), "--gen", str(gen), "--build",
                        str(build)], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout[-4000:] + p.stderr[-2000:]
    rep = json.loads((build / "report_m4f.json").read_text())
    for key, r in rep["results"].items():
        assert r["qemu"]["FW_RESULT"] == "PASS", key
        assert all(ok for ok, _ in r["checks"].values()), (key, r["checks"])
        assert r["objects"]["total"]["data"] == 0 and r["objects"]["total"]["bss"] == 0
    f32 = rep["results"]["float32 -O2"]
    assert not re_.double_symbols(f32["undefined"])
    for opt in ("-O2", "-Os"):
        checks = rep["results"][f"float32 {opt}"]["checks"]
        assert any(k.startswith("float32 example: main.o and ELF") and ok for k, (ok, _) in checks.items()), checks
    assert f32["qemu"]["FW_STEP"]["max_instr"] <= 8000
    _check_integral_builds(rep)
    text = (build / "report_m4f.txt").read_text()
    assert "instructions/step" in text and "static (excluding libm)" in text
    assert "QEMU emulator version" in text and rep["versions"]["qemu"].startswith("QEMU")


def _check_integral_builds(rep) -> None:
    """The -DROBOFISH_WITH_INTEGRAL builds ran the integral law's golden vectors (governed steps included) and the
    paper's builds report ERR_NOT_BUILT; the integral step costs more than the paper's and links more text."""
    for prec in ("float32", "double"):
        for opt in ("-O2", "-Os"):
            r, plain = rep["results"][f"{prec} {opt} integral"], rep["results"][f"{prec} {opt}"]
            gi = r["qemu"]["FW_GOLDEN_INTEGRAL"]
            assert gi["failures"] == 0 and gi["governed"] > 10 and gi["cases"] > 200 and gi["setup_rejected"] > 10
            assert gi["ill_conditioned_skipped"] == (3 if prec == "float32" else 0)
            si = r["qemu"]["FW_STEP_INTEGRAL"]
            assert plain["qemu"]["FW_STEP"]["max_instr"] < si["mean_instr"] <= si["max_instr"]
            assert r["linked_controller"]["text"] > plain["linked_controller"]["text"] + 4000
            assert "FW_NOT_BUILT" in plain["qemu"] and "FW_GOLDEN_INTEGRAL" not in plain["qemu"]


def test_firmware_failure_propagates_to_exit_code(tmp_path):
    """A firmware whose golden check fails must make QEMU exit non-zero (so CI fails)."""
    sys.path.insert(0, str(ROOT / "embedded"))
    import _common
    import run_embedded as re_

    gen = render_fresh(tmp_path / "gen")
    build = tmp_path / "build"
    gv = _common.golden(build)
    v = _common.VARIANTS[0]
    r = re_.build_variant(gen, build, gv, v, 60, "-O2", fw_extra=("-DROBOFISH_TOL_TAIL=-1.0f",))
    assert r["qemu"]["rc"] != 0 and r["qemu"]["FW_RESULT"] == "FAIL"
    assert not r["checks"]["QEMU golden vectors"][0]
    # the integral law's golden run fails the firmware too (its other outputs checked with the same tolerance)
    r = re_.build_variant(gen, build, gv, v, 60, "-O2", fw_extra=("-DROBOFISH_TOL=-1.0f",), integral=True)
    assert r["qemu"]["rc"] != 0 and r["qemu"]["FW_GOLDEN_INTEGRAL"]["failures"] > 200
    assert not r["checks"]["QEMU golden vectors of the integral law and the governor"][0]


@pytest.mark.parametrize("target", ["m3", "rv32"])
def test_other_targets_report(tmp_path, target):
    """Cortex-M3 (software float) and RISC-V: golden vectors in both precisions, footprint, stack, instructions."""
    if target == "rv32" and any(shutil.which(t) is None for t in RV_TOOLS):
        pytest.skip("RISC-V toolchain / QEMU not installed")
    sys.path.insert(0, str(ROOT / "embedded"))
    import run_embedded as re_
    import targets as T

    gen = render_fresh(tmp_path / "gen")
    build = tmp_path / "build"
    p = subprocess.run([sys.executable, str(ROOT / "embedded" / "run_embedded.py"), "--gen", str(gen), "--build",
                        str(build), "--target", target], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout[-4000:] + p.stderr[-2000:]
    rep = json.loads((build / f"report_{target}.json").read_text())
    assert set(rep["results"]) == {f"{p} {o}{i}" for p in ("float32", "double") for o in ("-O2", "-Os")
                                   for i in ("", " integral")}
    for key, r in rep["results"].items():
        assert r["target"] == target
        assert r["qemu"]["FW_RESULT"] == "PASS" and r["qemu"]["FW_GOLDEN"]["failures"] == 0, key
        assert all(ok for ok, _ in r["checks"].values()), (key, r["checks"])
        assert r["objects"]["total"]["data"] == 0 and r["objects"]["total"]["bss"] == 0
        assert not r["footprint"]["heap_linked"]
        assert 0 < r["qemu"]["FW_STACK"]["step_full_max_bytes"] < 2048
    f32 = rep["results"]["float32 -O2"]
    assert not re_.double_symbols(f32["undefined"], T.TARGETS[target].soft_double)
    cal = f32["qemu"]["FW_CAL"]
    if target == "rv32":  # minstret under -icount shift=0 counts instructions: exactly 1 per tick
        assert cal["counter"] == "minstret" and cal["instr_per_tick"] == 1.0
        assert f32["qemu"]["FW_STEP"]["max_instr"] < 8000  # hardware float32, like the M4F
    else:  # software float32: an order of magnitude more instructions than the M4F, but within 10 ms at 48 MHz
        assert cal["counter"] == "SysTick"
        assert 8000 < f32["qemu"]["FW_STEP"]["max_instr"] * 3 <= 480_000
        assert any("10 ms at 48 MHz" in k and ok for k, (ok, _) in rep["targets"].items()), rep["targets"]
        assert any("integral law + governor step within 10 ms" in k and ok for k, (ok, _) in rep["targets"].items())
    _check_integral_builds(rep)


def test_riscv_soft_double_detector():
    sys.path.insert(0, str(ROOT / "embedded"))
    import run_embedded as re_
    import targets as T

    syms = ["__adddf3", "__extendsfdf2", "__truncdfsf2", "__floatsidf", "__fixunsdfsi", "__ltdf2", "__math_invalidf",
            "__addsf3", "__issignalingf", "sinf", "atan2"]
    assert re_.double_symbols(syms, T.RISCV_SOFT_DOUBLE) == sorted(
        ["__adddf3", "__extendsfdf2", "__truncdfsf2", "__floatsidf", "__fixunsdfsi", "__ltdf2", "atan2"])


@pytest.mark.parametrize("target", ["m4f", "m3", "rv32"])
def test_firmware_example_builds_and_runs_per_target(tmp_path, target):
    """examples/firmware: one variable (TARGET) selects the core; the float32 build runs under QEMU (exit 0)."""
    if any(shutil.which(t) is None for t in (RV_TOOLS if target == "rv32" else TOOLS)):
        pytest.skip("toolchain / QEMU not installed")
    p = subprocess.run(["make", "-s", "-C", str(ROOT / "examples" / "firmware"), f"TARGET={target}",
                        f"BUILD={tmp_path}",
                        "run"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr
    assert (tmp_path / "robofish_example.elf").exists() and "robofish_example.elf" in p.stdout  # size output
