"""PX4 as the autopilot: the SITL process, the ground-station link, and the start-up to the release.

Everything goes through standard MAVLink, as a ground station and a pilot would do it:

- the process: PX4 SITL from a build dir (`--px4-build`, `FTPPC_PX4_BUILD`), in a working dir of
  its own with a copy of the build's `etc/` plus this project's airframe, on a free instance
  (so free ports), in lockstep with the harness as its simulator;
- the link: PX4's onboard MAVLink instance (UDP 14540 + instance), or for a board in HITL a
  second link by URL (ftc_hil.link.gcs_transport), driven from the lockstep loop on simulated
  time (PX4 SITL counts its timeouts in simulated time: set-points sent on wall time arrive too
  rarely and trip its offboard-loss failsafe);
- the start-up (`Startup`): heartbeat, parameters, estimator ready on the held plant, the
  scenario's steady wind told to EKF2, OFFBOARD with attitude set-points streaming, arm; then the
  release: the plant flies PX4's outputs.

`Startup` sees PX4 only through `GcsView` and acts only through `GcsLink`, so it runs the same
against PX4 and against the scripted fake autopilot of tests/test_px4_startup.py.
"""
from __future__ import annotations

import ctypes
import enum
import fcntl
import math
import os
import shutil
import signal
import socket
import struct
import subprocess
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from ftc_hil import paths
from ftc_hil.link.gcs_transport import GcsTransport, UdpGcsTransport

SIM_MODEL = "ftc_aerosonde"
AIRFRAME_GLOB = "22100_ftc_aerosonde*"          # the airframe and its .post file
AIRFRAME_DIR = paths.REPO_ROOT / "px4_module" / "airframes"
BUILD_ENV = "FTPPC_PX4_BUILD"
SITL_SPAWNS = ("--autopilot px4 starts PX4 SITL itself (a PX4 started by hand: --no-spawn without --autopilot px4; "
               "a board in HITL: --autopilot px4 --serial DEVICE --gcs-url URL)")
HITL_NEEDS_GCS = ("--autopilot px4 --serial (a board in HITL) needs a ground-station link beside the serial "
                  "simulator link: --gcs-url URL, e.g. serial:///dev/ttyUSB1:57600 or udpin://0.0.0.0:14550")
# PX4 SITL instances 0..9 have ports of their own (above 9 the onboard link's remote port is
# shared); 0 is left to a user's own PX4.
INSTANCES = range(1, 10)
GCS_SYS_ID, GCS_COMP_ID = 255, 190
# Topics the run's ULog holds, with PX4's logging interval in ms (0: every sample). PX4 reads
# etc/logging/logger_topics.txt from its working dir; the file replaces PX4's default set, so
# it names the module's status (every step) and what a reader needs beside it.
LOGGED_TOPICS = (("ftppc_status", 0), ("vehicle_command", 0), ("vehicle_command_ack", 0),
                 ("vehicle_attitude", 20), ("vehicle_local_position", 20), ("vehicle_attitude_setpoint", 20),
                 ("wind", 100), ("airspeed_validated", 50), ("vehicle_status", 200),
                 ("vehicle_control_mode", 200), ("estimator_status", 200), ("actuator_servos", 20),
                 ("estimator_states", 100), ("estimator_sensor_bias", 100), ("estimator_innovations", 100),
                 ("sensor_combined", 0), ("vehicle_magnetometer", 100), ("vehicle_gps_position", 100),
                 ("estimator_aid_src_gnss_pos", 0), ("estimator_aid_src_gnss_vel", 0), ("estimator_status_flags", 0))

MAV_CMD_DO_SET_MODE = 176
MAV_CMD_COMPONENT_ARM_DISARM = 400
MAV_CMD_INJECT_FAILURE = 420
MAV_CMD_EXTERNAL_WIND_ESTIMATE = 43004      # MAVLink development.xml; PX4's EKF2 takes it while landed
MAV_MODE_FLAG_SAFETY_ARMED = 128
MAV_MODE_FLAG_CUSTOM_MODE_ENABLED = 1
PX4_MAIN_MODE_OFFBOARD = 6
ARM_FORCE_MAGIC = 21196      # MAV_CMD_COMPONENT_ARM_DISARM p2: arm without PX4's take-off checks
MAV_RESULT_ACCEPTED = 0
MAV_RESULT_NAMES = {0: "ACCEPTED", 1: "TEMPORARILY_REJECTED", 2: "DENIED", 3: "UNSUPPORTED", 4: "FAILED",
                    5: "IN_PROGRESS", 6: "CANCELLED"}
