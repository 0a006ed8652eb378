"""Run many trials on Dask ``distributed`` and write one Parquet row per trial, chunk by chunk, resumable.

* Execution: a ``distributed.LocalCluster`` with one single-threaded worker process per core by default
  (nothing to start), or an existing cluster (``scheduler="tcp://HOST:PORT"``): the same code path for both.
  Trials are batched into chunks (one task each) large enough that scheduling costs little
  (``auto_chunk``: about 2 s of work per task); at most a few chunks per worker are in flight.
* Output: a Parquet dataset folder (read it with ``pyarrow.parquet.read_table(folder)``): ``part-NNNNNN.parquet``
  per chunk (the rows of trials [N c, N (c + 1)), written on the client, atomically: temporary file + rename),
  and ``_sweep.json`` (the design, its digest, the trial count and the chunk size). A sweep that is stopped
  (Ctrl-C, killed) resumes where it stopped when run again with the same design and folder: the chunks already
  written are skipped, nothing written is lost or duplicated. Another design in the same folder is refused.
* Rows: every input of the trial (its axes), then the metrics (``METRICS``); ``wall_s`` is the only column that
  differs between two runs of the same sweep.
* Progress: a bar with the trial rate and the time left (tqdm), and a closing line with the measured rate and
  the scheduling overhead share 1 - (summed task compute time) / (workers x wall time).

The trials themselves are built by ``builder(context, inputs) -> Scenario`` (a module-level function, so that
workers import it by name): ``sweep_design.scenario_for`` for ``robofish sweep``, the robustness study's own for
``robofish robustness``. Dask and pyarrow are the ``sweep`` extra (pyproject.toml), imported only here.
"""

from __future__ import annotations

import json
import logging
import math
import os
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from robofish import generated as G

MANIFEST = "_sweep.json"
TARGET_TASK_SECONDS = 2.0
# measured cost of one simulated second (resolved plant, one beat per hold; docs/sweeps.md): the chunk estimate
SECONDS_PER_SIMULATED_SECOND = 3e-4

# metric -> Parquet type ("f" float64, "s" string, "b" bool)
METRICS: dict[str, str] = {
    "status": "s", "ok": "b", "fail_time": "f", "fail_cause": "s", "initial_error": "f", "final_error": "f",
    "rms_error": "f", "max_error": "f", "t_converge": "f", "t_converge2": "f", "conv_rate": "f",
    "last_away": "f", "saturated_share": "f", "wall_s": "f",
}
BAND, BAND2 = 0.05, 0.07  # m: the study's convergence bands
# Dask settings of the sweep's client and LocalCluster (its workers inherit them): the defaults' worker profiler
# (a stack sample every 10 ms), monitors and ticks cost an idle LocalCluster of 2 workers 9.7 % of a core in the
# client and 8.3-8.6 % in each worker; with these 2.0 % and 0.7-1.0 % (measured, docs/sweeps.md). Work stealing
# is off: the tasks are chunks of similar size and at most 3 per worker are in flight. An existing cluster
# keeps its own settings (DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False etc. where it is started).
LOW_OVERHEAD = {
    "distributed.scheduler.work-stealing": False,
    "distributed.worker.profile.enabled": False,
    "distributed.admin.system-monitor.interval": "5s",
    "distributed.admin.tick.interval": "1s",
    "distributed.worker.memory.monitor-interval": "1s",
}


def _need(module: str):
    import importlib

    try:
        return importlib.import_module(module)
    except ImportError:
        raise ValueError(f"robofish sweeps need {module.split('.')[0]} "
                         "(install the extra: pip install 'robofish[sweep]'; in a source checkout: make setup-python)"
                         ) from None


