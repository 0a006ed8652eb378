"""Processor-in-the-loop: the paper's line and circle with the controller on the emulated target (embedded/run_pil.py).

Skipped when the cross toolchain / QEMU / newlib source of .ci/apt-packages.txt is missing (CI installs them).
"""

from __future__ import annotations

import shutil
import struct
import subprocess
import sys
import warnings

import numpy as np
import pytest

from _c_api_fixtures import ROOT, have_generated

from robofish import generated as G
from robofish.runtime import pil

ARM = ("arm-none-eabi-gcc", "qemu-system-arm")
RV = ("riscv64-unknown-elf-gcc", "qemu-system-riscv32")


def _missing(tools) -> bool:
    return any(shutil.which(t) is None for t in tools)


def _embedded():
    sys.path.insert(0, str(ROOT / "embedded"))
    import host_libm
    import run_pil
    import targets

    return run_pil, targets, host_libm


def _need(tools):
    if not have_generated():
        pytest.skip("generated/c not present (make generate)")
    if _missing(tools):
        pytest.skip(f"toolchain missing: {' '.join(t for t in tools if shutil.which(t) is None)}")
    _, _, host_libm = _embedded()
    try:
        host_libm.newlib_tarball()
    except FileNotFoundError as exc:
        pytest.skip(str(exc))


@pytest.fixture(scope="module")
def shared_build(tmp_path_factory):
    """One build directory for the module: the host C API libraries and firmwares are built once."""
    return tmp_path_factory.mktemp("pil")


def _check_report(rep, trials, controller="backstepping"):
    """Every PIL check passed, with the numbers behind them."""
    assert all(ok for ok, _ in rep["checks"].values()), {k: v for k, v in rep["checks"].items() if not v[0]}
    run = rep["controllers"][controller]
    assert len(run["trials"]) == 2 * trials
    for r in run["trials"]:
        assert r["host"]["status"] == "ok"
        pd, pf = r["pil_double"], r["pil_float32"]
        assert pd["status"] == "ok" and pf["status"] == "ok"
        assert pd["steps"] == pf["steps"] == 225  # 150 s of 0.667 s holds
        # double: bit-identical to the host C loop with the targets' libm (where the target's double subtraction is
        # IEEE on the probe; else within the stated tolerance); only libm ulps away from the glibc loop
        if rep["softdouble_probe_exponent_differences"]:
            assert pd["vs_capi_newlib"]["identical"] or pd["vs_capi_newlib"]["max_abs_diff"] <= 1e-12
        else:
            assert pd["vs_capi_newlib"]["identical"] and pd["vs_capi_newlib"]["max_abs_diff"] == 0.0
        assert not r["capi_newlib_vs_host"]["identical"] and 0 < pd["vs_host"]["max_abs_diff"] < 1e-9
        assert r["capi_glibc_vs_host"]["identical"]
        # float32 really is float32 (differs from double), within the derived, non-vacuous bound
        b = r["float32_bound"]["bound"]
        assert 0 < pf["final_error_diff"] <= b < 1e-3
        assert len(r["float32_bound"]["per_channel"]) == (8 if controller == "backstepping_integral" else 6)
    for prec in ("float32", "double"):
        s = run["precisions"][prec]
        assert s["instructions"]["steps"] == 225 * 2 * trials and s["instructions"]["mean"] > 0
        assert 0 < s["stack_max_bytes"] < 2048


def test_pil_line_and_circle_m4f(shared_build):
    """2 trials each of the paper's line and circle, the paper's law on the Cortex-M4F (both precisions)."""
    _need(ARM)
    run_pil, T, _ = _embedded()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", G.GainConditionWarning)
        rep = run_pil.run_target(T.TARGETS["m4f"], run_pil.DEFAULT_GEN, shared_build, trials=2,
                                 controllers=("backstepping",))
    _check_report(rep, 2)
    # Arm's soft double (libgcc's __aeabi_dsub) rounds 1.0 - b one ulp low only at exponent difference 33
    assert rep["softdouble_probe_exponent_differences"] == [33]
    # ... and a host-run C transcription of that routine gives the target's results bit for bit (QEMU is faithful)
    m = rep["softdouble_libgcc_model"]
    assert m["model_matches_target"] and m["model_differs_from_ieee_at"] == [33]
    assert m["pil_operand_result"] == "0x3fefffffffea70ac"
    run = rep["controllers"]["backstepping"]
    assert sum(r["pil_double"]["vs_capi_newlib"]["identical"] for r in run["trials"]) >= 3
    f32 = run["precisions"]["float32"]["instructions"]
    assert 2000 < f32["mean"] <= f32["max"] <= 8000  # the golden-vector target of make embedded holds in the loop
    assert run["precisions"]["double"]["instructions"]["mean"] > 20 * f32["mean"]  # software double on the M4F