MAV_SYS_STATUS_PREARM_CHECK = 0x10000000
ATTITUDE_TARGET_IGNORE_RATES = 7            # type_mask: body rates ignored, attitude and thrust used


class Px4Error(Exception):
    """PX4 could not be started or brought to the release (the run exits 3)."""


def px4_binary(build_dir: Path) -> Path:
    exe = Path(build_dir) / "bin" / "px4"
    if not exe.is_file():
        raise Px4Error(f"no PX4 SITL build at {build_dir} (expected bin/px4; --px4-build or {BUILD_ENV}, "
                       "see px4_module/README.md)")
    return exe


def _port_free(port: int, kind: int) -> bool:
    with socket.socket(socket.AF_INET, kind) as s:
        try:
            s.bind(("127.0.0.1", port))
        except OSError:
            return False
    return True


def instance_ports(instance: int) -> dict[str, tuple[int, int]]:
    """(port, socket kind) of each link a SITL instance opens (PX4's px4-rc.mavlink, rcS)."""
    tcp, udp = socket.SOCK_STREAM, socket.SOCK_DGRAM
    return {"simulator": (4560 + instance, tcp), "onboard_remote": (14540 + instance, udp),
            "onboard_local": (14580 + instance, udp), "gcs_local": (18570 + instance, udp),
            "payload_local": (14280 + instance, udp), "gimbal_local": (13030 + instance, udp)}


def _instance_held(n: int) -> bool:
    """A running PX4 instance n holds an flock on /tmp/px4_lock-n (PX4's posix main.cpp); a file
    a killed PX4 left behind is not locked."""
    try:
        fd = os.open(f"/tmp/px4_lock-{n}", os.O_RDWR)
    except OSError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        fcntl.flock(fd, fcntl.LOCK_UN)
        return False
    except OSError:
        return True
    finally:
        os.close(fd)


def free_instance() -> int:
    """An instance whose every port is free and that no running PX4 holds."""
    for n in INSTANCES:
        if _instance_held(n):
            continue
        if all(_port_free(port, kind) for port, kind in instance_ports(n).values()):
            return n
    raise Px4Error(f"no free PX4 SITL instance among {INSTANCES.start}..{INSTANCES.stop - 1} (ports in use)")


def _die_with_parent() -> None:
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL, 0, 0, 0)   # PR_SET_PDEATHSIG


class Px4Process:
    """One PX4 SITL in work_dir: etc/ copied from the build with the project's airframe added."""

    def __init__(self, build_dir: Path, work_dir: Path, instance: int) -> None:
        self.exe = px4_binary(build_dir)
        self.build_dir = Path(build_dir)
        self.work_dir = Path(work_dir)
        self.instance = instance
        self._proc: subprocess.Popen[bytes] | None = None

    @property
    def sim_port(self) -> int:
        return 4560 + self.instance

    @property
    def gcs_port(self) -> int:
        """Where PX4's onboard link sends (the harness listens here)."""
        return 14540 + self.instance

    @property
    def px4_gcs_port(self) -> int:
        """Where PX4's onboard link listens."""
        return 14580 + self.instance

    @property
    def system_id(self) -> int:
        return self.instance + 1          # PX4 SITL: MAV_SYS_ID = instance + 1

    @property
    def log_path(self) -> Path:
        return self.work_dir / "px4.log"

    def prepare(self) -> Path:
        etc = self.work_dir / "etc"
        shutil.copytree(self.build_dir / "etc", etc, symlinks=True)
        airframes = etc / "init.d-posix" / "airframes"
        found = sorted(AIRFRAME_DIR.glob(AIRFRAME_GLOB))
        if not found:
            raise Px4Error(f"no airframe {AIRFRAME_GLOB} in {AIRFRAME_DIR}")
        for f in found:
            shutil.copy(f, airframes / f.name)
        logging = self.work_dir / "etc" / "logging"
        logging.mkdir(parents=True, exist_ok=True)
        (logging / "logger_topics.txt").write_text("".join(f"{t} {ms}\n" for t, ms in LOGGED_TOPICS))
        return etc

    def start(self) -> None:
        etc = self.prepare()
        env = dict(os.environ, PX4_SIM_MODEL=SIM_MODEL, HEADLESS="1")
        with self.log_path.open("wb") as log:
            try:
                self._proc = subprocess.Popen([str(self.exe), "-d", "-i", str(self.instance), str(etc)],
                                              cwd=self.work_dir, env=env, stdin=subprocess.DEVNULL, stdout=log,
                                              stderr=subprocess.STDOUT, start_new_session=True,
                                              preexec_fn=_die_with_parent)  # safe: no threads yet
            except OSError as err:
                raise Px4Error(f"cannot start {self.exe}: {err.strerror}") from None

    def alive(self) -> bool:
        return self._proc is not None and self._proc.poll() is None

    def last_line(self) -> str:
        try:
            lines = self.log_path.read_text(errors="replace").strip().splitlines()
        except OSError:
            return ""
        return lines[-1] if lines else ""

    def exit_description(self) -> str:
        if self._proc is None:
            return "PX4 never started"
        code = self._proc.poll()
        if code is None:
            return "PX4 still running"
        how = f"signal {-code}" if code < 0 else f"status {code}"
        last = self.last_line()
        return f"PX4 exited with {how}" + (f" ({last})" if last else "")

    def ulog_files(self) -> list[Path]:
        return sorted((self.work_dir / "log").glob("**/*.ulg"))

    def stop(self, timeout_s: float = 10.0) -> None:
        proc = self._proc
        if proc is None or proc.poll() is not None:
            return
        for sig in (signal.SIGTERM, signal.SIGKILL):
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                return
            try:
                proc.wait(timeout_s)
                return
            except subprocess.TimeoutExpired:
                continue


