"""`ftc-hil run --autopilot px4` against a scripted fake PX4 (tests/fake_px4.py) over real sockets.

CI has no PX4 tree; the fake plays PX4's side of both links (simulator TCP, onboard MAVLink UDP)
on the simulator's clock, so the harness's process handling, start-up state machine
(ftc_hil.autopilot.px4.Startup), release, set-point stream, fault injection, disarm and the one-line
exit 3 run here as they run against PX4. What PX4 itself does is tested with a real PX4 by
tests/test_px4_sitl.py (skipped without FTPPC_PX4_BUILD).
"""
from __future__ import annotations

import itertools
import json
import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from ftc_hil import paths
from ftc_hil.autopilot import px4

FTC_HIL = Path(sys.executable).with_name("ftc-hil")
PAPER = str(paths.SCENARIO_DIR / "paper.toml")
FAKE = Path(__file__).with_name("fake_px4.py")
# 3 s of the paper run with its first fault moved to 1 s.
SHORT = ["--set", "scenario.duration_s=3",
         "--set", 'fault=[{time_s = 1.0, surface = "aileron", type = "wrong", effectiveness = 0.5, bias_deg = 2.0}]']


def _fake_build(tmp: Path) -> Path:
    build = tmp / "px4_build"
    (build / "etc" / "init.d-posix" / "airframes").mkdir(parents=True)
    exe = build / "bin" / "px4"
    exe.parent.mkdir()
    exe.write_text(f'#!/bin/sh\nexec "{sys.executable}" "{FAKE}" "$@"\n')
    exe.chmod(exe.stat().st_mode | stat.S_IXUSR)
    return build


def _run(tmp: Path, script: dict, *extra: str, timeout_s: float = 240.0) -> tuple[subprocess.CompletedProcess, dict]:
    record = tmp / "record.json"
    env = {**os.environ, "MAVLINK20": "1", "FAKE_PX4_SCRIPT": json.dumps(script), "FAKE_PX4_RECORD": str(record)}
    env.pop("FTPPC_PX4_BUILD", None)
    p = subprocess.run([str(FTC_HIL), "run", PAPER, *SHORT, "--autopilot", "px4", "--px4-build", str(_fake_build(tmp)),
                        "--out", str(tmp / "out"), "--no-progress", "--no-figures", *extra],
                       capture_output=True, text=True, timeout=timeout_s, cwd=paths.REPO_ROOT, env=env,
                       check=False)
    return p, (json.loads(record.read_text()) if record.exists() else {})


def test_start_up_reaches_the_release_and_flies_the_scenario(tmp_path: Path) -> None:
    p, rec = _run(tmp_path, {})
    assert p.returncode in (0, 1), p.stderr
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["autopilot"] == "px4" and s["sim_time_s"] == pytest.approx(3.0)
    phases = [e["phase"] for e in s["px4_startup"]]
    assert phases == ["PARAMS", "ESTIMATOR", "WIND", "OFFBOARD", "ARM", "RELEASED"]
    # Parameters by their types: the module's from module.yaml, SYS_FAILURE_EN as PX4 reports it.
    assert rec["params_set"]["FTC_K1"] == pytest.approx(20.0)
    assert rec["params_set"]["SYS_FAILURE_EN"] == 1.0 and rec["params_set"]["FTC_CTRL"] == 0.0
    assert rec["params_set"]["FTC_FLT_A_EFF"] == pytest.approx(0.5)
    # OFFBOARD only once set-points stream (the fake, like PX4, refuses it otherwise), then a forced arm.
    cmds = [c[1] for c in rec["commands"]]
    assert cmds.index(43004) < cmds.index(176) < cmds.index(400)
    # The scenario's calm told to EKF2 while disarmed (EKF2 takes it only on the ground): speed 0
    # to 0.1 m/s, from the north-east (so both components get half the variance), to 10 deg.
    wind = rec["commands"][cmds.index(43004)]
    assert wind[2:7] == [0.0, pytest.approx(0.1), 45.0, 10.0, 0.0]
    arm = rec["commands"][cmds.index(400)]
    assert arm[2:4] == [1.0, 21196.0]
    # Set-points at 50 Hz simulated, through the release.
    times = rec["setpoint_times_s"]
    gaps = [b - a for a, b in itertools.pairwise(times)]
    assert len(times) > 100 and max(gaps) < 0.05
    # Exactly one injection, acknowledged once, in flight.
    (inj,) = [c for c in rec["commands"] if c[1] == 420]
    assert inj[2:5] == [102.0, 4.0, 1.0]
    assert s["fault_acks"] == [{"time_s": 1.0, "surface": "aileron", "type": "wrong", "results": ["ACCEPTED"]}]
    # After the flight it disarms (the logger's end of the ULog).
    assert rec["commands"][-1][1] == 400 and rec["commands"][-1][2] == 0.0
    # The judge's reference is its own; the fake reports none.
    assert s["reference_source"].startswith("scenario") and s["autopilot_reference_max_diff_rad"] is None
    assert (tmp_path / "out" / "log.csv").exists() and (tmp_path / "out" / "px4.log").exists()


