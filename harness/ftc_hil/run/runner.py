"""One scenario end to end: set up autopilot and links, fly in lockstep, judge, write the reports.

Data flow (one way): scenario -> plant and link (lockstep.py) -> raw log (run_log.py) -> judge
-> summary.json, log.csv, junit.xml, figures. Nothing is written into the output directory
before the run has been judged, so bad input (exit 2) and an impossible run (exit 3) leave no
half-written files. Everything costly per sample (truth mu by wind_axes, errors, bounds, status
decoding, the CSV) runs once on the logged arrays after the run.
"""
from __future__ import annotations

import json
import math
import os
import shutil
import time
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any

import numpy as np

from ftc_hil import paths
from ftc_hil.autopilot import px4, px4_ulog
from ftc_hil.autopilot.cpu_placement import CpuPlacement
from ftc_hil.autopilot.embedded import EmbeddedAutopilot, find_library
from ftc_hil.autopilot.process import AutopilotError, AutopilotProcess, find_binary, free_udp_port, parameter_ranges
from ftc_hil.autopilot.settings import autopilot_settings, check_ranges
from ftc_hil.judge import verdict
from ftc_hil.judge.verdict import Judgement
from ftc_hil.link import mavlink_dialect
from ftc_hil.link.gcs import Gcs, GcsConfig, GcsError, ParamValueError, UnknownParamError
from ftc_hil.link.sim_link import LinkError, SerialTransport, SimLink, TcpServerTransport, UnixServerTransport
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig
from ftc_hil.plant.state import PlantState
from ftc_hil.plant.trim import TrimError, TrimResult
from ftc_hil.report import junit
from ftc_hil.run import log_csv
from ftc_hil.run import px4_runner as px4_run
from ftc_hil.run.lockstep import Flight, FlightPlan, HoldFeeder, InProcess, RunNotPossible, Silence, StepFrames, fly
from ftc_hil.run.run_log import LOG_ORDER, assemble, no_status, status_columns
from ftc_hil.scenario import reference
from ftc_hil.scenario.spec import (
    AXES,
    Command,
    Fault,
    Scenario,
    ScenarioError,
    check_flyable,
    reference_commands,
)

__all__ = ["EXIT_FAILED", "EXIT_PASSED", "RunNotPossible", "RunOptions", "RunResult", "run"]

EXIT_PASSED, EXIT_FAILED = 0, 1


@dataclass(frozen=True)
class RunOptions:
    out_dir: Path
    build_dir: Path = paths.CPP_BUILD_DIR
    spawn: bool = True                  # False: wait for an autopilot started by the user (PX4 SITL)
    sim_port: int = 0                   # 0 = a free port (spawned autopilot); PX4 SITL uses 4560
    gcs_port: int = 0                   # UDP port the harness listens on as GCS; PX4 SITL sends to 14540
    serial_device: str | None = None    # HITL: sim link over this serial port instead of TCP
    serial_baud: int = 921600
    gcs_url: str | None = None          # MAVSDK connection URL instead of udpin on gcs_port (e.g. a telemetry radio)
    connect_timeout_s: float = 10.0
    step_timeout_s: float = 2.0
    progress: bool = True
    write_figures: bool = True
    autopilot: str = "ftppc_sitl"       # or "px4": PX4 SITL from px4_build (ftc_hil.run.px4_runner)
    px4_build: Path | None = None
    write_log: bool = True              # log.csv and junit.xml (a campaign run whose log is not kept: neither)
    cpu: int | None = None              # the CPU the lockstep pair starts on (a campaign worker's); None: the idlest
    embedded: bool = False              # ftppc_sitl inside this process (autopilot.embedded), not spawned


@dataclass(frozen=True)
class RunResult:
    exit_code: int
    summary: dict[str, Any]
    columns: dict[str, np.ndarray]



def _configure_autopilot(scenario: Scenario, gcs: Gcs) -> None:
    """Every setting of autopilot_settings, by MAVLink."""
    for name, value, key in autopilot_settings(scenario):
        try:
            gcs.set_param(name, value)
        except (UnknownParamError, ParamValueError) as err:
            raise ScenarioError(str(scenario.path), key, str(err)) from None


