"""One scenario through PX4 (SITL, or a board in HITL): boot on the held plant, hand over, fly,
judge like any run.

Before the release the plant is held at the scenario's initial condition (trimmed, with its
initial offsets): JSBSim is not stepped, the harness sends that state moving on at its constant
velocity (position advancing, no rotation, the specific force of unaccelerated flight), so
PX4's estimator converges on exactly the state the scenario starts from. Meanwhile the start-up
(ftc_hil.autopilot.px4.Startup) sets the parameters, waits for the estimator, selects OFFBOARD with the
scenario's first attitude set-point streaming and arms. At the release JSBSim restarts from the
held state where the hold has brought it, and the scenario's t = 0 is that step: from there on
the plant flies PX4's outputs, the ground station streams SET_ATTITUDE_TARGET from the
scenario's commands in step with simulated time, and faults go in as MAV_CMD_INJECT_FAILURE at
their times. The judge is the same as for ftppc_sitl: truth from the plant, bounds and
reference from the scenario.

All of that is shared; what differs is the session (Px4Session): SitlSession starts PX4 SITL in
a work dir of its own and runs it in lockstep (simulator link TCP, ground station PX4's onboard
UDP link, ULog from the work dir); HitlSession starts nothing, talks to a board over its serial
port and a second ground-station link, and paces simulated time to wall time (the board's
clock is its own; its ULog stays on its SD card).
"""
from __future__ import annotations

import math
import shutil
import tempfile
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import ModuleType
from typing import Any, Protocol

import numpy as np
import yaml

from ftc_hil.autopilot import px4, px4_ulog
from ftc_hil.link import gcs_transport
from ftc_hil.link.gcs import GcsError
from ftc_hil.link.sim_link import LinkError, SerialTransport, SimLink, TcpServerTransport
from ftc_hil.plant.airframe import STANDARD_GRAVITY_MPS2
from ftc_hil.plant.jsbsim_plant import JsbsimPlant
from ftc_hil.plant.sensors import ned_to_body
from ftc_hil.plant.state import PlantState
from ftc_hil.plant.wind_axes import body_euler_from_wind_axes
from ftc_hil.run.lockstep import Flight, FlightPlan, RunNotPossible, Silence, StepFrames, fly, lenient_exchange
from ftc_hil.scenario import reference
from ftc_hil.scenario.spec import (
    FAULT_PARAM_PREFIX,
    SURFACES,
    Command,
    Fault,
    Scenario,
    ScenarioError,
    SensorsSection,
)

WGS84_A_M = 6378137.0               # the ellipsoid JSBSim's geodetic position and PX4's GNSS use
WGS84_E2 = 6.69437999014e-3
SETPOINT_PERIOD_S = 0.02            # SET_ATTITUDE_TARGET at 50 Hz simulated
HEARTBEAT_PERIOD_S = 1.0
FAULT_PARAMS_LEAD_S = 1.0           # a fault's size parameters go out this long before it
ACK_TIMEOUT_S = 2.0                 # simulated
BOOT_SILENCE_S = 30.0               # wall: PX4 sends no outputs during the first moments of its boot
DISARM_S = 3.0                      # after the flight: disarm, so PX4's logger closes the ULog
SERVO_INSTANCE = {s: i + 1 for i, s in enumerate(SURFACES)}
FAILURE_UNIT_SYSTEM_SERVO = 102


# ---------------------------------------------------------------- the held plant

def ellipsoid_radii_m(lat_deg: float, alt_m: float) -> tuple[float, float]:
    """Meridian and prime-vertical radii of curvature of the WGS-84 ellipsoid, plus the height:
    metres per radian of latitude, and of longitude times cos(latitude). The held plant's
    position moves at its velocity on the ellipsoid the GNSS position is read on: on a sphere
    it would move 0.1-0.2 % slower or faster than its velocity (3-5 cm/s at 25 m/s), which EKF2
    takes in as a velocity inconsistency before the flight has started."""
    d = 1.0 - WGS84_E2 * math.sin(math.radians(lat_deg)) ** 2
    return WGS84_A_M * (1.0 - WGS84_E2) / (d * math.sqrt(d)) + alt_m, WGS84_A_M / math.sqrt(d) + alt_m


