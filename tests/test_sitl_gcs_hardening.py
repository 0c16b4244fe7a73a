"""ftppc_sitl's GCS link against hostile or foreign senders, over real sockets: a parameter-list
flood during lockstep, the loopback bind, MAVLink 2 signing (pymavlink's), both encodings of
integer parameters, and the real MAVProxy setting parameters and injecting a failure."""
from __future__ import annotations

import os
import shutil
import socket
import struct
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from types import ModuleType
from typing import Any

import pytest
from test_sitl_lockstep import Session
from test_sitl_support import SitlPorts, pick_ports, sitl_binary, start_sitl, stop

from ftc_hil.link import mavlink_dialect

# The worst delay a step may see under GCS traffic. ftppc_sitl does a bounded amount of GCS
# work per loop iteration (px4_module/sitl/README.md), a few milliseconds at most; the bound
# leaves room for a loaded 2-core machine and is still far below the 2 s that aborts a run.
MAX_STEP_DELAY_S = 0.5
FLOOD_STEPS = 500
REPLY_TIMEOUT_S = 3.0
KEY = bytes(range(32))
SIGNING_EPOCH_UNIX_S = 1420070400

# A separate process, so that the flood does not share the test's interpreter lock.
FLOOD_SOURCE = """
import socket, sys
from ftc_hil.link import mavlink_dialect
d = mavlink_dialect.load()
mav = d.MAVLink(None, srcSystem=255, srcComponent=190)
frame = d.MAVLink_param_request_list_message(1, 1).pack(mav)
datagram = frame * 8
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
port = int(sys.argv[1])
print("flooding", flush=True)
while True:
    s.sendto(datagram, ("127.0.0.1", port))
"""


def bytewise_int(wire: float) -> int:
    """An INT32 parameter's value in PX4's bytewise encoding."""
    return int(struct.unpack("<i", struct.pack("<f", wire))[0])


class Gcs:
    """A ground station on the autopilot's GCS remote port, speaking the project dialect."""

    def __init__(self, ports: SitlPorts, key: bytes | None = None) -> None:
        self.dialect: ModuleType = mavlink_dialect.load()
        self.mav: Any = self.dialect.MAVLink(None, srcSystem=255, srcComponent=190)
        self.mav.robust_parsing = True
        if key is not None:
            self.mav.signing.secret_key = key
            self.mav.signing.link_id = 1
            self.mav.signing.timestamp = int((time.time() - SIGNING_EPOCH_UNIX_S) * 100_000)
            self.mav.signing.sign_outgoing = True
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 * 1024 * 1024)
        self.sock.bind(("127.0.0.1", ports.gcs_remote_udp))
        self.target = ("127.0.0.1", ports.gcs_local_udp)

    def await_heartbeat(self) -> None:
        """Waits until the autopilot's link is up (it sends a heartbeat once it is bound)."""
        assert self.wait_for("HEARTBEAT", timeout_s=10.0) is not None, "no heartbeat from the autopilot"

    def send(self, msg: Any) -> None:
        self.sock.sendto(msg.pack(self.mav), self.target)

    def wait_for(self, kind: str, timeout_s: float = REPLY_TIMEOUT_S, **fields: Any) -> Any | None:
        deadline = time.monotonic() + timeout_s
        while (remaining := deadline - time.monotonic()) > 0:
            self.sock.settimeout(remaining)
            try:
                data = self.sock.recv(65536)
            except TimeoutError:
                return None
            for msg in self.mav.parse_buffer(data) or []:
                if msg.get_type() == kind and all(getattr(msg, k) == v for k, v in fields.items()):
                    return msg
        return None

    def read_param(self, name: str) -> Any | None:
        self.send(self.dialect.MAVLink_param_request_read_message(1, 1, name.encode(), -1))
        return self.wait_for("PARAM_VALUE", param_id=name)

    def set_param(self, name: str, wire_value: float, wire_type: int) -> Any | None:
        self.send(self.dialect.MAVLink_param_set_message(1, 1, name.encode(), wire_value, wire_type))
        return self.wait_for("PARAM_VALUE", param_id=name)

    def close(self) -> None:
        self.sock.close()


@pytest.fixture()
def binary(cpp_build_dir: Path) -> Path:
    return sitl_binary(cpp_build_dir)


@pytest.fixture()
def autopilot(binary: Path) -> Iterator[SitlPorts]:
    ports = pick_ports()
    proc = start_sitl(binary, ports, "--connect-timeout-s", "60")
    yield ports
    stop(proc)


