"""`ftc-hil run --autopilot px4 --serial DEVICE --gcs-url URL` (a Pixhawk in HITL) against the
scripted fake PX4 (tests/fake_px4.py) as a board: real pty, real UDP, no PX4 and no board.

The fake's simulator link is the master end of a pseudo-terminal, whose other end the harness
opens as its serial port (as a board's USB port); its onboard MAVLink link sends UDP to the
harness's --gcs-url (as a telemetry radio behind a router would). Nothing is spawned by the
harness: the test starts the "board". What a real board does differently (its own clock, its
ULog on the SD card) is documented in px4_module/README.md ("HITL"); it cannot be tested here.
"""
from __future__ import annotations

import itertools
import json
import os
import signal
import subprocess
import sys
import tty
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest

from ftc_hil import paths
from ftc_hil.autopilot import px4
from ftc_hil.autopilot.process import free_udp_port

FTC_HIL = Path(sys.executable).with_name("ftc-hil")
PAPER = str(paths.SCENARIO_DIR / "paper.toml")
FAKE = Path(__file__).with_name("fake_px4.py")
# 2 s of the paper run with its first fault moved to 1 s.
SHORT = ["--set", "scenario.duration_s=2",
         "--set", 'fault=[{time_s = 1.0, surface = "elevator", type = "stuck"}]']


@dataclass(frozen=True)
class Board:
    """The fake PX4 as a board: the pty end the harness opens, the UDP port the harness listens on."""
    device: str
    gcs_port: int
    process: subprocess.Popen[bytes]
    record: Path

    def stop(self) -> dict:
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
        self.process.wait(20)
        return json.loads(self.record.read_text()) if self.record.exists() else {}


@pytest.fixture
def board(tmp_path: Path, request: pytest.FixtureRequest) -> Iterator[Board]:
    script: dict = getattr(request, "param", {})
    master, slave = os.openpty()
    tty.setraw(slave)        # no echo before the harness sets its own raw mode
    gcs_port = free_udp_port()
    record = tmp_path / "record.json"
    env = {**os.environ, "MAVLINK20": "1", "FAKE_PX4_SCRIPT": json.dumps(script), "FAKE_PX4_RECORD": str(record)}
    proc = subprocess.Popen([sys.executable, str(FAKE), "--hitl-sim-fd", str(master),
                             "--hitl-gcs", f"127.0.0.1:{gcs_port}"], pass_fds=(master,), env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    os.close(master)         # the board holds it now
    b = Board(os.ttyname(slave), gcs_port, proc, record)
    try:
        yield b
    finally:
        # The slave stays open until the board is stopped: a pty whose every slave fd is closed
        # reads EIO on its master, which the fake takes as the end of the link.
        b.stop()
        os.close(slave)


def _run(tmp_path: Path, board: Board, *extra: str, timeout_s: float = 240.0) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "FTPPC_PX4_BUILD"}
    env["MAVLINK20"] = "1"
    return subprocess.run([str(FTC_HIL), "run", PAPER, *SHORT, "--autopilot", "px4", "--serial", board.device,
                           "--gcs-url", f"udpin://127.0.0.1:{board.gcs_port}", "--out", str(tmp_path / "out"),
                           "--no-progress", "--no-figures", *extra],
                          capture_output=True, text=True, timeout=timeout_s, cwd=paths.REPO_ROOT, env=env, check=False)