@dataclass(frozen=True)
class HeldPlant:
    """The start state moving on at its velocity: what PX4 sees until the release."""
    start: PlantState
    dt_s: float

    def state(self, k: int) -> PlantState:
        st, t = self.start, k * self.dt_s
        vn, ve, vd = st.vel_ned_mps
        north_m, _ = ellipsoid_radii_m(st.lat_deg, st.alt_msl_m)
        lat = st.lat_deg + math.degrees(vn * t / north_m)
        mid_lat_deg = 0.5 * (st.lat_deg + lat)      # a straight track: east radius and cos at mid-way
        _, east_m = ellipsoid_radii_m(mid_lat_deg, st.alt_msl_m)
        lon = st.lon_deg + math.degrees(ve * t / (east_m * math.cos(math.radians(mid_lat_deg))))
        f_body = ned_to_body(st.q_body_to_ned, (0.0, 0.0, -STANDARD_GRAVITY_MPS2))
        return st._replace(time_s=st.time_s + t, lat_deg=lat, lon_deg=lon, alt_msl_m=st.alt_msl_m - vd * t,
                           rates_body_radps=(0.0, 0.0, 0.0),
                           specific_force_body_mps2=f_body)


# ---------------------------------------------------------------- set-points

def _quat_from_euler(phi: float, theta: float, psi: float) -> tuple[float, float, float, float]:
    cp, sp = math.cos(phi / 2), math.sin(phi / 2)
    ct, st = math.cos(theta / 2), math.sin(theta / 2)
    cs, ss = math.cos(psi / 2), math.sin(psi / 2)
    return (cp * ct * cs + sp * st * ss, sp * ct * cs - cp * st * ss,
            cp * st * cs + sp * ct * ss, cp * ct * ss - sp * st * cs)


def attitude_setpoint(command: Command, st: PlantState) -> tuple[float, float, float, float]:
    """The body attitude that has the commanded (mu, alpha, beta) about the present air velocity."""
    vn, ve, vd = (v - w for v, w in zip(st.vel_ned_mps, st.wind_ned_mps, strict=True))
    chi, gamma = math.atan2(ve, vn), math.atan2(-vd, math.hypot(vn, ve))
    phi, theta, psi = body_euler_from_wind_axes(command[0], command[1], command[2], chi, gamma)
    return _quat_from_euler(float(phi), float(theta), float(psi))


# ---------------------------------------------------------------- the pilot in flight

@dataclass
class Injection:
    fault: Fault
    sent_s: float
    results: list[int] = field(default_factory=list)


