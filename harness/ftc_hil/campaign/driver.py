"""`ftc-hil campaign`: plan, fly through an engine, store run by run, re-fly the worst with figures, report.

Exit status: 0 every run was carried out and judged (which passed is the result, in the
report); 2 bad input (one line, nothing run or written); 3 a run could not be carried out
(after one retry), the engine could not start, or the campaign was interrupted. The store
keeps every finished run in all cases, and `--resume` continues from it.
"""
from __future__ import annotations

import importlib
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass, field, replace
from importlib.metadata import version
from pathlib import Path
from typing import Any

from ftc_hil import paths
from ftc_hil.autopilot.process import AutopilotError, find_binary
from ftc_hil.campaign import envelope as env
from ftc_hil.campaign import spec
from ftc_hil.campaign.engine import DaskEngine, Engine, EngineError, LocalEngine, default_workers
from ftc_hil.campaign.plan import ParamTable, PlannedRun, Planner
from ftc_hil.campaign.store import Store, make_row
from ftc_hil.campaign.task import RunOutcome
from ftc_hil.cli_checks import OptionError
from ftc_hil.run.out_dir import OutDirError
from ftc_hil.run.out_dir import check as check_out_dir

EXIT_DONE, EXIT_BAD_INPUT, EXIT_NOT_RUN = 0, 2, 3
MAX_ATTEMPTS = 2                     # a run whose worker died, or whose autopilot did not answer, is tried once more
FIGURE_FILES = ("angles.png", "errors.png", "deflections.png", "summary.json")
WORST_DIR = "worst"
RUNS_DIR = "runs"
REPORT_MODULE = "ftc_hil.campaign.report"


@dataclass(frozen=True)
class CampaignOptions:
    campaign: Path
    out_dir: Path | None = None
    workers: int | None = None
    scheduler: str | None = None
    resume: bool = False
    build_dir: Path | None = None
    progress: bool = True


@dataclass
class Tally:
    done: int = 0
    failed: int = 0
    not_run: int = 0
    resumed: int = 0
    flown: int = 0
    flown_wall_s: float = 0.0


def code_version() -> str:
    """git describe of the checkout the harness runs from, else the package version."""
    try:
        done = subprocess.run(["git", "-C", str(paths.REPO_ROOT), "describe", "--always", "--dirty"],
                              capture_output=True, text=True, timeout=10, check=True)
        return done.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return f"ftc-hil {version('ftc-hil')}"


def _param_table(build_dir: Path | None) -> ParamTable | None:
    """The local autopilot's parameter table, or None when there is no local build (Dask)."""
    try:
        binary = find_binary(build_dir or paths.CPP_BUILD_DIR)
        done = subprocess.run([str(binary), "--list-params=json"], capture_output=True, text=True, timeout=30,
                              check=True)
        return {row["name"]: row for row in json.loads(done.stdout)}
    except (AutopilotError, OSError, subprocess.SubprocessError, ValueError):
        return None


def _engine(options: CampaignOptions) -> Engine:
    if options.scheduler:
        return DaskEngine(options.scheduler)
    return LocalEngine(options.workers or default_workers())


def _check_out_dir(out_dir: Path, resume: bool) -> Path:
    """A new, empty or ftc-hil output directory (run.out_dir's rules), or with --resume a store."""
    try:
        is_store = Store(out_dir).exists()
    except OSError:                  # a name the file system refuses: check() says why
        is_store = False
    if is_store:
        if not resume:
            raise OutDirError(out_dir, "holds a campaign's results: --resume continues it, or choose another --out")
        return out_dir
    return check_out_dir(out_dir)


def _check_build(build_dir: Path | None) -> None:
    try:
        find_binary(build_dir or paths.CPP_BUILD_DIR)
    except AutopilotError as err:
        raise OptionError("--build", build_dir or paths.CPP_BUILD_DIR, str(err)) from None


def _write_dir_atomically(target: Path, files: dict[str, bytes]) -> None:
    """files into target/, whole or not at all (temp folder, then rename)."""
    target.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", dir=target.parent))
    for name, data in files.items():
        (tmp / name).write_bytes(data)
    if target.exists():
        shutil.rmtree(target)
    os.replace(tmp, target)