@pytest.mark.parametrize(("script", "message"), [
    ({"arm_result": 2, "arm_text": "Arming denied: fake reason"}, "while arming at"),
    ({"heartbeat": False}, "while waiting for PX4's heartbeat"),
    ({"wind_results": [3]}, "while telling EKF2 the wind at"),
])
def test_a_start_up_that_cannot_finish_says_why_in_one_line_and_exits_3(tmp_path: Path, script: dict,
                                                                         message: str) -> None:
    p, _ = _run(tmp_path, script)
    assert p.returncode == 3, p.stderr
    lines = [line for line in p.stderr.splitlines() if line.startswith("ftc-hil")]
    assert len(lines) == 1 and "run not possible: PX4 start-up failed" in lines[0] and message in lines[0], p.stderr
    if "arm_text" in script:   # what PX4 said comes along
        assert "arming refused (DENIED)" in lines[0] and "fake reason" in lines[0]
    assert not (tmp_path / "out").exists()


def test_the_wind_told_to_ekf2_is_the_scenarios_steady_wind() -> None:
    # 3 m/s north and 4 m/s east blow toward the north-east, so from 233.13 deg.
    speed, accuracy, from_deg, from_accuracy = px4.external_wind_params((3.0, 4.0, 0.0), px4.StartupConfig())
    assert (speed, accuracy, from_deg, from_accuracy) == (pytest.approx(5.0), 0.1, pytest.approx(233.1301), 10.0)
    # Blowing westward: from the east.
    assert px4.external_wind_params((0.0, -2.0, 0.0), px4.StartupConfig())[2] == pytest.approx(90.0)


def test_a_refused_injection_exits_3(tmp_path: Path) -> None:
    p, _ = _run(tmp_path, {"inject_result": 3})
    assert p.returncode == 3 and "PX4 refused wrong on the aileron" in p.stderr and "UNSUPPORTED" in p.stderr


@pytest.mark.parametrize(("args", "message"), [
    (["--autopilot", "px4"], "--px4-build"),
    (["--autopilot", "px4", "--px4-build", "/nonexistent/px4"], "no PX4 SITL build at /nonexistent/px4"),
])
def test_px4_without_a_build_is_bad_input(tmp_path: Path, args: list[str], message: str) -> None:
    env = {k: v for k, v in os.environ.items() if k != "FTPPC_PX4_BUILD"}
    p = subprocess.run([str(FTC_HIL), "run", PAPER, *args, "--out", str(tmp_path / "o")], capture_output=True,
                       text=True, timeout=60, cwd=paths.REPO_ROOT, env=env, check=False)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1 and message in p.stderr, p.stderr
    assert not (tmp_path / "o").exists()