def _write_outputs(out_dir: Path, scenario: Scenario, columns: dict[str, np.ndarray], summary: dict[str, Any],
                   judgement: Judgement, figures: bool, log: bool = True) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    if log:
        log_csv.write(out_dir / "log.csv", columns, LOG_ORDER)
        junit.write(out_dir / "junit.xml", f"ftc_hil.{scenario.run.name}.{scenario.run.controller}",
                    judgement, summary["sim_time_s"])
    if figures:
        # matplotlib loads only when figures are drawn: a process (a campaign's worker) that
        # draws none saves about a second of CPU
        from ftc_hil.report import figures as fig

        fig.plot(out_dir, scenario, [(scenario.run.controller, columns)])
    # summary.json last: its presence means the run's outputs are complete.
    tmp = out_dir / "summary.json.tmp"
    tmp.write_text(json.dumps(summary, indent=2) + "\n")
    os.replace(tmp, out_dir / "summary.json")


class PhaseClock:
    """Wall time of each phase of a run's set-up, on its own (summary `setup_phases_wall_s`, `make bench`)."""

    def __init__(self) -> None:
        self.phases_s: dict[str, float] = {}
        self._last = time.perf_counter()

    def lap(self, phase: str) -> None:
        """The time since the previous lap is phase's."""
        now = time.perf_counter()
        self.phases_s[phase] = self.phases_s.get(phase, 0.0) + now - self._last
        self._last = now