@dataclass
class Pilot:
    """The ground station during the flight, one call per step on simulated time."""
    gcs: px4.Px4Gcs
    scenario: Scenario
    commands: list[Command]
    throttle: float
    t0_us: int                                  # time_usec of the release step
    dt_us: int
    injections: list[Injection] = field(default_factory=list)
    _next_setpoint_s: float = 0.0
    _next_heartbeat_s: float = 0.0
    _param_times: list[tuple[float, Fault]] = field(default_factory=list)
    _acks_seen: int = 0

    def __post_init__(self) -> None:
        self._param_times = sorted(((max(0.0, f.time_s - FAULT_PARAMS_LEAD_S), f) for f in self.scenario.faults
                                    if f.type == "wrong"), key=lambda p: p[0])
        self._acks_seen = len(self.gcs.view.acks.get(px4.MAV_CMD_INJECT_FAILURE, []))

    def time_boot_ms(self, k: int) -> int:
        return (self.t0_us + k * self.dt_us) // 1000

    def setpoints(self, t_s: float, k: int, st: PlantState, command: Command) -> None:
        if t_s + 1e-9 >= self._next_heartbeat_s:
            self.gcs.heartbeat()
            self._next_heartbeat_s += HEARTBEAT_PERIOD_S
        if t_s + 1e-9 >= self._next_setpoint_s:
            self.gcs.attitude_target(self.time_boot_ms(k), attitude_setpoint(command, st), self.throttle)
            self._next_setpoint_s += SETPOINT_PERIOD_S

    def step(self, k: int, st: PlantState) -> None:
        t_s = k * self.dt_us * 1e-6
        self.gcs.poll()
        self.setpoints(t_s, k, st, self.commands[min(k, len(self.commands) - 1)])
        while self._param_times and t_s >= self._param_times[0][0]:
            _, f = self._param_times.pop(0)
            prefix = FAULT_PARAM_PREFIX[f.surface]
            self.gcs.set_param(f"{prefix}_EFF", f.effectiveness, px4.MAV_PARAM_TYPE_REAL32)
            self.gcs.set_param(f"{prefix}_BIAS", f.bias_deg, px4.MAV_PARAM_TYPE_REAL32)
        self._collect_acks(t_s)

    def _collect_acks(self, t_s: float) -> None:
        acks = self.gcs.view.acks.get(px4.MAV_CMD_INJECT_FAILURE, [])
        for result in acks[self._acks_seen:]:
            if self.injections:
                self.injections[-1].results.append(result)
        self._acks_seen = len(acks)
        for inj in self.injections:
            if not inj.results and t_s - inj.sent_s > ACK_TIMEOUT_S:
                raise GcsError(f"PX4 did not acknowledge {inj.fault.type} on the {inj.fault.surface} "
                               f"(MAV_CMD_INJECT_FAILURE at {inj.sent_s:.2f} s) within {ACK_TIMEOUT_S:g} s simulated")
            if inj.results and inj.results[0] != px4.MAV_RESULT_ACCEPTED:
                raise GcsError(f"PX4 refused {inj.fault.type} on the {inj.fault.surface} at {inj.sent_s:.2f} s: "
                               f"{px4.MAV_RESULT_NAMES.get(inj.results[0], inj.results[0])}")

    def inject(self, fault: Fault, st: PlantState, command: Command) -> None:
        if fault.type == "wrong":
            prefix = FAULT_PARAM_PREFIX[fault.surface]
            for name, value in ((f"{prefix}_EFF", fault.effectiveness), (f"{prefix}_BIAS", fault.bias_deg)):
                got = self.gcs.view.params.get(name)
                if got is None or not math.isclose(got[0], value, rel_tol=1e-6, abs_tol=1e-6):
                    raise GcsError(f"PX4 did not confirm {name} = {value:g} before the fault at {fault.time_s:g} s")
        failure_type = getattr(self.gcs.dialect, f"FAILURE_TYPE_{fault.type.upper()}")  # MAVLink's own code
        self.gcs.command(px4.MAV_CMD_INJECT_FAILURE, FAILURE_UNIT_SYSTEM_SERVO, failure_type,
                         SERVO_INSTANCE[fault.surface])
        self.injections.append(Injection(fault, fault.time_s))


# ---------------------------------------------------------------- settings

def px4_settings(scenario: Scenario, base: list[tuple[str, float, str]]) -> list[tuple[str, float, int | None]]:
    """(name, value, MAVLink type or None = ask PX4): module parameters checked against module.yaml
    first (bad input, exit 2, before PX4 starts), then SYS_FAILURE_EN and other PX4 parameters."""
    defs: dict[str, dict[str, Any]] = {}
    # module.yaml and, for the research build (baselines, FTC_CTRL, fault sizes), module_baselines.yaml
    for path in sorted(reference.MODULE_YAML.parent.glob("module*.yaml")):
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        for group in doc.get("parameters", []):
            defs.update(group.get("definitions", {}))
    out: list[tuple[str, float, int | None]] = []
    for name, value, key in base:
        d = defs.get(name)
        if d is None:
            if name.startswith("FTC_"):
                raise ScenarioError(str(scenario.path), key, f"ftppc_control has no parameter {name}")
            out.append((name, value, None))
            continue
        lo, hi = float(d.get("min", -math.inf)), float(d.get("max", math.inf))
        if not lo <= value <= hi:
            raise ScenarioError(str(scenario.path), key, f"{name} = {value:g} is outside the module's range "
                                                         f"{lo:g}..{hi:g}")
        is_int = d.get("type") in ("int32", "enum", "boolean")
        if is_int and value != int(value):
            raise ScenarioError(str(scenario.path), key, f"{name} is an integer parameter, {value:g} is not")
        out.append((name, value, px4.MAV_PARAM_TYPE_INT32 if is_int else px4.MAV_PARAM_TYPE_REAL32))
    return out


# ---------------------------------------------------------------- the sessions

@dataclass(frozen=True)
class Px4Outputs:
    """What a session leaves beside the harness's own files: PX4's ULog (or why there is none)
    and its console log; work_dir goes once they are copied."""
    ulog: Path | None
    ulog_missing: str | None
    console_log: Path | None
    work_dir: Path | None


