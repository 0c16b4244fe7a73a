"""A scripted stand-in for PX4 SITL, over the same sockets PX4 uses (no PX4 in CI).

Run as a build's `bin/px4` (`px4 -d -i N ETC`, through a two-line shell wrapper): it connects
to the simulator on TCP 4560 + N, answers every HIL_SENSOR with HIL_ACTUATOR_CONTROLS (the
trim controls the script gives), and plays PX4's onboard MAVLink link on UDP 14580 + N -> 14540
+ N on the simulator's clock: HEARTBEAT (armed flag, custom main mode), SYS_STATUS (pre-arm bit
once the script's estimator is ready), LOCAL_POSITION_NED (the simulator's velocity), and it
answers PARAM_REQUEST_READ, PARAM_SET, MAV_CMD_DO_SET_MODE (only with attitude set-points
streaming, as PX4), MAV_CMD_COMPONENT_ARM_DISARM and MAV_CMD_INJECT_FAILURE.

As a board in HITL (`fake_px4.py --hitl-sim-fd FD --hitl-gcs HOST:PORT`): the simulator link is
the inherited fd (a pty's master end, whose other end the harness opens as its serial port) and
the onboard link sends from a UDP port of its own to HOST:PORT, with system id 1.

The script is JSON in $FAKE_PX4_SCRIPT (see Script); what the fake saw goes to
$FAKE_PX4_RECORD as JSON when it ends.
"""
from __future__ import annotations

import json
import os
import select
import signal
import socket
import sys
import time
from dataclasses import asdict, dataclass, field

os.environ.setdefault("MAVLINK20", "1")

from ftc_hil.link import mavlink_dialect

INT32, REAL32 = 6, 9


@dataclass
class Script:
    heartbeat: bool = True
    ready_at_s: float = 2.0              # SYS_STATUS pre-arm bit from here
    velocity_error_mps: float = 0.0      # added to the reported estimator velocity
    arm_result: int = 0                  # MAV_RESULT for arming
    arm_text: str = ""                   # STATUSTEXT sent with a refused arm
    inject_result: int = 0
    inject_acks: int = 1                 # ACKs sent per MAV_CMD_INJECT_FAILURE
    # ACKs for MAV_CMD_EXTERNAL_WIND_ESTIMATE, in order: PX4 of 2026-03 sends EKF2's ACCEPTED and
    # commander's UNSUPPORTED (it does not list the command among those others handle)
    wind_results: list[int] = field(default_factory=lambda: [0, 3])
    params: dict[str, list[float]] = field(default_factory=lambda: {"SYS_FAILURE_EN": [0.0, INT32]})
    controls: list[float] = field(default_factory=lambda: [0.0, 0.0, 0.0, 0.5])
    vanish_armed_s: float | None = None  # this long after arming the fake exits (both links gone)


@dataclass
class Record:
    params_set: dict[str, float] = field(default_factory=dict)
    commands: list[list[float]] = field(default_factory=list)      # [t_s, command, p1, p2, p3, p4, armed]
    setpoint_times_s: list[float] = field(default_factory=list)
    first_sensor_s: float | None = None
    steps: int = 0


def _encode(value: float, ptype: int) -> float:
    import struct
    return struct.unpack("<f", struct.pack("<i", int(value)))[0] if ptype == INT32 else value


def _decode(raw: float, ptype: int) -> float:
    import struct
    return float(struct.unpack("<i", struct.pack("<f", raw))[0]) if ptype == INT32 else raw


class _TcpSim:
    """PX4 SITL's simulator link: PX4 connects to the simulator's TCP port."""

    def __init__(self, port: int) -> None:
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=30.0)
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

    def fileno(self) -> int:
        return self.sock.fileno()

    def read(self) -> bytes:
        return self.sock.recv(65536)

    def write(self, data: bytes) -> None:
        self.sock.sendall(data)


