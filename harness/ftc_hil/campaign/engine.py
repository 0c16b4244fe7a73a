"""Where a campaign's runs are flown: warm local worker processes, or a Dask cluster.

Both take RunTasks (submit) and hand back RunOutcomes as runs finish (next_done). A worker that
dies loses only the run it held: its outcome says so (retryable), the engine starts another
worker, and the driver decides on the retry. Local workers keep their Python process (imports,
the MAVLink dialect, the autopilot's parameter table, the judge's shaped references) from run
to run, start as the engine is made (forked from the campaign, so they begin with its imports,
and load the runner while it plans), and each has a CPU of its own for its runs. Each run still
builds its own JSBSim and opens its own autopilot (embedded: it is never open when a worker
forks), so its log is the one the same run alone gives; in a warm worker those cost
milliseconds (`make bench`: run_setup_warm_*). Dask workers on one machine take a CPU each
in the same way.
"""
from __future__ import annotations

import multiprocessing
import multiprocessing.connection
import os
import signal
import sys
import threading
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

from ftc_hil.campaign.task import RunOutcome, RunTask, build_hash, execute, worker_name

CONNECT_TIMEOUT_S = 30.0


class EngineError(Exception):
    """The engine cannot run anything (no scheduler, workers disagree on the build): exit 3."""


class Engine(Protocol):
    def submit(self, task: RunTask) -> None: ...

    def next_done(self) -> RunOutcome: ...

    @property
    def pending(self) -> int: ...

    @property
    def waiting(self) -> int:
        """Runs submitted that no worker has taken yet."""
        ...

    def build_hash(self, build_dir: Path | None) -> str: ...

    def describe(self) -> str: ...

    def close(self) -> None: ...


def default_workers() -> int:
    return max(1, len(os.sched_getaffinity(0)))


def _error_outcome(task: RunTask, why: str) -> RunOutcome:
    return RunOutcome(key=task.key, summary=None, reason=why, retryable=True, worker=worker_name(),
                      attempt=task.attempt)


def _worker_main(conn: multiprocessing.connection.Connection, cpu: int | None,
                 inherited: tuple[multiprocessing.connection.Connection, ...] = ()) -> None:
    """A local worker: runs tasks until told to stop (None) or its parent goes away.

    inherited: the campaign's ends of the workers' pipes, which a forked worker holds copies of
    (closed, so each worker's pipe ends when the campaign closes it)."""
    from ftc_hil.autopilot.process import _die_with_parent

    _die_with_parent()                                # never outlive the campaign
    for other in inherited:
        other.close()
    signal.signal(signal.SIGINT, signal.SIG_IGN)      # Ctrl-C is the campaign's to handle
    # A forked worker starts with the campaign's handlers and streams: a spawned one's instead.
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.signal(signal.SIGALRM, signal.SIG_DFL)
    sys.stdout, sys.stderr = sys.__stdout__, sys.__stderr__
    os.environ.setdefault("MAVLINK20", "1")
    import ftc_hil.run.runner  # noqa: F401  (warm: the imports are paid once per worker)

    while True:
        try:
            task = conn.recv()
        except EOFError:
            return
        if task is None:
            return
        try:
            outcome = execute(task, cpu)
        except Exception as err:  # a harness bug must not take the worker's later runs along
            outcome = _error_outcome(task, f"worker error: {type(err).__name__}: {err}")
        conn.send(outcome)


@dataclass
class _Slot:
    process: Any
    conn: multiprocessing.connection.Connection
    cpu: int | None
    task: RunTask | None = None


def worker_cpus(workers: int) -> list[int | None]:
    """Worker i's CPU: the allowed CPUs in turn while there are at least as many as workers;
    with more workers than CPUs each run's pair is placed on the idlest (None)."""
    allowed = sorted(os.sched_getaffinity(0))
    if workers > len(allowed):
        return [None] * workers
    return [allowed[i] for i in range(workers)]


# Threads a fork copies safely: their library's own fork handlers take and reset every lock they
# use (pyarrow's jemalloc starts its background thread as pyarrow loads).
FORK_SAFE_THREADS = frozenset({"jemalloc_bg_thd"})


def other_threads() -> list[str] | None:
    """Names of this process's threads besides the calling one, native ones included (/proc);
    None where /proc cannot say."""
    me = threading.get_native_id()
    try:
        return [Path(f"/proc/self/task/{tid}/comm").read_text().strip()
                for tid in os.listdir("/proc/self/task") if int(tid) != me]
    except (OSError, ValueError):
        return None


