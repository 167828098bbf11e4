"""Campaigns of design runs: resumable results file, progress bar, local pool or Dask."""

from __future__ import annotations

import json
import os
import sys
import time
from collections.abc import Callable, Iterable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field

from .. import ConfigError
from ..design.protocol import Configuration, Protocol, configuration, design_pair, evaluate_pair

__all__ = ["Campaign", "ResultsFile", "Task", "run_campaign", "run_task"]


@dataclass(frozen=True)
class Task:
    """One run: a configuration, a run index and the seed derived from them."""

    configuration: str  #: paper name
    run: int
    seed: int
    protocol: dict  #: Protocol.to_dict()

    @property
    def key(self) -> str:
        return f"{configuration(self.configuration).slug}/{self.run}"


@dataclass
class Campaign:
    """Every configuration x runs; run i of every configuration uses seed base_seed + i, so
    that the runs of different configurations are paired (Wilcoxon, Friedman)."""

    name: str
    configurations: list[Configuration]
    runs: int = 10
    protocol: Protocol = field(default_factory=Protocol)
    base_seed: int = 0

    def __post_init__(self):
        if self.runs < 1:
            raise ConfigError(f"runs: must be >= 1, got {self.runs}")
        if not self.configurations:
            raise ConfigError("configurations: a campaign needs at least one configuration")

    def tasks(self) -> list[Task]:
        p = self.protocol.to_dict()
        return [Task(c.name, i, self.base_seed + i, p) for i in range(self.runs) for c in self.configurations]

    def descriptor(self) -> dict:
        return {
            "name": self.name,
            "configurations": [c.name for c in self.configurations],
            "base_seed": self.base_seed,
            "protocol": self.protocol.to_dict(),
        }


def run_task(task: Task) -> dict:
    """Designs the pair of one run and scores it on the test references (runs in any process)."""
    protocol = Protocol.from_dict(task.protocol)
    config = configuration(task.configuration)
    d = design_pair(config, protocol, seed=task.seed)
    ev = evaluate_pair(d.pair, protocol.test_paths(), protocol.dt)
    hx, hy = d.x.optimization.history, d.y.optimization.history
    return {
        "key": task.key,
        "configuration": config.name,
        "run": task.run,
        "seed": task.seed,
        "test_iae": ev["iae"],
        "test_per_path": ev["per_path"],
        "test_iae_x": ev["iae_x"],
        "test_iae_y": ev["iae_y"],
        "training_cost_x": d.x.cost,
        "training_cost_y": d.y.cost,
        "mf_counts_x": list(d.x.mf_counts),
        "mf_counts_y": list(d.y.mf_counts),
        "adaptation_x": d.x.adaptation_enabled,
        "adaptation_y": d.y.adaptation_enabled,
        "evaluations": int(d.x.optimization.evaluations + d.y.optimization.evaluations),
        "simulations": int(d.x.simulations + d.y.simulations),
        "seconds": d.seconds,
        "history_evaluations": [int(v) for v in (hx["evaluations"] + hy["evaluations"])],
        "history_best_x": [float(v) for v in hx["best"]],
        "history_best_y": [float(v) for v in hy["best"]],
    }


class ResultsFile:
    """A campaign's results: JSON lines, the first line describes the campaign.

    Every finished run is appended at once as one complete line (a single write,
    flushed to disk). A line cut short by a crash has no newline or no valid JSON: it
    is dropped when the file is opened again (the valid part is rewritten atomically),
    so an interrupted campaign loses at most the runs that were in flight.
    """

    def __init__(self, path: str | os.PathLike):
        self.path = os.fspath(path)

    def load(self) -> tuple[dict | None, dict[str, dict]]:
        """(campaign descriptor, records by key); repairs a torn last line."""
        if not os.path.exists(self.path):
            return None, {}
        with open(self.path, "rb") as fh:
            raw = fh.read()
        lines = raw.split(b"\n")
        good: list[bytes] = []
        header, records = None, {}
        for i, line in enumerate(lines):
            if not line.strip():
                continue
            complete = i < len(lines) - 1  # followed by a newline
            try:
                obj = json.loads(line) if complete else None
            except json.JSONDecodeError:
                obj = None
            if obj is None:
                continue  # torn or corrupt: the run is done again
            good.append(line)
            if "campaign" in obj:
                header = obj["campaign"]
            else:
                records[obj["key"]] = obj
        repaired = b"".join(g + b"\n" for g in good)
        if repaired != raw:
            self._write_atomic(repaired)
        return header, records

    def start(self, descriptor: dict) -> None:
        self._write_atomic((json.dumps({"campaign": descriptor}, sort_keys=True) + "\n").encode())

    def append(self, record: dict) -> None:
        line = (json.dumps(record, sort_keys=True, allow_nan=True) + "\n").encode()
        fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            os.write(fd, line)
            os.fsync(fd)
        finally:
            os.close(fd)

    def _write_atomic(self, data: bytes) -> None:
        folder = os.path.dirname(os.path.abspath(self.path))
        os.makedirs(folder, exist_ok=True)
        tmp = f"{self.path}.tmp{os.getpid()}"
        with open(tmp, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, self.path)