@dataclass
class _Flight:
    """One campaign in flight: what is submitted, what waits on which key, the progress bar."""
    engine: Engine
    store: Store
    version: str
    out_dir: Path
    stored: dict[str, dict[str, Any]]
    tally: Tally = field(default_factory=Tally)
    in_flight: dict[str, PlannedRun] = field(default_factory=dict)
    waiters: dict[str, list[tuple[env.RaySearch, float]]] = field(default_factory=dict)
    counted: set[str] = field(default_factory=set)     # stored runs already counted as resumed
    bar: Any = None

    def finished_row(self, key: str) -> dict[str, Any] | None:
        row = self.stored.get(key)
        return row if row is not None and row["status"] != "not_run" else None

    def want(self, run: PlannedRun, waiter: tuple[env.RaySearch, float] | None = None) -> dict[str, Any] | None:
        """The stored row for the run, or None after making sure it is (or will be) flown."""
        row = self.finished_row(run.label.key)
        if row is not None:
            return row
        if waiter is not None:
            self.waiters.setdefault(run.label.key, []).append(waiter)
        if run.label.key not in self.in_flight:
            self.in_flight[run.label.key] = run
            self.engine.submit(run.task)
        return None

    def take(self, outcome: RunOutcome) -> dict[str, Any] | None:
        """Store a finished run (or retry it); the row, or None when it was sent again."""
        run = self.in_flight[outcome.key]
        if outcome.summary is None and outcome.retryable and outcome.attempt < MAX_ATTEMPTS:
            self.engine.submit(_retry(run.task))
            return None
        del self.in_flight[outcome.key]
        row = make_row(run.label, outcome, self.version)
        if outcome.files and run.task.files:
            _write_dir_atomically(self.out_dir / RUNS_DIR / outcome.key, outcome.files)
        self.store.write(row)
        self.stored[outcome.key] = row
        self.tally.done += 1
        self.tally.flown += 1
        self.tally.flown_wall_s += outcome.wall_time_s
        self.tally.failed += row["status"] == "failed"
        self.tally.not_run += row["status"] == "not_run"
        return row


def _retry(task: Any) -> Any:
    return replace(task, attempt=task.attempt + 1)


def _ok(row: dict[str, Any]) -> tuple[bool | None, bool | None]:
    if row["status"] == "not_run":
        return None, None
    return bool(row["passed"]), bool(row["survived"])


class _Searches:
    """The envelope searches: each asks for points, and replays stored runs without flying them."""

    def __init__(self, planner: Planner, searches: list[env.RaySearch]) -> None:
        self.planner = planner
        self.all = searches

    def advance(self, flight: _Flight) -> int:
        """Ask every search for its next points until none can be answered from the store;
        returns how many were answered from it."""
        replayed = 0
        progressed = True
        while progressed:
            progressed = False
            for search in self.all:
                for s in sorted(search.wanted()):
                    run = self.planner.envelope_run(search, s)
                    if any(w is search and ws == s for w, ws in flight.waiters.get(run.label.key, [])):
                        continue
                    row = flight.want(run, (search, s))
                    if row is not None:
                        search.record(s, *_ok(row))
                        replayed += run.label.key not in flight.counted   # a run several rays share counts once
                        flight.counted.add(run.label.key)
                        progressed = True
        return replayed

    def deliver(self, flight: _Flight, row: dict[str, Any]) -> None:
        for search, s in flight.waiters.pop(row["key"], []):
            search.record(s, *_ok(row))

    def remaining(self) -> int:
        return sum(s.remaining_bound() for s in self.all)


def _progress(enabled: bool, name: str, initial: int, total: int) -> Any:
    # tqdm loads only here: it imports logging, whose at-fork hooks run in every later fork (see cli._terminate)
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, desc=name, unit="run", disable=not enabled, file=sys.stderr,
                dynamic_ncols=True, smoothing=0.1)


def _load_report_with_the_last_runs(engine: Engine) -> None:
    """Import the report (matplotlib: about 0.4 s of CPU) once every run is with a worker: beside
    the last runs it takes a share of the CPUs (or one a finished worker left idle), after them
    it would add its whole time to the campaign's."""
    if engine.waiting == 0 and REPORT_MODULE not in sys.modules:
        importlib.import_module(REPORT_MODULE)


def _fly(flight: _Flight, grid: list[PlannedRun], searches: _Searches, progress: bool, name: str) -> None:
    for run in grid:
        if flight.want(run) is not None and run.label.key not in flight.counted:
            flight.counted.add(run.label.key)
            flight.tally.resumed += 1
    flight.tally.resumed += searches.advance(flight)
    flight.tally.done = flight.tally.resumed
    flight.bar = _progress(progress, name, flight.tally.resumed,
                           flight.tally.resumed + len(flight.in_flight) + searches.remaining())
    while flight.engine.pending:
        row = flight.take(flight.engine.next_done())
        if row is None:
            continue
        searches.deliver(flight, row)
        replayed = searches.advance(flight)
        flight.tally.resumed += replayed
        flight.tally.done += replayed
        flight.bar.total = max(flight.tally.done + len(flight.in_flight) + searches.remaining(), flight.tally.done)
        flight.bar.set_postfix(failed=flight.tally.failed, not_run=flight.tally.not_run, refresh=False)
        flight.bar.update(1 + replayed)
        _load_report_with_the_last_runs(flight.engine)
    flight.bar.close()


