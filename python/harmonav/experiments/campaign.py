"""Campaigns of design runs: resumable results file, progress bar, local pool or Dask.

A campaign has two phases. The design phase designs each run's pair and scores it on the
protocol's test references; the navigation phase (when the campaign names environments)
lets each run's pair navigate the simulated environments I and II. Each phase writes a
run's record as soon as it is done (the navigation phase writes the run's record again,
with its navigation results; the last line of a key counts), so ``--resume`` continues
either phase where it stopped.
"""

from __future__ import annotations

import contextlib
import ctypes
import fcntl
import json
import multiprocessing
import multiprocessing.connection
import os
import signal
import socket
import sys
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from .. import ConfigError
from .._files import atomic_open
from .._json import loads as read_json
from .._json import preview, require_int
from ..design.protocol import Configuration, Protocol, configuration, design_pair, evaluate_pair
from .navigation import navigate_environment

__all__ = [
    "Campaign",
    "FolderLock",
    "NavigationTask",
    "ResultsFile",
    "Task",
    "run_campaign",
    "run_navigation_task",
    "record_key",
    "run_task",
]


@dataclass(frozen=True)
class Task:
    """One run: a configuration, a run index and the seed derived from them."""

    configuration: str  #: paper name
    run: int
    seed: int
    protocol: dict  #: Protocol.to_dict()

    @property
    def key(self) -> str:
        return record_key(self.configuration, self.run, self.seed)


def record_key(config: str, run: int, seed: int) -> str:
    """The key of a run's record: configuration, run and seed (a record of another seed is another run)."""
    return f"{configuration(config).slug}/{run}/seed={seed}"


@dataclass(frozen=True)
class NavigationTask:
    """The navigation of one run's designed pair in the environments it has not navigated yet."""

    key: str
    pair_json: str  #: the run's pair (format harmonav.controller_pair)
    environments: tuple[str, ...]


@dataclass
class Campaign:
    """Every configuration x runs; run i of every configuration uses seed base_seed + i, so
    that the runs of different configurations are paired (Wilcoxon, Friedman)."""

    name: str
    configurations: list[Configuration]
    runs: int = 10
    protocol: Protocol = field(default_factory=Protocol)
    base_seed: int = 0
    #: worlds every run's pair navigates after its design (the navigation case study); () for none.
    #: Not part of the descriptor: environments can be added to a finished campaign with --resume.
    environments: tuple[str, ...] = ()

    def __post_init__(self):
        if isinstance(self.runs, bool) or not isinstance(self.runs, int) or not 1 <= self.runs <= 100_000:
            raise ConfigError("runs", f"must be an integer in [1, 100000], got {self.runs!r}")
        if not self.configurations:
            raise ConfigError("configurations", "a campaign needs at least one configuration")
        if isinstance(self.base_seed, bool) or not isinstance(self.base_seed, int):
            raise ConfigError("base_seed", f"must be an integer, got {self.base_seed!r}")
        if not 0 <= self.base_seed <= 2**64 - 1 - self.runs:
            raise ConfigError("base_seed", f"must lie in [0, 2^64 - 1 - runs], got {self.base_seed}")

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
        "pair": d.pair.to_json(indent=-1),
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


def run_navigation_task(task: NavigationTask) -> dict:
    """Navigates the run's pair in each environment of the task (runs in any process).
    Returns {"key", "environments": {world: result}, "navigation_seconds"}."""
    from ..control import ControllerPair

    pair = ControllerPair.from_json(task.pair_json)
    t0 = time.perf_counter()
    envs = {w: navigate_environment(pair, w) for w in task.environments}
    return {"key": task.key, "environments": envs, "navigation_seconds": time.perf_counter() - t0}