class _Session:
    """The links and the autopilot for one run; close() releases all of them, on every exit path."""

    def __init__(self, scenario: Scenario, options: RunOptions, step_frames: StepFrames, initial_state: PlantState,
                 initial_command: Command, clock: PhaseClock | None = None) -> None:
        self.transport: TcpServerTransport | UnixServerTransport | SerialTransport | EmbeddedAutopilot | None = None
        self.autopilot: AutopilotProcess | None = None
        self.gcs: Gcs | None = None
        self._step_frames = step_frames
        self.spawned = options.spawn
        self.placement = CpuPlacement(options.cpu)
        clock = clock or PhaseClock()
        try:
            if options.embedded and not options.spawn:
                raise RunNotPossible("--embedded runs ftppc_sitl in the harness: it cannot wait for an external one")
            if options.serial_device is not None:
                if options.spawn:
                    raise RunNotPossible("a serial (HITL) link needs --no-spawn: the autopilot is the board")
                self.transport = SerialTransport(options.serial_device, options.serial_baud)
            elif not options.embedded:
                # A spawned autopilot on a Unix socket (the lockstep's two sends a step cost less
                # than over TCP) unless a TCP port is asked for; an external one over TCP.
                if options.spawn and options.sim_port == 0:
                    self.transport = UnixServerTransport()
                else:
                    self.transport = TcpServerTransport("127.0.0.1" if options.spawn else "0.0.0.0",
                                                        options.sim_port)
            gcs_port = options.gcs_port or free_udp_port()
            url = options.gcs_url or f"udpin://{'127.0.0.1' if options.spawn else '0.0.0.0'}:{gcs_port}"
            self.gcs = Gcs(GcsConfig(url, options.connect_timeout_s))
            clock.lap("links")
            if options.embedded:
                # Opened once the GCS listens: its first heartbeat goes out at once, the next a second later.
                check_ranges(scenario, parameter_ranges(find_binary(options.build_dir)))
                self.transport = EmbeddedAutopilot(find_library(options.build_dir), gcs_port)
                clock.lap("autopilot_spawn")
            assert self.transport is not None
            self.link = SimLink(self.transport, step_frames.specs, options.step_timeout_s)
            if options.embedded:
                self.gcs.wait_autopilot()
                clock.lap("autopilot_discovery")
                _configure_autopilot(scenario, self.gcs)
                clock.lap("autopilot_parameters")
                self.placement.pin()
                clock.lap("cpu_pin")
            elif options.spawn:
                # The autopilot's own link timeout is generous: simulated time is held (no HIL_SENSOR)
                # while faults are injected; a harness that dies takes it along anyway (PDEATHSIG).
                server = self.transport
                # a serial link never spawns (refused above), the embedded autopilot took the branch before
                assert isinstance(server, TcpServerTransport | UnixServerTransport)
                binary = find_binary(options.build_dir)
                check_ranges(scenario, parameter_ranges(binary))
                if isinstance(server, UnixServerTransport):
                    sim_port, sim_unix = 0, server.path
                else:
                    sim_port, sim_unix = server.port, None
                self.autopilot = AutopilotProcess(binary, sim_port, gcs_port,
                                                  options.connect_timeout_s, max(10.0, options.step_timeout_s),
                                                  sim_unix=sim_unix)
                self.autopilot.start()
                if self.autopilot.pid is not None:
                    self.placement.attach(self.autopilot.pid)
                clock.lap("autopilot_spawn")
                self.gcs.wait_autopilot()
                clock.lap("autopilot_discovery")
                _configure_autopilot(scenario, self.gcs)
                clock.lap("autopilot_parameters")
                server.accept(options.connect_timeout_s, self.alive)
                clock.lap("sim_connect")
                # Pinned once set-up is done: the CPU idle over set-up wins, with no wait of its own.
                self.placement.pin()
                clock.lap("cpu_pin")
            else:
                # An external autopilot (PX4 SITL) connects first and boots on simulated time.
                if isinstance(self.transport, TcpServerTransport):
                    self.transport.accept(options.connect_timeout_s, self.alive)
                with HoldFeeder(self.link, step_frames, initial_state, initial_command):
                    self.gcs.wait_autopilot()
                    _configure_autopilot(scenario, self.gcs)
        except (LinkError, GcsError, AutopilotError) as err:
            why = ""
            if self.autopilot is not None and not self.autopilot.alive():
                why = f" ({self.autopilot.exit_description()})"
            self.close()
            raise RunNotPossible(f"{err}{why}") from None
        except BaseException:
            self.close()
            raise

    def inject(self, fault: Fault, state: PlantState, command: Command) -> None:
        """Inject with simulated time held (spawned ftppc_sitl), or with the plant held (external)."""
        assert self.gcs is not None
        try:
            if self.spawned:
                self.gcs.inject(fault)
                return
            with HoldFeeder(self.link, self._step_frames, state, command):
                self.gcs.inject(fault)
        except GcsError as err:
            raise RunNotPossible(f"{err}{self.lost_reason()}") from None

    def on_window(self, us_per_step: float) -> None:
        self.placement.adapt(us_per_step)

    def on_step(self, k: int, state: PlantState) -> None:
        """Nothing between steps: ftppc_sitl's ground station runs on wall time."""

    def alive(self) -> bool:
        return self.autopilot is None or self.autopilot.alive()

    def lost_reason(self) -> str:
        """Why the link went down, if the spawned autopilot has exited (it may take a moment to be reaped)."""
        if self.autopilot is None:
            return ""
        deadline = time.monotonic() + 0.5
        while self.autopilot.alive() and time.monotonic() < deadline:
            time.sleep(0.01)
        return "" if self.autopilot.alive() else f" ({self.autopilot.exit_description()})"

    def close(self) -> None:
        if self.gcs is not None:
            self.gcs.close()
            self.gcs = None
        if self.autopilot is not None:
            self.autopilot.stop()
        if self.transport is not None:
            self.transport.close()
            self.transport = None
        self.placement.restore()


def _reference_diff(columns: dict[str, np.ndarray]) -> float | None:
    """Largest |x1d the controller reports - the judge's x1d| (a diagnostic, never judged); None
    when the autopilot reports none."""
    diff = np.abs(np.column_stack([columns[f"ctrl_{a}_ref_rad"] - columns[f"{a}_ref_rad"] for a in AXES]))
    finite = diff[np.isfinite(diff)]
    return float(finite.max()) if finite.size else None


