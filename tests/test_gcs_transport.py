"""The PX4 ground station's byte links (ftc_hil.link.gcs_transport) over real sockets and a pty:
what --gcs-url opens for a board in HITL, and the URLs it refuses."""
from __future__ import annotations

import os
import socket
import time
import tty

import pytest

from ftc_hil.link import gcs_transport
from ftc_hil.link.gcs_transport import Endpoint, parse_url
from ftc_hil.link.sim_link import LinkError

WAIT_S = 10.0


def _receive(t: gcs_transport.GcsTransport) -> bytes:
    deadline = time.monotonic() + WAIT_S
    while time.monotonic() < deadline:
        data = t.receive()
        if data:
            return data
        time.sleep(0.01)
    return b""


def test_urls_parse_to_their_endpoints() -> None:
    assert parse_url("udpin://0.0.0.0:14550") == Endpoint("udpin", host="0.0.0.0", port=14550)
    assert parse_url("udp://:14550") == Endpoint("udp", host="0.0.0.0", port=14550)
    assert parse_url("udpout://10.0.0.2:14550") == Endpoint("udpout", host="10.0.0.2", port=14550)
    assert parse_url("tcpout://127.0.0.1:5760") == Endpoint("tcpout", host="127.0.0.1", port=5760)
    assert parse_url("serial:///dev/ttyUSB1:57600") == Endpoint("serial", device="/dev/ttyUSB1", baud=57600)
    assert parse_url("serial:///dev/ttyUSB1").baud == gcs_transport.SERIAL_DEFAULT_BAUD


@pytest.mark.parametrize("url", ["tcpin://0.0.0.0:5760", "serial_flowcontrol:///dev/ttyUSB1:57600",
                                 "udpout://:14550", "serial://host:57600", "bogus"])
def test_urls_it_cannot_open_are_refused(url: str) -> None:
    with pytest.raises(ValueError):
        parse_url(url)
    with pytest.raises(LinkError, match="ground-station URL"):
        gcs_transport.open_url(url)


def test_udpin_answers_whoever_sent_last() -> None:
    probe = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    probe.bind(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    t = gcs_transport.open_url(f"udpin://127.0.0.1:{port}")
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as board:
        board.bind(("127.0.0.1", 0))
        board.settimeout(WAIT_S)
        t.send(b"lost")              # nobody has spoken yet: dropped, no error
        assert t.receive() == b""
        board.sendto(b"heartbeat", ("127.0.0.1", port))
        assert _receive(t) == b"heartbeat"
        t.send(b"answer")
        assert board.recv(100) == b"answer"
    t.close()


def test_udpout_sends_to_its_peer() -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as router:
        router.bind(("127.0.0.1", 0))
        router.settimeout(WAIT_S)
        t = gcs_transport.open_url(f"udpout://127.0.0.1:{router.getsockname()[1]}")
        t.send(b"heartbeat")
        data, addr = router.recvfrom(100)
        assert data == b"heartbeat"
        router.sendto(b"answer", addr)
        assert _receive(t) == b"answer"
        t.close()


def test_tcpout_carries_both_ways_and_a_closed_peer_is_a_lost_link() -> None:
    with socket.socket() as server:
        server.bind(("127.0.0.1", 0))
        server.listen(1)
        t = gcs_transport.open_url(f"tcpout://127.0.0.1:{server.getsockname()[1]}")
        conn, _ = server.accept()
        conn.settimeout(WAIT_S)
        t.send(b"heartbeat")
        assert conn.recv(100) == b"heartbeat"
        conn.sendall(b"answer")
        assert _receive(t) == b"answer"
        conn.close()
        with pytest.raises(LinkError, match="closed by the peer"):
            _receive(t)
        t.close()


def test_tcpout_without_a_server_says_so() -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    with pytest.raises(LinkError, match=f"cannot connect to TCP 127.0.0.1:{port}"):
        gcs_transport.open_url(f"tcpout://127.0.0.1:{port}")


def test_serial_over_a_pty() -> None:
    master, slave = os.openpty()
    tty.setraw(master)
    try:
        t = gcs_transport.open_url(f"serial://{os.ttyname(slave)}:57600")
        assert t.receive() == b""        # nothing yet: no wait, no error
        t.send(b"heartbeat")
        assert os.read(master, 100) == b"heartbeat"
        os.write(master, b"answer")
        assert _receive(t) == b"answer"
        t.close()
    finally:
        os.close(master)
        os.close(slave)