class _SerialSim:
    """A board's USB serial port in HITL: here the master end of a pty (its fd inherited)."""

    def __init__(self, fd: int) -> None:
        self.fd = fd

    def fileno(self) -> int:
        return self.fd

    def read(self) -> bytes:
        try:
            return os.read(self.fd, 65536)
        except OSError:         # EIO: the harness closed its end
            return b""

    def write(self, data: bytes) -> None:
        view = memoryview(data)
        while view:
            view = view[os.write(self.fd, view):]


class FakePx4:
    def __init__(self, sim: _TcpSim | _SerialSim, gcs_bind: tuple[str, int], gcs: tuple[str, int], sysid: int,
                 script: Script) -> None:
        self.d = mavlink_dialect.load()
        self.script, self.rec = script, Record()
        self.sysid = sysid
        self.sim = sim
        self.udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.udp.bind(gcs_bind)
        self.udp.setblocking(False)
        self.gcs = gcs
        self.sim_mav = self.d.MAVLink(None, srcSystem=self.sysid, srcComponent=1)
        self.gcs_mav = self.d.MAVLink(None, srcSystem=self.sysid, srcComponent=1)
        for m in (self.sim_mav, self.gcs_mav):
            m.robust_parsing = True
        self.t_s = 0.0
        self.armed = False
        self.armed_at_s = 0.0
        self.main_mode = 4
        self.velocity = (0.0, 0.0, 0.0)
        self.next_hb = self.next_status = self.next_pos = 0.0

    def _to_gcs(self, msg: object) -> None:
        try:
            self.udp.sendto(msg.pack(self.gcs_mav), self.gcs)  # type: ignore[attr-defined]
        except OSError:
            pass

    def _ack(self, command: int, result: int) -> None:
        self._to_gcs(self.d.MAVLink_command_ack_message(command, result, 0, 0, 255, 190))

    def _param_value(self, name: str) -> None:
        value, ptype = self.script.params[name]
        self._to_gcs(self.d.MAVLink_param_value_message(name.encode(), _encode(value, int(ptype)), int(ptype), 1, 0))

    def _gcs_message(self, msg: object) -> None:
        kind = msg.get_type()  # type: ignore[attr-defined]
        if kind == "PARAM_REQUEST_READ":
            if msg.param_id in self.script.params:  # type: ignore[attr-defined]
                self._param_value(msg.param_id)  # type: ignore[attr-defined]
        elif kind == "PARAM_SET":
            name, ptype = msg.param_id, msg.param_type  # type: ignore[attr-defined]
            value = _decode(msg.param_value, ptype)  # type: ignore[attr-defined]
            self.script.params[name] = [value, ptype]
            self.rec.params_set[name] = value
            self._param_value(name)
        elif kind == "SET_ATTITUDE_TARGET":
            self.rec.setpoint_times_s.append(self.t_s)
        elif kind == "COMMAND_LONG":
            c = msg.command  # type: ignore[attr-defined]
            self.rec.commands.append([self.t_s, c, msg.param1, msg.param2, msg.param3,  # type: ignore[attr-defined]
                                      msg.param4, float(self.armed)])  # type: ignore[attr-defined]
            if c == 176:
                recent = [t for t in self.rec.setpoint_times_s if t > self.t_s - 1.0]
                ok = len(recent) >= 10 and int(msg.param2) == 6  # type: ignore[attr-defined]
                if ok:
                    self.main_mode = 6
                self._ack(c, 0 if ok else 2)
            elif c == 400:
                if self.script.arm_text:
                    self._to_gcs(self.d.MAVLink_statustext_message(3, self.script.arm_text.encode()))
                if self.script.arm_result == 0:
                    self.armed = msg.param1 == 1.0  # type: ignore[attr-defined]
                    self.armed_at_s = self.t_s
                self._ack(c, self.script.arm_result)
            elif c == 43004:
                for result in self.script.wind_results:
                    self._ack(c, result)
            elif c == 420:
                for _ in range(self.script.inject_acks):
                    self._ack(c, self.script.inject_result)

    def _periodic(self) -> None:
        d = self.d
        if self.script.heartbeat and self.t_s >= self.next_hb:
            base = d.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED | (d.MAV_MODE_FLAG_SAFETY_ARMED if self.armed else 0)
            self._to_gcs(d.MAVLink_heartbeat_message(d.MAV_TYPE_FIXED_WING, d.MAV_AUTOPILOT_PX4, base,
                                                     self.main_mode << 16, d.MAV_STATE_STANDBY, 3))
            self.next_hb += 1.0
        if self.t_s >= self.next_status:
            health = 0x10000000 if self.t_s >= self.script.ready_at_s else 0
            self._to_gcs(d.MAVLink_sys_status_message(0, 0, health, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0))
            self.next_status += 0.5
        if self.t_s >= self.next_pos:
            vn, ve, vd = self.velocity
            self._to_gcs(d.MAVLink_local_position_ned_message(int(self.t_s * 1000), 0.0, 0.0, 0.0,
                                                              vn + self.script.velocity_error_mps, ve, vd))
            self.next_pos += 0.1

    def run(self) -> None:
        while True:
            ready, _, _ = select.select([self.sim, self.udp], [], [], 10.0)
            if not ready:
                return
            if self.udp in ready:
                while True:
                    try:
                        data = self.udp.recv(65536)
                    except BlockingIOError:
                        break
                    for msg in self.gcs_mav.parse_buffer(data) or []:
                        self._gcs_message(msg)
            if self.sim in ready:
                data = self.sim.read()
                if not data:
                    return
                for msg in self.sim_mav.parse_buffer(data) or []:
                    self._sim_message(msg)

    def _sim_message(self, msg: object) -> None:
        kind = msg.get_type()  # type: ignore[attr-defined]
        if kind == "HIL_STATE_QUATERNION":
            self.velocity = (msg.vx / 100.0, msg.vy / 100.0, msg.vz / 100.0)  # type: ignore[attr-defined]
        elif kind == "HIL_SENSOR":
            t_us = msg.time_usec  # type: ignore[attr-defined]
            self.t_s = t_us * 1e-6
            if self.rec.first_sensor_s is None:
                self.rec.first_sensor_s = self.t_s
            self.rec.steps += 1
            vanish = self.script.vanish_armed_s
            if vanish is not None and self.armed and self.t_s - self.armed_at_s >= vanish:
                raise SystemExit(0)
            self._periodic()
            controls = list(self.script.controls) + [0.0] * (16 - len(self.script.controls))
            mode = 128 if self.armed else 0
            out = self.d.MAVLink_hil_actuator_controls_message(t_us, controls, mode, 1)
            self.sim.write(out.pack(self.sim_mav))