def test_hitl_start_up_reaches_the_release_and_flies_the_scenario(tmp_path: Path, board: Board) -> None:
    p = _run(tmp_path, board)
    rec = board.stop()
    assert p.returncode in (0, 1), p.stderr
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["autopilot"] == "px4" and s["px4_hitl"] is True and s["sim_time_s"] == pytest.approx(2.0)
    # The same start-up as SITL's, every phase after the heartbeat in order.
    assert [e["phase"] for e in s["px4_startup"]] == [p.name for p in px4.Phase if p is not px4.Phase.CONNECT]
    # Every step of the flight went over the pty and was answered there.
    assert s["steps"] == 500 and rec["steps"] >= s["steps"] + s["held_steps_before_run"]
    assert s["unanswered_steps"] == 0
    # The ground station found the board by its heartbeat (system id 1) and set it up over UDP.
    assert rec["params_set"]["FTC_K1"] == pytest.approx(20.0) and rec["params_set"]["SYS_FAILURE_EN"] == 1.0
    cmds = [c[1] for c in rec["commands"]]
    assert cmds.index(176) < cmds.index(400)
    assert rec["commands"][cmds.index(400)][2:4] == [1.0, 21196.0]
    times = rec["setpoint_times_s"]
    assert len(times) > 100 and max(b - a for a, b in itertools.pairwise(times)) < 0.05
    # The fault through MAV_CMD_INJECT_FAILURE: servo 2 (elevator) stuck, acknowledged once.
    (inj,) = [c for c in rec["commands"] if c[1] == 420]
    assert inj[2:5] == [102.0, 2.0, 2.0]
    assert s["fault_acks"] == [{"time_s": 1.0, "surface": "elevator", "type": "stuck", "results": ["ACCEPTED"]}]
    assert rec["commands"][-1][1] == 400 and rec["commands"][-1][2] == 0.0      # disarmed after the flight
    # The board keeps its ULog on its SD card: the summary says so, no px4.ulg or console log.
    assert s["px4_ulog"] is None and "SD card" in s["px4_ulog_missing"]
    out = tmp_path / "out"
    assert (out / "log.csv").exists() and not (out / "px4.ulg").exists() and not (out / "px4.log").exists()
    # HITL keeps simulated time no faster than wall time (a board runs on its own clock).
    assert s["real_time_factor"] <= 1.05


@pytest.mark.parametrize("board", [{"arm_result": 2, "arm_text": "Arming denied: fake reason"}], indirect=True)
def test_hitl_start_up_that_cannot_finish_says_why_in_one_line_and_exits_3(tmp_path: Path, board: Board) -> None:
    p = _run(tmp_path, board)
    assert p.returncode == 3, p.stderr
    lines = [line for line in p.stderr.splitlines() if line.startswith("ftc-hil")]
    assert len(lines) == 1, p.stderr
    assert "run not possible: PX4 start-up failed while arming at" in lines[0]
    assert "arming refused (DENIED)" in lines[0] and "fake reason" in lines[0] and board.device in lines[0]
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("board", [{"vanish_armed_s": 0.5}], indirect=True)
def test_a_board_that_goes_away_in_flight_is_a_lost_link_in_one_line_and_exit_3(tmp_path: Path,
                                                                                board: Board) -> None:
    p = _run(tmp_path, board)
    assert p.returncode == 3, p.stderr
    lines = [line for line in p.stderr.splitlines() if line.startswith("ftc-hil")]
    assert len(lines) == 1, p.stderr
    assert f"serial link {board.device}" in lines[0] and "at t = 0." in lines[0], lines[0]
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(("extra", "message"), [
    ([], "needs a ground-station link"),
    (["--gcs-url", "tcpin://127.0.0.1:5760"], "the PX4 ground station opens udpin://"),
    (["--gcs-url", "serial://{tty}:38400"], "baud rate 38400 is not one of"),
])
def test_hitl_without_a_ground_station_link_it_can_open_is_bad_input(tmp_path: Path, extra: list[str],
                                                                      message: str) -> None:
    master, slave = os.openpty()
    tty_name = os.ttyname(slave)
    try:
        p = subprocess.run([str(FTC_HIL), "run", PAPER, "--autopilot", "px4", "--serial", tty_name,
                            *(a.format(tty=tty_name) for a in extra), "--out", str(tmp_path / "out")],
                           capture_output=True, text=True, timeout=60, cwd=paths.REPO_ROOT, check=False)
    finally:
        os.close(master)
        os.close(slave)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert "--gcs-url" in p.stderr and message in p.stderr, p.stderr
    assert not (tmp_path / "out").exists()


def test_px4_sitl_with_no_spawn_is_bad_input(tmp_path: Path) -> None:
    p = subprocess.run([str(FTC_HIL), "run", PAPER, "--autopilot", "px4", "--no-spawn", "--out", str(tmp_path / "out")],
                       capture_output=True, text=True, timeout=60, cwd=paths.REPO_ROOT, check=False)
    assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1, p.stderr
    assert "--no-spawn" in p.stderr and "starts PX4 SITL itself" in p.stderr
