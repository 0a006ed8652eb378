"""Sweeps on Dask (runtime/sweep_design.py, sweep_engine.py, sweep_report.py): designs, the same rows on a
two-worker LocalCluster, after a killed run and on a scheduler started here as in one process, and the reports.

Small on purpose (16 trials of 60 s): the study-sized runs are `make bench-sweep` and docs/sweeps.md.
"""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
import tomllib
from pathlib import Path

import pytest

pytest.importorskip("distributed")
pytest.importorskip("pyarrow")

from robofish.runtime import sweep_design as sd  # noqa: E402
from robofish.runtime import sweep_engine as se  # noqa: E402
from robofish.runtime.cli import main  # noqa: E402

DESIGN = """
[base]
trajectory = "line"
controller = "backstepping"
duration = 60.0
[grid]
"gains.K_2" = [0.2, 0.45]
"gains.K_Ze" = [0.5, 0.8]
"start.lateral" = [-0.12, 0.12]
"start.heading_deg" = [-120.0, 90.0]
"""
BIN = Path(sys.executable).parent
# the paper's gains violate K_2 K_Ze > 1/4 (erratum 6): building their scenarios warns, as it should
pytestmark = pytest.mark.filterwarnings("ignore::robofish.generated.GainConditionWarning")


def _design(tmp_path: Path) -> tuple[Path, sd.SweepDesign]:
    f = tmp_path / "design.toml"
    f.write_text(DESIGN)
    return f, sd.SweepDesign.from_dict(tomllib.loads(DESIGN))