def trial_metrics(res) -> dict:
    """The metrics of one Result (SI units; NaN where undefined, e.g. for a failed run)."""
    m = res.metrics(band=BAND)
    e = res.position_error()
    e0 = float(e[0]) if e.size else float("nan")
    tc = m["t_converge"]
    fe = m["final_error"]
    rate = float("nan")
    if res.ok and math.isfinite(tc) and tc > 0 and fe > 0 and e0 > fe:
        rate = math.log(e0 / fe) / tc
    away = res.t_fine[e >= BAND]
    return {
        "status": res.status, "ok": bool(res.ok),
        "fail_time": float("nan") if res.fail_time is None else float(res.fail_time),
        "fail_cause": res.fail_cause or "", "initial_error": e0, "final_error": fe, "rms_error": m["rms_error"],
        "max_error": m["max_error"], "t_converge": tc,
        "t_converge2": res.metrics(band=BAND2)["t_converge"] if res.ok else float("nan"),
        "conv_rate": rate,
        "last_away": float(away[-1]) if (res.ok and away.size) else (0.0 if res.ok else float("nan")),
        "saturated_share": float(np.mean(res.saturated)) if res.saturated.size else float("nan"),
    }


def run_trial(builder: Callable, context, inputs: dict) -> dict:
    """One trial: its inputs and metrics. Never raises for a failing trial (the cause goes into ``fail_cause``)."""
    t0 = time.perf_counter()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", G.GainConditionWarning)
        try:
            metrics = trial_metrics(builder(context, inputs).run())
        except Exception as exc:  # noqa: BLE001 -- recorded in the row: one bad trial must not stop a sweep
            metrics = {k: (float("nan") if t == "f" else "" if t == "s" else False) for k, t in METRICS.items()}
            metrics.update(status="failed", fail_cause=f"{type(exc).__name__}: {exc}")
    metrics["wall_s"] = time.perf_counter() - t0
    return {**inputs, **metrics}


def run_chunk(builder: Callable, context, items: list[tuple[int, dict]]) -> tuple[list[dict], float]:
    """A task: the rows of the trials ``items`` = [(trial index, inputs)], and the compute time it took (s)."""
    t0 = time.perf_counter()
    rows = [{"trial": i, **run_trial(builder, context, inputs)} for i, inputs in items]
    return rows, time.perf_counter() - t0


def _warm() -> int:
    """Run on every worker before the sweep: load the generated library (built once per source hash)."""
    from . import scenario  # noqa: F401

    G.resolved_beat.clone()
    return os.getpid()


def auto_chunk(n_trials: int, duration: float) -> int:
    """Trials per task: about TARGET_TASK_SECONDS of work, and at least 16 tasks where there are that many trials."""
    est = max(1e-3, float(duration) * SECONDS_PER_SIMULATED_SECOND)
    return max(1, min(int(math.ceil(TARGET_TASK_SECONDS / est)), int(math.ceil(n_trials / 16))))


def _schema(trials: list[dict]):
    """Parquet schema: trial, every input column (type from its values), the metrics."""
    pa = _need("pyarrow")
    cols: dict[str, set] = {}
    for t in trials:
        for k, v in t.items():
            cols.setdefault(k, set()).add(type(v))
    fields = [pa.field("trial", pa.int64())]
    for k, types in cols.items():
        if k in METRICS or k == "trial":
            raise ValueError(f"sweep input {k!r} collides with a result column")
        if types <= {bool}:
            typ = pa.bool_()
        elif types <= {int}:
            typ = pa.int64()
        elif types <= {int, float}:
            typ = pa.float64()
        else:
            typ = pa.string()
        fields.append(pa.field(k, typ))
    fields += [pa.field(k, {"f": pa.float64(), "s": pa.string(), "b": pa.bool_()}[t]) for k, t in METRICS.items()]
    return pa.schema(fields)


def _table(rows: list[dict], schema):
    pa = _need("pyarrow")
    cols = {}
    for f in schema:
        vals = [r.get(f.name) for r in rows]
        if pa.types.is_string(f.type):
            vals = [None if v is None else str(v) for v in vals]
        cols[f.name] = pa.array(vals, type=f.type)
    return pa.table(cols, schema=schema)


def _part(out: Path, c: int) -> Path:
    return out / f"part-{c:06d}.parquet"


def _write_part(out: Path, c: int, rows: list[dict], schema) -> None:
    pq = _need("pyarrow.parquet")
    tmp = out / f".part-{c:06d}.parquet.tmp-{os.getpid()}"
    pq.write_table(_table(sorted(rows, key=lambda r: r["trial"]), schema), tmp)
    os.replace(tmp, _part(out, c))