def start_method() -> str:
    """fork while the campaign runs no other thread than fork-safe ones, as when the pool starts:
    the worker begins with the campaign's imports (numpy, pyarrow, the scenario and campaign
    modules), where a spawned one loads them again, some 0.4 s of CPU per worker as the campaign
    starts. spawn once other threads exist (a worker replaced after the progress bar's monitor
    started): a fork copies the locks other threads hold, not the threads that release them."""
    others = other_threads()
    return "fork" if others is not None and set(others) <= FORK_SAFE_THREADS else "spawn"


class LocalEngine:
    """A pool of warm worker processes (default one per core) fed one task at a time."""

    def __init__(self, workers: int) -> None:
        self._n = workers
        self._queue: deque[RunTask] = deque()
        self._done: deque[RunOutcome] = deque()
        self._slots: list[_Slot] = []
        for cpu in worker_cpus(workers):
            self._slots.append(self._start(cpu))

    def _start(self, cpu: int | None) -> _Slot:
        method = start_method()
        ctx = multiprocessing.get_context("fork") if method == "fork" else multiprocessing.get_context("spawn")
        parent, child = ctx.Pipe()
        # What a forked worker must close; a spawned one inherits nothing (and pickles its arguments).
        inherited = (parent, *(s.conn for s in self._slots)) if method == "fork" else ()
        proc = ctx.Process(target=_worker_main, args=(child, cpu, inherited), daemon=True,
                           name="ftc-campaign-worker")
        proc.start()
        child.close()
        return _Slot(proc, parent, cpu)

    @property
    def worker_pids(self) -> list[int]:
        return [s.process.pid for s in self._slots]

    def submit(self, task: RunTask) -> None:
        self._queue.append(task)
        self._dispatch()

    @property
    def pending(self) -> int:
        return len(self._queue) + len(self._done) + sum(s.task is not None for s in self._slots)

    @property
    def waiting(self) -> int:
        return len(self._queue)

    def _dispatch(self) -> None:
        for i, slot in enumerate(self._slots):
            if slot.task is None and self._queue:
                if not slot.process.is_alive():      # died while idle: nothing was lost, start another
                    slot.conn.close()
                    slot = self._slots[i] = self._start(slot.cpu)
                slot.task = self._queue.popleft()
                try:
                    slot.conn.send(slot.task)
                except OSError:                       # it died just now: next_done() sees the sentinel
                    pass

    def _replace(self, slot: _Slot) -> None:
        slot.process.join(5.0)
        code = slot.process.exitcode
        task = slot.task
        assert task is not None
        how = f"signal {-code}" if code is not None and code < 0 else f"status {code}"
        self._done.append(_error_outcome(task, f"worker {slot.process.pid} died ({how})"))
        slot.conn.close()
        self._slots[self._slots.index(slot)] = self._start(slot.cpu)

    def next_done(self) -> RunOutcome:
        while not self._done:
            self._dispatch()
            busy = [s for s in self._slots if s.task is not None]
            if not busy:
                raise EngineError("next_done() with nothing submitted")
            ready = multiprocessing.connection.wait([s.conn for s in busy] + [s.process.sentinel for s in busy])
            for slot in busy:
                if slot.conn in ready or slot.process.sentinel in ready:
                    self._collect(slot)
        return self._done.popleft()

    def _collect(self, slot: _Slot) -> None:
        try:
            if slot.conn.poll():
                self._done.append(slot.conn.recv())
                slot.task = None
                self._dispatch()             # its next run at once, before the driver stores this one
                return
        except (EOFError, OSError):
            pass
        if not slot.process.is_alive():
            self._replace(slot)

    def build_hash(self, build_dir: Path | None) -> str:
        return build_hash(build_dir)

    def describe(self) -> str:
        return f"{self._n} local worker{'s' if self._n != 1 else ''}"

    def close(self) -> None:
        for slot in self._slots:
            if slot.task is None and slot.process.is_alive():
                try:
                    slot.conn.send(None)
                except OSError:
                    pass
        for slot in self._slots:
            if slot.task is not None:
                slot.process.terminate()            # interrupted: its run is lost, nothing else
            slot.process.join(5.0)
            if slot.process.is_alive():
                slot.process.kill()
                slot.process.join(5.0)
            slot.conn.close()
        self._slots = []


