"""CLI: clear errors naming the bad flag/key/value; a small simulate run writes its figure."""

from __future__ import annotations


import pytest

from robofish.runtime.cli import main


pytestmark = pytest.mark.usefixtures("quiet_warnings")


def _err(capsys, argv):
    code = main(argv)
    return code, capsys.readouterr().err


@pytest.mark.parametrize(
    "argv, needle",
    [
        (["simulate", "--gain", "K_Q=1"], "unknown backstepping option(s) ['K_Q']"),
        (["simulate", "--gain", "K_Xe"], "--gain expects NAME=VALUE"),
        (["simulate", "--param", "m_b=-1"], "m_b"),
        (["simulate", "--duration", "-5"], "duration must be a positive"),
        (["simulate", "--controller", "pi", "--gain", "K_P1=-2"], "K_P1"),
        (["simulate", "--trajectory", "circle", "--traj-opt", "radius=-0.2"], "circle radius"),
        (["simulate", "--trajectory", "line", "--traj-opt", "wobble=1"], "bad option"),
        (["simulate", "--seed", "-1"], "seed"),
    ],
)
def test_bad_values_name_the_problem(capsys, argv, needle):
    code, err = _err(capsys, argv)
    assert code == 2
    assert needle in err, err


def test_bad_config_file(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("duration = [oops\n")
    code, err = _err(capsys, ["simulate", "--config", str(bad)])
    assert code == 2 and "invalid TOML" in err
    code, err = _err(capsys, ["simulate", "--config", str(tmp_path / "missing.toml")])
    assert code == 2 and "file not found" in err
    unk = tmp_path / "unk.toml"
    unk.write_text('trajectory = "line"\ndurration = 10\n')
    code, err = _err(capsys, ["simulate", "--config", str(unk)])
    assert code == 2 and "durration" in err


def test_bad_choice_is_rejected_by_argparse(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["simulate", "--plant", "ocean"])
    assert exc.value.code == 2
    assert "ocean" in capsys.readouterr().err


def test_simulate_from_toml_with_flag_override(tmp_path, capsys):
    cfg = tmp_path / "run.toml"
    cfg.write_text('trajectory = "circle"\ncontroller = "pi"\nduration = 200.0\nseed = 4\n'
                   '[gains]\nlookahead = 0.1\n[trajectory_options]\nradius = 0.25\n')
    fig = tmp_path / "out.png"
    npz = tmp_path / "out.npz"
    code = main(["simulate", "--config", str(cfg), "--duration", "8", "--output", str(fig), "--npz", str(npz),
                 "--no-progress"])
    out = capsys.readouterr().out
    assert code == 0, out
    assert "pi / circle / resolved: ok" in out
    assert fig.stat().st_size > 1000 and npz.stat().st_size > 100


def test_reproduce_small_study_writes_everything(tmp_path, capsys):
    cfg = tmp_path / "study.toml"
    cfg.write_text('trajectories = ["circle"]\ncontrollers = ["backstepping", "pi"]\nduration = 6.0\n'
                   'ahead_controllers = ["backstepping_integral"]\nahead_trials = 1\n')
    out = tmp_path / "out"
    code = main(["reproduce", "--config", str(cfg), "--trials", "2", "--out", str(out), "--no-progress"])
    assert code == 0
    names = {p.name for p in out.iterdir()}
    assert {"summary.csv", "summary.md", "trials.csv", "timeseries.npz", "config.json",
            "fig3_circle_trajectories.png", "fig5_circle_error.png", "fig7_circle_ahead_error.png", ".robofish-study"} == names
    md = (out / "summary.md").read_text()
    assert "| circle | backstepping | 2/2 |" in md and "| circle | backstepping_integral | 1/1 |" in md
    assert "circle: backstepping vs pi:" in md


def test_reproduce_bad_config_key(tmp_path, capsys):
    cfg = tmp_path / "study.toml"
    cfg.write_text("n_trails = 3\n")
    code, err = _err(capsys, ["reproduce", "--config", str(cfg), "--out", str(tmp_path / "o")])
    assert code == 2 and "n_trails" in err
    cfg.write_text('controllers = ["lqr"]\n')
    code, err = _err(capsys, ["reproduce", "--config", str(cfg), "--out", str(tmp_path / "o")])
    assert code == 2 and "lqr" in err


@pytest.mark.parametrize("key", ["trajectories", "controllers"])
def test_reproduce_string_where_a_list_is_expected(tmp_path, capsys, key):
    """A TOML string is not split into characters: the error names the key."""
    cfg = tmp_path / "study.toml"
    cfg.write_text(f'{key} = "line"\n')
    code, err = _err(capsys, ["reproduce", "--config", str(cfg), "--out", str(tmp_path / "o")])
    assert code == 2 and f"{key} must be a list" in err, err
    assert not (tmp_path / "o").exists()
