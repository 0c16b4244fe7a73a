"""A Dask cluster on this machine as separate processes (`dask scheduler`, `dask worker`), for the
benchmark and the tests: the same commands scenarios/campaigns/README.md gives for several
machines, with every address on the loopback."""
from __future__ import annotations

import contextlib
import socket
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

DASK = Path(sys.executable).with_name("dask")
START_TIMEOUT_S = 180.0


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _stop(procs: list[subprocess.Popen[bytes]]) -> None:
    for p in procs:
        if p.poll() is None:
            p.terminate()
    for p in procs:
        try:
            p.wait(30)
        except subprocess.TimeoutExpired:
            p.kill()
            p.wait(10)


@contextlib.contextmanager
def dask_processes(workers: int, log: IO[bytes] | int = subprocess.DEVNULL) -> Iterator[str]:
    """A scheduler and `workers` single-thread workers; yields the scheduler's address."""
    import distributed  # Dask loads only for a Dask campaign (about a second)

    dist: Any = distributed

    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    scheduler = subprocess.Popen([str(DASK), "scheduler", "--host", "127.0.0.1", "--port", str(port),
                                  "--no-dashboard"], stdout=log, stderr=log)
    procs: list[subprocess.Popen[bytes]] = []
    try:
        procs = [subprocess.Popen([str(DASK), "worker", address, "--nthreads", "1", "--nworkers", "1",
                                   "--host", "127.0.0.1", "--no-dashboard"], stdout=log, stderr=log)
                 for _ in range(workers)]
        with dist.Client(address, timeout=f"{START_TIMEOUT_S:g}s") as client:
            client.wait_for_workers(workers, timeout=START_TIMEOUT_S)
        yield address
    finally:
        _stop(procs)
        _stop([scheduler])
