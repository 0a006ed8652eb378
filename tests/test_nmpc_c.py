"""Generated C of the NMPC (runtime/nmpc_c.py): agrees with the CasADi solver it came from, on the host and on the
Cortex-M4F (QEMU, when the cross toolchain is installed)."""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from robofish import generated as G
from robofish.runtime import nmpc_c as C
from robofish.runtime import nmpc_ocp as O
from robofish.runtime.scenario import Scenario

pytestmark = pytest.mark.usefixtures("quiet_warnings")
ROOT = Path(__file__).resolve().parents[1]
N = 8  # a short horizon keeps the generated C small; the code is the same for any N


def test_generated_c_agrees_with_the_casadi_solver():
    code = C.NMPCCode(horizon=N)
    solver_c, stage_c, observer_c = C.load_host(code)
    solver = code.solver_function()
    lay = O.ParamLayout(N)
    s = lay.slices()
    rng = np.random.default_rng(3)
    dt = 2 * np.pi / G.DEFAULT_PARAMS[-1]
    lbx, ubx = O.bounds(N, G.make_cfg(dt=dt))
    for _ in range(3):
        x_hat = np.array([*rng.uniform(-0.1, 0.1, 2), rng.uniform(-1, 1), 0.02, 0.0, 0.05])
        args = (x_hat, np.array([0.1, 0.4]), 0.33, dt, G.DEFAULT_PARAMS, np.zeros(6))
        z0, z0_c = (np.asarray(f(*args)).ravel() for f in (O.initial_stage(1), stage_c))
        np.testing.assert_allclose(z0_c, z0, rtol=0, atol=1e-14)
        obs = (x_hat, x_hat + 0.01, np.array([0.2, 0.5]), np.array([0.1, 0.4]), 0.33, 0.33, dt, G.DEFAULT_PARAMS,
               np.full(6, 1e-3), 0.05, np.ones(6))
        d, d_c = (np.asarray(f(*obs)).ravel() for f in (O.disturbance_update(1), observer_c))
        assert np.abs(d - 1e-3).max() > 1e-5  # the observer moved d
        np.testing.assert_allclose(d_c, d, rtol=0, atol=1e-14)
        P = np.zeros(lay.size)
        P[s["has_prev"]], P[s["dt"]], P[s["p"]] = 1.0, dt, G.DEFAULT_PARAMS
        P[s["weights"]] = [2500.0, 4.0, 25.0, 5.0]
        t = dt * np.arange(1, N + 1)
        P[s["ref"]] = np.vstack([0.02 * t, 0 * t, 1 + 0 * t, 0 * t]).T.ravel()
        lb, ub = lbx.copy(), ubx.copy()
        lb[:O.NZ] = ub[:O.NZ] = z0
        w0 = np.zeros(O.n_decision(N))
        kw = dict(x0=w0, p=P, lbx=lb, ubx=ub, lbg=0, ubg=0)
        w, w_c = (np.asarray(f(**kw)["x"]).ravel() for f in (solver, solver_c))
        assert np.all(np.isfinite(w)) and np.abs(w[O.tail_index(N)]).max() > 1e-3  # a real step, not zeros
        np.testing.assert_allclose(w_c, w, rtol=0, atol=1e-9)


def test_closed_loop_through_the_generated_c_equals_casadi():
    runs = [Scenario(trajectory="circle", controller="nmpc", gains={"horizon": N, "backend": b, "qpsol": "qrqp"},
                     seed=2022, duration=20.0).run() for b in ("casadi", "c")]
    assert all(r.ok for r in runs)
    np.testing.assert_allclose(runs[1].tail, runs[0].tail, rtol=0, atol=1e-9)
    # the same failed solves too (qrqp's first QP from the cold guess leaves the box here: the fallback in both)
    np.testing.assert_array_equal(runs[1].diagnostics["nmpc_failed"], runs[0].diagnostics["nmpc_failed"])
    assert runs[1].diagnostics["nmpc_failed"].sum() <= 1


@pytest.mark.skipif(not (shutil.which("arm-none-eabi-gcc") and shutil.which("qemu-system-arm")),
                    reason="no Arm cross toolchain / QEMU (apt-get install gcc-arm-none-eabi qemu-system-arm)")
def test_generated_c_on_the_cortex_m4f(tmp_path):
    """Double firmware (software double on the M4F) under QEMU: agrees with CasADi; instructions, stack, sizes."""
    sys.path.insert(0, str(ROOT / "embedded"))
    import run_nmpc

    rc = run_nmpc.main(["--build", str(tmp_path), "--horizon", str(N), "--duration", "8", "--no-host", "--opt=-O1",
                        "--target", "m4f", "--target-cases", "2", "--precision", "double"])
    rep = json.loads((tmp_path / "report_m4f.json").read_text())
    assert rc == 0, rep
    (m4f,) = rep["results"]
    assert m4f["NMPC_RESULT"] == "PASS" and m4f["target"] == "m4f"
    assert m4f["NMPC_AGREE"]["max_err_tail"] < run_nmpc.TOL["double"] and m4f["NMPC_AGREE"]["real_bytes"] == 8
    assert m4f["instructions"]["n"] == 2 and m4f["instructions"]["max"] > 10_000
    assert 1000 < m4f["NMPC_STACK"]["max_bytes"] < 65536 and m4f["linked"]["text"] > 10_000
