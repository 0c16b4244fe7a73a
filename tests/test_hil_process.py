"""The run cannot be carried out: exit 3 within seconds, a clear line, nothing written, no stray processes."""
from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

from test_hil_support import FTC_HIL, LONG_RUN, alive, build_dir, children, command_line, cpu_ticks, ftc_hil

from ftc_hil import paths
from ftc_hil.autopilot.process import free_udp_port

PAPER = str(paths.SCENARIO_DIR / "paper.toml")


def test_no_autopilot_ever_connects(cpp_build_dir: Path, tmp_path: Path) -> None:
    """--no-spawn and nobody there (PX4 SITL not started): exit 3 after the connect timeout."""
    t0 = time.monotonic()
    r = ftc_hil(["run", PAPER, "--no-spawn", "--gcs-port", str(free_udp_port()), "--sim-port", "0",
                 "--connect-timeout-s", "1.5"], tmp_path / "out", build_dir(cpp_build_dir), timeout_s=30)
    assert r.code == 3, (r.stdout, r.stderr)
    assert time.monotonic() - t0 < 10.0
    assert "did not connect" in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "out").exists()


def test_unreachable_gcs_url_is_one_line(cpp_build_dir: Path, tmp_path: Path) -> None:
    """A well-formed --gcs-url nobody answers on: exit 3, one line carrying MAVSDK's reason."""
    r = ftc_hil(["run", PAPER, "--gcs-url", "tcpout://127.0.0.1:1", "--connect-timeout-s", "1.5"],
                tmp_path / "out", build_dir(cpp_build_dir), timeout_s=60)
    lines = r.stderr.strip().splitlines()
    assert r.code == 3 and len(lines) == 1 and "no autopilot heartbeat" in lines[0], r.stderr
    assert "(MAVSDK: " in lines[0]
    assert not (tmp_path / "out").exists()


def _start_long_run(build: Path, out: Path) -> subprocess.Popen:
    # Far longer than the test waits, so it is surely still running.
    return subprocess.Popen([str(FTC_HIL), "run", PAPER, *LONG_RUN,
                             "--out", str(out), "--build", str(build), "--no-progress", "--step-timeout-s", "1"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=paths.REPO_ROOT,
                            env={**os.environ, "MAVLINK20": "1"})


def _autopilot_child(harness: subprocess.Popen, timeout_s: float = 20.0) -> int:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        # the flying autopilot, not the short `ftppc_sitl --list-params=json` the harness runs first
        kids = [p for p in children(harness.pid)
                if (argv := command_line(p)) and Path(argv[0]).name == "ftppc_sitl" and "--sim-unix" in argv]
        if kids:
            return kids[0]
        time.sleep(0.05)
    raise AssertionError("ftppc_sitl was not started")


def _wait_for_lockstep(child: int, timeout_s: float = 30.0) -> None:
    """Until the autopilot has computed for a while: it only does so once the lockstep loop runs."""
    deadline = time.monotonic() + timeout_s
    while cpu_ticks(child) < 20 and time.monotonic() < deadline:
        time.sleep(0.05)
    assert cpu_ticks(child) >= 20, "the lockstep loop did not start"


def test_autopilot_dies_mid_run(cpp_build_dir: Path, tmp_path: Path) -> None:
    harness = _start_long_run(build_dir(cpp_build_dir), tmp_path / "out")
    try:
        child = _autopilot_child(harness)
        _wait_for_lockstep(child)
        assert harness.poll() is None
        os.kill(child, signal.SIGKILL)
        t_kill = time.monotonic()
        _, err = harness.communicate(timeout=15)
        assert harness.returncode == 3, err
        assert time.monotonic() - t_kill < 5.0
        lines = err.strip().splitlines()
        assert len(lines) == 1 and "ftppc_sitl exited with signal 9" in lines[0] and "t = " in lines[0], lines
        assert not (tmp_path / "out").exists()
    finally:
        if harness.poll() is None:
            harness.kill()
            harness.wait()


def test_autopilot_hangs_mid_run(cpp_build_dir: Path, tmp_path: Path) -> None:
    """A frozen autopilot (SIGSTOP: the socket stays open, nothing answers): exit 3 after the step timeout."""
    harness = _start_long_run(build_dir(cpp_build_dir), tmp_path / "out")
    try:
        child = _autopilot_child(harness)
        _wait_for_lockstep(child)
        os.kill(child, signal.SIGSTOP)
        t_stop = time.monotonic()
        _, err = harness.communicate(timeout=20)
        assert harness.returncode == 3, err
        assert time.monotonic() - t_stop < 8.0     # 1 s step timeout, then stop() kills the frozen child
        assert "within 1 s" in err and len(err.strip().splitlines()) == 1, err
        assert not alive(child) and not (tmp_path / "out").exists()
    finally:
        if harness.poll() is None:
            harness.kill()
            harness.wait()


def test_killed_harness_leaves_no_autopilot_behind(cpp_build_dir: Path, tmp_path: Path) -> None:
    harness = _start_long_run(build_dir(cpp_build_dir), tmp_path / "out")
    try:
        child = _autopilot_child(harness)
        time.sleep(1.0)
        harness.send_signal(signal.SIGTERM)
        harness.wait(timeout=10)
        assert harness.returncode == 3
        deadline = time.monotonic() + 5.0
        while alive(child) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not alive(child)
        harness2 = _start_long_run(build_dir(cpp_build_dir), tmp_path / "out2")
        child2 = _autopilot_child(harness2)
        time.sleep(1.0)
        harness2.kill()                      # SIGKILL: no cleanup code runs; PR_SET_PDEATHSIG must do it
        harness2.wait(timeout=10)
        deadline = time.monotonic() + 5.0
        while alive(child2) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert not alive(child2)
    finally:
        for h in [x for x in (harness, locals().get("harness2")) if x is not None]:
            if h.poll() is None:
                h.kill()
                h.wait()
