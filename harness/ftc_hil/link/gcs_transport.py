"""Byte links for the PX4 ground station (autopilot.px4.Px4Gcs): UDP, TCP client, serial port.

The ground station polls its link once per simulated step, so every transport here is
non-blocking: `receive()` returns what has arrived (b"" when nothing has) and `send()` never
waits for a peer that is not there yet. PX4 SITL's onboard link is UDP on known ports
(`UdpGcsTransport` with its peer given); a Pixhawk in HITL is reached by a connection URL in
MAVSDK's form (`open_url`): `udpin://HOST:PORT` (listen, answer whoever sends, as behind a MAVLink
router), `udpout://HOST:PORT`, `tcpout://HOST:PORT` (a router's TCP server) or
`serial:///dev/DEVICE[:BAUD]` (a telemetry radio).
"""
from __future__ import annotations

import re
import socket
from dataclasses import dataclass
from typing import Protocol

from ftc_hil.link.sim_link import LinkError, LinkSilent, SerialTransport

SERIAL_DEFAULT_BAUD = 57600     # MAVSDK's, and a SiK telemetry radio's
_URL = re.compile(r"(?P<scheme>udp|udpin|udpout|tcp|tcpout|serial)://"
                  r"(?:(?P<host>[^\s:/]*):(?P<port>[0-9]{1,5})|(?P<device>/[^\s:]+)(?::(?P<baud>[0-9]{1,7}))?)")
_LISTEN = ("udp", "udpin")


class GcsTransport(Protocol):
    def send(self, data: bytes) -> None: ...
    def receive(self) -> bytes: ...
    def close(self) -> None: ...


@dataclass(frozen=True)
class Endpoint:
    """A parsed connection URL: a network address or a serial device."""
    scheme: str
    host: str = ""
    port: int = 0
    device: str = ""
    baud: int = SERIAL_DEFAULT_BAUD


def parse_url(url: str) -> Endpoint:
    """The endpoint of a URL this module can open; ValueError names what it cannot."""
    m = _URL.fullmatch(url)
    if m is None:
        raise ValueError("the PX4 ground station opens udpin://HOST:PORT, udpout://HOST:PORT, tcpout://HOST:PORT "
                         "or serial:///dev/DEVICE[:BAUD]")
    scheme = m["scheme"]
    if scheme == "serial":
        if m["device"] is None:
            raise ValueError(f"{scheme}:// needs a device path")
        return Endpoint(scheme, device=m["device"], baud=int(m["baud"] or SERIAL_DEFAULT_BAUD))
    if m["port"] is None:
        raise ValueError(f"{scheme}:// needs HOST:PORT")
    host = m["host"] or ("0.0.0.0" if scheme in _LISTEN else "")
    if not host:
        raise ValueError(f"{scheme}:// needs a host to connect to")
    return Endpoint(scheme, host=host, port=int(m["port"]))


class UdpGcsTransport:
    """UDP: bound to bind_addr, sending to peer (None: to whoever sent last, udpin's way)."""

    def __init__(self, bind_addr: tuple[str, int], peer: tuple[str, int] | None, follow_sender: bool = True) -> None:
        self._sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self._sock.bind(bind_addr)
        except OSError as err:
            self._sock.close()
            raise LinkError(f"cannot listen on UDP {bind_addr[0]}:{bind_addr[1]}: {err.strerror}") from None
        self._sock.setblocking(False)
        self._peer = peer
        self._follow = follow_sender

    def send(self, data: bytes) -> None:
        if self._peer is None:
            return          # nobody has spoken yet: the start-up waits for the autopilot's heartbeat
        try:
            self._sock.sendto(data, self._peer)
        except OSError:
            pass            # nobody listening yet: the autopilot still booting

    def receive(self) -> bytes:
        try:
            data, addr = self._sock.recvfrom(65536)
        except OSError:     # nothing waiting (BlockingIOError), or an ICMP error from an earlier send
            return b""
        if self._follow:
            self._peer = addr   # answer where the autopilot sends from
        return data

    def close(self) -> None:
        self._sock.close()


class TcpClientGcsTransport:
    """TCP to a server (a MAVLink router's, e.g. mavlink-routerd's 5760)."""

    def __init__(self, host: str, port: int, connect_timeout_s: float = 10.0) -> None:
        try:
            self._sock = socket.create_connection((host, port), timeout=connect_timeout_s)
        except OSError as err:
            raise LinkError(f"cannot connect to TCP {host}:{port}: {err.strerror or err}") from None
        self._sock.setblocking(False)
        self.where = f"TCP {host}:{port}"

    def send(self, data: bytes) -> None:
        try:
            self._sock.sendall(data)
        except BlockingIOError:
            raise LinkError(f"ground-station link {self.where}: the peer reads nothing") from None
        except OSError as err:
            raise LinkError(f"ground-station link {self.where} lost: {err.strerror or err}") from None

    def receive(self) -> bytes:
        try:
            data = self._sock.recv(65536)
        except BlockingIOError:
            return b""
        except OSError as err:
            raise LinkError(f"ground-station link {self.where} lost: {err.strerror or err}") from None
        if not data:
            raise LinkError(f"ground-station link {self.where} closed by the peer")
        return data

    def close(self) -> None:
        self._sock.close()


class SerialGcsTransport:
    """A serial port (a telemetry radio), raw, as the simulator link's serial port."""

    def __init__(self, device: str, baud: int) -> None:
        self._port = SerialTransport(device, baud)

    def send(self, data: bytes) -> None:
        self._port.send(data)

    def receive(self) -> bytes:
        try:
            return self._port.recv(0.0)
        except LinkSilent:
            return b""

    def close(self) -> None:
        self._port.close()


def open_url(url: str) -> GcsTransport:
    """The transport a connection URL names (parse_url's forms); raises LinkError if it cannot open."""
    try:
        ep = parse_url(url)
    except ValueError as err:
        raise LinkError(f"ground-station URL {url}: {err}") from None
    if ep.scheme == "serial":
        return SerialGcsTransport(ep.device, ep.baud)
    if ep.scheme in _LISTEN:
        return UdpGcsTransport((ep.host, ep.port), None)
    if ep.scheme == "udpout":
        return UdpGcsTransport(("0.0.0.0", 0), (ep.host, ep.port), follow_sender=False)
    return TcpClientGcsTransport(ep.host, ep.port)
