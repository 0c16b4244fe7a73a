"""ftppc_sitl embedded in the harness (`--embedded`, the campaigns' engine) against the spawned binary.

The same autopilot code on both sides of the same MAVLink frames: a run gives the same log.csv
and verdict either way, faults injected by MAVSDK over the embedded autopilot's real UDP link.
"""
from __future__ import annotations

from pathlib import Path

import pytest
from test_hil_support import build_dir, ftc_hil

from ftc_hil import paths

PAPER = str(paths.SCENARIO_DIR / "paper.toml")
# 20 s with two faults (aileron at 5 s, rudder stuck at 12 s): every fault path, a short run.
SHORT = ["--set", "scenario.duration_s=20",
         "--set", 'fault=[{time_s = 5.0, surface = "aileron", type = "wrong", effectiveness = 0.5, bias_deg = 2.0},'
                  ' {time_s = 12.0, surface = "rudder", type = "stuck"}]']


@pytest.fixture(scope="module")
def build(cpp_build_dir: Path) -> Path:
    return build_dir(cpp_build_dir)


@pytest.mark.parametrize("controller", ["pidftppc", "bsc"])
def test_an_embedded_run_logs_what_a_spawned_run_does(build: Path, tmp_path: Path, controller: str) -> None:
    args = ["run", PAPER, "--controller", controller, "--no-figures", *SHORT]
    spawned = ftc_hil(args, tmp_path / "spawned", build)
    embedded = ftc_hil([*args, "--embedded"], tmp_path / "embedded", build)
    assert spawned.code in (0, 1), spawned.stderr
    assert embedded.code == spawned.code, embedded.stderr
    assert (tmp_path / "embedded" / "log.csv").read_bytes() == (tmp_path / "spawned" / "log.csv").read_bytes()
    s_sp, s_em = spawned.summary(), embedded.summary()
    assert s_em["autopilot_embedded"] is True and s_sp["autopilot_embedded"] is False
    assert s_em["passed"] == s_sp["passed"]


def test_a_flight_that_crashes_ends_embedded_where_it_ends_spawned(build: Path, tmp_path: Path) -> None:
    """The compiled loop's own end: a descent from 12 m meets the ground mid-window, after a fault."""
    args = ["run", PAPER, "--no-figures", "--set", "initial.altitude_m=12", "--set", "initial.gamma_deg=-6",
            "--set", "scenario.duration_s=20", "--set", 'fault=[{time_s = 1.0, surface = "aileron", type = "stuck"}]']
    spawned = ftc_hil(args, tmp_path / "spawned", build)
    embedded = ftc_hil([*args, "--embedded"], tmp_path / "embedded", build)
    assert spawned.code == embedded.code == 1, embedded.stderr
    assert (tmp_path / "embedded" / "log.csv").read_bytes() == (tmp_path / "spawned" / "log.csv").read_bytes()
    s_sp, s_em = spawned.summary(), embedded.summary()
    assert s_em["end_reason"] == s_sp["end_reason"] == "crashed: altitude reached zero"
    assert 250 < s_em["steps"] == s_sp["steps"] < 5000 and s_em["steps"] % 512 != 0


@pytest.mark.parametrize("clash", [["--no-spawn"], ["--sim-port", "4560"], ["--autopilot", "px4", "--px4-build", "."]])
def test_embedded_with_an_external_autopilot_option_is_bad_input(build: Path, tmp_path: Path,
                                                                  clash: list[str]) -> None:
    out = tmp_path / "out"
    r = ftc_hil(["run", PAPER, "--embedded", *clash], out, build)
    assert r.code == 2, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "--embedded" in lines[0] and clash[0] in lines[0], r.stderr
    assert not out.exists()
