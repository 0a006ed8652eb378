"""NMPC baseline (runtime/nmpc.py): tracking on the averaged model, limits, failed solves, options, study/CLI."""

from __future__ import annotations

import math

import numpy as np
import pytest

from robofish import generated as G
from robofish.runtime import experiments
from robofish.runtime import nmpc as NM
from robofish.runtime import nmpc_ocp as O
from robofish.runtime.actuation import TailLimits
from robofish.runtime.cli import main as cli_main
from robofish.runtime.scenario import Scenario

pytestmark = pytest.mark.usefixtures("quiet_warnings")

# Stated bound (docs/nmpc.md): on the averaged model (its own design model, exact state) from the study's nominal
# starts, the RTI NMPC brings |C - P_r| below 1 mm within 40 s (measured: below 0.05 mm) on the line and the circle.
TRACK_BOUND_M = 1e-3


@pytest.mark.parametrize("trajectory", ["line", "circle"])
@pytest.mark.parametrize("seed", [2019, 2024])
def test_tracks_the_averaged_model_from_nominal_starts(trajectory, seed):
    r = Scenario(trajectory=trajectory, controller="nmpc", plant="averaged", seed=seed, duration=60.0).run()
    assert r.ok, r.fail_cause
    e = r.position_error()
    assert e[r.t_fine >= 40.0].max() < TRACK_BOUND_M
    assert e[0] > 0.03  # the start is far from the path: the bound is not met trivially
    assert np.all(r.diagnostics["nmpc_failed"] == 0)
    assert r.config["gains_used"]["solver"] == "rti" and r.config["gains_used"]["estimate_lag"] == 0.0


@pytest.mark.parametrize("cold_guess, converges", [("los", True), ("straight", False)])
def test_a_start_ahead_facing_away_needs_the_line_of_sight_cold_guess(cold_guess, converges):
    """The study's start ahead of the reference, seed 2023 (facing -139 deg): from a straight cold guess the first
    solve stops the fish (alpha_a = 0, where u and its gradient vanish) and it never swims again."""
    cfg = experiments.StudyConfig()
    r = Scenario(trajectory="line", controller="nmpc", gains={"cold_guess": cold_guess}, seed=cfg.seed + 4,
                 duration=60.0, initial=dict(cfg.ahead_initial)).run()
    e_end = r.position_error()[-1]
    if converges:
        assert r.ok and e_end < 0.01
    else:
        # alpha_a stays at 0; the reference swims away until the loop's error-growth bound ends the run (> 1 m)
        assert np.all(r.tail[1] < 1e-3) and e_end > 0.5
        assert r.ok or r.fail_cause.startswith("diverged: position error grew"), r.fail_cause


@pytest.mark.parametrize("solver", ["rti", "ipopt"])
def test_limits_respected_at_every_update(solver):
    lim = TailLimits(alpha0_min_deg=-20.0, alpha0_max_deg=35.0, alpha_a_max_deg=25.0)
    sc = Scenario(trajectory="circle", controller="nmpc", gains={"solver": solver}, limits=lim.__dict__, seed=2021,
                  duration=40.0)
    r = sc.run()
    assert r.ok and np.all(r.diagnostics["nmpc_failed"] == 0)
    a0, aa = np.degrees(r.tail)
    assert np.all(a0 >= -20.0 - 1e-9) and np.all(a0 <= 35.0 + 1e-9)
    assert np.all(aa >= -1e-9) and np.all(aa <= 25.0 + 1e-9)
    # the limits are active (so the check is not vacuous) and flagged as saturation
    at_limit = (np.abs(a0 - 35.0) < 1e-3) | (np.abs(a0 + 20.0) < 1e-3) | (np.abs(aa - 25.0) < 1e-3)
    assert at_limit.any() and np.all(r.saturated[at_limit])
    # the solver's own solution respects the box (the applied command is not merely clipped)
    ctrl = NM.build_nmpc(G.DEFAULT_PARAMS, sc.build_trajectory(), {"solver": solver}, lim, 0.0)[0]
    ctrl.step(0.0, np.asarray(r.config["x0_used"]), sc.build_trajectory().jet(0.0), r.config["hold_period"])
    plan = ctrl._w[ctrl._ia]
    assert np.all(plan[:, 0] >= math.radians(-20.0) - NM.BOX_TOL_RAD)
    assert np.all(plan[:, 1] <= math.radians(25.0) + NM.BOX_TOL_RAD)