class Px4Session(Protocol):
    """One PX4 to fly, as the hold, the start-up, the pilot and the disarm see it: a simulator link
    and a ground-station link. SITL starts its PX4 and runs it in lockstep; HITL finds a board
    that runs on its own clock."""

    link: SimLink
    gcs: px4.Px4Gcs

    def connect(self) -> None:
        """Bring the simulator link up (raises px4.Px4Error, LinkError)."""

    def pace(self, sim_time_s: float) -> None:
        """Called every step with the simulator's clock: keep it in step with PX4's."""

    def lost_reason(self) -> str:
        """Why PX4 went away, " (...)" appended to an error, or ""."""

    def close(self) -> None:
        """Close both links, stop what the session started; the outputs stay."""

    def outputs(self) -> Px4Outputs:
        """After close(): PX4's logs."""


class SitlSession:
    """PX4 SITL from a build dir in a work dir of its own, on a free instance, in lockstep: the
    simulator link is TCP (PX4 connects), the ground station PX4's onboard UDP link."""

    def __init__(self, build_dir: Path, dialect: ModuleType, step_frames: StepFrames, step_timeout_s: float) -> None:
        px4.px4_binary(build_dir)                   # before anything is made
        instance = px4.free_instance()
        self.work_dir = Path(tempfile.mkdtemp(prefix="ftc_hil_px4_"))
        self.process = px4.Px4Process(build_dir, self.work_dir, instance)
        self.transport: TcpServerTransport | None = None
        try:
            self.transport = TcpServerTransport("127.0.0.1", self.process.sim_port)
            self.link = SimLink(self.transport, step_frames.specs, step_timeout_s)
            self.gcs = px4.Px4Gcs.udp(dialect, self.process.gcs_port, self.process.px4_gcs_port,
                                      self.process.system_id)
        except BaseException:
            if self.transport is not None:
                self.transport.close()
            shutil.rmtree(self.work_dir, ignore_errors=True)
            raise

    def connect(self) -> None:
        assert self.transport is not None
        self.process.start()
        self.transport.accept(60.0, self.process.alive)

    def pace(self, sim_time_s: float) -> None:
        """Nothing: PX4 SITL runs on the harness's clock (lockstep)."""

    def lost_reason(self) -> str:
        return "" if self.process.alive() else f" ({self.process.exit_description()})"

    def close(self) -> None:
        self.gcs.close()
        self.process.stop()
        if self.transport is not None:
            self.transport.close()
            self.transport = None

    def outputs(self) -> Px4Outputs:
        ulogs = self.process.ulog_files()
        return Px4Outputs(ulogs[-1] if ulogs else None, None if ulogs else "PX4 SITL wrote no ULog",
                          self.process.log_path, self.work_dir)


HITL_ULOG_MISSING = "HITL: PX4 logs to the board's SD card (its log/ directory), not read over the link"


class HitlSession:
    """A Pixhawk in HITL (SYS_HITL = 1): nothing is started, the board is the autopilot. The
    simulator link is its USB serial port, the ground station a second link by URL (a telemetry
    radio, or a MAVLink router's UDP or TCP port). The board runs on its own clock, so the
    simulator keeps simulated time at most in step with wall time."""

    def __init__(self, device: str, baud: int, gcs_url: str, dialect: ModuleType, step_frames: StepFrames,
                 step_timeout_s: float) -> None:
        self.where = f"{device} and {gcs_url}"
        self.transport = SerialTransport(device, baud)
        try:
            self.link = SimLink(self.transport, step_frames.specs, step_timeout_s)
            self.gcs = px4.Px4Gcs(dialect, gcs_transport.open_url(gcs_url), None)
        except BaseException:
            self.transport.close()
            raise
        self._wall0_s: float | None = None
        self._sim0_s = 0.0

    def connect(self) -> None:
        """Nothing to accept: the serial port is open, the board answers once it reads sensors."""

    def pace(self, sim_time_s: float) -> None:
        now = time.monotonic()
        if self._wall0_s is None:
            self._wall0_s, self._sim0_s = now, sim_time_s
            return
        ahead_s = (sim_time_s - self._sim0_s) - (now - self._wall0_s)
        if ahead_s > 0.0:
            time.sleep(ahead_s)

    def lost_reason(self) -> str:
        return f" (the board on {self.where})"

    def close(self) -> None:
        self.gcs.close()
        self.transport.close()

    def outputs(self) -> Px4Outputs:
        return Px4Outputs(None, HITL_ULOG_MISSING, None, None)