def bound_udp_addresses(port: int) -> list[str]:
    """Local addresses (hex, as /proc/net/udp gives them) of the UDP sockets bound to port."""
    found = []
    for line in Path("/proc/net/udp").read_text().splitlines()[1:]:
        address, port_hex = line.split()[1].split(":")
        if int(port_hex, 16) == port:
            found.append(address)
    return found


def wait_bound(port: int, timeout_s: float = 10.0) -> list[str]:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if found := bound_udp_addresses(port):
            return found
        time.sleep(0.05)
    return []


def test_gcs_link_binds_loopback_by_default(binary: Path) -> None:
    ports = pick_ports()
    proc = start_sitl(binary, ports, "--connect-timeout-s", "30")
    try:
        assert wait_bound(ports.gcs_local_udp) == ["0100007F"]  # 127.0.0.1
    finally:
        stop(proc)


def test_gcs_host_option_binds_other_addresses(binary: Path) -> None:
    ports = pick_ports()
    proc = start_sitl(binary, ports, "--connect-timeout-s", "30", "--gcs-host", "0.0.0.0")
    try:
        assert wait_bound(ports.gcs_local_udp) == ["00000000"]
    finally:
        stop(proc)


def test_param_list_flood_does_not_stall_lockstep(binary: Path) -> None:
    session = Session(binary)
    gcs = Gcs(session.ports)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    flood = subprocess.Popen([sys.executable, "-c", FLOOD_SOURCE, str(session.ports.gcs_local_udp)],
                             stdout=subprocess.PIPE, text=True, env=env)
    try:
        assert flood.stdout is not None and flood.stdout.readline().strip() == "flooding"
        time.sleep(0.5)  # the autopilot's socket is full of requests before the first step
        delays = []
        for _ in range(FLOOD_STEPS):
            start = time.monotonic()
            session.step()
            delays.append(time.monotonic() - start)
        assert flood.poll() is None, "the flood stopped early"
        values = gcs.wait_for("PARAM_VALUE")
    finally:
        flood.kill()
        flood.wait()
        gcs.close()
        session.close()
    worst = max(delays)
    print(f"[gcs flood] {FLOOD_STEPS} steps, worst step {worst * 1e3:.1f} ms, "
          f"median {sorted(delays)[len(delays) // 2] * 1e3:.2f} ms")
    assert values is not None, "the parameter list was not answered during the flood"
    assert worst < MAX_STEP_DELAY_S, f"a step waited {worst:.3f} s under a PARAM_REQUEST_LIST flood"


def test_integer_params_take_both_encodings(autopilot: SitlPorts) -> None:
    gcs = Gcs(autopilot)
    try:
        gcs.await_heartbeat()
        d = gcs.dialect
        # C-cast (MAV_PARAM_TYPE_REAL32, the value as a float): what MAVProxy sends before it
        # knows the type.
        reply = gcs.set_param("SYS_FAILURE_EN", 1.0, d.MAV_PARAM_TYPE_REAL32)
        assert reply is not None and reply.param_type == d.MAV_PARAM_TYPE_INT32
        assert bytewise_int(reply.param_value) == 1
        bytewise_one = reply.param_value
        # Bytewise (MAV_PARAM_TYPE_INT32): PX4's, MAVSDK's encoding.
        zero = gcs.set_param("SYS_FAILURE_EN", 0.0, d.MAV_PARAM_TYPE_INT32)
        assert zero is not None and zero.param_value == 0.0
        one = gcs.set_param("SYS_FAILURE_EN", bytewise_one, d.MAV_PARAM_TYPE_INT32)
        assert one is not None and one.param_value == bytewise_one
    finally:
        gcs.close()


def write_key(path: Path, key: bytes) -> Path:
    path.write_text(key.hex() + "\n")
    return path


@pytest.fixture()
def signed_autopilot(binary: Path, tmp_path: Path) -> Iterator[SitlPorts]:
    ports = pick_ports()
    proc = start_sitl(binary, ports, "--connect-timeout-s", "60",
                      "--gcs-signing-key", str(write_key(tmp_path / "key", KEY)))
    yield ports
    stop(proc)