def _endpoint(text: str) -> tuple[str, int]:
    host, port = text.rsplit(":", 1)
    return host, int(port)


def main() -> int:
    args = sys.argv[1:]
    script = Script(**json.loads(os.environ.get("FAKE_PX4_SCRIPT", "{}")))
    if "--hitl-sim-fd" in args:
        # A board in HITL: the simulator link on the inherited pty fd, the ground station on UDP
        # from a port of its own to the harness's --gcs-url (as a radio behind a router), MAV_SYS_ID 1.
        sim: _TcpSim | _SerialSim = _SerialSim(int(args[args.index("--hitl-sim-fd") + 1]))
        fake = FakePx4(sim, ("127.0.0.1", 0), _endpoint(args[args.index("--hitl-gcs") + 1]), 1, script)
    else:
        instance = int(args[args.index("-i") + 1])
        # PX4 boots for a moment before it connects to the simulator.
        time.sleep(0.2)
        fake = FakePx4(_TcpSim(4560 + instance), ("127.0.0.1", 14580 + instance), ("127.0.0.1", 14540 + instance),
                       instance + 1, script)
    signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(SystemExit(0)))
    try:
        fake.run()
    finally:
        record = os.environ.get("FAKE_PX4_RECORD")
        if record:
            with open(record, "w") as f:
                json.dump(asdict(fake.rec), f)
    return 0


if __name__ == "__main__":
    sys.exit(main())
