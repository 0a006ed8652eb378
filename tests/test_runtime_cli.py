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
    assert {"summary.csv", "summary.md", "trials.csv", "compute.csv", "timeseries.npz", "config.json",
            "fig3_circle_trajectories.png", "fig5_circle_error.png", "fig7_circle_ahead_error.png",
            "fig9_circle_inputs.png",
            ".robofish-study"} == names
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


# ---- everyday use (issue 14): help, version, presets, quiet/verbose, units, provenance ----------------------

def _actions(parser):
    import argparse

    for a in parser._actions:
        if isinstance(a, argparse._SubParsersAction):
            for name, sp in a.choices.items():
                yield from ((name, b) for b in sp._actions)


def test_every_flag_has_help_with_units_and_defaults():
    import argparse

    from robofish.runtime.cli import _parser

    for cmd, a in _actions(_parser()):
        if isinstance(a, argparse._HelpAction):
            continue
        assert a.help, f"{cmd} {a.option_strings} has no help"
        if a.type in (float,) or a.dest in ("duration", "t_s"):
            assert "(s" in a.help or "(m" in a.help, f"{cmd} {a.option_strings}: no unit in {a.help!r}"
        if (a.option_strings
                and not isinstance(a, (argparse._StoreTrueAction, argparse._CountAction, argparse._AppendAction))
                and a.dest not in ("config", "x0", "pil", "npz", "output")):
            assert "default" in a.help, f"{cmd} {a.option_strings}: no default in {a.help!r}"