# ---------------------------------------------------------------- the run

@dataclass
class Px4Flight:
    flight: Flight
    release_time_us: int
    held_steps: int
    startup_log: list[tuple[float, str]]
    injections: list[Injection]
    outputs: Px4Outputs
    unanswered_steps: int           # steps of the flight PX4 did not answer (the previous controls stayed)

    @property
    def ulog(self) -> Path | None:
        return self.outputs.ulog


def _noisy(scenario: Scenario) -> Scenario:
    """PX4 takes a barometer or pitot whose readings repeat exactly for a failed sensor: the
    sensors get their seeded noise on every PX4 run."""
    return replace(scenario, sensors=SensorsSection(noise=True, seed=scenario.sensors.seed))


def _hold(session: Px4Session, step_frames: StepFrames, held: HeldPlant, startup: px4.Startup,
          command: Command, throttle: float, silence: Silence) -> int:
    """Steps of the held plant until the release; returns how many were sent."""
    gcs = session.gcs
    unpack = step_frames.specs.actuator_controls.payload.unpack_from
    next_hb = next_sp = 0.0
    k = 0
    while True:
        st = held.state(k)
        frames = step_frames.frames(k, st, command)
        _, actuators = lenient_exchange(session.link, frames, step_frames.time_usec, silence)
        # HIL_ACTUATOR_CONTROLS: time_usec, flags, controls[16], mode
        armed = actuators is not None and bool(unpack(actuators)[-1] & px4.MAV_MODE_FLAG_SAFETY_ARMED)
        t_s = step_frames.time_usec * 1e-6
        gcs.poll()
        if t_s >= next_hb:
            gcs.heartbeat()
            next_hb += HEARTBEAT_PERIOD_S
        if startup.phase is not px4.Phase.CONNECT and t_s >= next_sp:
            gcs.attitude_target(step_frames.time_usec // 1000, attitude_setpoint(command, st), throttle)
            next_sp += SETPOINT_PERIOD_S
        k += 1
        session.pace(t_s)
        if startup.advance(t_s, st.vel_ned_mps, armed):
            return k


def _disarm(session: Px4Session, step_frames: StepFrames, plant: JsbsimPlant, silence: Silence,
            command: Command) -> None:
    """Disarm (forced) so that the logger closes the ULog; the plant keeps flying meanwhile."""
    gcs = session.gcs
    n = int(DISARM_S / (step_frames.dt_us * 1e-6))
    for k in range(n):
        if k % 50 == 0 and gcs.view.armed:
            gcs.command(px4.MAV_CMD_COMPONENT_ARM_DISARM, 0.0, px4.ARM_FORCE_MAGIC)
        st = plant.state()
        lenient_exchange(session.link, step_frames.frames(k, st, command), step_frames.time_usec, silence)
        gcs.poll()
        session.pace(step_frames.time_usec * 1e-6)
        plant.step(1)


@dataclass(frozen=True)
class _InFlight:
    """PX4 as the lockstep loop sees it: the pilot on simulated time, the session's PX4."""
    pilot: Pilot
    session: Px4Session
    step_frames: StepFrames

    def inject(self, fault: Fault, state: PlantState, command: Command) -> None:
        try:
            self.pilot.inject(fault, state, command)
        except GcsError as err:
            raise RunNotPossible(f"{err}{self.session.lost_reason()}") from None

    def on_step(self, k: int, state: PlantState) -> None:
        try:
            self.pilot.step(k, state)
        except GcsError as err:
            raise RunNotPossible(f"{err}{self.session.lost_reason()}") from None
        self.session.pace(self.step_frames.time_usec * 1e-6)

    def lost_reason(self) -> str:
        return self.session.lost_reason()

    def on_window(self, us_per_step: float) -> None:
        """Nothing: PX4's threads are its own to place."""


@dataclass(frozen=True)
class Px4Link:
    """Which PX4 a run flies: SITL from build_dir, or (serial set) a board in HITL."""
    build_dir: Path | None = None
    serial: str | None = None
    baud: int = 921600
    gcs_url: str | None = None


def _open_session(where: Px4Link, dialect: ModuleType, step_frames: StepFrames, step_timeout_s: float) -> Px4Session:
    if where.serial is None:
        assert where.build_dir is not None       # the command line checked it (cli_checks)
        try:
            return SitlSession(where.build_dir, dialect, step_frames, step_timeout_s)
        except (px4.Px4Error, OSError, LinkError) as err:
            raise RunNotPossible(f"PX4 SITL cannot be set up: {err}") from None
    assert where.gcs_url is not None             # the command line checked it (cli_checks)
    try:
        return HitlSession(where.serial, where.baud, where.gcs_url, dialect, step_frames, step_timeout_s)
    except (OSError, LinkError) as err:
        raise RunNotPossible(f"PX4 HITL cannot be set up: {err}") from None


def _discard(session: Px4Session) -> None:
    work_dir = session.outputs().work_dir
    if work_dir is not None:
        shutil.rmtree(work_dir, ignore_errors=True)


def fly_px4(scenario: Scenario, plant: JsbsimPlant, commands: list[Command], throttle: float,
            settings: list[tuple[str, float, int | None]], where: Px4Link, dialect: ModuleType,
            step_timeout_s: float, progress: bool) -> tuple[Px4Flight, StepFrames]:
    step_frames = StepFrames(dialect, _noisy(scenario), plant, commands)
    session = _open_session(where, dialect, step_frames, step_timeout_s)
    silence = Silence(step_timeout_s)
    boot_silence = Silence(BOOT_SILENCE_S)
    try:
        session.connect()
        startup = px4.Startup(session.gcs, list(settings), scenario.environment.wind_ned_mps)
        held = HeldPlant(plant.state(), step_frames.dt_us * 1e-6)
        held_steps = _hold(session, step_frames, held, startup, commands[0], throttle, boot_silence)
        at = held.state(held_steps)
        plant.relocate(at.lat_deg, at.lon_deg, at.alt_msl_m)
        release_us = step_frames.time_usec + step_frames.dt_us
        pilot = Pilot(session.gcs, scenario, commands, throttle, release_us, step_frames.dt_us)
        plan = FlightPlan(scenario, commands, step_frames, strict=False, silence=silence, progress=progress)
        flight = fly(plan, session.link, _InFlight(pilot, session, step_frames))
        unanswered = silence.unanswered
        _disarm(session, step_frames, plant, silence, commands[-1])
        time.sleep(0.5)    # the logger writes on wall time
    except (px4.StartupFailed, LinkError, GcsError, px4.Px4Error) as err:
        session.close()
        why = f"{err}{session.lost_reason()}"
        _discard(session)   # nothing is written for a run not carried out
        raise RunNotPossible(why) from None
    except BaseException:
        session.close()
        _discard(session)
        raise
    session.close()
    return Px4Flight(flight, release_us, held_steps, startup.log, pilot.injections, session.outputs(),
                     unanswered), step_frames


def status_from_ulog(result: Px4Flight, n_steps: int, dt_us: int,
                     empty: dict[str, np.ndarray]) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
    """The module's status per step from PX4's ULog (empty's NaN columns without one), and what
    it says about the run."""
    info: dict[str, Any] = {"ulog": None, "engaged_at_s": None}
    if result.ulog is None:
        return empty, info
    samples = px4_ulog.read_status(result.ulog)
    steps_us = result.release_time_us + np.arange(n_steps, dtype=np.int64) * dt_us
    engaged_us = px4_ulog.engaged_from_us(samples)
    if engaged_us is not None:
        info["engaged_at_s"] = (engaged_us - result.release_time_us) * 1e-6
    info["ulog"] = result.ulog
    status = dict(empty)
    status.update(px4_ulog.at_steps(samples, steps_us))
    return status, info


def estimator_summary(result: Px4Flight, columns: dict[str, np.ndarray], dt_us: int) -> dict[str, Any] | None:
    """EKF2's yaw and wind against the plant's (px4_ulog.estimator_errors); None without a ULog."""
    if result.ulog is None:
        return None
    steps_us = result.release_time_us + np.arange(columns["time_s"].size, dtype=np.int64) * dt_us
    return px4_ulog.estimator_errors(px4_ulog.read_estimator(result.ulog), steps_us, columns)
