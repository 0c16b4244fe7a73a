"""A real ftppc_sitl behind a TCP proxy that makes its FTPPC_STATUS lie: x1d := x1.

Usage (as the `ftppc_sitl` of a build dir, through a two-line shell wrapper):

    python lying_status_proxy.py REAL_FTPPC_SITL [ftppc_sitl arguments...]

The autopilot connects to the proxy, the proxy to the harness's --sim-port; every frame passes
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
    if "--sim-port" not in args:
        os.execv(real, [real, *args])
    i = _arg(args, "--sim-port")
    harness_port = int(args[i])
    dialect = mavlink_dialect.load()   # before the autopilot starts: no delay on its first steps
    listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    listener.bind(("127.0.0.1", 0))
    listener.listen(1)
    args[i] = str(listener.getsockname()[1])
    child = subprocess.Popen([real, *args], preexec_fn=_die_with_parent)  # safe: no threads
    signal.signal(signal.SIGTERM, lambda *_: (child.terminate(), sys.exit(0)))
    listener.settimeout(30.0)
    autopilot, _ = listener.accept()
    harness = socket.create_connection(("127.0.0.1", harness_port), timeout=30.0)
    for s in (autopilot, harness):
        s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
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
