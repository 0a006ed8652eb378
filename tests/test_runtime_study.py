"""The reproduction study: bookkeeping, failed trials reported while the others finish and are written."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from robofish.runtime import experiments
from robofish.runtime.loop import DivergenceLimits
from robofish.runtime.scenario import InitialConditionSpec, Scenario, random_initial_condition
from robofish.runtime import trajectories as T


pytestmark = pytest.mark.usefixtures("quiet_warnings")


def test_initial_conditions_are_seeded_and_inside_the_distribution():
    tr = T.line()
    spec = InitialConditionSpec()
    a, b = random_initial_condition(tr, 7, spec), random_initial_condition(tr, 7, spec)
    np.testing.assert_array_equal(a, b)
    xs = np.array([random_initial_condition(tr, s, spec) for s in range(200)])
    assert np.all((xs[:, 0] >= spec.along_min) & (xs[:, 0] <= spec.along_max))
    assert np.all(np.abs(xs[:, 1]) <= spec.lateral)
    assert np.all(np.abs(xs[:, 2]) <= np.radians(spec.heading_deg))
    assert np.all(xs[:, 3:] == 0)
    with pytest.raises(ValueError, match="along_min"):
        InitialConditionSpec(along_min=1.0, along_max=0.0)


def test_study_config_validation():
    with pytest.raises(ValueError, match="n_trials"):
        experiments.StudyConfig(n_trials=0).validate()
    with pytest.raises(ValueError, match="unknown study controller"):
        experiments.StudyConfig(controllers=("lqr",)).validate()


def test_failed_trials_reported_others_complete_and_written(tmp_path, monkeypatch):
    cfg = experiments.StudyConfig(trajectories=("line",), controllers=("backstepping", "pi"), n_trials=3,
                                  duration=12.0, seed=100, ahead_trials=0)
    real_run = Scenario.run

    def run(self, progress=False, divergence=DivergenceLimits()):
        if self.seed == 101 and self.controller == "pi":  # make one trial diverge
            divergence = DivergenceLimits(max_position_error=0.02)
        return real_run(self, progress, divergence)

    monkeypatch.setattr(Scenario, "run", run)
    study = experiments.run_study(cfg, progress=False)
    written = experiments.write_outputs(study, tmp_path)
    names = {p.name for p in written}
    assert {"summary.csv", "summary.md", "trials.csv", "timeseries.npz", "config.json",
            "fig2_line_trajectories.png", "fig4_line_error.png"} <= names
    rows = list(csv.DictReader(open(tmp_path / "trials.csv")))
    assert len(rows) == 6
    failed = [r for r in rows if r["status"] == "failed"]
    assert len(failed) == 1 and failed[0]["seed"] == "101" and "position error" in failed[0]["fail_cause"]
    assert float(failed[0]["fail_time_s"]) > 0
    summ = {(r["trajectory"], r["controller"]): r for r in csv.DictReader(open(tmp_path / "summary.csv"))}
    assert summ[("line", "pi")]["failed"] == "1" and summ[("line", "backstepping")]["ok"] == "3"
    md = (tmp_path / "summary.md").read_text()
    assert "Failed trials" in md and "seed 101" in md
    conf = json.loads((tmp_path / "config.json").read_text())
    assert conf["study"]["n_trials"] == 3 and len(conf["x0"]["line/pi"]) == 3
    z = np.load(tmp_path / "timeseries.npz")
    assert "line/pi/1/x_fine" in z.files and z["line/backstepping/0/x"].shape[0] == 6
    assert not list(tmp_path.glob(".*tmp"))


def test_trial_raising_inside_the_run_fails_with_time_others_written(tmp_path, monkeypatch):
    """A user trajectory that raises at an interior time: that trial fails with time and cause, the study
    finishes and writes everything. The 401-point pre-check (Trajectory.check) would reject this trajectory
    before the run; it is switched off to reach the in-loop handling (a failure on an interval the check's
    grid misses behaves the same)."""

    def fn(t):
        if t > 7.3:
            raise RuntimeError("lookup table exhausted")
        return [[0.02 * t, 0.02, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0]]

    monkeypatch.setitem(T.BUILTIN, "raising", lambda: T.from_callable(fn, name="raising"))
    monkeypatch.setattr(T.Trajectory, "check", lambda self, t_end, n=401: None)
    cfg = experiments.StudyConfig(trajectories=("line", "raising"), controllers=("backstepping",), n_trials=2,
                                  duration=12.0, seed=100)
    study = experiments.run_study(cfg, progress=False)
    written = {p.name for p in experiments.write_outputs(study, tmp_path)}
    assert {"summary.csv", "trials.csv", "timeseries.npz", "fig_raising_error.png", "fig4_line_error.png"} <= written
    rows = list(csv.DictReader(open(tmp_path / "trials.csv")))
    by = {(r["trajectory"], r["trial"]): r for r in rows}
    assert all(by[("line", i)]["status"] == "ok" for i in ("0", "1"))
    for i in ("0", "1"):
        r = by[("raising", i)]
        assert r["status"] == "failed" and "lookup table exhausted" in r["fail_cause"]
        assert 6.6 < float(r["fail_time_s"]) <= 7.3  # the hold whose positions need t > 7.3 s
    md = (tmp_path / "summary.md").read_text()
    assert "raising/backstepping trial 0" in md


def test_trial_failing_before_the_loop_is_recorded(tmp_path, monkeypatch):
    """An exception outside the loop in one trial (here: raised by its set-up) fails that trial only."""
    real_run = Scenario.run

    def run(self, progress=False, divergence=DivergenceLimits()):
        if self.seed == 1 and self.trajectory == "line":
            raise KeyError("no such reference")
        return real_run(self, progress, divergence)

    monkeypatch.setattr(Scenario, "run", run)
    cfg = experiments.StudyConfig(trajectories=("circle", "line"), controllers=("pi",), n_trials=2,
                                  duration=6.0, seed=0,
                                  ahead_trials=0)
    study = experiments.run_study(cfg, progress=False)
    experiments.write_outputs(study, tmp_path)
    rows = {(r["trajectory"], r["trial"]): r for r in csv.DictReader(open(tmp_path / "trials.csv"))}
    assert rows[("line", "0")]["status"] == "ok" and rows[("circle", "1")]["status"] == "ok"
    assert rows[("line", "1")]["status"] == "failed" and "KeyError" in rows[("line", "1")]["fail_cause"]
    assert "(time unknown)" in (tmp_path / "summary.md").read_text()


def test_broken_trajectory_is_refused_before_the_study_runs(monkeypatch):
    def fn(t):
        raise KeyError("no such reference")

    monkeypatch.setitem(T.BUILTIN, "broken", lambda: T.from_callable(fn, name="broken"))
    cfg = experiments.StudyConfig(trajectories=("line", "broken"), controllers=("pi",), n_trials=1, duration=6.0,
                                  ahead_trials=0)
    with pytest.raises(ValueError, match="study case paper broken/pi: KeyError"):
        experiments.run_study(cfg, progress=False)


def test_error_figure_leaves_failed_trials_out():
    ok = Scenario(trajectory="line", duration=6.0, seed=1).run()
    bad = Scenario(trajectory="line", duration=6.0, seed=2).run(divergence=DivergenceLimits(max_position_error=0.01))
    assert not bad.ok
    t, E = experiments._error_matrix([ok, bad, ok])
    assert E.shape == (2, ok.t_fine.size) and np.all(np.isfinite(E))
    np.testing.assert_array_equal(t, ok.t_fine)
    t, E = experiments._error_matrix([bad])
    assert E.size == 0