def test_survives_a_forced_solver_failure(monkeypatch):
    """Solves 5..8 raise: the trial goes on with the previous plan shifted, flagged and counted."""
    real = NM.NMPCController._solve
    calls = {"n": 0}
    plans = []

    def flaky(self, w0, lam_g0, lam_x0, P):
        calls["n"] += 1
        if 5 <= calls["n"] <= 8:
            raise RuntimeError("forced failure")
        out, stats = real(self, w0, lam_g0, lam_x0, P)
        plans.append((calls["n"], out["x"][self._ia].copy()))
        return out, stats

    monkeypatch.setattr(NM.NMPCController, "_solve", flaky)
    r = Scenario(trajectory="line", controller="nmpc", seed=2019, duration=40.0).run()
    assert r.ok
    failed = r.diagnostics["nmpc_failed"]
    np.testing.assert_array_equal(np.nonzero(failed)[0], [4, 5, 6, 7])
    assert r.ctrl_state[2, -1] == 4  # the controller's failed-solve count
    # fallback: the plan of solve 4 shifted by one hold per failed update
    last_plan = dict(plans)[4]
    for j, k in enumerate(range(4, 8), start=1):
        np.testing.assert_allclose(r.tail[:, k], last_plan[j], rtol=0, atol=1e-12)
    assert np.all(np.isnan(r.diagnostics["nmpc_cost"][4:8])) and np.all(np.isfinite(r.diagnostics["nmpc_cost"][8:]))
    assert r.metrics()["final_error"] < 0.01  # it recovers
    summary = experiments.compute_metrics([r])
    assert summary["failed_solves"] == 4


def test_a_real_solver_failure_is_a_fallback_not_a_crash():
    """ipopt limited to one iteration never converges: every update falls back, the trial still completes."""
    r = Scenario(trajectory="line", controller="nmpc", gains={"solver": "ipopt", "max_iter": 1}, seed=2019,
                 duration=10.0).run()
    assert r.ok
    assert np.all(r.diagnostics["nmpc_failed"] == 1)
    np.testing.assert_allclose(r.tail[1], NM.COLD_INTERIOR * math.radians(30.0))  # the cold plan (line of sight)
    assert np.all(np.isfinite(r.tail)) and r.ctrl_state[2, -1] == r.tail.shape[1]


def test_solvers_agree_at_a_converged_problem():
    """The full SQP, ipopt and fatrop solve the same problem to the same first command (cold start)."""
    traj = Scenario(trajectory="circle").build_trajectory()
    x0 = np.array([0.05, 0.15, -0.2, 0.02, 0.0, 0.05])
    firsts = {}
    for solver, tol in (("sqp", 1e-6), ("ipopt", 1e-8), ("fatrop", 1e-8)):  # GN-SQP stalls below 1e-6
        ctrl, _ = NM.build_nmpc(G.DEFAULT_PARAMS, traj, {"solver": solver, "tol": tol, "max_iter": 300},
                                TailLimits(), 0.0)
        out = ctrl.step(0.0, x0, traj.jet(0.0), 2 * np.pi / (3 * np.pi))
        assert out.info["nmpc_failed"] == 0
        firsts[solver] = out.tail
    np.testing.assert_allclose(firsts["sqp"], firsts["ipopt"], atol=1e-6)
    np.testing.assert_allclose(firsts["fatrop"], firsts["ipopt"], atol=1e-6)


@pytest.mark.parametrize("options, match", [({"horizon": 0}, "horizon"), ({"solver": "snopt"}, "solver"),
                                            ({"q_pos": -1.0}, "q_pos"), ({"horizn": 3}, "horizn"),
                                            ({"backend": "c", "solver": "ipopt"}, "backend"),
                                            ({"disturbance_states": "some"}, "disturbance_states"),
                                            ({"cold_guess": "pi"}, "cold_guess")])
def test_bad_options_are_named(options, match):
    with pytest.raises(ValueError, match=match):
        Scenario.from_dict({"controller": "nmpc", "gains": options}).validate()


def test_ocp_layout():
    N = 4
    ocp = O.build_ocp(N)
    assert ocp.w.shape[0] == O.n_decision(N) == 10 * N + 8
    assert ocp.g.shape[0] == O.NZ * N and ocp.P.shape[0] == ocp.layout.size
    lbx, ubx = O.bounds(N, TailLimits().cfg(0.6))
    ia = O.tail_index(N)
    assert np.all(np.isfinite(lbx[ia])) and np.all(np.isinf(np.delete(lbx, ia.ravel())))


def test_cli_simulate_and_study_with_nmpc(tmp_path, capsys):
    assert cli_main(["simulate", "--trajectory", "line", "--controller", "nmpc", "--gain", "horizon=10",
                     "--duration", "15", "--no-progress", "--npz", str(tmp_path / "r.npz")]) == 0
    assert "nmpc / line / resolved: ok" in capsys.readouterr().out
    data = np.load(tmp_path / "r.npz")
    assert "diagnostics/nmpc_failed" in data and "diagnostics/step_s" in data
    cfg = tmp_path / "study.toml"
    cfg.write_text('trajectories = ["circle"]\ncontrollers = ["backstepping", "nmpc"]\nn_trials = 1\n'
                   'duration = 15.0\nahead_trials = 0\n')
    assert cli_main(["reproduce", "--config", str(cfg), "--out", str(tmp_path / "out"), "--no-progress"]) == 0
    md = (tmp_path / "out" / "summary.md").read_text()
    assert "| circle | nmpc | 1/1 |" in md and "failed solves" in md
    assert (tmp_path / "out" / "fig3_circle_trajectories.png").exists()
