"""The simulator side of the PX4 simulator link: MAVLink 2 framing straight on a byte stream.

Transports: a TCP server (the autopilot connects, as PX4 SITL does, default port 4560), a
Unix-domain socket (an autopilot spawned on this host) and a serial port (a Pixhawk in HITL;
plain POSIX termios, so no extra package is needed).

The frames the simulator sends are the plant stepper's (ftc_hil.plant.stepper, compiled); this
module moves them and decodes the answers. Speed matters here, so the decoder does not build
pymavlink message objects: each message type it knows gets a pre-compiled struct.Struct from the
dialect module's own wire format and CRC extra, checked with pymavlink's CRC-16/MCRF4XX (native
fastcrc when installed).
"""
from __future__ import annotations

import errno
import math
import os
import select
import shutil
import socket
import struct
import tempfile
import termios
import time
from collections.abc import Callable
from dataclasses import dataclass
from types import ModuleType
from typing import Protocol

from pymavlink.generator import mavcrc

MAGIC_V2 = 0xFD
MAGIC_V1 = 0xFE
SIGNATURE_LEN = 13
# The TCP link's socket blocks, bounded by the kernel's own timeouts (SO_RCVTIMEO, SO_SNDTIMEO):
# one recv() per answer, no polling. A harness that shares its CPU with the autopilot (see
# cpu_placement.py) sleeps there and hands the CPU straight to it; a spin with sched_yield()
# instead hands it to whatever else is runnable, which on a loaded machine is another job's
# whole time slice.
SEND_TIMEOUT_S = 5.0   # a peer that stops reading: the link counts as lost after this