def test_pil_riscv_picolibc_matches_newlib(shared_build):
    """RISC-V (picolibc's libm, libgcc's C soft-fp double): every double PIL trial is bit-identical to the
    newlib-libm host loop, including the line trial that the Arm targets' soft-double subtraction perturbs; for the
    paper's law and for the integral law with the governor and the reference at the estimate's time."""
    _need(RV)
    run_pil, T, _ = _embedded()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", G.GainConditionWarning)
        rep = run_pil.run_target(T.TARGETS["rv32"], run_pil.DEFAULT_GEN, shared_build, trials=2)
    assert rep["softdouble_probe_exponent_differences"] == []
    _check_report(rep, 2)
    _check_report(rep, 2, "backstepping_integral")
    paper, integral = (rep["controllers"][c] for c in ("backstepping", "backstepping_integral"))
    for p_row, i_row in zip(paper["trials"], integral["trials"]):  # the variant's final errors (both trajectories)
        assert i_row["host"]["final_error"] < 0.5 * p_row["host"]["final_error"]
    f32p, f32i = (r["precisions"]["float32"]["instructions"]["mean"] for r in (paper, integral))
    assert f32p < f32i < 2 * f32p  # the integral step with the governor costs more, on the same core


def test_pil_integral_law_through_the_link(shared_build):
    """The 'I' frame selects the integral law and the governor: their rejections and the governed status come back."""
    _need(ARM)
    run_pil, T, _ = _embedded()
    cmd = T.TARGETS["m4f"].qemu_cmd(run_pil.build_firmware(T.TARGETS["m4f"], "float32", run_pil.DEFAULT_GEN,
                                                           shared_build))
    p, k, cfg, ki, gov = (G.DEFAULT_PARAMS, G.GAIN_PRESETS["sampled_data"], G.DEFAULT_CFG, G.DEFAULT_INTEGRAL_GAINS,
                          G.DEFAULT_GOVERNOR)
    with pil.PILLink(cmd, timeout=30) as link:
        kb = ki.copy()
        kb[1] = -1.0
        assert link.init(p, k, cfg, kb, gov) == 0x0800  # ERR_GAIN from init_integral
        assert link.init(p, k, cfg, ki, np.array([1.0, 0.05])) == 0x1000  # ERR_CFG from set_governor
        assert link.init(p, k, cfg, ki, gov) == 0
        x, ref = np.array([0.35, 0.0, 0.0, 0.0, 0.0, 0.0]), np.array([0, 0.02, 0, 0, 0, 0, 0, 0, 0.02, 0, 0.0])
        r = link.step(x, ref, 0.6667)
        assert r.status & pil.GOVERNED and 0 < r.g < 1 and r.eta != 0 and r.xi_next.shape == (2,)
        ctrl = pil.CApiController(link, p, k, law="integral", ki=ki, governor=gov, ref_at_estimate_time=True)
        out = ctrl.step(0.0, x, ref, 0.6667)
        assert out.info["governed"] == 1.0 and ctrl.internal_state().shape == (6,)
    with pytest.raises(ValueError):  # the host validates ki before the target sees it
        pil.CApiController(None, p, k, law="integral", ki=kb)


def test_pil_rejected_step_and_bad_init(tmp_path):
    """Error statuses from the target: init rejection and a non-finite state (safe output, trial fails)."""
    _need(ARM)
    run_pil, T, _ = _embedded()
    cmd = T.TARGETS["m4f"].qemu_cmd(run_pil.build_firmware(T.TARGETS["m4f"], "float32", run_pil.DEFAULT_GEN, tmp_path))
    ref = np.zeros(11)
    with pil.PILLink(cmd, timeout=30) as link:
        assert link.precision == "float32" and link.dims == pil.expected_dims()
        cfg = G.DEFAULT_CFG.copy()
        cfg[0] = -1.0
        assert link.init(G.DEFAULT_PARAMS, G.DEFAULT_GAINS, cfg) == 0x1000  # ERR_CFG
        r = link.step(np.zeros(6), ref, 0.66)
        assert r.status == 0x200 and list(r.tail) == [0.0, 0.0]  # ERR_NOT_INIT, safe output
        ctrl = pil.CApiController(link, G.DEFAULT_PARAMS, G.DEFAULT_GAINS)
        x = np.array([0.0, 0.1, 0.0, 0.01, 0.0, 0.0])
        ref[1] = ref[8] = 0.02
        out = ctrl.step(0.0, x, ref, 0.66)
        assert np.all(np.isfinite(out.tail)) and ctrl.instructions[0] > 0
        x[2] = np.nan
        with pytest.raises(ValueError, match="status 0x20"):  # ERR_X
            ctrl.step(0.66, x, ref, 0.66)
    assert link.proc.returncode == 0  # 'Q' ends the firmware with status 0