def test_help_documents_exit_codes_and_bare_command_prints_help(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--help"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert "exit status:" in out and "130" in out and "\n  2 " in out
    assert main([]) == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: robofish") and "reproduce" in out and "simulate" in out
    with pytest.raises(SystemExit):
        main(["simulate", "--help"])
    assert "exit status:" in capsys.readouterr().out


def test_version_and_python_m(capsys):
    import subprocess
    import sys

    import robofish

    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0 and capsys.readouterr().out.startswith(f"robofish {robofish.__version__} (numpy ")
    p = subprocess.run([sys.executable, "-m", "robofish", "--version"], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0 and p.stdout.startswith("robofish "), p.stderr


def test_simulate_pi_tail_and_units_printed(capsys):
    code = main(["simulate", "--controller", "pi_tail", "--duration", "4", "--trajectory", "circle"])
    out = capsys.readouterr()
    assert code == 0, out.err
    assert out.out.startswith("pi_tail / circle / resolved: ok")
    assert "final error" in out.out and " cm," in out.out and "band)" in out.out
    assert "\r" not in out.err  # not a terminal: no progress bar frames


def test_warning_once_quiet_and_verbose(capsys):
    assert main(["simulate", "--duration", "4"]) == 0  # 6 whole holds of 2/3 s: no rounding note
    err = [ln for ln in capsys.readouterr().err.strip().splitlines() if not ln.startswith("robofish: compiling")]
    assert len(err) == 1 and err[0].startswith("robofish: warning: gain preset 'paper' violates K_2*K_Ze"), err
    assert "sampled_data" in err[0] and "Warning:" not in err[0]
    assert main(["simulate", "--duration", "3", "-q"]) == 0
    assert capsys.readouterr().err == ""
    assert main(["simulate", "--duration", "3", "-v", "--preset", "sampled_data"]) == 0
    err = capsys.readouterr().err
    assert "settings:" in err and "K_1*K_Xe" in err and "K_2*K_Ze" not in err


def test_duration_rounded_up_to_whole_holds_is_said(capsys):
    assert main(["simulate", "--duration", "1e-9", "--preset", "sampled_data"]) == 0
    err = capsys.readouterr().err
    assert "robofish: simulating 0.666667 s: the duration 1e-09 s is rounded up to whole holds of 0.666667 s" in err
    assert main(["simulate", "--duration", "1e-9", "-q"]) == 0
    assert capsys.readouterr().err == ""


def test_usage_errors_are_one_line(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["simulate", "--controller", "nope"])
    err = capsys.readouterr().err.strip().splitlines()
    assert exc.value.code == 2 and len(err) == 1, err
    assert err[0].startswith("robofish simulate: error: argument --controller: invalid choice: 'nope'")
    assert err[0].endswith("(see robofish simulate --help)")


def test_reproduce_says_the_gain_conditions_once(tmp_path, capsys):
    cfg = tmp_path / "study.toml"
    cfg.write_text('trajectories = ["line", "circle"]\ncontrollers = ["backstepping", "backstepping_integral"]\n'
                   'duration = 4.0\nahead_controllers = ["backstepping"]\nahead_trials = 1\n')
    assert main(["reproduce", "--config", str(cfg), "--trials", "2", "--out", str(tmp_path / "o"), "--no-figures"]) == 0
    err = [ln for ln in capsys.readouterr().err.strip().splitlines() if not ln.startswith("robofish: compiling")]
    assert len(err) == 1, err
    assert "'paper' violates K_2*K_Ze" in err[0] and "'sampled_data' violates K_1*K_Xe" in err[0]


def test_bad_figure_extension_refused_before_the_run(capsys, tmp_path):
    code = main(["simulate", "--duration", "3", "--output", str(tmp_path / "x.bmp")])
    out = capsys.readouterr()
    assert code == 2 and ".png" in out.err and out.out == ""  # nothing ran


def test_toml_keys_and_paths_relative_to_the_file(tmp_path, capsys, monkeypatch):
    d = tmp_path / "cfgdir"
    d.mkdir()
    (d / "run.toml").write_text('duration = 3.0\nnpz = "series/run.npz"\nouput = "x.png"\n')
    code = main(["simulate", "--config", str(d / "run.toml")])
    err = capsys.readouterr().err
    assert code == 2 and "'output'" in err and "'npz'" in err and "ouput" in err
    (d / "run.toml").write_text('duration = 3.0\nnpz = "series/run.npz"\n')
    monkeypatch.chdir(tmp_path)
    assert main(["simulate", "--config", "cfgdir/run.toml"]) == 0
    assert (d / "series" / "run.npz").is_file() and not (tmp_path / "series").exists()
    assert "creating folder" in capsys.readouterr().err


def test_npz_and_csv_carry_units_and_labels(tmp_path, capsys):
    import csv
    import json

    import numpy as np

    npz = tmp_path / "run.npz"
    assert main(["simulate", "--duration", "3", "--npz", str(npz)]) == 0
    z = np.load(npz)
    assert list(z["rows/x"]) == ["X", "Y", "psi", "V_cx", "V_cy", "omega_z"] and z["units/x"][2] == "rad"
    assert z["x"].shape[0] == len(z["rows/x"]) and z["ref"].shape[0] == len(z["units/ref"])
    meta = json.loads(str(z["config"]))
    assert (meta["provenance"]["command"].startswith("robofish simulate")
            and meta["scenario"]["controller"] == "backstepping")
    cfg = tmp_path / "study.toml"
    cfg.write_text('trajectories = ["line"]\ncontrollers = ["backstepping", "pi"]\nduration = 4.0\nahead_trials = 0\n')
    out = tmp_path / "o"
    assert main(["reproduce", "--config", str(cfg), "--trials", "1", "--out", str(out), "--no-figures"]) == 0
    for name in ("summary.csv", "trials.csv"):
        header = next(csv.reader((out / name).open()))
        assert "final_error_mean_cm" in header or "final_error_cm" in header, header
        assert any(h.startswith("t_converge_5cm") and h.endswith("_s") for h in header), header
        assert not any(h in ("final_error", "final_error_mean", "t_converge") for h in header)
    rows = list(csv.DictReader((out / "summary.csv").open()))
    md = (out / "summary.md").read_text()
    assert f"{float(rows[0]['final_error_mean_cm']):.3g}" in md  # the CSV and the table agree: both cm
    z = np.load(out / "timeseries.npz")
    assert "units/t_fine" in z.files and "line/pi/0/x" in z.files


def test_config_json_provenance(tmp_path, capsys):
    import json
    import platform

    import robofish

    cfg = tmp_path / "study.toml"
    cfg.write_text('trajectories = ["line"]\ncontrollers = ["backstepping"]\nduration = 3.0\nahead_trials = 0\n')
    out = tmp_path / "o"
    assert main(["reproduce", "--config", str(cfg), "--trials", "1", "--out", str(out), "--no-figures", "-q"]) == 0
    prov = json.loads((out / "config.json").read_text())["provenance"]
    assert prov["robofish"] == robofish.__version__
    assert prov["versions"]["numpy"] and prov["versions"]["casadi"]
    assert prov["command"].startswith("robofish reproduce --config") and prov["platform"] == platform.platform()
    assert prov["backend"]["double"] in ("c", "vm")
    from pathlib import Path

    if (Path(robofish.__file__).resolve().parents[1] / ".git").exists():
        assert len(prov["git"]["commit"]) == 40 and isinstance(prov["git"]["dirty"], bool)


def test_figures_without_matplotlib_say_how_to_get_them(monkeypatch, tmp_path, capsys):
    import sys

    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib -> ImportError
    code = main(["simulate", "--duration", "3", "--output", str(tmp_path / "x.png")])
    err = capsys.readouterr().err
    assert code == 2 and "pip install 'robofish[plot]'" in err
    code = main(["reproduce", "--out", str(tmp_path / "o"), "--trials", "1", "--duration", "3"])
    err = capsys.readouterr().err
    assert code == 2 and "robofish[plot]" in err and "--no-figures" in err
    assert not (tmp_path / "o").exists()
