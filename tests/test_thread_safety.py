"""Thread safety: the validated generated calls and ``Scenario.run`` give, from 8 threads at once, exactly the
results of the sequential calls (docs/contracts.md). Before the fix they shared the module-level ``.fast``
buffers: about 1 % wrong controller_step results, and Scenario runs with wrong errors or a segfault."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

import robofish.generated as G

N_THREADS = 8


def _inputs(n: int, seed: int) -> list[tuple[np.ndarray, ...]]:
    rng = np.random.default_rng(seed)
    out: list[tuple[np.ndarray, ...]] = []
    for _ in range(n):
        x = np.array([rng.normal(0, 0.2), rng.normal(0, 0.2), rng.uniform(-3, 3), rng.normal(0.02, 0.03),
                      rng.normal(0, 0.01), rng.normal(0, 0.2)])
        ref = np.array([0, 0.02, 0, 0, 0, 0, 0, 0, 0.02, 0, 0]) * rng.uniform(0.5, 2)
        out.append((x, rng.normal(0, 0.02, 4), ref, G.DEFAULT_PARAMS, G.DEFAULT_GAINS, G.DEFAULT_CFG))
    return out


def _stack(results) -> np.ndarray:
    return np.array([np.concatenate([r.tail, r.u, r.v, r.lam_next, r.flags]) for r in results])


@pytest.mark.parametrize("precision", ["double", "float32"])
def test_validated_controller_step_from_8_threads_equals_sequential(precision):
    fn = G.controller_step if precision == "double" else G.load("controller_step", precision="float32")
    per_thread = 1250
    chunks = [_inputs(per_thread, seed) for seed in range(N_THREADS)]
    want = [_stack([fn(*a) for a in chunk]) for chunk in chunks]
    with ThreadPoolExecutor(N_THREADS) as ex:
        got = list(ex.map(lambda chunk: _stack([fn(*a) for a in chunk]), chunks))
    for w, g in zip(want, got):
        np.testing.assert_array_equal(g, w)


def test_validated_vm_and_other_functions_from_threads():
    """The CasADi VM backend and a function with a matrix output (the Jacobian) are thread-safe too."""
    vm = G.load("controller_step", backend="vm")
    jac = G.averaged_dynamics_jacobian
    chunks = [_inputs(200, 100 + s) for s in range(N_THREADS)]

    def work(chunk):
        a = _stack([vm(*c) for c in chunk])
        b = np.array([np.concatenate([jac(c[0], c[1][:2], c[3]).A.ravel(),
                                      jac(c[0], c[1][:2], c[3]).B.ravel()]) for c in chunk])
        return a, b

    want = [work(c) for c in chunks]
    with ThreadPoolExecutor(N_THREADS) as ex:
        got = list(ex.map(work, chunks))
    for (wa, wb), (ga, gb) in zip(want, got):
        np.testing.assert_array_equal(ga, wa)
        np.testing.assert_array_equal(gb, wb)


def test_for_thread_gives_each_thread_its_own_clone():
    f = G.tail_inverse
    mine = f.for_thread()
    assert mine is f.for_thread() and mine is not f
    with ThreadPoolExecutor(2) as ex:
        others = list(ex.map(lambda _: id(f.for_thread()), range(2)))
    assert id(mine) not in others


SCENARIO_SCRIPT = textwrap.dedent(
    """
    import warnings
    warnings.simplefilter("ignore")
    from concurrent.futures import ThreadPoolExecutor
    import numpy as np
    from robofish.runtime.scenario import Scenario

    CASES = [dict(trajectory=t, controller=c, plant=pl, duration=60, seed=s)
             for s, (t, c, pl) in enumerate([("line", "backstepping", "resolved"), ("circle", "pi", "resolved"),
                                             ("line", "pi", "averaged"), ("circle", "backstepping", "resolved_tip"),
                                             ("circle", "backstepping_integral", "resolved")] * 4)]

    def run(kw):
        r = Scenario(**kw).run()
        return r.status, np.concatenate([r.x.ravel(), r.tail.ravel(), r.x_fine.ravel(), r.ctrl_state.ravel()])

    seq = [run(kw) for kw in CASES]
    with ThreadPoolExecutor(8) as ex:
        par = list(ex.map(run, CASES))
    bad = [i for i, (a, b) in enumerate(zip(seq, par)) if a[0] != b[0] or not np.array_equal(a[1], b[1])]
    print("runs", len(CASES), "status", sorted({s for s, _ in seq}), "differing", bad)
    raise SystemExit(1 if bad else 0)
    """
)


def test_scenarios_in_8_threads_equal_sequential_runs():
    """20 runs (both backstepping laws, PI, three plants) on 8 threads, in a subprocess: before the fix this
    crashed the interpreter (segfault in the shared buffers)."""
    p = subprocess.run([sys.executable, "-c", SCENARIO_SCRIPT], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout + p.stderr[-2000:]
    assert "differing []" in p.stdout and "status ['ok']" in p.stdout, p.stdout


def test_studies_written_from_two_threads_equal_sequential(tmp_path, quiet_warnings):
    """run_study + write_outputs (tables, NPZ, and in the threads the figures, drawn without pyplot)."""
    from robofish.runtime import experiments

    def study(seed, out, figures):
        cfg = experiments.StudyConfig(trajectories=("line",), controllers=("backstepping", "pi"), n_trials=2,
                                      duration=4.0, seed=seed, ahead_trials=0)
        experiments.write_outputs(experiments.run_study(cfg, progress=False), out, figures=figures)
        return (out / "trials.csv").read_text()

    seq = [study(s, tmp_path / f"seq{s}", False) for s in (1, 2)]
    with ThreadPoolExecutor(2) as ex:
        par = list(ex.map(lambda s: study(s, tmp_path / f"par{s}", True), (1, 2)))
    assert par == seq
    for s in (1, 2):
        for name in experiments.FIG_NAMES["line"][:2]:  # no starts-ahead case here
            assert (tmp_path / f"par{s}" / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