def test_pil_link_rejects_foreign_programs():
    """The host end fails with a clear PILError, not a hang, for a program that is not the PIL firmware."""
    with pytest.raises(pil.PILError, match="exited"):
        pil.PILLink([sys.executable, "-c", "pass"], timeout=10)
    with pytest.raises(pil.PILError, match="not a robofish PIL firmware"):
        pil.PILLink([sys.executable, "-c", "import sys; sys.stdout.buffer.write(bytes(68))"], timeout=10)
    dims = list(pil.expected_dims())
    dims[5] += 1  # e.g. a firmware built before a cfg element was added
    hello = struct.pack(f"<{6 + len(dims)}I", pil.MAGIC, pil.VERSION, 4, *dims, 1, 1, 0)
    with pytest.raises(pil.PILError, match="rebuild the firmware"):
        pil.PILLink([sys.executable, "-c", f"import sys; sys.stdout.buffer.write({hello!r}); sys.stdin.read()"],
                    timeout=10)
    with pytest.raises(pil.PILError, match="no answer"):
        pil.PILLink([sys.executable, "-c", "import time; time.sleep(5)"], timeout=0.5)


def test_cli_simulate_pil():
    """``robofish simulate --pil m4f`` runs and reports the target's instructions per step."""
    _need(ARM)
    p = subprocess.run([sys.executable, "-m", "robofish.runtime.cli", "simulate", "--trajectory", "line",
                        "--duration", "20",
                        "--pil", "m4f", "--no-progress"], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "backstepping / line / resolved: ok" in p.stdout
    assert "PIL m4f float32: 30 steps on the target, instructions per step mean" in p.stdout
    p = subprocess.run([sys.executable, "-m", "robofish.runtime.cli", "simulate", "--trajectory", "circle",
                        "--duration", "20", "--controller", "backstepping_integral", "--pil", "m4f", "--no-progress"],
                       capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert p.returncode == 0, p.stdout + p.stderr
    assert "backstepping_integral / circle / resolved: ok" in p.stdout and "PIL m4f float32: 30 steps" in p.stdout


def test_scenario_passes_the_law_settings_to_make_controller():
    """Scenario.run(make_controller=...) hands the controller's law, k, ki, governor and reference timing over
    (host only: no toolchain needed); PI has no C API controller to swap in."""
    from robofish.runtime.backstepping import BacksteppingController
    from robofish.runtime.scenario import Scenario

    seen = []

    def make(p, k, limits, **law):
        seen.append((k, law))
        return BacksteppingController(p, k, limits, **law)

    for name, options in (("backstepping_integral", {"k_iy": 0.3, "rho_min": 0.5}),
                          ("backstepping", {"governor": True})):
        Scenario(trajectory="line", controller=name, gains=options, duration=5.0).build(make_controller=make)
    (k_i, law_i), (k_p, law_p) = seen
    assert law_i["law"] == "integral" and law_i["ref_at_estimate_time"] is True
    assert np.array_equal(k_i, G.GAIN_PRESETS["sampled_data"]) and law_i["ki"][1] == 0.3
    assert np.array_equal(law_i["governor"], [0.5, G.DEFAULT_GOVERNOR[1]])
    assert law_p["law"] == "paper" and law_p["ki"] is None and law_p["ref_at_estimate_time"] is False
    assert np.array_equal(k_p, G.DEFAULT_GAINS) and np.array_equal(law_p["governor"], G.DEFAULT_GOVERNOR)
    with pytest.raises(ValueError, match="replaces a backstepping controller"):
        Scenario(controller="pi", duration=5.0).build(make_controller=make)