def _start_plant(scenario: Scenario, clock: PhaseClock | None = None) -> tuple[JsbsimPlant, TrimResult]:
    """JSBSim trimmed at the scenario's initial condition, then set off trim by its offsets.
    A condition the airframe cannot be trimmed at is bad input in [initial] (exit 2)."""
    clock = clock or PhaseClock()
    plant = JsbsimPlant(PlantConfig(rate_hz=scenario.run.plant_rate_hz,
                                    turbulence_severity=scenario.environment.turbulence_severity,
                                    turbulence_seed=scenario.environment.turbulence_seed,
                                    wind_ned_mps=scenario.environment.wind_ned_mps))
    clock.lap("jsbsim_load")
    ini = scenario.initial
    try:
        trim = plant.start(InitialCondition(
            airspeed_mps=ini.airspeed_mps, altitude_m=ini.altitude_m, gamma_rad=math.radians(ini.gamma_deg),
            heading_rad=math.radians(ini.heading_deg), lat_deg=ini.lat_deg, lon_deg=ini.lon_deg,
            mu_offset_rad=math.radians(ini.mu_offset_deg), alpha_offset_rad=math.radians(ini.alpha_offset_deg),
            beta_offset_rad=math.radians(ini.beta_offset_deg)))
    except TrimError as err:
        raise ScenarioError(str(scenario.path), "initial", str(err)) from None
    clock.lap("trim")
    return plant, trim


def _judged(scenario: Scenario, flight: Flight, status: dict[str, np.ndarray], commands: list[Command],
            dt_us: int, trim: TrimResult) -> tuple[dict[str, np.ndarray], Judgement, dict[str, Any]]:
    """The flight judged: columns, judgement and the summary's common part."""
    if len(flight.plant_rows) == 0:
        raise RunNotPossible(f"no step was flown ({flight.end_reason})")
    x1d = reference.scenario_reference(scenario, commands, dt_us, len(flight.plant_rows))
    columns = assemble(flight.plant_rows, status, commands, 1.0 / scenario.run.controller_rate_hz,
                       flight.surfaces_after_rad, x1d)
    judgement = verdict.evaluate(scenario, columns, flight.sim_time_s)
    columns.update(judgement.derived)
    summary = verdict.summary(scenario, judgement, flight.sim_time_s, flight.wall_time_s, flight.end_reason)
    summary["trim"] = {"alpha_deg": math.degrees(trim.alpha_rad), "elevator_deg": math.degrees(trim.elevator_rad),
                       "throttle": trim.throttle}
    summary["steps"] = len(flight.plant_rows)
    return columns, judgement, summary


def angle_errors_deg(columns: dict[str, np.ndarray]) -> dict[str, dict[str, float]] | None:
    """The angles the controller reports flying on against the plant's truth, per axis: median
    and 99th percentile of |controller - truth| (a diagnostic of the autopilot's estimator, never
    judged); None when the controller reports none."""
    out: dict[str, dict[str, float]] = {}
    for a in AXES:
        diff = np.degrees(columns[f"ctrl_{a}_rad"] - columns[f"{a}_rad"])
        if a == "mu":
            diff = (diff + 180.0) % 360.0 - 180.0
        diff = diff[np.isfinite(diff)]
        if diff.size == 0:
            return None
        out[a] = {"median": float(np.median(diff)), "p99_abs": float(np.percentile(np.abs(diff), 99))}
    return out


def _reference_summary(scenario: Scenario, columns: dict[str, np.ndarray], summary: dict[str, Any]) -> None:
    summary["reference_source"] = (f"scenario, shaped by the harness ({reference.OMEGA_PARAM} "
                                   f"{reference.omega_radps(scenario):g} rad/s)")
    summary["autopilot_reference_max_diff_rad"] = _reference_diff(columns)
    summary["controller_angle_error_deg"] = angle_errors_deg(columns)


@dataclass
class SetUp:
    """A run ready for its first step: plant trimmed, commands, autopilot connected and configured."""
    dialect: ModuleType
    step_frames: StepFrames
    plant: JsbsimPlant
    trim: TrimResult
    commands: list[Command]
    session: _Session
    clock: PhaseClock