# A Dask worker's CPU for its runs (dask_execute), set as the campaign starts (build_hash); None: the idlest.
_dask_cpu: int | None = None


def host_cpus(index: int, on_host: int) -> int | None:
    """The CPU of the index-th of on_host workers on this machine: as worker_cpus gives local ones."""
    cpus = worker_cpus(on_host)
    return cpus[index] if 0 <= index < len(cpus) else None


def _prepare_dask_worker(build_dir: str | None, places: dict[str, tuple[int, int]],
                         dask_worker: Any = None) -> str:
    """On every Dask worker as the campaign starts (Client.run): take this worker's CPU from its
    place among its host's workers (without one, the runs of two workers that start together
    would both take the same idlest CPU and fly at half speed); the worker's ftppc_sitl hash."""
    global _dask_cpu
    index, on_host = places.get(dask_worker.address if dask_worker is not None else "", (-1, 0))
    _dask_cpu = host_cpus(index, on_host)
    return build_hash(Path(build_dir) if build_dir else None)


def dask_execute(task: RunTask) -> RunOutcome:
    """execute() on a Dask worker, on the CPU the campaign gave it."""
    return execute(task, _dask_cpu)


def dask_places(workers: dict[str, dict[str, Any]]) -> dict[str, tuple[int, int]]:
    """address -> (place among the workers on its host, how many there are), from scheduler_info()."""
    hosts: dict[str, list[str]] = {}
    for address, info in workers.items():
        hosts.setdefault(str(info.get("host", address)), []).append(address)
    return {a: (i, len(same)) for same in hosts.values() for i, a in enumerate(sorted(same))}


class DaskEngine:
    """Runs on a Dask cluster (`dask scheduler` plus `dask worker` on each machine)."""

    def __init__(self, address: str) -> None:
        import distributed  # Dask loads only for a Dask campaign (about a second)

        dist: Any = distributed          # untyped: every call goes through Any
        try:
            self._client: Any = dist.Client(address, timeout=f"{CONNECT_TIMEOUT_S:g}s", set_as_default=False)
        except (OSError, TimeoutError) as err:
            raise EngineError(f"cannot reach the Dask scheduler at {address}: {err}") from None
        self._address = address
        self._completed: Any = dist.as_completed(loop=self._client.loop)
        self._tasks: dict[str, tuple[RunTask, Any]] = {}
        self._count = 0
        self._workers = 0                # as the scheduler last said (build_hash asks every worker)

    def submit(self, task: RunTask) -> None:
        self._count += 1
        key = f"ftc-run-{task.key[:16]}-{self._count}"
        fut = self._client.submit(dask_execute, task, pure=False, key=key)
        self._tasks[key] = (task, fut)
        self._completed.add(fut)

    @property
    def pending(self) -> int:
        return len(self._tasks)

    @property
    def waiting(self) -> int:
        return max(0, len(self._tasks) - self._workers)

    def next_done(self) -> RunOutcome:
        if not self._tasks:
            raise EngineError("next_done() with nothing submitted")
        fut = next(self._completed)
        task, _ = self._tasks.pop(fut.key)
        try:
            outcome: RunOutcome = fut.result()
        except Exception as err:  # KilledWorker, a lost connection, a worker without the project
            outcome = _error_outcome(task, f"dask: {type(err).__name__}: {err}".splitlines()[0])
        fut.release()
        return outcome

    def build_hash(self, build_dir: Path | None) -> str:
        """The workers' ftppc_sitl hash; they must all have the same build."""
        try:
            places = dask_places(self._client.scheduler_info().get("workers", {}))
            hashes = self._client.run(_prepare_dask_worker, str(build_dir) if build_dir else None, places)
        except Exception as err:
            raise EngineError(f"dask workers cannot hash their ftppc_sitl: {type(err).__name__}: {err}") from None
        if not hashes:
            raise EngineError(f"the Dask scheduler at {self._address} has no workers")
        if len(set(hashes.values())) != 1:
            raise EngineError(f"dask workers have different ftppc_sitl builds: {sorted(hashes)}")
        self._workers = len(hashes)
        return str(next(iter(hashes.values())))

    def describe(self) -> str:
        n = len(self._client.scheduler_info().get("workers", {}))
        return f"dask at {self._address} ({n} workers)"

    def close(self) -> None:
        if self._tasks:   # interrupted: the runs in flight are dropped, the cluster goes on serving others
            self._client.cancel([fut for _, fut in self._tasks.values()])
        self._client.close()
