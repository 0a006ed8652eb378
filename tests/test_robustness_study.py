"""The robustness study (runtime/robustness.py): its settings, the verdict logic, and a small end-to-end run.

The full study is `make robustness` (docs/robustness.md); here only a few short trials run.
"""

from __future__ import annotations

import csv

import pytest

from robofish.runtime import robustness as R
from robofish.runtime.cli import main
# the paper's gains violate K_2 K_Ze > 1/4 (erratum 6): building their scenarios warns, as it should
pytestmark = pytest.mark.filterwarnings("ignore::robofish.generated.GainConditionWarning")


def test_settings_cover_every_perturbation_and_build():
    cfg = R.RobustnessConfig(trials=2)
    settings = cfg.settings()
    names = {p for p, _s, _e in settings}
    assert names == {"nominal", "sensing_nominal", *R.PERTURBATIONS}
    assert ("differentiated_velocity", 1.0, "ekf") not in settings  # the EKF never sees velocities
    assert len(cfg.trials_inputs()) == len(settings) * 3 * len(cfg.controllers) * 2
    assert {"backstepping", "backstepping_integral", "pi", "pi_tail"} <= set(cfg.controllers)
    # the overrides do what the names say
    sc = R.build_trial(cfg.context(), {"perturbation": "mismatch_C_D", "size": -20.0, "estimator": "beat_mean",
                                       "trajectory": "circle", "controller": "pi", "seed": 3})
    assert sc.plant_params == {"C_D": pytest.approx(0.97 * 0.8)} and sc.controller == "pi"
    sc = R.build_trial(cfg.context(), {"perturbation": "heading_noise", "size": 3.0, "estimator": "ekf",
                                       "trajectory": "line", "controller": "pi_tail", "seed": 3})
    assert sc.estimator == "ekf" and sc.perturbation == {"samples_per_hold": 8, "heading_noise_deg": 3.0}
    assert sc.gains["outputs"] == "tail"  # the preset of the label
    a = R.PERTURBATIONS["mismatch_all"].overrides(10.0, 1, "resolved")
    b = R.PERTURBATIONS["mismatch_all"].overrides(10.0, 2, "resolved")
    assert a != b and len(a["plant_params"]) + len(a["params"]) == len(R.TABLE_I)  # seeded signs per trial
    cur = R.PERTURBATIONS["current_varying"].overrides(2.0, 5, "resolved")["perturbation"]
    assert cur["current_speed"] == 0.02 and cur["current_period"] == R.CURRENT_PERIOD
    with pytest.raises(ValueError, match="unknown controller"):
        R.RobustnessConfig(controllers=("mpc",)).validate()
    with pytest.raises(ValueError, match="unknown perturbation"):
        R.RobustnessConfig(perturbations=("wind",)).validate()


def _row(pert, size, tr, ctrl, fails, est="beat_mean"):
    return {"perturbation": pert, "size": size, "estimator": est, "trajectory": tr, "controller": ctrl, "fails": fails}


def test_first_failure_and_verdict_pick_the_smallest_failing_size():
    rows = [_row("nominal", 0.0, "line", "a", False), _row("heading_noise", 1.0, "line", "a", False),
            _row("heading_noise", 3.0, "circle", "a", True), _row("heading_noise", 5.0, "line", "a", True),
            _row("mismatch_C_D", -30.0, "line", "a", True), _row("mismatch_C_D", 20.0, "line", "a", True),
            _row("mismatch_C_D", -20.0, "line", "a", False), _row("tail_limits", 0.7, "line", "a", False),
            _row("tail_limits", 0.5, "line", "a", True), _row("nominal", 0.0, "line", "b", True)]
    first = R.first_failures(rows)
    assert first[("a", "beat_mean")] == {"heading_noise": (3.0, "circle"), "mismatch_C_D": (20.0, "line"),
                                         "tail_limits": (0.5, "line")}
    cfg = R.RobustnessConfig(controllers=("a", "b"), estimators=("beat_mean",),
                             perturbations=("heading_noise", "mismatch_C_D", "tail_limits"))
    text = R.verdicts(rows, cfg)
    # ranked by the failing size as a share of the largest tested: heading 3/5 = 0.6, C_D 20/30 = 0.67, tail limits
    # (1 - 0.5) / (1 - 0.5) = 1
    assert text[0].startswith("- **a**: breaks first under heading noise sigma at 3 deg (circle); also fails under "
                              "C_D off (plant vs model) +20 % (line); tail limits x those believed 0.5 x (line).")
    assert text[1].startswith("- **b**: fails already unperturbed on line")


def test_small_study_end_to_end(tmp_path, capsys):
    out = tmp_path / "rob"
    args = ["robustness", "--out", str(out), "--trials", "1", "--duration", "20", "--controller", "backstepping",
            "--controller", "pi", "--trajectory", "line", "--perturbation", "heading_noise", "--perturbation",
            "tail_limits", "--workers", "1", "--no-progress"]
    assert main(args) == 0
    printed = capsys.readouterr().out
    assert "# Verdict per controller" in printed and "**backstepping**" in printed
    for name in ("summary.md", "summary.csv", "verdict.md", "first_failures.md", "fig_heading_noise.png",
                 "fig_tail_limits.png"):
        assert (out / name).exists(), name
    rows = list(csv.DictReader(open(out / "summary.csv")))
    # nominal 1 + sensing nominal 2 + heading 3 x 2 estimators + tail limits 3 = 12 settings x 2 controllers
    assert len(rows) == 24 and all(r["trials"] == "1" for r in rows)
    for r in rows:  # the fails flag follows the stated rule
        fe = float(r["final_error_mean_cm"]) if r["final_error_mean_cm"] not in ("nan", "") else float("nan")
        want = float(r["diverged_share"]) > 0.2 or not fe <= 10.0  # cm, as in the study's CSVs
        assert (r["fails"] == "True") == want
    assert main(args) == 0  # resumes: nothing left to run
    assert "0 trials in" in capsys.readouterr().out