# ---------------------------------------------------------------- the ground-station link

@dataclass
class GcsView:
    """What the harness has heard from PX4 so far (kept by Px4Gcs, read by Startup)."""
    heartbeats: int = 0
    base_mode: int = 0
    custom_mode: int = 0
    sensors_health: int = 0
    velocity_ned_mps: tuple[float, float, float] | None = None
    params: dict[str, tuple[float, int]] = field(default_factory=dict)     # name -> (raw float, type)
    acks: dict[int, list[int]] = field(default_factory=dict)                # command -> results, in order
    texts: list[str] = field(default_factory=list)

    @property
    def armed(self) -> bool:
        return bool(self.base_mode & MAV_MODE_FLAG_SAFETY_ARMED)

    @property
    def main_mode(self) -> int:
        return (self.custom_mode >> 16) & 0xFF


class GcsLink(Protocol):
    view: GcsView

    def send(self, msg: Any) -> None: ...
    def poll(self) -> None: ...


MAV_PARAM_TYPE_INT32 = 6
MAV_PARAM_TYPE_REAL32 = 9


def encode_param(value: float, param_type: int) -> float:
    """PX4 sends and takes integer parameters bytewise in the float field."""
    if param_type == MAV_PARAM_TYPE_INT32:
        return float(struct.unpack("<f", struct.pack("<i", round(value)))[0])
    return float(value)


def decode_param(raw: float, param_type: int) -> float:
    if param_type == MAV_PARAM_TYPE_INT32:
        return float(struct.unpack("<i", struct.pack("<f", raw))[0])
    return raw