def prepare_folder(out: Path, manifest: dict) -> set[int]:
    """Create or check the sweep folder; the chunk ids already written (a resumed sweep)."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ValueError(f"sweep output {out} exists and is not a folder")
    man = out / MANIFEST
    if out.exists() and any(out.iterdir()):
        if not man.exists():
            raise ValueError(f"sweep output {out} holds files that are not a robofish sweep; "
                             "choose a new or empty folder")
        old = json.loads(man.read_text())
        if old.get("digest") != manifest["digest"]:
            raise ValueError(f"sweep output {out} holds another sweep (its design differs); choose another folder or "
                             f"delete it")
        manifest["chunk"] = int(old["chunk"])  # resume with the chunking it started with
    out.mkdir(parents=True, exist_ok=True)
    for stale in out.glob(".part-*.tmp-*"):
        stale.unlink(missing_ok=True)
    tmp = out / f".{MANIFEST}.tmp-{os.getpid()}"
    tmp.write_text(json.dumps(manifest, indent=1, default=repr) + "\n")  # key order kept: the design's trial order
    os.replace(tmp, man)
    done = set()
    for p in out.glob("part-*.parquet"):
        stem = p.name[len("part-"):-len(".parquet")]
        if stem.isdigit():
            done.add(int(stem))
    return done


@dataclass
class SweepRun:
    """What a sweep did: trials run now and before, workers, wall time, summed task time, chunk size."""

    out: Path
    n_trials: int
    n_run: int
    n_resumed: int
    workers: int
    wall: float
    compute: float
    chunk: int
    client_cpu: float = 0.0  # CPU time of this (client) process during the run, incl. a LocalCluster's scheduler, s

    @property
    def rate(self) -> float:
        """Trials per second of wall time (this run)."""
        return self.n_run / self.wall if self.wall > 0 else float("nan")

    @property
    def overhead(self) -> float:
        """Share of the workers' time not spent in trials: 1 - compute / (workers x wall)."""
        return 1 - self.compute / (self.workers * self.wall) if self.wall > 0 and self.workers else float("nan")

    def line(self) -> str:
        return (f"{self.n_run} trials in {self.wall:.1f} s ({self.rate:.1f} trials/s) on {self.workers} workers, "
                f"{self.n_resumed} already written, chunk {self.chunk}, "
                f"scheduling overhead {100 * self.overhead:.1f} %")


def client_for(scheduler: str | None, workers: int | None):
    """(Client, cluster or None, worker count): LocalCluster by default, else the scheduler at ``scheduler``."""
    distributed = _need("distributed")
    if scheduler:
        if not isinstance(scheduler, str) or "://" not in scheduler:
            raise ValueError(f"--scheduler expects an address like tcp://HOST:PORT, got {scheduler!r}")
        try:
            client = distributed.Client(scheduler, timeout=30)
        except (OSError, TimeoutError) as exc:
            raise ValueError(f"--scheduler {scheduler}: cannot connect: {exc}") from None
        n = len(client.scheduler_info().get("workers", {}))
        if n == 0:
            client.wait_for_workers(1, timeout=60)
            n = len(client.scheduler_info()["workers"])
        return client, None, n
    n = int(workers or os.cpu_count() or 1)
    if n < 1:
        raise ValueError(f"--workers must be >= 1, got {workers}")
    # CRITICAL: a worker's heartbeat racing the scheduler's shutdown logs a harmless ERROR traceback; a task's
    # exception still reaches the client through its future
    cluster = distributed.LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                                       silence_logs=logging.CRITICAL)
    return distributed.Client(cluster), cluster, n


