"""The CLI refuses bad settings and output paths before running (exit 2, one line naming the key), writes a
study as a whole (never two runs mixed), cleans temporaries of killed runs, and exits 130 on Ctrl-C."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from robofish.runtime import experiments
from robofish.runtime.cli import main
from toml_helpers import dumps

pytestmark = pytest.mark.usefixtures("quiet_warnings")

SMALL = {"trajectories": ["line"], "controllers": ["backstepping"], "n_trials": 1, "duration": 2.0, "ahead_trials": 0}


def _reproduce(tmp_path, capsys, cfg: dict, *flags, out=None):
    path = tmp_path / "study.toml"
    path.write_text(dumps(cfg))
    out = out or tmp_path / "out"
    code = main(["reproduce", "--config", str(path), "--out", str(out), "--no-progress", "--no-figures", *flags])
    err = capsys.readouterr().err
    return code, err, out


@pytest.mark.parametrize(
    "change, flags, needle",
    [
        ({"gains": {"backstepping": {"K_Q": 1.0}}}, [], "K_Q"),
        ({"params": {"K_mm": 1.0}}, [], "K_mm"),
        ({"initial": {"laterel": 0.1}}, [], "laterel"),
        ({"trajectories": ["lin"]}, [], "lin"),
        ({"plant": "resolvd"}, [], "resolvd"),
        ({"t_s": 0}, [], "t_s"),
        ({}, ["--seed", "-5"], "seed"),
        ({}, ["--duration", "nan"], "duration"),
        ({}, ["--duration", "inf"], "duration"),
        ({"seed": "1"}, [], "seed"),
        ({"gains": 3}, [], "gains"),
        ({"params": [1, 2]}, [], "params"),
        ({"n_trials": True}, [], "n_trials"),
        ({"gains": {"backstepping": {"K_Xe": "1"}}}, [], "K_Xe"),
        ({"controllers": ["pi"], "gains": {"pi": {"feedforward": "yes"}}}, [], "feedforward"),
        ({"initial": {"lateral": 1e12}}, [], "initial"),
        ({"t_s": 7.0}, [], "t_s"),  # hold 6.67 s > DT_MAX: the controller would reject it at its first step
        # settings that would exhaust memory or time: refused with the estimate
        ({"t_s": 1e-9, "plant": "averaged"}, [], "GiB"),
        ({}, ["--duration", "1e12"], "duration 1e+12 s"),
        ({"params": {"omega_a": 1e7}}, [], "omega_a = 1e+07"),
    ],
)
def test_reproduce_refuses_bad_settings_before_running(tmp_path, capsys, change, flags, needle):
    code, err, out = _reproduce(tmp_path, capsys, {**SMALL, **change}, *flags)
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("robofish reproduce: error: ") and needle in lines[0], err
    assert not out.exists()


def test_reproduce_output_paths_checked_before_running(tmp_path, capsys):
    a_file = tmp_path / "a_file"
    a_file.write_text("x")
    for out, needle in ((a_file, "not a folder"), (a_file / "sub" / "out", "is a file, not a folder"),
                        (Path("/proc/robofish-study"), "cannot write in /proc")):
        code, err, _ = _reproduce(tmp_path, capsys, SMALL, out=out)
        assert code == 2 and needle in err and "Traceback" not in err, err
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("precious")
    code, err, _ = _reproduce(tmp_path, capsys, SMALL, out=foreign)
    assert code == 2 and "not a robofish study" in err
    assert (foreign / "thesis.tex").read_text() == "precious"


@pytest.mark.parametrize(
    "flags, needle",
    [
        (["--output", "{tmp}"], "give a figure file ending in"),
        (["--output", "{tmp}/fig.xyz"], "give a figure file ending in"),
        (["--output", "{tmp}/fig"], "give a figure file ending in"),
        (["--output", "{tmp}/a_file/fig.png"], "is a file, not a folder"),
        (["--output", "{tmp}/d.png"], "is a folder"),
        (["--npz", "{tmp}/a_file/x.npz"], "is a file, not a folder"),
        (["--npz", "/proc/robofish.npz"], "cannot write in /proc"),
    ],
)
def test_simulate_output_paths_checked_before_running(tmp_path, capsys, flags, needle):
    (tmp_path / "a_file").write_text("x")
    (tmp_path / "d.png").mkdir()
    flags = [f.format(tmp=tmp_path) for f in flags]
    code = main(["simulate", "--duration", "2", "--no-progress", "--output", str(tmp_path / "ok.png"), *flags])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and "Traceback" not in err, err
    assert not (tmp_path / "ok.png").exists()  # nothing half-written


def _study(tmp_path, seed: int, duration: float = 2.0):
    cfg = experiments.StudyConfig(trajectories=("line",), controllers=("backstepping",), n_trials=1, seed=seed,
                                  duration=duration, ahead_trials=0)
    return experiments.run_study(cfg, progress=False)


def test_interrupted_write_leaves_the_previous_study_untouched(tmp_path, monkeypatch):
    out = tmp_path / "out"
    experiments.write_outputs(_study(tmp_path, 1), out)
    before = {p.name: p.read_bytes() for p in out.iterdir()}

    def interrupted(study, folder):
        raise KeyboardInterrupt

    monkeypatch.setattr(experiments, "_figures", interrupted)  # after the tables, before the figures
    with pytest.raises(KeyboardInterrupt):
        experiments.write_outputs(_study(tmp_path, 2), out)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert [p.name for p in tmp_path.iterdir()] == ["out"]  # no temporary left


def test_stale_temporaries_of_killed_runs_are_cleaned(tmp_path):
    out = tmp_path / "out"
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    stale = tmp_path / f".out.tmp-{dead.pid}-abc"
    stale.mkdir()
    (stale / ".fig2_line_trajectories.png.x1y2.tmp").write_bytes(b"half a png")
    lost = tmp_path / f".out.old-{dead.pid}-def"  # a complete earlier study, moved away by a killed swap
    lost.mkdir()
    (lost / "summary.md").write_text("earlier study")
    (lost / experiments.STUDY_MARKER).write_text("")
    experiments.clean_stale(out)
    assert not stale.exists() and (out / "summary.md").read_text() == "earlier study"
    live = tmp_path / f".out.tmp-{os.getpid()}-xyz"  # this process: not stale
    live.mkdir()
    experiments.write_outputs(_study(tmp_path, 3), out)
    assert sorted(p.name for p in tmp_path.iterdir()) == [live.name, "out"]
    assert "earlier study" not in (out / "summary.md").read_text()
    from robofish.runtime.atomic import umask

    assert out.stat().st_mode & 0o777 == 0o777 & ~umask()  # a new folder's mode, not mkdtemp's 0o700


def test_ctrl_c_exits_130_with_one_line_and_keeps_the_previous_study(tmp_path):
    out = tmp_path / "out"
    experiments.write_outputs(_study(tmp_path, 1), out)
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    cfg = tmp_path / "long.toml"
    cfg.write_text(dumps({"trajectories": ["line", "circle"], "n_trials": 50, "duration": 150.0, "ahead_trials": 0}))
    env = dict(os.environ, PYTHONWARNINGS="ignore::UserWarning")  # the paper's gains warn (GainConditionWarning)
    p = subprocess.Popen([sys.executable, "-m", "robofish.runtime.cli", "reproduce", "--config", str(cfg),
                          "--out", str(out),
                          "--no-progress"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    time.sleep(3.0)  # import and validation done, trials running
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=60)
    assert p.returncode == 130, (stdout, stderr)
    assert stderr.strip().splitlines() == [f"robofish reproduce: interrupted; {out} left as it was"], stderr
    assert {q.name: q.read_bytes() for q in out.iterdir()} == before
    assert sorted(q.name for q in tmp_path.iterdir()) == ["long.toml", "out"]