class Px4Gcs:
    """A MAVLink ground station on a non-blocking byte link: the lockstep loop polls it every step.

    target_system None: the first autopilot whose heartbeat arrives (a board behind a router or a
    radio, whatever its MAV_SYS_ID); until then nothing from any other system is taken."""

    def __init__(self, dialect: Any, transport: GcsTransport, target_system: int | None) -> None:
        self.dialect = dialect
        self.view = GcsView()
        self.target_system = target_system
        self._t = transport
        self._mav = dialect.MAVLink(None, srcSystem=GCS_SYS_ID, srcComponent=GCS_COMP_ID)
        self._mav.robust_parsing = True

    @classmethod
    def udp(cls, dialect: Any, listen_port: int, px4_port: int, target_system: int,
            host: str = "127.0.0.1") -> Px4Gcs:
        """PX4 SITL's onboard link: listen on listen_port, send to px4_port (then where PX4 sends from)."""
        return cls(dialect, UdpGcsTransport((host, listen_port), (host, px4_port)), target_system)

    def send(self, msg: Any) -> None:
        data = msg.pack(self._mav)
        self._mav.seq = (self._mav.seq + 1) % 256
        self._t.send(data)

    def poll(self) -> None:
        """Take everything that has arrived; raises LinkError if a stream link is lost."""
        while True:
            data = self._t.receive()
            if not data:
                return
            for msg in self._mav.parse_buffer(data) or []:
                self._take(msg)

    def _is_target(self, msg: Any) -> bool:
        if self.target_system is None and msg.get_type() == "HEARTBEAT" and msg.get_srcComponent() == 1 \
                and msg.autopilot != self.dialect.MAV_AUTOPILOT_INVALID:
            self.target_system = msg.get_srcSystem()
        return bool(msg.get_srcSystem() == self.target_system)

    def _take(self, msg: Any) -> None:
        if not self._is_target(msg):
            return
        v, kind = self.view, msg.get_type()
        if kind == "HEARTBEAT" and msg.get_srcComponent() == 1:
            v.heartbeats += 1
            v.base_mode, v.custom_mode = msg.base_mode, msg.custom_mode
        elif kind == "SYS_STATUS":
            v.sensors_health = msg.onboard_control_sensors_health
        elif kind == "LOCAL_POSITION_NED":
            v.velocity_ned_mps = (msg.vx, msg.vy, msg.vz)
        elif kind == "PARAM_VALUE":
            name = msg.param_id.rstrip("\x00") if isinstance(msg.param_id, str) else msg.param_id
            v.params[name] = (msg.param_value, msg.param_type)
        elif kind == "COMMAND_ACK":
            v.acks.setdefault(msg.command, []).append(msg.result)
        elif kind == "STATUSTEXT":
            v.texts.append(msg.text.rstrip("\x00"))

    @property
    def _target(self) -> int:
        return self.target_system or 0      # 0: broadcast, before the autopilot is known

    # ---- messages
    def heartbeat(self) -> None:
        d = self.dialect
        self.send(d.MAVLink_heartbeat_message(d.MAV_TYPE_GCS, d.MAV_AUTOPILOT_INVALID, 0, 0, d.MAV_STATE_ACTIVE, 3))

    def command(self, command: int, *params: float) -> None:
        p = list(params) + [0.0] * (7 - len(params))
        self.send(self.dialect.MAVLink_command_long_message(self._target, 1, command, 0, *p))

    def request_param(self, name: str) -> None:
        self.send(self.dialect.MAVLink_param_request_read_message(self._target, 1, name.encode(), -1))

    def set_param(self, name: str, value: float, param_type: int) -> None:
        self.send(self.dialect.MAVLink_param_set_message(self._target, 1, name.encode(),
                                                         encode_param(value, param_type), param_type))

    def attitude_target(self, time_boot_ms: int, q: tuple[float, float, float, float], thrust: float) -> None:
        self.send(self.dialect.MAVLink_set_attitude_target_message(
            time_boot_ms, self._target, 1, ATTITUDE_TARGET_IGNORE_RATES, list(q), 0.0, 0.0, 0.0, thrust))

    def close(self) -> None:
        self._t.close()


# ---------------------------------------------------------------- start-up state machine

class Phase(enum.Enum):
    CONNECT = "waiting for PX4's heartbeat"
    PARAMS = "setting parameters"
    ESTIMATOR = "waiting for PX4's estimator on the held plant"
    WIND = "telling EKF2 the wind"
    OFFBOARD = "selecting OFFBOARD"
    ARM = "arming"
    RELEASED = "released"


@dataclass(frozen=True)
class StartupConfig:
    """Limits in simulated seconds (PX4 runs on the harness's clock)."""
    connect_s: float = 30.0
    params_s: float = 30.0
    estimator_s: float = 120.0
    wind_s: float = 10.0
    offboard_s: float = 10.0
    arm_s: float = 10.0
    min_boot_s: float = 8.0                 # no arming before the estimator has had this long
    velocity_tolerance_mps: float = 0.5     # estimator velocity within this of the truth...
    velocity_settled_s: float = 3.0         # ...for this long
    retry_s: float = 1.0                    # an unanswered request goes out again after this
    # How well the ground station knows the scenario's steady wind (a forecast, not the plant's
    # gusts): EKF2 starts its wind states there instead of on its zero-sideslip guess.
    wind_speed_accuracy_mps: float = 0.1
    wind_direction_accuracy_deg: float = 10.0