def test_signed_link_takes_only_signed_writes(signed_autopilot: SitlPorts) -> None:
    unsigned, wrong, signed = Gcs(signed_autopilot), None, None
    try:
        d = unsigned.dialect
        unsigned.await_heartbeat()
        before = unsigned.read_param("FTC_K1")  # reads may come unsigned
        assert before is not None and before.param_value == pytest.approx(20.0)
        assert unsigned.set_param("FTC_K1", 30.0, d.MAV_PARAM_TYPE_REAL32) is None
        unsigned.send(d.MAVLink_command_long_message(1, 1, d.MAV_CMD_INJECT_FAILURE, 0, 102, 4, 1, 0, 0, 0, 0))
        assert unsigned.wait_for("COMMAND_ACK") is None
        unsigned.close()

        wrong = Gcs(signed_autopilot, key=bytes(reversed(KEY)))
        assert wrong.set_param("FTC_K1", 31.0, d.MAV_PARAM_TYPE_REAL32) is None
        wrong.send(d.MAVLink_command_long_message(1, 1, d.MAV_CMD_INJECT_FAILURE, 0, 102, 4, 1, 0, 0, 0, 0))
        assert wrong.wait_for("COMMAND_ACK") is None
        wrong.close()

        signed = Gcs(signed_autopilot, key=KEY)
        assert signed.read_param("FTC_K1").param_value == pytest.approx(20.0)  # nothing got through
        reply = signed.set_param("FTC_K1", 32.0, d.MAV_PARAM_TYPE_REAL32)
        assert reply is not None and reply.param_value == pytest.approx(32.0)
        assert reply.get_signed(), "the autopilot signs what it sends"
        signed.send(d.MAVLink_command_long_message(1, 1, d.MAV_CMD_INJECT_FAILURE, 0, 102, 4, 1, 0, 0, 0, 0))
        ack = signed.wait_for("COMMAND_ACK", command=d.MAV_CMD_INJECT_FAILURE)
        assert ack is not None and ack.result == d.MAV_RESULT_DENIED  # SYS_FAILURE_EN is 0
    finally:
        for g in (unsigned, wrong, signed):
            if g is not None:
                g.close()


@pytest.mark.parametrize("content", [b"", b"abc\n", b"00" * 31 + b"\n", b"zz" * 32, b"00" * 33])
def test_bad_signing_key_file_exits_2_with_one_line(binary: Path, tmp_path: Path, content: bytes) -> None:
    key = tmp_path / "key"
    key.write_bytes(content)
    done = subprocess.run([str(binary), "--gcs-signing-key", str(key), "--connect-timeout-s", "5"],
                          capture_output=True, text=True, timeout=10)
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1 and "--gcs-signing-key" in done.stderr


def test_missing_signing_key_file_exits_2(binary: Path, tmp_path: Path) -> None:
    done = subprocess.run([str(binary), "--gcs-signing-key", str(tmp_path / "none")],
                          capture_output=True, text=True, timeout=10)
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1 and "cannot read" in done.stderr


def mavproxy() -> str:
    path = shutil.which("mavproxy.py", path=str(Path(sys.executable).parent))
    if path is None:
        pytest.fail("mavproxy.py missing from the venv: MAVProxy is in harness/pyproject.toml's test extra")
    return path


def test_mavproxy_sets_float_and_integer_params_and_injects_a_failure(autopilot: SitlPorts,
                                                                     tmp_path: Path) -> None:
    commands = ["param set FTC_K1 21.5", "param set SYS_FAILURE_EN 1", "long MAV_CMD_INJECT_FAILURE 102 4 1"]
    proc = subprocess.Popen([mavproxy(), "--master", f"udpin:127.0.0.1:{autopilot.gcs_remote_udp}", "--no-state",
                             "--default-modules", "param,cmdlong,misc", "--state-basedir", str(tmp_path)],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            cwd=tmp_path)
    assert proc.stdin is not None and proc.stdout is not None
    lines: list[str] = []
    try:
        # MAVProxy fetches the parameter list on connect; commands follow once it has it.
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and not any("Received 94 parameters" in ln for ln in lines):
            lines.append(proc.stdout.readline())
        for cmd in commands:
            proc.stdin.write(cmd + "\n")
            proc.stdin.flush()
            time.sleep(2.0)
        proc.stdin.write("exit\n")
        proc.stdin.flush()
        out, _ = proc.communicate(timeout=30)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    text = "".join(lines) + out
    assert "Received 94 parameters" in text, text
    assert "Failed to set" not in text, text
    assert "Got COMMAND_ACK: INJECT_FAILURE: ACCEPTED" in text, text
    # The autopilot's own values, read back by a second ground station on the same port.
    gcs = Gcs(autopilot)
    try:
        k1 = gcs.read_param("FTC_K1")
        enabled = gcs.read_param("SYS_FAILURE_EN")
    finally:
        gcs.close()
    assert k1 is not None and k1.param_value == pytest.approx(21.5)
    assert enabled is not None and bytewise_int(enabled.param_value) == 1
