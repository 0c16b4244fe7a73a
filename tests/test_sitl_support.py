"""Shared pieces of the ftppc_sitl tests (real binary, real sockets), and checks of them.

The binary is the one `make cpp` builds (tests/conftest.py's cpp_build_dir, build/cpp);
FTPPC_SITL_BIN points the tests at another binary while developing, and without it the dev
build dir of FTC_HIL_TEST_BUILD_DIR (test_hil_support.build_dir) is used, so one variable
moves every test to the same build.
"""
from __future__ import annotations

import math
import os
import select
import socket
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

import pytest
from test_hil_support import build_dir

from ftc_hil.autopilot.process import _die_with_parent
from ftc_hil.link import mavlink_dialect
from ftc_hil.plant.airframe import STANDARD_GRAVITY_MPS2

GRAVITY_MPS2 = STANDARD_GRAVITY_MPS2
SENSOR_TIMEOUT_S = 5.0


def sitl_binary(cpp_build_dir: Path) -> Path:
    override = os.environ.get("FTPPC_SITL_BIN")
    path = Path(override) if override else build_dir(cpp_build_dir) / "ftppc_sitl"
    if not path.is_file():
        pytest.fail(f"ftppc_sitl missing at {path}: run `make cpp`")
    return path


def free_port(kind: int) -> int:
    """A port the kernel just handed out (bind to 0), free again once closed."""
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@dataclass(frozen=True)
class SitlPorts:
    sim_tcp: int
    gcs_local_udp: int
    gcs_remote_udp: int


def pick_ports() -> SitlPorts:
    return SitlPorts(free_port(socket.SOCK_STREAM), free_port(socket.SOCK_DGRAM), free_port(socket.SOCK_DGRAM))


def start_sitl(binary: Path, ports: SitlPorts, *extra: str) -> subprocess.Popen:
    args = [
        str(binary),
        "--sim-port", str(ports.sim_tcp),
        "--gcs-local-port", str(ports.gcs_local_udp),
        "--gcs-remote-port", str(ports.gcs_remote_udp),
        *extra,
    ]
    # The harness's own PR_SET_PDEATHSIG: the autopilot dies with the test process, no strays after a crash.
    return subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_die_with_parent)


def stop(proc: subprocess.Popen) -> tuple[int, str]:
    """Ends the process (SIGTERM, then SIGKILL) and returns (exit status, stderr)."""
    if proc.poll() is None:
        proc.terminate()
    try:
        _, err = proc.communicate(timeout=5)
    except subprocess.TimeoutExpired:
        proc.kill()
        _, err = proc.communicate(timeout=5)
    return proc.returncode, err


class SimServer:
    """The simulator side of the link: a TCP server ftppc_sitl connects to, or a Unix-domain one
    (unix_path: ftppc_sitl --sim-unix)."""

    def __init__(self, port: int, unix_path: str | None = None):
        self.dialect: ModuleType = mavlink_dialect.load()
        if unix_path is None:
            self._listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
            self._listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            self._listener.bind(("127.0.0.1", port))
        else:
            self._listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            self._listener.bind(unix_path)
        self._listener.listen(1)
        self.conn: socket.socket | None = None
        self._mav = self.dialect.MAVLink(None, srcSystem=1, srcComponent=51)
        self._mav.robust_parsing = True

    def accept(self, timeout_s: float = 10.0) -> None:
        self._listener.settimeout(timeout_s)
        self.conn, _ = self._listener.accept()
        if self.conn.family == socket.AF_INET:
            self.conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

    def send(self, *messages) -> None:
        assert self.conn is not None
        self.conn.sendall(b"".join(m.pack(self._mav) for m in messages))

    def receive(self, count: int, timeout_s: float = SENSOR_TIMEOUT_S) -> list:
        """The next `count` messages (or fewer if the timeout passes first)."""
        assert self.conn is not None
        out: list = []
        deadline = time.monotonic() + timeout_s
        while len(out) < count:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                break
            ready, _, _ = select.select([self.conn], [], [], remaining)
            if not ready:
                break
            data = self.conn.recv(65536)
            if not data:
                break
            out.extend(self._mav.parse_buffer(data) or [])
        return out

    def drain(self, wait_s: float) -> list:
        """Everything that arrives within wait_s (to prove nothing more comes)."""
        return self.receive(10_000, timeout_s=wait_s)

    def close(self) -> None:
        if self.conn is not None:
            self.conn.close()
            self.conn = None
        self._listener.close()


