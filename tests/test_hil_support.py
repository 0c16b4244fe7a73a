"""Helpers for the harness end-to-end tests: run the real `ftc-hil` command, find its children."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

from ftc_hil import paths

FTC_HIL = Path(sys.executable).with_name("ftc-hil")
# A run that lasts: paper.toml for 100 s (inside what its reference can fly) at 2 kHz exchanges and a
# 10 kHz plant, 8 times the work of the default rates per simulated second.
LONG_RUN = ["--set", "scenario.duration_s=100", "--set", "scenario.controller_rate_hz=2000",
            "--set", "scenario.plant_rate_hz=10000", "--set", "fault=[]"]


def build_dir(cpp_build_dir: Path) -> Path:
    """build/cpp (what `make test` builds); FTC_HIL_TEST_BUILD_DIR points at a dev build instead."""
    return Path(os.environ.get("FTC_HIL_TEST_BUILD_DIR", cpp_build_dir))


@dataclass(frozen=True)
class CliResult:
    code: int
    stdout: str
    stderr: str
    out_dir: Path

    def summary(self) -> dict:
        return json.loads((self.out_dir / "summary.json").read_text())


def ftc_hil(args: list[str], out_dir: Path, build: Path, timeout_s: float = 120.0) -> CliResult:
    cmd = [str(FTC_HIL), *args, "--out", str(out_dir), "--build", str(build), "--no-progress"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s, cwd=paths.REPO_ROOT,
                       env={**os.environ, "MAVLINK20": "1"})
    return CliResult(p.returncode, p.stdout, p.stderr, out_dir)


def children(pid: int) -> list[int]:
    """Direct children of pid, from /proc."""
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(entry))
    return out


def alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            state = f.read().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def command_line(pid: int) -> list[str]:
    """argv of pid ([] if it is gone)."""
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return [a.decode(errors="replace") for a in f.read().split(b"\0") if a]
    except OSError:
        return []


def cpu_ticks(pid: int) -> int:
    """User + system CPU time of pid in clock ticks (0 if it is gone)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
    except OSError:
        return 0
    return int(fields[11]) + int(fields[12])