class Progress:
    """A one-line progress bar on stderr: runs done, runs left, time to go."""

    def __init__(self, total: int, done: int = 0, stream=None, enabled: bool = True):
        self.total, self.done, self.start_done = total, done, done
        self.stream = stream or sys.stderr
        self.enabled = enabled
        self.t0 = time.perf_counter()
        self.last = 0.0
        self.tty = hasattr(self.stream, "isatty") and self.stream.isatty()

    def update(self, n: int = 1) -> None:
        self.done += n
        now = time.perf_counter()
        if self.enabled and (self.tty or now - self.last >= 2.0 or self.done == self.total):
            self.last = now
            self.stream.write(("\r" if self.tty else "") + self.line() + ("" if self.tty else "\n"))
            self.stream.flush()

    def line(self) -> str:
        width = 30
        frac = self.done / self.total if self.total else 1.0
        bar = "#" * int(round(frac * width))
        elapsed = time.perf_counter() - self.t0
        finished = self.done - self.start_done
        left = self.total - self.done
        eta = elapsed / finished * left if finished else float("nan")
        eta_text = "--" if eta != eta else f"{eta:.0f} s"
        return f"[{bar:<{width}}] {self.done}/{self.total} runs done, {left} left, {eta_text} to go"

    def close(self) -> None:
        if self.enabled and self.tty:
            self.stream.write("\n")
            self.stream.flush()


def _local_results(tasks: list[Task], workers: int) -> Iterable[dict]:
    if workers <= 1:
        for t in tasks:
            yield run_task(t)
        return
    with ProcessPoolExecutor(max_workers=workers) as pool:
        pending = {pool.submit(run_task, t) for t in tasks}
        try:
            while pending:
                done, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in done:
                    yield fut.result()
        except BaseException:
            for fut in pending:
                fut.cancel()
            raise


def _dask_results(tasks: list[Task], scheduler) -> Iterable[dict]:
    try:
        from distributed import Client, as_completed
    except ImportError:  # pragma: no cover - dask is a test dependency
        raise ConfigError("scheduler: Dask is not installed (pip install 'harmonav[dask]')") from None
    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    own = client is not scheduler
    try:
        futures = client.map(run_task, tasks, pure=False)
        try:
            for fut in as_completed(futures):
                yield fut.result()
        except BaseException:
            client.cancel(futures)
            raise
    finally:
        if own:
            client.close()


def run_campaign(
    campaign: Campaign,
    results: str | os.PathLike,
    *,
    resume: bool = False,
    workers: int | None = None,
    scheduler=None,
    progress: bool = True,
    on_record: Callable[[dict], None] | None = None,
) -> list[dict]:
    """Runs every task not yet in the results file and returns all records (in task order).

    ``workers``: local processes (default: one per core); ``scheduler``: a Dask scheduler
    address (``tcp://HOST:PORT``) or a ``distributed.Client`` instead of the local pool.
    Without ``resume`` an existing results file is started afresh.
    """
    rf = ResultsFile(results)
    header, done = rf.load() if resume else (None, {})
    if resume and header is not None and header != campaign.descriptor():
        raise ConfigError(
            f"{rf.path}: holds another campaign (different configurations, seed or protocol); "
            "use another results file or drop --resume"
        )
    if header is None:
        rf.start(campaign.descriptor())
        done = {}
    tasks = campaign.tasks()
    todo = [t for t in tasks if t.key not in done]
    bar = Progress(len(tasks), len(tasks) - len(todo), enabled=progress)
    try:
        source = (
            _dask_results(todo, scheduler)
            if scheduler is not None
            else _local_results(todo, workers if workers is not None else (os.cpu_count() or 1))
        )
        for rec in source:
            rf.append(rec)
            done[rec["key"]] = rec
            if on_record:
                on_record(rec)
            bar.update()
    finally:
        bar.close()
    return [done[t.key] for t in tasks if t.key in done]
