"""One campaign run as a worker receives it (RunTask) and as it comes back (RunOutcome).

execute() is the whole of a worker's job: load the scenario with the run's --set lines and fly
it with the same runner `ftc-hil run` uses, in a private temporary folder whose chosen files
travel back with the outcome. It runs in a warm local worker or in a Dask worker alike.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import socket
import tempfile
import time
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

from ftc_hil import paths
from ftc_hil.autopilot.process import AutopilotError, find_binary
from ftc_hil.scenario.spec import Scenario, ScenarioError, load

LOG_FILE = "log.csv"


@dataclass(frozen=True)
class RunTask:
    key: str                        # the resume key: hash of resolved scenario, controller and build
    scenario: str                   # base scenario file, relative to the repository when inside it
    overrides: tuple[str, ...]      # every --set KEY=VALUE of the run, the controller's last
    build_dir: str | None = None    # None: the worker's own build (build/cpp of its checkout)
    files: tuple[str, ...] = ()     # output files to send back (log.csv, figures, ...)
    figures: bool = False
    attempt: int = 1


@dataclass(frozen=True)
class RunOutcome:
    key: str
    summary: dict[str, Any] | None  # None: the run was not carried out
    reason: str = ""                # why not (one line)
    retryable: bool = False         # the worker died or the autopilot could not be reached
    files: dict[str, bytes] = field(default_factory=dict)
    worker: str = ""
    wall_time_s: float = 0.0
    build_hash: str = ""
    attempt: int = 1


def scenario_ref(path: Path) -> str:
    """path relative to the repository when inside it (so another machine's checkout finds it)."""
    resolved = path.resolve()
    try:
        return str(resolved.relative_to(paths.REPO_ROOT))
    except ValueError:
        return str(resolved)


def resolve_scenario(ref: str) -> Path:
    p = Path(ref)
    return p if p.is_absolute() else paths.REPO_ROOT / p


def file_sha256(path: Path) -> str:
    h = hashlib.sha256()
    with path.open("rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


@lru_cache(maxsize=8)
def _cached_hash(path: str, mtime_ns: int, size: int) -> str:
    return file_sha256(Path(path))


def build_hash(build_dir: Path | None) -> str:
    """sha256 of the ftppc_sitl binary of the build a run uses (the 'build' of the resume key); it
    stands for the embedded library too, which the same build makes from the same sources."""
    binary = find_binary(build_dir or paths.CPP_BUILD_DIR)
    st = binary.stat()
    return _cached_hash(str(binary), st.st_mtime_ns, st.st_size)


def run_key(scenario: Scenario, build: str) -> str:
    """Hash of the resolved scenario (controller included) and the build: equal keys fly equal runs."""
    content = dataclasses.asdict(scenario)
    content.pop("path")
    text = json.dumps({"scenario": content, "build": build}, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def worker_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def execute(task: RunTask, cpu: int | None = None) -> RunOutcome:
    """Fly one run; never raises for a run that could not be carried out (the outcome says why).

    cpu: the CPU the run's lockstep pair starts on (a local worker's own), None for the idlest.
    log.csv and junit.xml are written only when the task sends log.csv back."""
    # the runner (JSBSim, MAVSDK) loads in the worker that flies the run, not in the campaign's driver
    from ftc_hil.run import runner

    t0 = time.perf_counter()
    base: dict[str, Any] = {"key": task.key, "worker": worker_name(), "attempt": task.attempt}
    build = Path(task.build_dir) if task.build_dir else None
    try:
        scenario = load(resolve_scenario(task.scenario), task.overrides)
        bhash = build_hash(build)
        if run_key(scenario, bhash) != task.key:   # another scenario file or another ftppc_sitl on this worker
            return RunOutcome(**base, summary=None, reason="the worker's scenario or ftppc_sitl build differs from "
                                                          "the campaign's (another resume key)")
        with tempfile.TemporaryDirectory(prefix="ftc_campaign_") as tmp:
            out = Path(tmp) / "run"
            # Embedded: the same log.csv as a spawned run, without two context switches a step.
            options = runner.RunOptions(out_dir=out, build_dir=build or paths.CPP_BUILD_DIR, progress=False,
                                        write_figures=task.figures, write_log=LOG_FILE in task.files, cpu=cpu,
                                        embedded=True)
            result = runner.run(scenario, options)
            files = {n: (out / n).read_bytes() for n in task.files if (out / n).is_file()}
    except ScenarioError as err:
        return RunOutcome(**base, summary=None, reason=f"bad input: {err}", wall_time_s=time.perf_counter() - t0)
    except (runner.RunNotPossible, AutopilotError) as err:
        return RunOutcome(**base, summary=None, reason=f"run not possible: {err}", retryable=True,
                          wall_time_s=time.perf_counter() - t0)
    return RunOutcome(**base, summary=result.summary, files=files, wall_time_s=time.perf_counter() - t0,
                      build_hash=bhash)