class ResultsFile:
    """A campaign's results: JSON lines, the first line describes the campaign.

    Every finished run is appended at once as one complete line (a single write,
    flushed to disk). A last line cut short by a crash has no newline or no valid JSON:
    it is dropped when the file is opened again (the valid part is rewritten atomically),
    so an interrupted campaign loses at most the runs that were in flight. Any other
    line that is not a record of the campaign the header describes (another seed,
    another configuration, not a record at all) is an error naming its line.
    """

    def __init__(self, path: str | os.PathLike):
        self.path = os.fspath(path)

    def load(self) -> tuple[dict | None, dict[str, dict]]:
        """(campaign descriptor, records by key); repairs a torn last line."""
        if not os.path.exists(self.path):
            return None, {}
        try:
            with open(self.path, "rb") as fh:
                raw = fh.read()
        except OSError as exc:
            raise ConfigError("", f"cannot read: {exc.strerror or exc}", source=self.path) from None
        lines = raw.split(b"\n")
        good: list[bytes] = []
        header, records = None, {}
        for i, line in enumerate(lines):
            if not line.strip() or i == len(lines) - 1:
                continue  # blank, or the last line without its newline: cut short by a crash, done again
            number = i + 1
            try:
                obj = read_json(line, source=self.path, allow_nan=True)
            except ConfigError as exc:
                raise ConfigError(f"line {number}", exc.message, source=self.path) from None
            if header is None:
                if not (
                    isinstance(obj, dict) and set(obj) == {"campaign"} and isinstance(obj["campaign"], dict)
                ):
                    raise ConfigError(
                        f"line {number}", "the first line must be the campaign's header", source=self.path
                    )
                header = self._check_header(obj["campaign"], number)
            else:
                key = self._check_record(obj, header, number)
                records[key] = obj
            good.append(line)
        repaired = b"".join(g + b"\n" for g in good)
        if repaired != raw:
            self._write_atomic(repaired)
        return header, records

    def _check_header(self, header: dict, number: int) -> dict:
        """The header, after checking the fields the records are checked against."""
        field = f"line {number}: campaign"
        if "configurations" not in header:
            raise ConfigError(f"{field}.configurations", "missing", source=self.path)
        names = header["configurations"]
        if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
            raise ConfigError(
                f"{field}.configurations",
                f"must be a list of configuration names, got {preview(names)}",
                source=self.path,
            )
        if "base_seed" in header:
            header["base_seed"] = require_int(
                header["base_seed"], f"{field}.base_seed", 0, 2**64 - 1, source=self.path
            )
        return header

    def _check_record(self, obj, header: dict, number: int) -> str:
        """The record's key, after checking it belongs to the campaign of `header`."""
        field = f"line {number}"

        def fail(message: str):
            raise ConfigError(field, message, source=self.path)

        if not isinstance(obj, dict) or "campaign" in obj:
            fail(f"not a run's record ({preview(obj)}); only the first line is a header")
        for name in ("key", "configuration", "run", "seed"):
            if name not in obj:
                fail(f"not a run's record: no '{name}'")
        if not isinstance(obj["configuration"], str) or obj["configuration"] not in header["configurations"]:
            fail(f"configuration {preview(obj['configuration'])} is not one of the campaign's")
        run = require_int(obj["run"], f"{field}: run", 0, 10**9, source=self.path)
        seed = require_int(obj["seed"], f"{field}: seed", 0, 2**64 - 1, source=self.path)
        base = header.get("base_seed")
        if base is not None and seed != base + run:
            fail(f"a record of seed {seed} (run {run}) in a campaign whose run {run} has seed {base + run}")
        key = record_key(obj["configuration"], run, seed)
        if obj["key"] != key:
            fail(f"key {preview(obj['key'])} does not match its configuration, run and seed ({key})")
        return key

    def start(self, descriptor: dict) -> None:
        self._write_atomic((json.dumps({"campaign": descriptor}, sort_keys=True) + "\n").encode())

    def append(self, record: dict) -> None:
        line = (json.dumps(record, sort_keys=True, allow_nan=True) + "\n").encode()
        try:
            fd = os.open(self.path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
            try:
                view = memoryview(line)
                while view:  # a short write (a full disk) leaves a torn line, dropped on the next load
                    view = view[os.write(fd, view) :]
                os.fsync(fd)
            finally:
                os.close(fd)
        except OSError as exc:
            raise OSError(exc.errno, exc.strerror, self.path) from None

    def _write_atomic(self, data: bytes) -> None:
        folder = os.path.dirname(os.path.abspath(self.path))
        try:
            os.makedirs(folder, exist_ok=True)
        except OSError as exc:
            raise OSError(exc.errno, exc.strerror, folder) from None
        with atomic_open(self.path, "wb") as fh:
            fh.write(data)


class FolderLock:
    """An exclusive lock on a campaign's output folder (``.harmonav-campaign.lock`` in it), so
    that a second campaign writing there is refused instead of interleaving its lines. The
    lock file names its holder (process, host, start time, command); the lock itself is the
    kernel's (flock), released when the holder ends, however it ends."""

    NAME = ".harmonav-campaign.lock"

    def __init__(self, folder: str | os.PathLike):
        self.folder = os.path.abspath(os.fspath(folder))
        self.path = os.path.join(self.folder, self.NAME)
        self._fd: int | None = None

    def __enter__(self) -> FolderLock:
        try:
            os.makedirs(self.folder, exist_ok=True)
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
        except OSError as exc:
            raise OSError(exc.errno, exc.strerror, self.path) from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            holder = os.pread(fd, 4096, 0).decode("utf-8", "replace").strip() or "another process"
            os.close(fd)
            raise ConfigError(
                "results",
                f"{self.folder} is in use by another campaign ({holder}); wait for it to end or use another folder",
                source=self.path,
            ) from None
        info = (
            f"pid {os.getpid()} on {socket.gethostname()} since {time.strftime('%Y-%m-%d %H:%M:%S')}: "
            + " ".join(sys.argv)[:200]
        )
        os.ftruncate(fd, 0)
        os.pwrite(fd, (info + "\n").encode(), 0)
        self._fd = fd
        return self

    def __exit__(self, *exc) -> None:
        if self._fd is not None:
            os.ftruncate(self._fd, 0)
            os.close(self._fd)  # releases the lock
            self._fd = None


class Progress:
    """A one-line progress bar on stderr: runs done, runs left, time to go."""

    def __init__(self, total: int, done: int = 0, stream=None, enabled: bool = True, what: str = "runs"):
        self.total, self.done, self.start_done = total, done, done
        self.what = what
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
        return f"[{bar:<{width}}] {self.done}/{self.total} {self.what} done, {left} left, {eta_text} to go"

    def close(self) -> None:
        if self.enabled and self.tty:
            self.stream.write("\n")
            self.stream.flush()


def _worker_init(parent: int) -> None:
    """In each pool worker: end with the parent, and leave Ctrl-C to it (it ends the workers)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG: killed when the parent dies, even by SIGKILL
    except (OSError, AttributeError):  # pragma: no cover - not Linux
        pass
    if os.getppid() != parent:  # the parent died before prctl
        os._exit(1)


def _worker_loop(conn, fn: Callable, parent: int) -> None:
    """A pool worker: runs fn on each task it receives and sends back (ok, result or exception)."""
    _worker_init(parent)
    while True:
        try:
            task = conn.recv()
        except EOFError:
            return
        if task is None:
            return
        try:
            reply = (True, fn(task))
        except Exception as exc:  # sent back to the parent, which raises it
            reply = (False, exc)
        try:
            conn.send(reply)
        except Exception as exc:  # an exception that cannot be pickled: its text at least
            conn.send((False, RuntimeError(f"{type(exc).__name__}: {exc}")))


class _Pool:
    """Worker processes, one pipe each, with no helper thread: stopping it (Ctrl-C, an error)
    kills the workers at once and cannot hang on a half-written result, which
    concurrent.futures' executor can when a worker dies while sending one."""

    def __init__(self, fn: Callable, workers: int):
        ctx = multiprocessing.get_context("fork")
        self.workers = []
        for _ in range(workers):
            ours, theirs = ctx.Pipe()
            proc = ctx.Process(target=_worker_loop, args=(theirs, fn, os.getpid()), daemon=True)
            proc.start()
            theirs.close()
            self.workers.append((proc, ours))

    def map_unordered(self, tasks: list) -> Iterable:
        todo = list(reversed(tasks))
        busy = {}
        for proc, conn in self.workers:
            if todo:
                conn.send(todo.pop())
                busy[conn] = proc
        while busy:
            waited = {proc.sentinel: conn for conn, proc in busy.items()}
            for ready in multiprocessing.connection.wait([*busy, *waited]):
                conn = waited.get(ready, ready)
                if conn not in busy:
                    continue
                try:
                    ok, value = conn.recv()
                except (EOFError, OSError):
                    proc = busy[conn]
                    proc.join(timeout=1.0)
                    raise RuntimeError(
                        f"a campaign worker (pid {proc.pid}) died, exit code {proc.exitcode}"
                    ) from None
                if not ok:
                    raise value
                if todo:
                    conn.send(todo.pop())
                else:
                    del busy[conn]
                yield value

    def close(self, kill: bool) -> None:
        for proc, conn in self.workers:
            if kill:
                with contextlib.suppress(OSError):
                    os.kill(proc.pid, signal.SIGKILL)
            else:
                with contextlib.suppress(OSError):
                    conn.send(None)
        for proc, conn in self.workers:
            proc.join(timeout=None if not kill else 5.0)
            conn.close()


def _local_results(fn: Callable, tasks: list, workers: int) -> Iterable[dict]:
    if workers <= 1:
        for t in tasks:
            yield fn(t)
        return
    pool = _Pool(fn, min(workers, len(tasks)))
    try:
        yield from pool.map_unordered(tasks)
    except BaseException:
        pool.close(kill=True)  # Ctrl-C, an error or a consumer that stopped: the runs in flight are dropped
        raise
    pool.close(kill=False)


def _dask_results(fn: Callable, tasks: list, scheduler) -> Iterable[dict]:
    try:
        from distributed import Client, as_completed
    except ImportError:  # pragma: no cover - dask is a test dependency
        raise ConfigError("scheduler", "Dask is not installed (pip install 'harmonav[dask]')") from None
    client = scheduler if isinstance(scheduler, Client) else Client(scheduler)
    own = client is not scheduler
    try:
        futures = client.map(fn, tasks, pure=False)
        try:
            for fut in as_completed(futures):
                yield fut.result()
        except BaseException:
            client.cancel(futures)
            raise
    finally:
        if own:
            client.close()


def _needs_navigation(record: dict, environments: tuple[str, ...]) -> tuple[str, ...]:
    have = record.get("environments") or {}
    return tuple(w for w in environments if w not in have)


def run_campaign(
    campaign: Campaign,
    results: str | os.PathLike,
    *,
    resume: bool = False,
    workers: int | None = None,
    scheduler=None,
    progress: bool = True,
    on_record: Callable[[dict], None] | None = None,
    timings: dict | None = None,
) -> list[dict]:
    """Runs every task not yet in the results file and returns all records (in task order).

    Phase 1 designs the pairs of the runs not done; phase 2 (when ``campaign.environments``
    is not empty) navigates each run's pair in the environments its record lacks and writes
    the record again with them. ``workers``: local processes (default: one per core);
    ``scheduler``: a Dask scheduler address (``tcp://HOST:PORT``) or a
    ``distributed.Client`` instead of the local pool. Without ``resume`` an existing results
    file is started afresh. ``timings``, if given, receives the wall time of each phase
    (``design_s``, ``navigation_s``) and the runs each did (``designed``, ``navigated``).
    """
    rf = ResultsFile(results)
    with FolderLock(os.path.dirname(os.path.abspath(rf.path))):
        return _run_locked(campaign, rf, resume, workers, scheduler, progress, on_record, timings)


def _run_locked(campaign, rf, resume, workers, scheduler, progress, on_record, timings) -> list[dict]:
    header, done = rf.load() if resume else (None, {})
    if resume and header is not None and header != campaign.descriptor():
        raise ConfigError(
            "resume",
            "the file holds another campaign (different configurations, seed or protocol); "
            "use another results file or drop --resume",
            source=rf.path,
        )
    if header is None:
        rf.start(campaign.descriptor())
        done = {}
    tasks = campaign.tasks()
    envs = tuple(campaign.environments)
    # a record without its pair (an older results file) cannot be navigated: design it again
    todo = [t for t in tasks if t.key not in done or (envs and "pair" not in done[t.key])]
    n_workers = workers if workers is not None else (os.cpu_count() or 1)

    def source(fn, items):
        if scheduler is not None:
            return _dask_results(fn, items, scheduler)
        return _local_results(fn, items, n_workers)

    t0 = time.perf_counter()
    bar = Progress(len(tasks), len(tasks) - len(todo), enabled=progress)
    try:
        for rec in source(run_task, todo) if todo else ():
            rf.append(rec)
            done[rec["key"]] = rec
            if on_record:
                on_record(rec)
            bar.update()
    finally:
        bar.close()
    t1 = time.perf_counter()
    navigated = 0
    if envs:
        nav_todo = [
            NavigationTask(t.key, done[t.key]["pair"], _needs_navigation(done[t.key], envs))
            for t in tasks
            if t.key in done and _needs_navigation(done[t.key], envs)
        ]
        bar = Progress(len(tasks), len(tasks) - len(nav_todo), enabled=progress, what="navigations")
        try:
            for res in source(run_navigation_task, nav_todo) if nav_todo else ():
                rec = dict(done[res["key"]])
                rec["environments"] = {**(rec.get("environments") or {}), **res["environments"]}
                rec["navigation_seconds"] = rec.get("navigation_seconds", 0.0) + res["navigation_seconds"]
                rf.append(rec)
                done[rec["key"]] = rec
                navigated += 1
                if on_record:
                    on_record(rec)
                bar.update()
        finally:
            bar.close()
    if timings is not None:
        timings.update(
            {
                "design_s": t1 - t0,
                "navigation_s": time.perf_counter() - t1,
                "designed": len(todo),
                "navigated": navigated,
            }
        )
    return [done[t.key] for t in tasks if t.key in done]