def set_up(scenario: Scenario, options: RunOptions) -> SetUp:
    """Everything before the first step, each phase timed (PhaseClock); the caller closes the session."""
    clock = PhaseClock()
    dialect = mavlink_dialect.load()
    clock.lap("dialect")
    plant, trim = _start_plant(scenario, clock)
    check_flyable(scenario, trim.alpha_rad)
    commands = reference_commands(scenario, trim.alpha_rad)
    clock.lap("commands")
    step_frames = StepFrames(dialect, scenario, plant, commands, options.build_dir)
    clock.lap("stepper")
    session = _Session(scenario, options, step_frames, plant.state(), commands[0], clock)
    return SetUp(dialect, step_frames, plant, trim, commands, session, clock)


def process_cpu_s(pid: int | None) -> float | None:
    """CPU time a process has used so far, in ns resolution (/proc/PID/schedstat, its first field);
    None where that is not to be had."""
    if pid is None:
        return None
    try:
        with open(f"/proc/{pid}/schedstat") as f:
            return int(f.read().split()[0]) * 1e-9
    except (OSError, ValueError, IndexError):
        return None


def run(scenario: Scenario, options: RunOptions) -> RunResult:
    """Fly the scenario; raises ScenarioError (exit 2) or RunNotPossible (exit 3)."""
    if options.autopilot == "px4":
        return _run_px4(scenario, options)
    t_start = time.perf_counter()
    ready = set_up(scenario, options)
    step_frames, commands, session = ready.step_frames, ready.commands, ready.session
    t_setup = time.perf_counter()
    try:
        held_steps = step_frames.sent_steps
        # Strict lockstep (one answer per step, else the link is lost) with the spawned ftppc_sitl;
        # an external autopilot may skip answers (see lenient_exchange).
        silence = Silence(options.step_timeout_s)
        autopilot_pid = session.autopilot.pid if session.autopilot is not None else None
        autopilot_cpu0_s = process_cpu_s(autopilot_pid)
        in_process = None
        if isinstance(session.transport, EmbeddedAutopilot):
            exchange, handle = session.transport.in_process()
            in_process = InProcess(exchange, handle, session.transport.error)
        plan = FlightPlan(scenario, commands, step_frames, strict=options.spawn, silence=silence,
                          progress=options.progress, in_process=in_process)
        flight = fly(plan, session.link, session)
        autopilot_cpu1_s = process_cpu_s(autopilot_pid)
    finally:
        session.close()

    status = status_columns(ready.dialect, flight.status_rows, flight.status_present)
    columns, judgement, summary = _judged(scenario, flight, status, commands,
                                          step_frames.dt_us, ready.trim)
    summary["held_steps_before_run"] = held_steps   # external autopilots only (see HoldFeeder)
    summary["held_steps_total"] = step_frames.sent_steps - len(flight.plant_rows)
    summary["unanswered_steps"] = silence.unanswered   # external autopilots only
    summary["cpu_placement_changes"] = session.placement.changes
    _reference_summary(scenario, columns, summary)
    summary["setup_and_judge_wall_time_s"] = time.perf_counter() - t_start - flight.wall_time_s
    # Set-up on its own: the plant (JSBSim, trim) and the autopilot (spawn, connect, discovery, parameters).
    summary["setup_wall_time_s"] = t_setup - t_start
    summary["setup_phases_wall_s"] = ready.clock.phases_s
    summary["loop_cpu_time_s"] = flight.cpu_time_s   # the harness's share of the loop (the autopilot's is its own)
    # The spawned autopilot's share of the loop alone (its start-up and parameter set-up left out).
    summary["loop_autopilot_cpu_time_s"] = (autopilot_cpu1_s - autopilot_cpu0_s
                                            if autopilot_cpu0_s is not None and autopilot_cpu1_s is not None
                                            else 0.0 if options.embedded else None)
    summary["autopilot_embedded"] = options.embedded   # then the autopilot's CPU is in loop_cpu_time_s
    plant_phases = ("dialect", "jsbsim_load", "trim", "stepper")
    summary["setup_plant_wall_time_s"] = sum(ready.clock.phases_s.get(p, 0.0) for p in plant_phases)
    _write_outputs(options.out_dir, scenario, columns, summary, judgement, options.write_figures,
                   options.write_log)
    return RunResult(EXIT_PASSED if judgement.passed else EXIT_FAILED, summary, columns)


