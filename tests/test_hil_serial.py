"""HITL path: the harness's simulator link over a serial tty, with the real ftppc_sitl on the far end.

A pseudo-terminal stands in for the Pixhawk's USB serial port; a small relay joins its other
end to ftppc_sitl's TCP simulator link (the board would speak the same bytes on its UART).
"""
from __future__ import annotations

import os
import select
import socket
import subprocess
import threading
from pathlib import Path

from test_hil_support import build_dir, ftc_hil

from ftc_hil import paths
from ftc_hil.autopilot.process import find_binary, free_udp_port


def _relay(master_fd: int, server: socket.socket, stop: threading.Event) -> None:
    server.settimeout(20.0)
    conn, _ = server.accept()
    with conn:
        while not stop.is_set():
            ready, _, _ = select.select([master_fd, conn], [], [], 0.2)
            try:
                if master_fd in ready:
                    conn.sendall(os.read(master_fd, 65536))
                if conn in ready:
                    data = conn.recv(65536)
                    if not data:
                        return
                    os.write(master_fd, data)
            except OSError:
                return


def test_run_over_a_serial_port(cpp_build_dir: Path, tmp_path: Path) -> None:
    master, slave = os.openpty()
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(1)
    gcs_port = free_udp_port()
    stop = threading.Event()
    relay = threading.Thread(target=_relay, args=(master, server, stop), daemon=True)
    relay.start()
    board = subprocess.Popen([str(find_binary(build_dir(cpp_build_dir))), "--sim-port", str(server.getsockname()[1]),
                              "--gcs-local-port", str(free_udp_port()), "--gcs-remote-port", str(gcs_port),
                              "--connect-timeout-s", "60", "--link-timeout-s", "60"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        r = ftc_hil(["run", str(paths.SCENARIO_DIR / "paper.toml"), "--no-spawn", "--serial", os.ttyname(slave),
                     "--gcs-port", str(gcs_port), "--no-figures", "--set", "scenario.duration_s=4",
                     "--set", "fault=[]"],
                    tmp_path / "out", build_dir(cpp_build_dir), timeout_s=60)
        # Carried out and judged. Not asserted to pass: an external autopilot's controller already
        # runs while the plant is held during set-up (held_steps_before_run, a wall-time-dependent
        # count), so its start differs from the spawned lockstep runs.
        assert r.code in (0, 1), (r.stdout, r.stderr)
        s = r.summary()
        assert s["steps"] == 1000 and s["reference_source"].startswith("scenario")
        # The board's shaper, started on the held command, tracks what the judge shapes.
        assert s["autopilot_reference_max_diff_rad"] <= 1e-6
        assert s["unanswered_steps"] == 0 and s["held_steps_before_run"] > 0
    finally:
        stop.set()
        board.terminate()
        board.wait(5)
        relay.join(5)
        server.close()
        os.close(master)
        os.close(slave)
