"""Campaign benchmark (part of `make bench`): runs per minute of paper-length runs, and scaling.

campaign_runs_per_min: a 40-run campaign of 60 s paper runs (the paper's faults, fault[0]'s
effectiveness swept so every run is its own) with 2 local workers, from the command's start to
its end (worker start-up, runs, store, report). The scaling figures fly one 32-run campaign
three ways in the same bench run and give ratios of runs per minute: 2 local workers over 1,
and Dask (a real scheduler and 2 worker processes on this machine) over 2 local workers.
Each figure comes with the 1-minute load average at its end (`*_loadavg_1min`): the machine is
shared, and a campaign's own 2 workers and their autopilots count about 2 of it.
Run alone: `.venv/bin/python -m ftc_hil.bench --only campaign`.

The issue's own yardstick, 1,000 sixty-second runs with 2 local workers, is its own part,
`campaign_long` (`make bench-campaign-long`, a few minutes here), outside `make bench`.
"""
from __future__ import annotations

import contextlib
import io
import json
import os
import tempfile
import time
from pathlib import Path

from ftc_hil import paths
from ftc_hil.campaign.cluster import dask_processes
from ftc_hil.campaign.driver import CampaignOptions, run_campaign

RUNS = 40
# Enough runs that the workers' own start-up (about a second) does not set the ratio: a paper run
# flies in about half a second.
SCALING_RUNS = 32
LONG_RUNS = 1000
TARGET_RUNS_PER_MIN = 100.0


def _campaign_file(folder: Path, name: str, runs: int) -> Path:
    path = folder / f"{name}.toml"
    path.write_text(f"""[campaign]
name = "{name}"
description = "bench: {runs} paper runs"
scenario = {json.dumps(str(paths.SCENARIO_DIR / 'paper.toml'))}
controllers = ["pidftppc"]
worst_runs = 0

[[axis]]
key = "fault[0].effectiveness"
linspace = [0.3, 0.7, {runs}]
""")
    return path


def _runs_per_min(path: Path, out: Path, build_dir: Path, workers: int | None = None,
                  scheduler: str | None = None) -> float:
    t0 = time.perf_counter()
    said = io.StringIO()      # the campaign's own lines stay out of the bench's NAME VALUE UNIT output
    with contextlib.redirect_stdout(said), contextlib.redirect_stderr(said):
        code = run_campaign(CampaignOptions(campaign=path, out_dir=out, workers=workers, scheduler=scheduler,
                                            build_dir=build_dir, progress=False))
    wall_s = time.perf_counter() - t0
    if code != 0:
        raise RuntimeError(f"bench campaign {path.name} exited {code}: {said.getvalue().strip()}")
    n = len(list((out / "results").glob("*.parquet")))
    return n / wall_s * 60.0


def _load_1min() -> float:
    return os.getloadavg()[0]


def run(build_dir: Path) -> list[tuple[str, float, str]]:
    with tempfile.TemporaryDirectory(prefix="ftc_hil_bench_campaign_") as tmp:
        folder = Path(tmp)
        rate = _runs_per_min(_campaign_file(folder, "bench40", RUNS), folder / "c40", build_dir, workers=2)
        rate_load = _load_1min()
        small = _campaign_file(folder, "bench_scaling", SCALING_RUNS)
        one = _runs_per_min(small, folder / "local1", build_dir, workers=1)
        one_load = _load_1min()
        two = _runs_per_min(small, folder / "local2", build_dir, workers=2)
        two_load = _load_1min()
        with dask_processes(2) as address:
            dask2 = _runs_per_min(small, folder / "dask2", build_dir, scheduler=address)
        dask2_load = _load_1min()
    return [
        ("campaign_runs_per_min", rate, "runs/min"),
        ("campaign_runs_per_min_loadavg_1min", rate_load, "1"),
        ("campaign_runs_per_min_target", TARGET_RUNS_PER_MIN, "runs/min"),
        ("campaign_local_1_worker_runs_per_min", one, "runs/min"),
        ("campaign_local_1_worker_loadavg_1min", one_load, "1"),
        ("campaign_local_2_workers_runs_per_min", two, "runs/min"),
        ("campaign_local_2_workers_loadavg_1min", two_load, "1"),
        ("campaign_dask_2_workers_runs_per_min", dask2, "runs/min"),
        ("campaign_dask_2_workers_loadavg_1min", dask2_load, "1"),
        ("campaign_scaling_local_2_vs_1", two / one, "x"),
        ("campaign_scaling_dask_2_vs_local_2", dask2 / two, "x"),
    ]


def run_long(build_dir: Path) -> list[tuple[str, float, str]]:
    """1,000 paper runs with 2 local workers, from the command's start to its end."""
    with tempfile.TemporaryDirectory(prefix="ftc_hil_bench_campaign_long_") as tmp:
        folder = Path(tmp)
        t0 = time.perf_counter()
        rate = _runs_per_min(_campaign_file(folder, "bench1000", LONG_RUNS), folder / "c1000", build_dir, workers=2)
        wall_s = time.perf_counter() - t0
    return [
        ("campaign_1000_runs_wall_s", wall_s, "s"),
        ("campaign_1000_runs_per_min", rate, "runs/min"),
        ("campaign_1000_runs_loadavg_1min", _load_1min(), "1"),
        ("campaign_1000_runs_wall_s_target", 600.0, "s"),
    ]
