"""Set-up benchmark (part of `make bench`): what a run costs before its first step, phase by phase.

The 60 s paper run is set up as a campaign's run is (ftppc_sitl embedded) and flown for one
step, then closed. Phases (runner.PhaseClock): dialect (MAVLink dialect and step frames),
jsbsim_load (FGFDMExec and the airframe XML), trim, commands, links (sockets, MAVSDK),
autopilot_spawn (the embedded ftppc_sitl opened), autopilot_discovery (heartbeat, parameter
list), autopilot_parameters, cpu_pin; then first_step (the first lockstep exchange) and close
(autopilot closed, links closed).

- cold: a fresh Python process, as every `ftc-hil run` (and so every run of an `xargs -P`
  campaign) pays it. run_setup_cold_total_s runs from the process's start to its first step
  answered, interpreter and imports included (run_setup_cold_imports_s: the rest of it).
- warm: the same in a process that has set runs up before, as a campaign's worker does for
  every run after its first; medians of REPEATS.
run_setup_cold_vs_warm is their ratio. The 1-minute load average at the end is given with the
figures (the machine is shared).
Run alone: `.venv/bin/python -m ftc_hil.bench --only setup`.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ftc_hil import paths
from ftc_hil.run import runner
from ftc_hil.scenario.spec import load

REPEATS = 7
TIMEOUT_S = 120.0
PHASES = ("dialect", "jsbsim_load", "trim", "commands", "links", "autopilot_spawn", "autopilot_discovery",
          "autopilot_parameters", "cpu_pin", "first_step", "close")


def set_up_once(build_dir: Path, out_dir: Path) -> tuple[dict[str, float], float]:
    """One paper run set up, flown for one step and closed: (seconds per phase, the system-wide
    monotonic clock when the first step was answered)."""
    scenario = load(paths.SCENARIO_DIR / "paper.toml")
    options = runner.RunOptions(out_dir=out_dir, build_dir=build_dir, progress=False, write_figures=False,
                                embedded=True)   # a campaign run's set-up
    ready = runner.set_up(scenario, options)
    clock = ready.clock
    try:
        frames = ready.step_frames.frames(0, ready.plant.state(), ready.commands[0])
        ready.session.link.exchange(frames)
        first_step_at_s = time.monotonic()
        clock.lap("first_step")
    finally:
        ready.session.close()
    clock.lap("close")
    return dict(clock.phases_s), first_step_at_s


def _cold(build_dir: Path, out_dir: Path) -> tuple[dict[str, float], float]:
    """(phases, wall time from starting the process to its first step answered) of a fresh
    interpreter; CLOCK_MONOTONIC is one clock for every process of the machine."""
    t0 = time.monotonic()
    done = subprocess.run([sys.executable, "-m", "ftc_hil.bench.setup", "--build", str(build_dir),
                           "--out", str(out_dir)], capture_output=True, text=True, timeout=TIMEOUT_S, check=True)
    answer = json.loads(done.stdout)
    return answer["phases_s"], answer["first_step_at_s"] - t0


def _total(phases: dict[str, float]) -> float:
    return sum(v for k, v in phases.items() if k != "close")


def run(build_dir: Path) -> list[tuple[str, float, str]]:
    with tempfile.TemporaryDirectory(prefix="ftc_hil_bench_setup_") as tmp:
        cold, cold_total_s = _cold(build_dir, Path(tmp) / "cold")
        set_up_once(build_dir, Path(tmp) / "warm-up")
        warm_runs = [set_up_once(build_dir, Path(tmp) / f"warm{i}")[0] for i in range(REPEATS)]
    warm = {p: statistics.median(r.get(p, 0.0) for r in warm_runs) for p in PHASES}
    warm_total_s = statistics.median(_total(r) for r in warm_runs)
    rows = [("run_setup_cold_total_s", cold_total_s, "s"),
            ("run_setup_cold_imports_s", cold_total_s - _total(cold), "s")]
    rows += [(f"run_setup_cold_{p}_s", cold.get(p, 0.0), "s") for p in PHASES]
    rows += [("run_setup_warm_total_s", warm_total_s, "s")]
    rows += [(f"run_setup_warm_{p}_s", warm[p], "s") for p in PHASES]
    rows += [("run_setup_cold_vs_warm", cold_total_s / warm_total_s, "x"),
             ("run_setup_loadavg_1min", os.getloadavg()[0], "1")]
    return rows


def main(argv: list[str] | None = None) -> int:
    """The cold probe: one set-up in this fresh process, its phases as JSON on stdout."""
    parser = argparse.ArgumentParser(prog="ftc_hil.bench.setup", description=main.__doc__)
    parser.add_argument("--build", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    args = parser.parse_args(argv)
    phases_s, first_step_at_s = set_up_once(args.build, args.out)
    print(json.dumps({"phases_s": phases_s, "first_step_at_s": first_step_at_s}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
