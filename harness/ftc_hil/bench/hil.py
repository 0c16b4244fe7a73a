"""HIL benchmark (part of `make bench`): the 60 s paper run in lockstep with the real ftppc_sitl.

Flown both ways: embedded in the harness's process (a campaign's runs; the headline figures) and
spawned as its own process over the Unix socket (`ftc-hil run`'s default; the `_spawned` figures).

Reports the best of a few runs (the machine is shared; the best run is the one least disturbed
by other work) and the median, as `NAME VALUE UNIT`. The loop's wall and CPU times cover exactly
the lockstep loop (plant, link, autopilot, fault injection through MAVSDK): the autopilot's
start-up and parameter set-up are not in its CPU time; set-up, judging and writing the outputs
are reported separately.
Run alone: `.venv/bin/python -m ftc_hil.bench --only hil`.
"""
from __future__ import annotations

import os
import statistics
import subprocess
import tempfile
from pathlib import Path
from typing import Any

from ftc_hil import paths
from ftc_hil.bench.plant import bare_plant_s
from ftc_hil.run import runner
from ftc_hil.scenario.spec import CONTROLLERS, load

REPEATS = 5
TARGET_REAL_TIME_FACTOR = 50.0
TARGET_HIL_VS_BARE = 0.5   # the lockstep loop at half the speed of the bare airframe or better


def run_paper(build_dir: Path, controller: str, out_dir: Path, embedded: bool) -> dict[str, Any]:
    scenario = load(paths.SCENARIO_DIR / "paper.toml", (f'scenario.controller="{controller}"',))
    options = runner.RunOptions(out_dir=out_dir, build_dir=build_dir, progress=False, write_figures=False,
                                embedded=embedded)
    return runner.run(scenario, options).summary


def run_bench(build_dir: Path, embedded: bool) -> list[tuple[str, float, str]]:
    """Each paper run is paired with the bare JSBSim airframe (trimmed, controls held) flying as
    long at the paper's plant rate, timed right before it and right after it: the ratio of the
    pair, against the mean of the two bare times, compares the two under the same load of the
    machine even while that load drifts. The CPU ratio (the harness's CPU time in the loop plus
    the autopilot's in the loop, its start-up and parameter set-up left out, against the bare
    airframe's) hardly depends on that load."""
    paper = load(paths.SCENARIO_DIR / "paper.toml")
    factors, ratios, cpu_ratios, walls, setups, plant_setups, after, steps = [], [], [], [], [], [], [], []
    with tempfile.TemporaryDirectory(prefix="ftc_hil_bench_") as tmp:
        bare_wall_s, bare_cpu_s = bare_plant_s(paper.run.plant_rate_hz, paper.run.duration_s)
        for i in range(REPEATS):
            s = run_paper(build_dir, "pidftppc", Path(tmp) / str(i), embedded)
            next_wall_s, next_cpu_s = bare_plant_s(paper.run.plant_rate_hz, paper.run.duration_s)
            factors.append(float(s["real_time_factor"]))
            ratios.append(0.5 * (bare_wall_s + next_wall_s) / float(s["wall_time_s"]))
            cpu_ratios.append(0.5 * (bare_cpu_s + next_cpu_s)
                              / (float(s["loop_cpu_time_s"]) + float(s["loop_autopilot_cpu_time_s"])))
            bare_wall_s, bare_cpu_s = next_wall_s, next_cpu_s
            walls.append(float(s["wall_time_s"]))
            setups.append(float(s["setup_wall_time_s"]))
            plant_setups.append(float(s["setup_plant_wall_time_s"]))
            after.append(float(s["setup_and_judge_wall_time_s"]) - setups[-1])
            steps.append(int(s["steps"]))
    best = max(range(REPEATS), key=lambda i: factors[i])
    suffix = "" if embedded else "_spawned"
    rows = [
        ("paper_pidftppc_real_time_factor", factors[best], "x"),
        ("paper_pidftppc_real_time_factor_median", statistics.median(factors), "x"),
        ("paper_pidftppc_wall_s", walls[best], "s"),
        ("paper_pidftppc_step_us", walls[best] / steps[best] * 1e6, "us"),
        ("paper_pidftppc_setup_and_judge_wall_s",
         statistics.median(su + af for su, af in zip(setups, after, strict=True)), "s"),
        ("paper_real_time_factor_target", TARGET_REAL_TIME_FACTOR, "x"),
        ("hil_vs_bare_jsbsim", statistics.median(ratios), "1"),
        ("hil_vs_bare_jsbsim_best", max(ratios), "1"),
        ("hil_vs_bare_jsbsim_target", TARGET_HIL_VS_BARE, "1"),
        ("hil_vs_bare_jsbsim_cpu", statistics.median(cpu_ratios), "1"),
        # Per-run cost outside the loop, each on its own (medians): set-up (JSBSim and trim; then
        # spawn ftppc_sitl, connect, MAVSDK discovery, parameters), and judging plus writing outputs.
        ("run_setup_wall_s", statistics.median(setups), "s"),
        ("run_setup_plant_wall_s", statistics.median(plant_setups), "s"),
        ("run_setup_autopilot_wall_s",
         statistics.median(su - pl for su, pl in zip(setups, plant_setups, strict=True)), "s"),
        ("run_judge_and_outputs_wall_s", statistics.median(after), "s"),
    ]
    return [(name + suffix, value, unit) for name, value, unit in rows
            if embedded or not name.endswith("_target")]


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
    rows = run_bench(build_dir, embedded=True) + run_bench(build_dir, embedded=False)
    for controller in CONTROLLERS:
        rows += run_sitl_round_trip(build_dir, controller)
    return rows