def run_sweep(builder: Callable, context, trials: list[dict], out: str | os.PathLike, manifest: dict,
              chunk: int | None = None, scheduler: str | None = None, workers: int | None = None,
              progress: bool = True, duration: float = 150.0) -> SweepRun:
    """Run ``trials`` (inputs per trial) into the Parquet folder ``out``; see the module docstring.

    ``manifest`` must hold a ``digest`` identifying the design."""
    out = Path(out).absolute()
    if scheduler is not None and (not isinstance(scheduler, str) or "://" not in scheduler):
        raise ValueError(f"--scheduler expects an address like tcp://HOST:PORT, got {scheduler!r}")
    if workers is not None and workers < 1:
        raise ValueError(f"--workers must be >= 1, got {workers}")
    schema = _schema(trials)
    manifest = {**manifest, "n_trials": len(trials), "chunk": int(chunk or auto_chunk(len(trials), duration)),
                "version": 1}
    if int(manifest["chunk"]) < 1:
        raise ValueError(f"--chunk must be >= 1, got {chunk}")
    done = prepare_folder(out, manifest)
    c = int(manifest["chunk"])
    n_chunks = int(math.ceil(len(trials) / c))
    todo = [k for k in range(n_chunks) if k not in done]
    n_resumed = sum(min(c, len(trials) - k * c) for k in done if k < n_chunks)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(trials), initial=n_resumed, unit="trial", desc="sweep", smoothing=0.05)
    n_workers, wall, compute, cpu, n_run = int(workers or 1), 0.0, 0.0, 0.0, 0
    try:
        if todo:
            _need("distributed")  # first: its defaults must be in dask's config before the set below (undone on exit)
            with _need("dask").config.set(LOW_OVERHEAD):
                n_workers, wall, compute, cpu, n_run = _execute(builder, context, trials, todo, c, out, schema,
                                                                 manifest["digest"], scheduler, workers, bar)
    finally:
        if bar is not None:
            bar.close()
    return SweepRun(out, len(trials), n_run, n_resumed, n_workers, wall, compute, c, cpu)


def _execute(builder, context, trials, todo, c, out, schema, digest, scheduler, workers, bar):
    """Run the chunks ``todo`` on a cluster, writing each part as it arrives; (workers, wall s, summed task
    compute s, client CPU s, trials run). The cluster is closed whatever happens."""
    distributed = _need("distributed")
    client = cluster = None
    compute, n_run = 0.0, 0
    t0, cpu0 = time.perf_counter(), time.process_time()
    try:
        client, cluster, n_workers = client_for(scheduler, workers)
        client.run(_warm)
        t0, cpu0 = time.perf_counter(), time.process_time()
        pending = iter(todo)
        chunk_of: dict[str, int] = {}

        def submit(k: int):
            items = [(i, trials[i]) for i in range(k * c, min(len(trials), (k + 1) * c))]
            fut = client.submit(run_chunk, builder, context, items, pure=False, key=f"chunk-{digest[:12]}-{k}")
            chunk_of[fut.key] = k
            return fut

        ac = distributed.as_completed([submit(k) for k in _take(pending, max(4, 3 * n_workers))])
        for fut in ac:
            rows, secs = fut.result()
            _write_part(out, chunk_of.pop(fut.key), rows, schema)
            compute += secs
            n_run += len(rows)
            if bar is not None:
                bar.update(len(rows))
            nxt = next(pending, None)
            if nxt is not None:
                ac.add(submit(nxt))
            fut.release()
        return n_workers, time.perf_counter() - t0, compute, time.process_time() - cpu0, n_run
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()


def _take(it, n: int) -> list:
    """The next ``n`` items of ``it``."""
    out = []
    for _ in range(n):
        v = next(it, None)
        if v is None:
            break
        out.append(v)
    return out


def read_rows(folder: str | os.PathLike):
    """The sweep's rows as a pyarrow Table, sorted by trial."""
    pq = _need("pyarrow.parquet")
    folder = Path(folder)
    if not folder.is_dir() or not (folder / MANIFEST).exists():
        raise ValueError(f"{folder} is not a robofish sweep folder (no {MANIFEST})")
    parts = sorted(folder.glob("part-*.parquet"))
    if not parts:
        raise ValueError(f"sweep folder {folder} has no rows yet")
    pa = _need("pyarrow")
    table = pa.concat_tables([pq.read_table(p) for p in parts])
    return table.sort_by("trial")


def read_manifest(folder: str | os.PathLike) -> dict:
    return json.loads((Path(folder) / MANIFEST).read_text())
