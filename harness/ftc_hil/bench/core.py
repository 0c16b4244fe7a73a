"""Core benchmark (part of `make bench`): cost of one ControlStack.update per controller.

The C++ program `ftppc_core_bench` (px4_module/bench/core_bench.cpp) records a 60 s
flight once and runs one controller over its first STEPS samples. Instructions per
update come from valgrind callgrind, as the difference between a run over the whole
flight and a run with STEPS = 0, divided by the step count (recording, start-up and exit
cancel, so the figure repeats exactly); nanoseconds per update are the best of several
native passes over the whole recording. The "normal" flight (manoeuvres, then the paper's
faults, pidftppc inside its bounds) gives the per-controller rows; the "stress" flight
(manoeuvres through the faults, pidftppc past its bounds and recovering) gives
`pidftppc_stress_step_instructions`, the dearer path.

Run alone: `.venv/bin/python -m ftc_hil.bench --only core`.
"""
from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

from ftc_hil.scenario.spec import CONTROLLERS

BENCH_PROGRAM = "ftppc_core_bench"
TIMEOUT_S = 600.0


@dataclass(frozen=True)
class BenchConfig:
    short_steps: int = 0        # the brief's "subtract a run with N = 0"
    long_steps: int = 15000     # the whole 60 s flight
    time_repeats: int = 25      # best of: the machine is shared, the minimum is the stable figure
    node_variants: tuple[int, ...] = (9, 49)  # pidftppc cost at other network sizes (default 25)


class BenchError(RuntimeError):
    """The bench could not be carried out (program or valgrind missing, run failed)."""


def _program(build_dir: Path) -> Path:
    exe = Path(build_dir) / BENCH_PROGRAM
    if not exe.is_file():
        raise BenchError(f"{exe}: not built (run `make cpp`)")
    return exe


def _run(cmd: list[str]) -> str:
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S, check=False)
    except subprocess.TimeoutExpired as exc:
        raise BenchError(f"{' '.join(cmd)}: no answer within {TIMEOUT_S:.0f} s") from exc
    if proc.returncode != 0:
        raise BenchError(f"{' '.join(cmd)}: exit {proc.returncode}: {proc.stderr.strip()[-300:]}")
    return proc.stdout


def _callgrind_total(exe: Path, controller: str, steps: int, work_dir: Path, extra: tuple[str, ...] = ()) -> int:
    out_file = work_dir / f"callgrind.{controller}.{steps}.{'_'.join(extra)}.out"
    _run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out_file}", str(exe), controller, str(steps), *extra])
    match = re.search(r"^summary:\s+(\d+)", out_file.read_text(), re.MULTILINE)
    if match is None:
        raise BenchError(f"{out_file}: no 'summary:' line")
    return int(match.group(1))


def instructions_per_update(exe: Path, controller: str, cfg: BenchConfig, work_dir: Path,
                            extra: tuple[str, ...] = ()) -> float:
    short = _callgrind_total(exe, controller, cfg.short_steps, work_dir, extra)
    long = _callgrind_total(exe, controller, cfg.long_steps, work_dir, extra)
    return (long - short) / (cfg.long_steps - cfg.short_steps)


def ns_per_update(exe: Path, controller: str, cfg: BenchConfig) -> float:
    stdout = _run([str(exe), controller, "0", "--time", str(cfg.time_repeats)])
    match = re.search(r"^ns_per_update\s+([0-9.]+)", stdout, re.MULTILINE)
    if match is None:
        raise BenchError(f"{exe}: no 'ns_per_update' line in its output")
    return float(match.group(1))


def run(build_dir: Path, cfg: BenchConfig = BenchConfig()) -> list[tuple[str, float, str]]:
    exe = _program(build_dir)
    if shutil.which("valgrind") is None:
        raise BenchError("valgrind not found (make deps installs it)")
    rows: list[tuple[str, float, str]] = []
    with tempfile.TemporaryDirectory(prefix="ftppc_bench_core_") as tmp:
        for controller in CONTROLLERS:
            rows.append((f"{controller}_step_instructions",
                         round(instructions_per_update(exe, controller, cfg, Path(tmp))), "instr"))
            rows.append((f"{controller}_step_ns", ns_per_update(exe, controller, cfg), "ns"))
        for nodes in cfg.node_variants:
            per_step = instructions_per_update(exe, "pidftppc", cfg, Path(tmp), ("--nodes", str(nodes)))
            rows.append((f"pidftppc_n{nodes}_step_instructions", round(per_step), "instr"))
        stress = instructions_per_update(exe, "pidftppc", cfg, Path(tmp), ("--flight", "stress"))
        rows.append(("pidftppc_stress_step_instructions", round(stress), "instr"))
    return rows