CALM_FROM_DEG = 45.0


def external_wind_params(wind_ned_mps: tuple[float, float, float], config: StartupConfig) -> tuple[float, ...]:
    """MAV_CMD_EXTERNAL_WIND_ESTIMATE's params 1-4: speed [m/s], its accuracy [m/s], the direction
    the wind blows from [deg, 0 = north] and its accuracy [deg]. EKF2 makes the speed's variance
    the one along the direction and the direction's times the speed squared the one across it, so
    a calm has nothing across: it goes in as from the north-east, which gives north and east half
    the speed's variance each (from the north, EKF2 would take the east component as exact)."""
    north, east = wind_ned_mps[0], wind_ned_mps[1]
    speed = math.hypot(north, east)
    from_deg = math.degrees(math.atan2(-east, -north)) % 360.0 if speed > 0.0 else CALM_FROM_DEG
    return (speed, config.wind_speed_accuracy_mps, from_deg, config.wind_direction_accuracy_deg)


class StartupFailed(Exception):
    """One line: what PX4 did not do, in which phase, by when."""


@dataclass
class Startup:
    """Boot -> parameters -> estimator -> wind -> OFFBOARD -> arm -> released, driven once per step."""
    gcs: Any                                            # GcsLink plus the message helpers of Px4Gcs
    settings: list[tuple[str, float, int | None]]       # (name, value, type or None to ask PX4)
    wind_ned_mps: tuple[float, float, float] = (0.0, 0.0, 0.0)     # the scenario's steady wind
    config: StartupConfig = field(default_factory=StartupConfig)
    phase: Phase = Phase.CONNECT
    phase_since_s: float = 0.0
    log: list[tuple[float, str]] = field(default_factory=list)
    _pending: int = 0
    _sent_at_s: float = -math.inf
    _settled_since_s: float | None = None
    _acks_before: int = 0

    def _enter(self, phase: Phase, t_s: float) -> None:
        self.log.append((t_s, phase.name))
        self.phase, self.phase_since_s, self._sent_at_s = phase, t_s, -math.inf

    def _limit(self) -> float:
        c = self.config
        return {Phase.CONNECT: c.connect_s, Phase.PARAMS: c.params_s, Phase.ESTIMATOR: c.estimator_s,
                Phase.WIND: c.wind_s, Phase.OFFBOARD: c.offboard_s, Phase.ARM: c.arm_s}.get(self.phase, math.inf)

    def _due(self, t_s: float) -> bool:
        if t_s - self._sent_at_s >= self.config.retry_s:
            self._sent_at_s = t_s
            return True
        return False

    def _fail(self, t_s: float, why: str) -> StartupFailed:
        texts = [t for t in self.gcs.view.texts[-3:] if t]
        said = f"; PX4 said: {' | '.join(texts)}" if texts else ""
        return StartupFailed(f"PX4 start-up failed while {self.phase.value} at {t_s:.1f} s simulated: {why}{said}")

    def _ack(self, command: int) -> int | None:
        results = self.gcs.view.acks.get(command, [])
        return results[-1] if len(results) > self._acks_before else None

    def advance(self, t_s: float, truth_velocity_ned_mps: tuple[float, float, float],
                outputs_armed: bool = False) -> bool:
        """One step at simulated time t_s; True once released. outputs_armed: this step's
        HIL_ACTUATOR_CONTROLS say armed (the heartbeat says so only once a second, and the module
        flies from that step on). Raises StartupFailed."""
        v = self.gcs.view
        if self.phase is not Phase.RELEASED and t_s - self.phase_since_s > self._limit():
            raise self._fail(t_s, f"nothing after {self._limit():g} s simulated")
        if self.phase is Phase.CONNECT:
            if v.heartbeats > 0:
                self._enter(Phase.PARAMS, t_s)
        elif self.phase is Phase.PARAMS:
            self._params(t_s)
        elif self.phase is Phase.ESTIMATOR:
            self._estimator(t_s, truth_velocity_ned_mps)
        elif self.phase is Phase.WIND:
            self._wind(t_s)
        elif self.phase is Phase.OFFBOARD:
            if self._due(t_s):
                self._acks_before = len(v.acks.get(MAV_CMD_DO_SET_MODE, []))
                self.gcs.command(MAV_CMD_DO_SET_MODE, MAV_MODE_FLAG_CUSTOM_MODE_ENABLED, PX4_MAIN_MODE_OFFBOARD)
            result = self._ack(MAV_CMD_DO_SET_MODE)
            if result is not None and result != MAV_RESULT_ACCEPTED:
                raise self._fail(t_s, f"OFFBOARD refused ({MAV_RESULT_NAMES.get(result, result)})")
            if v.main_mode == PX4_MAIN_MODE_OFFBOARD:
                self._enter(Phase.ARM, t_s)
        elif self.phase is Phase.ARM:
            if v.main_mode != PX4_MAIN_MODE_OFFBOARD:
                raise self._fail(t_s, f"PX4 left OFFBOARD (main mode {v.main_mode})")
            if self._due(t_s):
                self._acks_before = len(v.acks.get(MAV_CMD_COMPONENT_ARM_DISARM, []))
                self.gcs.command(MAV_CMD_COMPONENT_ARM_DISARM, 1.0, ARM_FORCE_MAGIC)
            result = self._ack(MAV_CMD_COMPONENT_ARM_DISARM)
            if result is not None and result != MAV_RESULT_ACCEPTED:
                raise self._fail(t_s, f"arming refused ({MAV_RESULT_NAMES.get(result, result)})")
            if outputs_armed or v.armed:
                self._enter(Phase.RELEASED, t_s)
        return self.phase is Phase.RELEASED

    def _params(self, t_s: float) -> None:
        v = self.gcs.view
        while self._pending < len(self.settings):
            name, value, ptype = self.settings[self._pending]
            got = v.params.get(name)
            if ptype is None:
                if got is None:           # the type comes from PX4's own answer
                    if self._due(t_s):
                        self.gcs.request_param(name)
                    return
                ptype = got[1]
                self.settings[self._pending] = (name, value, ptype)
                self._sent_at_s = -math.inf
            if got is not None and math.isclose(decode_param(got[0], got[1]), value, rel_tol=1e-6, abs_tol=1e-6):
                self._pending += 1
                self._sent_at_s = -math.inf
                continue
            if self._due(t_s):
                self.gcs.set_param(name, value, ptype)
            return
        self._enter(Phase.ESTIMATOR, t_s)

    def _estimator(self, t_s: float, truth: tuple[float, float, float]) -> None:
        v, c = self.gcs.view, self.config
        est = v.velocity_ned_mps
        if est is None or math.dist(est, truth) >= c.velocity_tolerance_mps:
            self._settled_since_s = None
            return
        if self._settled_since_s is None:
            self._settled_since_s = t_s
        settled_s = t_s - self._settled_since_s
        # PX4's pre-arm verdict is for its present mode (SYS_STATUS), which may not be the one
        # armed in; the arm is forced, so a settled estimate alone suffices after a longer wait.
        ready = bool(v.sensors_health & MAV_SYS_STATUS_PREARM_CHECK) or settled_s >= 3.0 * c.velocity_settled_s
        if t_s >= c.min_boot_s and settled_s >= c.velocity_settled_s and ready:
            self._enter(Phase.WIND, t_s)

    def _wind(self, t_s: float) -> None:
        """EKF2 takes an external wind only while landed (disarmed), and keeps it at the in-air
        start instead of resetting the wind to make the sideslip zero: without it, whatever
        sideslip the aircraft has at the release becomes a wind error across the track, which the
        module then flies as a sideslip error. EKF2 answers ACCEPTED; a commander that does not
        list the command among those other modules handle (PX4 main of 2026-03) answers
        UNSUPPORTED beside it, in either order, so any ACCEPTED within the wait counts."""
        results = self.gcs.view.acks.get(MAV_CMD_EXTERNAL_WIND_ESTIMATE, [])[self._acks_before:]
        if MAV_RESULT_ACCEPTED in results:
            self._enter(Phase.OFFBOARD, t_s)
        elif results and t_s - self._sent_at_s >= self.config.retry_s:
            raise self._fail(t_s, f"external wind estimate refused ({MAV_RESULT_NAMES.get(results[0], results[0])})")
        elif not results and self._due(t_s):
            self._acks_before = len(self.gcs.view.acks.get(MAV_CMD_EXTERNAL_WIND_ESTIMATE, []))
            self.gcs.command(MAV_CMD_EXTERNAL_WIND_ESTIMATE, *external_wind_params(self.wind_ned_mps, self.config))