def _worst(rows: list[dict[str, Any]], n: int) -> list[dict[str, Any]]:
    """The n runs that went worst: lost aircraft first, then the largest bound ratio."""
    flown = [r for r in rows if r["status"] != "not_run"]
    flown.sort(key=lambda r: (bool(r["survived"]), -_finite(r["worst_bound_ratio"])))
    return flown[:n]


def _finite(x: float | None) -> float:
    return math.inf if x is None or math.isnan(x) else x


def _fly_worst(flight: _Flight, runs: dict[str, PlannedRun], worst: list[dict[str, Any]]) -> None:
    """Re-fly the worst runs with figures (the same run, so the same result) into worst/<key>/."""
    todo = {}
    for row in worst:
        target = flight.out_dir / WORST_DIR / row["key"]
        if not (target / "summary.json").is_file():
            task = replace(runs[row["key"]].task, files=FIGURE_FILES, figures=True)
            todo[row["key"]] = (task, target)
            flight.engine.submit(task)
    while flight.engine.pending:
        outcome = flight.engine.next_done()
        task, target = todo[outcome.key]
        if outcome.summary is None and outcome.retryable and outcome.attempt < MAX_ATTEMPTS:
            flight.engine.submit(_retry(task))
            continue
        if outcome.summary is not None:
            _write_dir_atomically(target, outcome.files)


def run_campaign(options: CampaignOptions) -> int:
    campaign = spec.load(options.campaign)
    out_dir = options.out_dir or Path("out") / "campaigns" / campaign.name
    out_dir = _check_out_dir(out_dir, options.resume)
    if not options.scheduler:
        _check_build(options.build_dir)
    t0 = time.perf_counter()
    # The engine first: local workers load the runner while this process plans (an engine that
    # is closed again on bad input has flown nothing and written nothing).
    try:
        engine = _engine(options)
    except EngineError as err:
        print(f"ftc-hil: campaign not possible: {err}", file=sys.stderr)
        return EXIT_NOT_RUN
    try:
        params = _param_table(options.build_dir) if not options.scheduler else None
        try:
            bhash = engine.build_hash(options.build_dir)
        except Exception as err:
            print(f"ftc-hil: campaign not possible: {err}", file=sys.stderr)
            return EXIT_NOT_RUN
        planner = Planner(campaign, bhash, params, options.build_dir)
        grid = planner.grid()                      # every run validated before anything flies
        searches = _Searches(planner, env.searches(campaign))
        planner.check_envelopes(searches.all)
        store = Store(out_dir)
        flight = _Flight(engine, store, code_version(), out_dir, store.rows() if options.resume else {})
        print(f"campaign {campaign.name}: {len(grid)} grid runs, {len(searches.all)} envelope rays, "
              f"{engine.describe()}, results in {out_dir}", file=sys.stderr, flush=True)
        try:
            _fly(flight, grid, searches, options.progress, campaign.name)
            runs = {r.label.key: r for r in grid}
            for search in searches.all:
                for s in search.results:
                    run = planner.envelope_run(search, s)
                    runs[run.label.key] = run
            rows = [flight.stored[k] for k in runs if k in flight.stored]
            worst = _worst(rows, campaign.worst_runs)
            _fly_worst(flight, runs, worst)
        except KeyboardInterrupt:
            if flight.bar is not None:
                flight.bar.close()
            print(f"ftc-hil: campaign interrupted: {flight.tally.done} runs stored in {out_dir}; "
                  f"--resume continues", file=sys.stderr, flush=True)
            return EXIT_NOT_RUN
        wall_s = time.perf_counter() - t0
        engine_text = engine.describe()
    finally:
        engine.close()                   # before the report: the workers exit while it is drawn
    from ftc_hil.campaign import report

    html = report.write(report.ReportInput(
        campaign=campaign, planner=planner, rows=rows, searches=searches.all, worst=worst, out_dir=out_dir,
        engine=engine_text, wall_time_s=wall_s, flown=flight.tally.flown, version=flight.version))
    not_run = sum(r["status"] == "not_run" for r in rows)
    passed = sum(r["status"] == "passed" for r in rows)
    print(f"campaign {campaign.name}: {len(rows)} runs ({passed} passed, {len(rows) - passed - not_run} failed, "
          f"{not_run} not carried out; {flight.tally.flown} flown now, {flight.tally.resumed} from the store) "
          f"in {wall_s:.0f} s; report: {html}", flush=True)
    return EXIT_NOT_RUN if not_run else EXIT_DONE