def _timeval(ms: int) -> bytes:
    """A struct timeval of ms milliseconds (SO_RCVTIMEO / SO_SNDTIMEO)."""
    return struct.pack("@ll", ms // 1000, (ms % 1000) * 1000)


class LinkError(Exception):
    """The run cannot go on: the autopilot did not connect, went silent or closed the link."""


class LinkSilent(LinkError):
    """Nothing arrived within the wait (the link may still be up: SimLink.offer tolerates it)."""


def _crc16_slow(data: bytes | memoryview, crc: int = 0xFFFF) -> int:
    x = mavcrc.x25crc_slow()
    x.crc = crc
    x.accumulate(data)
    crc_out: int = x.crc
    return crc_out


# CRC-16/MCRF4XX(data, initial value): pymavlink's native fastcrc when installed.
_crc16: Callable[[bytes | memoryview, int], int] = mavcrc.mcrf4xx or _crc16_slow


@dataclass(frozen=True)
class MessageSpec:
    """What the codec needs of one message type, taken from the generated dialect."""
    msg_id: int
    payload: struct.Struct
    crc_extra_byte: bytes


def message_spec(dialect: ModuleType, name: str) -> MessageSpec:
    cls = getattr(dialect, f"MAVLink_{name.lower()}_message")
    return MessageSpec(cls.id, struct.Struct(cls.unpacker.format), bytes((cls.crc_extra,)))


class Decoder:
    """Splits a byte stream into (msg_id, payload) frames; CRC-checked for the ids it knows.

    Payloads come back zero-extended to their full length (MAVLink 2 trims trailing zeros).
    """

    def __init__(self, specs: list[MessageSpec]) -> None:
        self._known = {s.msg_id: (s.crc_extra_byte, s.payload.size) for s in specs}
        self._buf = b""
        self.crc_errors = 0

    def feed(self, data: bytes) -> list[tuple[int, bytes]]:
        # Usually the rest of the last chunk is empty and data holds whole frames: no copy then.
        buf = self._buf + data if self._buf else data
        out: list[tuple[int, bytes]] = []
        i = 0
        n = len(buf)
        known = self._known
        while i < n:
            magic = buf[i]
            if magic == MAGIC_V2:
                if n - i < 10:
                    break
                plen = buf[i + 1]
                total = 12 + plen + (SIGNATURE_LEN if buf[i + 2] & 0x01 else 0)
                if n - i < total:
                    break
                msg_id = buf[i + 7] | (buf[i + 8] << 8) | (buf[i + 9] << 16)
                spec = known.get(msg_id)
                if spec is not None:
                    crc_extra, full_len = spec
                    end = i + 10 + plen
                    if _crc16(buf[i + 1:end] + crc_extra, 0xFFFF) != buf[end] | (buf[end + 1] << 8):
                        self.crc_errors += 1
                        i += 1  # resynchronise on the next magic byte
                        continue
                    payload = buf[i + 10:end]
                    if plen < full_len:
                        payload += bytes(full_len - plen)
                    out.append((msg_id, payload))
                i += total
            elif magic == MAGIC_V1:
                if n - i < 2:
                    break
                total = 8 + buf[i + 1]
                if n - i < total:
                    break
                i += total  # MAVLink 1 frames are not part of the simulator protocol: skipped
            else:
                i += 1
        self._buf = buf[i:] if i < n else b""
        return out


class Transport(Protocol):
    def send(self, data: bytes) -> None: ...
    def recv(self, timeout_s: float) -> bytes: ...
    def close(self) -> None: ...


class _StreamServerTransport:
    """A listening stream socket; accept() waits (with a timeout) for the autopilot to connect."""

    def __init__(self, server: socket.socket, where: str) -> None:
        self._server = server
        self.where = where   # for messages: "TCP port N", "Unix socket PATH"
        self._server.listen(1)
        self._conn: socket.socket | None = None
        self._recv_timeout_ms = 0
        self._recv_timeout_s = 0.0

    def accept(self, timeout_s: float, alive: Callable[[], bool] = lambda: True) -> None:
        """Wait for the autopilot; alive() is polled so a dead autopilot ends the wait early."""
        deadline = time.monotonic() + timeout_s
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise LinkError(f"the autopilot did not connect to {self.where} within {timeout_s:g} s")
            if not alive():
                raise LinkError("the autopilot exited before connecting to the simulator link")
            ready, _, _ = select.select([self._server], [], [], min(left, 0.1))
            if ready:
                conn, _ = self._server.accept()
                if conn.family == socket.AF_INET:
                    conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
                conn.setblocking(True)
                conn.setsockopt(socket.SOL_SOCKET, socket.SO_SNDTIMEO, _timeval(math.ceil(SEND_TIMEOUT_S * 1000.0)))
                self._conn = conn
                self._recv_timeout_ms = 0
                self._recv_timeout_s = 0.0
                return

    def send(self, data: bytes) -> None:
        assert self._conn is not None
        try:
            self._conn.sendall(data)
        except BlockingIOError:  # SO_SNDTIMEO ran out with the socket buffer still full
            raise LinkError(f"the autopilot read nothing for {SEND_TIMEOUT_S:g} s (link stalled)") from None
        except OSError as err:
            raise LinkError(f"simulator link lost while sending: {err.strerror or err}") from None

    def _set_recv_timeout(self, timeout_s: float) -> None:
        """SO_RCVTIMEO in whole milliseconds, rounded up; set only when it changes (a step's
        wait is the same every step, so this costs nothing per step)."""
        if timeout_s == self._recv_timeout_s:
            return
        assert self._conn is not None
        timeout_ms = max(1, math.ceil(timeout_s * 1000.0))
        if timeout_ms != self._recv_timeout_ms:
            self._conn.setsockopt(socket.SOL_SOCKET, socket.SO_RCVTIMEO, _timeval(timeout_ms))
            self._recv_timeout_ms = timeout_ms
        self._recv_timeout_s = timeout_s

    def recv(self, timeout_s: float) -> bytes:
        assert self._conn is not None
        self._set_recv_timeout(timeout_s)
        try:
            data = self._conn.recv(65536)
        except BlockingIOError:  # SO_RCVTIMEO ran out
            raise LinkSilent(f"no answer from the autopilot within {timeout_s:g} s (link silent)") from None
        except OSError as err:
            raise LinkError(f"simulator link lost: {err.strerror or err}") from None
        if not data:
            raise LinkError("the autopilot closed the simulator link")
        return data

    def close(self) -> None:
        if self._conn is not None:
            self._conn.close()
            self._conn = None
        self._server.close()


class TcpServerTransport(_StreamServerTransport):
    """TCP on host:port: what PX4 SITL and a HITL bridge connect to (PX4's default port 4560)."""

    def __init__(self, host: str = "127.0.0.1", port: int = 4560) -> None:
        server = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            server.bind((host, port))
        except OSError as err:
            server.close()
            raise LinkError(f"cannot listen on {host}:{port}: {err.strerror}") from None
        self.port: int = server.getsockname()[1]
        super().__init__(server, f"TCP port {self.port}")


class UnixServerTransport(_StreamServerTransport):
    """A Unix-domain stream socket in a new private directory, for an autopilot spawned on this
    host (ftppc_sitl --sim-unix): the same bytes as over TCP, without the TCP/IP stack's work on
    each of the two sends of every step. The socket and its directory go once the autopilot is
    connected (a harness killed mid-run leaves nothing behind), or at close()."""

    def __init__(self) -> None:
        self._dir = tempfile.mkdtemp(prefix="ftc_hil_sim_")
        self.path = os.path.join(self._dir, "sim.sock")
        server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            server.bind(self.path)
        except OSError as err:
            server.close()
            shutil.rmtree(self._dir, ignore_errors=True)
            raise LinkError(f"cannot listen on {self.path}: {err.strerror}") from None
        super().__init__(server, f"Unix socket {self.path}")

    def accept(self, timeout_s: float, alive: Callable[[], bool] = lambda: True) -> None:
        super().accept(timeout_s, alive)
        shutil.rmtree(self._dir, ignore_errors=True)

    def close(self) -> None:
        super().close()
        shutil.rmtree(self._dir, ignore_errors=True)


# Only the rates this platform's termios has: a missing one is refused, never opened at another rate.
_BAUD = {b: getattr(termios, f"B{b}") for b in (57600, 115200, 230400, 460800, 921600) if hasattr(termios, f"B{b}")}
BAUD_RATES = tuple(_BAUD)


class SerialTransport:
    """A serial port in raw mode (Pixhawk HITL over USB/UART), POSIX termios only."""

    def __init__(self, device: str, baud: int = 921600) -> None:
        if baud not in _BAUD:
            raise LinkError(f"unsupported baud rate {baud} (one of {', '.join(map(str, _BAUD))})")
        try:
            self._fd = os.open(device, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
        except OSError as err:
            raise LinkError(f"cannot open serial port {device}: {err.strerror}") from None
        attrs = termios.tcgetattr(self._fd)
        attrs[0] = 0                                   # iflag: no translation, no flow control
        attrs[1] = 0                                   # oflag: raw output
        attrs[2] = termios.CS8 | termios.CREAD | termios.CLOCAL
        attrs[3] = 0                                   # lflag: no echo, no canonical mode
        attrs[4] = attrs[5] = _BAUD[baud]
        attrs[6][termios.VMIN] = 0
        attrs[6][termios.VTIME] = 0
        termios.tcsetattr(self._fd, termios.TCSANOW, attrs)
        self.device = device

    def send(self, data: bytes) -> None:
        view = memoryview(data)
        deadline = time.monotonic() + SEND_TIMEOUT_S
        while view:
            try:
                view = view[os.write(self._fd, view):]
            except BlockingIOError:
                if time.monotonic() > deadline:
                    raise LinkError(f"serial link {self.device}: nothing read for {SEND_TIMEOUT_S:g} s") from None
                select.select([], [self._fd], [], 0.1)
            except OSError as err:
                raise LinkError(f"serial link {self.device} lost: {err.strerror}") from None

    def recv(self, timeout_s: float) -> bytes:
        ready, _, _ = select.select([self._fd], [], [], timeout_s)
        if not ready:
            raise LinkSilent(f"no answer on {self.device} within {timeout_s:g} s (link silent)")
        try:
            data = os.read(self._fd, 65536)
        except OSError as err:
            if err.errno == errno.EAGAIN:
                return b""
            raise LinkError(f"serial link {self.device} lost: {err.strerror}") from None
        if not data:
            raise LinkError(f"serial link {self.device} closed")
        return data

    def close(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1


_STAMP = struct.Struct("<Q")


def _stamp(payload: bytes) -> int:
    """time_usec of a HIL_ACTUATOR_CONTROLS payload (its first field)."""
    stamp: int = _STAMP.unpack_from(payload)[0]
    return stamp


@dataclass(frozen=True)
class Specs:
    """Every message of the simulator link, pre-resolved from the dialect."""
    hil_sensor: MessageSpec
    hil_gps: MessageSpec
    hil_state_quaternion: MessageSpec
    wind_cov: MessageSpec
    reference: MessageSpec
    status: MessageSpec
    actuator_controls: MessageSpec
    heartbeat: MessageSpec

    @staticmethod
    def from_dialect(dialect: ModuleType) -> Specs:
        return Specs(*(message_spec(dialect, n) for n in (
            "HIL_SENSOR", "HIL_GPS", "HIL_STATE_QUATERNION", "WIND_COV", "FTPPC_REFERENCE",
            "FTPPC_STATUS", "HIL_ACTUATOR_CONTROLS", "HEARTBEAT")))


class Link(Protocol):
    """The simulator link as the lockstep loop uses it (SimLink is the harness's)."""

    def exchange(self, outgoing: bytes) -> tuple[bytes | None, bytes]:
        """Send, then wait for this step's answer: (FTPPC_STATUS payload or None, HIL_ACTUATOR_CONTROLS payload)."""

    def offer(self, outgoing: bytes, time_usec: int, wait_s: float) -> tuple[bytes | None, bytes | None]:
        """Send, then wait at most wait_s for an answer stamped time_usec or later (None if none came)."""


class SimLink:
    """One lockstep exchange per controller step: send the step's messages, wait for the answer."""

    def __init__(self, transport: Transport, specs: Specs, step_timeout_s: float) -> None:
        self._t = transport
        self._timeout_s = step_timeout_s
        self._decoder = Decoder([specs.status, specs.actuator_controls])
        self._status_id = specs.status.msg_id
        self._actuator_id = specs.actuator_controls.msg_id
        self._pending: list[tuple[int, bytes]] = []

    def exchange(self, outgoing: bytes) -> tuple[bytes | None, bytes]:
        """Send, then wait for HIL_ACTUATOR_CONTROLS; returns (last FTPPC_STATUS payload before it, its payload)."""
        self._t.send(outgoing)
        status: bytes | None = None
        status_id, actuator_id = self._status_id, self._actuator_id
        wait_s = self._timeout_s   # the first wait is the whole step timeout: no clock read for it
        deadline = 0.0
        while True:
            pending = self._pending
            for i, (msg_id, payload) in enumerate(pending):
                if msg_id == status_id:
                    status = payload
                elif msg_id == actuator_id:
                    del pending[:i + 1]   # what came after it belongs to the next step
                    return status, payload
            pending.clear()
            if deadline:
                wait_s = deadline - time.monotonic()
                if wait_s <= 0.0:
                    raise LinkError(f"no HIL_ACTUATOR_CONTROLS from the autopilot within {self._timeout_s:g} s")
            else:
                deadline = time.monotonic() + wait_s
            try:
                self._pending = self._decoder.feed(self._t.recv(wait_s))
            except LinkSilent:
                # The transport saw only the rest of the wait; name the whole step timeout.
                raise LinkSilent(f"no answer from the autopilot within {self._timeout_s:g} s (link silent)") from None

    def offer(self, outgoing: bytes, time_usec: int, wait_s: float) -> tuple[bytes | None, bytes | None]:
        """Send, then wait at most wait_s for the HIL_ACTUATOR_CONTROLS of this step; (status, None) if none came.

        For an autopilot that does not answer every step (PX4 while it boots): silence for a step
        is not an error here, a closed link still is. An answer stamped before time_usec belongs
        to an earlier step and is dropped, so a late answer is never applied to the wrong step.
        """
        self._t.send(outgoing)
        status: bytes | None = None
        deadline = time.monotonic() + wait_s
        while True:
            while self._pending:
                msg_id, payload = self._pending.pop(0)
                if msg_id == self._status_id:
                    status = payload
                elif msg_id == self._actuator_id and _stamp(payload) >= time_usec:
                    return status, payload
            left = deadline - time.monotonic()
            if left <= 0.0:
                return status, None
            try:
                self._pending.extend(self._decoder.feed(self._t.recv(left)))
            except LinkSilent:
                return status, None

    def close(self) -> None:
        self._t.close()
