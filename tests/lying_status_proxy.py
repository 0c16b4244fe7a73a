"""A real ftppc_sitl behind a TCP proxy that makes its FTPPC_STATUS lie: x1d := x1.

Usage (as the `ftppc_sitl` of a build dir, through a two-line shell wrapper):

    python lying_status_proxy.py REAL_FTPPC_SITL [ftppc_sitl arguments...]

The autopilot connects to the proxy (TCP), the proxy to the harness's --sim-unix socket or
--sim-port; every frame passes
unchanged except FTPPC_STATUS, whose reported reference is replaced by the measured angles (a
controller that claims to track whatever it flies). Anything but a flight (--list-params,
--help) goes straight to the real binary.
"""
from __future__ import annotations

import ctypes
import os
import select
import signal
import socket
import subprocess
import sys

os.environ.setdefault("MAVLINK20", "1")

from ftc_hil.link import mavlink_dialect

PR_SET_PDEATHSIG = 1


def _die_with_parent() -> None:
    ctypes.CDLL("libc.so.6").prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)


def _arg(args: list[str], name: str) -> int:
    return args.index(name) + 1


def main() -> int:
    real, args = sys.argv[1], sys.argv[2:]
    if "--sim-port" not in args and "--sim-unix" not in args:
        os.execv(real, [real, *args])
    dialect = mavlink_dialect.load()   # before the autopilot starts: no delay on its first steps
    listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    listener.bind(("127.0.0.1", 0))
    listener.listen(1)
    proxy_port = str(listener.getsockname()[1])
    harness_address: str | tuple[str, int]
    if "--sim-unix" in args:
        i = _arg(args, "--sim-unix")
        harness_address = args[i]
        args[i - 1:i + 1] = ["--sim-host", "127.0.0.1", "--sim-port", proxy_port]
    else:
        i = _arg(args, "--sim-port")
        harness_address = ("127.0.0.1", int(args[i]))
        args[i] = proxy_port
    child = subprocess.Popen([real, *args], preexec_fn=_die_with_parent)  # safe: no threads
    signal.signal(signal.SIGTERM, lambda *_: (child.terminate(), sys.exit(0)))
    listener.settimeout(30.0)
    autopilot, _ = listener.accept()
    if isinstance(harness_address, str):
        harness = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        harness.settimeout(30.0)
        harness.connect(harness_address)
    else:
        harness = socket.create_connection(harness_address, timeout=30.0)
        harness.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    autopilot.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    for s in (autopilot, harness):
        s.settimeout(None)
    parser = dialect.MAVLink(None)
    parser.robust_parsing = True
    packer = dialect.MAVLink(None)
    lies = 0
    while child.poll() is None:
        ready, _, _ = select.select([autopilot, harness], [], [], 1.0)
        if harness in ready:
            data = harness.recv(65536)
            if not data:
                break
            autopilot.sendall(data)
        if autopilot in ready:
            data = autopilot.recv(65536)
            if not data:
                break
            out = []
            for msg in parser.parse_buffer(data) or []:
                if msg.get_type() == "FTPPC_STATUS":
                    msg.x1d_rad = list(msg.x1_rad)
                    packer.srcSystem, packer.srcComponent = msg.get_srcSystem(), msg.get_srcComponent()
                    packer.seq = msg.get_seq()
                    out.append(msg.pack(packer))
                    lies += 1
                else:
                    out.append(bytes(msg.get_msgbuf()))
            harness.sendall(b"".join(out))
    print(f"lying_status_proxy: {lies} FTPPC_STATUS rewritten", file=sys.stderr)
    child.terminate()
    return child.wait()


if __name__ == "__main__":
    sys.exit(main())
