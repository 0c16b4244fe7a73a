"""HIL benchmark (part of `make bench`): the 60 s paper run in lockstep with the real ftppc_sitl.

Reports the best of a few runs (the machine is shared; the best run is the one least disturbed
by other work) and the median, as `NAME VALUE UNIT`. The loop's wall time covers exactly the
lockstep loop (plant, link, autopilot, fault injection through MAVSDK); set-up, judging and
writing the outputs are reported separately.
Run alone: `.venv/bin/python -m ftc_hil.bench --only hil`.
"""
from __future__ import annotations

import os
import statistics
import subprocess
import tempfile
from pathlib import Path

from ftc_hil import paths
from ftc_hil.run import runner
from ftc_hil.scenario.spec import CONTROLLERS, load

REPEATS = 3
TARGET_REAL_TIME_FACTOR = 50.0


def run_paper(build_dir: Path, controller: str, out_dir: Path) -> dict:
    scenario = load(paths.SCENARIO_DIR / "paper.toml", (f'scenario.controller="{controller}"',))
    options = runner.RunOptions(out_dir=out_dir, build_dir=build_dir, progress=False, write_figures=False)
    return runner.run(scenario, options).summary


def run_bench(build_dir: Path) -> list[tuple[str, float, str]]:
    factors, walls, setups, steps = [], [], [], []
    with tempfile.TemporaryDirectory(prefix="ftc_hil_bench_") as tmp:
        for i in range(REPEATS):
            s = run_paper(build_dir, "pidftppc", Path(tmp) / str(i))
            factors.append(float(s["real_time_factor"]))
            walls.append(float(s["wall_time_s"]))
            setups.append(float(s["setup_and_judge_wall_time_s"]))
            steps.append(int(s["steps"]))
    best = max(range(REPEATS), key=lambda i: factors[i])
    return [
        ("paper_pidftppc_real_time_factor", factors[best], "x"),
        ("paper_pidftppc_real_time_factor_median", statistics.median(factors), "x"),
        ("paper_pidftppc_wall_s", walls[best], "s"),
        ("paper_pidftppc_step_us", walls[best] / steps[best] * 1e6, "us"),
        ("paper_pidftppc_setup_and_judge_wall_s", statistics.median(setups), "s"),
        ("paper_real_time_factor_target", TARGET_REAL_TIME_FACTOR, "x"),
    ]


def run_sitl_round_trip(build_dir: Path, controller: str) -> list[tuple[str, float, str]]:
    """ftppc_sitl's own lockstep cost, measured by the C client ftppc_sitl_bench (no Python in the loop).

    Client and autopilot share one CPU, as the harness places them: in this VM a wake-up across
    CPUs costs tens of microseconds and would dominate the figure.
    """
    one_cpu = {min(os.sched_getaffinity(0))}
    done = subprocess.run([str(build_dir / "ftppc_sitl_bench"), "--controller", controller],
                          capture_output=True, text=True, timeout=120, check=True,
                          preexec_fn=lambda: os.sched_setaffinity(0, one_cpu))
    rows = []
    for line in done.stdout.splitlines():
        name, value, unit = line.split()
        rows.append((name, float(value), unit))
    return rows


def run(build_dir: Path) -> list[tuple[str, float, str]]:
    """The bench.py entry point."""
    rows = run_bench(build_dir)
    for controller in CONTROLLERS:
        rows += run_sitl_round_trip(build_dir, controller)
    return rows