def _px4_link(options: RunOptions) -> px4_run.Px4Link:
    """PX4 SITL from --px4-build, or with --serial a board in HITL (needs --gcs-url); the command
    line checks the same (cli_checks), this for callers of run() that bypass it."""
    if options.serial_device is not None:
        if options.gcs_url is None:
            raise ScenarioError("--gcs-url", "(missing)", px4.HITL_NEEDS_GCS)
        return px4_run.Px4Link(serial=options.serial_device, baud=options.serial_baud, gcs_url=options.gcs_url)
    if not options.spawn:
        raise ScenarioError("--autopilot px4", "--no-spawn", px4.SITL_SPAWNS)
    if options.px4_build is None:
        raise ScenarioError("--px4-build", "(missing)", f"--autopilot px4 needs a PX4 SITL build dir "
                                                        f"(--px4-build DIR or {px4.BUILD_ENV})")
    try:
        px4.px4_binary(options.px4_build)
    except px4.Px4Error as err:
        raise ScenarioError("--px4-build", str(options.px4_build), str(err)) from None
    return px4_run.Px4Link(build_dir=options.px4_build)


def _run_px4(scenario: Scenario, options: RunOptions) -> RunResult:
    """The scenario through PX4 (ftc_hil.run.px4_runner), SITL or a board in HITL; the same outputs
    plus, from SITL, PX4's ULog and console log."""

    t_start = time.perf_counter()
    where = _px4_link(options)
    settings = px4_run.px4_settings(scenario, autopilot_settings(scenario))
    dialect = mavlink_dialect.load()
    plant, trim = _start_plant(scenario)
    check_flyable(scenario, trim.alpha_rad)
    commands = reference_commands(scenario, trim.alpha_rad)
    result, step_frames = px4_run.fly_px4(scenario, plant, commands, trim.throttle, settings, where,
                                          dialect, options.step_timeout_s, options.progress)
    n = len(result.flight.plant_rows)
    try:
        try:
            status, info = px4_run.status_from_ulog(result, n, step_frames.dt_us,
                                                    no_status(dialect, n))
        except px4_ulog.UlogError as err:
            raise RunNotPossible(str(err)) from None
        columns, judgement, summary = _judged(scenario, result.flight, status, commands, step_frames.dt_us, trim)
        summary["autopilot"] = "px4"
        summary["px4_hitl"] = where.serial is not None
        summary["held_steps_before_run"] = result.held_steps
        summary["unanswered_steps"] = result.unanswered_steps
        summary["px4_release_time_us"] = result.release_time_us   # PX4's clock (and its ULog's) at t = 0
        summary["px4_startup"] = [{"t_s": round(t, 3), "phase": name} for t, name in result.startup_log]
        summary["px4_engaged_at_s"] = info["engaged_at_s"]
        summary["fault_acks"] = [{"time_s": i.fault.time_s, "surface": i.fault.surface, "type": i.fault.type,
                                  "results": [px4.MAV_RESULT_NAMES.get(r, str(r)) for r in i.results]}
                                 for i in result.injections]
        summary["sensor_noise"] = True
        _reference_summary(scenario, columns, summary)
        summary["px4_estimator_error"] = px4_run.estimator_summary(result, columns, step_frames.dt_us)
        summary["setup_and_judge_wall_time_s"] = time.perf_counter() - t_start - result.flight.wall_time_s
        summary["px4_ulog"] = "px4.ulg" if info["ulog"] is not None else None
        summary["px4_ulog_missing"] = result.outputs.ulog_missing     # why px4_ulog is null
        options.out_dir.mkdir(parents=True, exist_ok=True)
        if result.outputs.console_log is not None:
            shutil.copy(result.outputs.console_log, options.out_dir / "px4.log")
        if info["ulog"] is not None:
            shutil.copy(info["ulog"], options.out_dir / "px4.ulg")
        _write_outputs(options.out_dir, scenario, columns, summary, judgement, options.write_figures)
    finally:
        if result.outputs.work_dir is not None:
            shutil.rmtree(result.outputs.work_dir, ignore_errors=True)
    return RunResult(EXIT_PASSED if judgement.passed else EXIT_FAILED, summary, columns)