def _rows(table) -> list[dict]:
    """Rows without the timing column, NaN made comparable."""
    out = []
    for r in table.to_pylist():
        r.pop("wall_s")
        out.append({k: ("nan" if isinstance(v, float) and math.isnan(v) else v) for k, v in r.items()})
    return out


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The rows computed serially in this process (no Dask), and the design."""
    d = sd.SweepDesign.from_dict(tomllib.loads(DESIGN))
    rows, _ = se.run_chunk(sd.scenario_for, d.base, list(enumerate(d.trials())))
    table = se._table(rows, se._schema(d.trials()))
    return _rows(table)


def test_design_grid_random_seeds_and_refusals():
    d = sd.SweepDesign.from_dict({"base": {"seed": 7},
                                  "grid": {"gains.K_2": [0.1, 0.2], "controller": ["pi", "backstepping"]},
                                  "random": {"n": 3, "seed": 1, "start.along": {"uniform": [0.0, 0.5]},
                                             "trajectory": {"choice": ["line", "circle"]}}, "seeds": 2})
    t = d.trials()
    assert len(t) == d.n_trials() == 2 * 2 * 3 * 2
    assert [x["controller"] for x in t[:12]] == ["pi"] * 6 + ["backstepping"] * 6  # last grid key fastest
    assert [x["seed"] for x in t[:4]] == [7, 8, 7, 8] and t == d.trials()  # seeded: the same every time
    assert all(0 <= x["start.along"] <= 0.5 for x in t)
    for bad, match in (({"grid": {"gains.K_2": []}}, "non-empty list"), ({"grid": {"wind": [1]}}, "unknown sweep axis"),
                       ({"random": {"n": 2, "start.tilt": {"uniform": [0, 1]}}}, "start axes"),
                       ({"random": {"n": 2, "gains.K_2": {"normal": [0, 1]}}}, "needs one of"),
                       ({"random": {"n": 0, "gains.K_2": {"uniform": [0, 1]}}}, "positive integer"),
                       ({"seeds": 0}, "seeds must be"), ({"grids": {}}, "unknown sweep key")):
        with pytest.raises(ValueError, match=match):
            sd.SweepDesign.from_dict(bad)
    with pytest.raises(ValueError, match="sweep trial .*unknown backstepping option"):
        sd.SweepDesign.from_dict({"grid": {"gains.K_Q": [1.0]}}).check_scenarios()
    with pytest.raises(ValueError, match="unknown controller 'mpc'"):
        sd.SweepDesign.from_dict({"grid": {"controller": ["mpc"]}}).check_scenarios()


def test_two_worker_localcluster_gives_the_serial_rows(tmp_path, reference):
    _, d = _design(tmp_path)
    out = tmp_path / "rows.parquet"
    run = se.run_sweep(sd.scenario_for, d.base, d.trials(), out, {"digest": d.digest(), "design": d.to_dict()},
                       chunk=3, workers=2, progress=False)
    assert run.workers == 2 and run.n_run == 16 and run.chunk == 3
    assert len(list(out.glob("part-*.parquet"))) == 6
    assert _rows(se.read_rows(out)) == reference
    assert sum(r["status"] == "ok" for r in reference) >= 8  # the sweep has both outcomes to tell apart
    # a finished sweep run again does nothing; another design in the same folder is refused
    again = se.run_sweep(sd.scenario_for, d.base, d.trials(), out, {"digest": d.digest(), "design": d.to_dict()},
                         workers=2, progress=False)
    assert again.n_run == 0 and again.n_resumed == 16
    with pytest.raises(ValueError, match="holds another sweep"):
        se.run_sweep(sd.scenario_for, d.base, d.trials()[:4], out, {"digest": "x" * 64}, workers=1, progress=False)
    # reports: basin (two start axes), gain map with the conditions and a 2 x 2 sampled-data boundary, best gains
    assert main(["sweep", "--report", str(out), "--report-out", str(tmp_path / "rep"), "--sampled-grid", "2"]) == 0
    text = (tmp_path / "rep" / "report.md").read_text()
    assert (tmp_path / "rep" / "basin.png").stat().st_size > 10_000 and (tmp_path / "rep" / "gain_map.png").exists()
    assert "## Best gains" in text and "sampled-data spectral radius on a 2x2 grid" in text
    n_conv = sum(r["status"] == "ok" and r["t_converge"] != "nan" and r["t_converge"] <= 30 for r in reference)
    assert f"{n_conv} converged" in text


def test_resume_after_a_killed_run_gives_the_same_rows(tmp_path, reference):
    f, d = _design(tmp_path)
    out = tmp_path / "killed.parquet"
    proc = subprocess.Popen([str(BIN / "robofish"), "sweep", str(f), "--out", str(out), "--workers", "1",
                             "--chunk", "1", "--no-progress"],
                            start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        deadline = time.time() + 120
        while time.time() < deadline and len(list(out.glob("part-*.parquet"))) < 2:
            time.sleep(0.005)
        os.killpg(proc.pid, signal.SIGKILL)  # the CLI, its LocalCluster nanny and worker: one session
    finally:
        proc.wait(timeout=30)
    done = len(list(out.glob("part-*.parquet")))
    assert 2 <= done < 16, f"the run was to be killed midway, {done} of 16 chunks written"
    run = se.run_sweep(sd.scenario_for, d.base, d.trials(), out, {"digest": d.digest(), "design": d.to_dict()},
                       workers=1, progress=False)
    assert run.n_resumed == done and run.n_run == 16 - done and run.chunk == 1  # the chunking it started with
    assert _rows(se.read_rows(out)) == reference


def test_an_external_scheduler_gives_the_same_rows(tmp_path, reference):
    f, _ = _design(tmp_path)
    sched_file = tmp_path / "scheduler.json"
    procs = [subprocess.Popen([str(BIN / "dask"), "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                               "--scheduler-file", str(sched_file)], start_new_session=True,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        deadline = time.time() + 60
        while not sched_file.exists() and time.time() < deadline:
            time.sleep(0.1)
        address = json.loads(sched_file.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        procs.append(subprocess.Popen([str(BIN / "dask"), "worker", address, "--nworkers", "2", "--nthreads", "1",
                                       "--no-dashboard"], start_new_session=True, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL))
        out = tmp_path / "remote.parquet"
        assert main(["sweep", str(f), "--out", str(out), "--scheduler", address, "--chunk", "4", "--no-progress"]) == 0
        assert _rows(se.read_rows(out)) == reference
    finally:
        for p in reversed(procs):
            os.killpg(p.pid, signal.SIGTERM)
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(timeout=10)


def test_cli_refusals(tmp_path, capsys):
    assert main(["sweep"]) == 2
    assert "give a sweep design" in capsys.readouterr().err
    bad = tmp_path / "bad.toml"
    bad.write_text('[grid]\n"gains.K_2" = [0.1, -1.0]\n')
    assert main(["sweep", str(bad), "--out", str(tmp_path / "x.parquet")]) == 2
    assert "gain" in capsys.readouterr().err and not (tmp_path / "x.parquet").exists()
    assert main(["sweep", "--report", str(tmp_path)]) == 2
    assert "not a robofish sweep folder" in capsys.readouterr().err
    good, _ = _design(tmp_path)
    assert main(["sweep", str(good), "--out", str(tmp_path / "y.parquet"), "--scheduler", "localhost:1"]) == 2
    assert "tcp://HOST:PORT" in capsys.readouterr().err and not (tmp_path / "y.parquet").exists()