@dataclass(frozen=True)
class FlightState:
    """A steady straight-and-level flight at 25 m/s with the trim angle of attack."""

    airspeed_mps: float = 25.0
    alpha_rad: float = math.radians(5.36)
    rates_radps: tuple[float, float, float] = (0.0, 0.0, 0.0)


def step_messages(dialect: ModuleType, time_usec: int, state: FlightState,
                  reference: tuple[float, float, float, float]):
    """HIL_STATE_QUATERNION, WIND_COV, FTPPC_REFERENCE, then HIL_SENSOR of one step."""
    theta = state.alpha_rad  # level flight: pitch = alpha, body x tilted up
    q = [math.cos(theta / 2), 0.0, math.sin(theta / 2), 0.0]
    v = state.airspeed_mps
    p, qr, r = state.rates_radps
    # Specific force in steady level flight: lift cancels gravity, f = -R^T g.
    f_body = (GRAVITY_MPS2 * math.sin(theta), 0.0, -GRAVITY_MPS2 * math.cos(theta))
    hil_state = dialect.MAVLink_hil_state_quaternion_message(
        time_usec, q, p, qr, r, 0, 0, 100_000, round(v * 100), 0, 0,
        round(v * 100), round(v * 100), 0, 0, -1000)
    wind = dialect.MAVLink_wind_cov_message(time_usec, 0.0, 0.0, 0.0, 0.0, 0.0, 100.0, 0.0, 0.0)
    ref = dialect.MAVLink_ftppc_reference_message(time_usec, *reference)
    sensor = dialect.MAVLink_hil_sensor_message(
        time_usec, f_body[0], f_body[1], f_body[2], p, qr, r, 0.2, 0.0, 0.4,
        1001.3, 0.5 * 1.2 * v * v / 100.0, 100.0, 14.35, 0x1FFF, 0)
    return hil_state, wind, ref, sensor


def reference_for(state: FlightState) -> tuple[float, float, float, float]:
    return (0.0, state.alpha_rad, 0.0, state.airspeed_mps)


# ---- checks of the support itself ------------------------------------------------

def test_dialect_messages_fit_one_mavlink2_frame():
    dialect = mavlink_dialect.load()
    assert dialect.MAVLINK_MSG_ID_FTPPC_REFERENCE == 52500
    assert dialect.MAVLINK_MSG_ID_FTPPC_STATUS == 52501
    assert dialect.MAVLink_ftppc_reference_message.unpacker.size == 24
    assert dialect.MAVLink_ftppc_status_message.unpacker.size <= 255


def test_dialect_roundtrip_keeps_values():
    dialect = mavlink_dialect.load()
    mav = dialect.MAVLink(None)
    sent = dialect.MAVLink_ftppc_reference_message(123456, 0.1, -0.05, 0.02, 24.5)
    (got,) = mav.parse_buffer(sent.pack(mav))
    assert got.get_type() == "FTPPC_REFERENCE"
    assert got.time_usec == 123456
    assert got.mu_rad == pytest.approx(0.1) and got.airspeed_mps == pytest.approx(24.5)


def test_dialect_regenerates_when_xml_is_newer(tmp_path, monkeypatch):
    """A stale generated module is rebuilt, not silently reused."""
    module_file = tmp_path / "ftppc_mavlink_dialect.py"
    module_file.write_text("# stale\n")
    os.utime(module_file, (0, 0))
    monkeypatch.setattr(mavlink_dialect, "generated_path", lambda: module_file)
    mavlink_dialect.load.cache_clear()
    try:
        module = mavlink_dialect.load()
        assert hasattr(module, "MAVLink_ftppc_status_message")
        assert module_file.stat().st_mtime > mavlink_dialect.DIALECT_XML.stat().st_mtime
    finally:
        mavlink_dialect.load.cache_clear()
