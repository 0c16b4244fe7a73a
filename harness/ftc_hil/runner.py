"""One scenario in lockstep: plant -> link -> autopilot -> link -> plant, then judge and report.

Data flow (one way): scenario -> plant and link -> raw log -> judge -> summary.json, log.csv,
junit.xml, figures. Nothing is written into the output directory before the run has been
judged, so bad input (exit 2) and an impossible run (exit 3) leave no half-written files.

The hot loop does only what each step needs: read the plant, pack the step's MAVLink frames
from pre-resolved structs, one send, wait for HIL_ACTUATOR_CONTROLS, apply, step the plant.
Everything else (truth mu by wind_axes, errors, bounds, status decoding, the CSV) runs once
on the logged arrays after the run.
"""
from __future__ import annotations

import json
import math
import os
import struct
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from ftc_hil import paths
from ftc_hil.scenario import AXES, CONTROLLERS, Scenario, ScenarioError, performance_params, reference_commands

EXIT_PASSED, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_NOT_RUN = 0, 1, 2, 3
MAV_SYS_ID, MAV_COMP_ID = 1, 51           # the simulator's own ids on the sim link (not the autopilot's)
SURFACE_LIMIT_PARAM = "FTC_SURF_LIM"
G0_MPS2 = 9.80665


class RunNotPossible(Exception):
    """Exit 3: the autopilot did not connect, died, or the link went silent."""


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


@dataclass(frozen=True)
class RunResult:
    exit_code: int
    summary: dict[str, Any]
    columns: dict[str, np.ndarray]


# ---------------------------------------------------------------- the raw log layout

PLANT_COLUMNS = ("time_s", "qw", "qx", "qy", "qz", "p_radps", "q_radps", "r_radps",
                 "vn_mps", "ve_mps", "vd_mps", "alpha_rad", "beta_rad", "gamma_rad", "airspeed_mps", "alt_m",
                 "da_applied_rad", "de_applied_rad", "dr_applied_rad", "throttle",
                 "wind_n_mps", "wind_e_mps", "wind_d_mps")

LOG_ORDER = [
    "time_s",
    "mu_rad", "alpha_rad", "beta_rad",
    "mu_ref_rad", "alpha_ref_rad", "beta_ref_rad",
    "mu_err_rad", "alpha_err_rad", "beta_err_rad",
    "mu_lower_rad", "mu_upper_rad", "alpha_lower_rad", "alpha_upper_rad", "beta_lower_rad", "beta_upper_rad",
    "mu_cmd_rad", "alpha_cmd_rad", "beta_cmd_rad", "airspeed_cmd_mps",
    "p_radps", "q_radps", "r_radps", "airspeed_mps", "alt_m", "gamma_rad",
    "qw", "qx", "qy", "qz", "vn_mps", "ve_mps", "vd_mps", "wind_n_mps", "wind_e_mps", "wind_d_mps",
    "da_cmd_rad", "de_cmd_rad", "dr_cmd_rad",
    "da_autopilot_rad", "de_autopilot_rad", "dr_autopilot_rad",
    "da_applied_rad", "de_applied_rad", "dr_applied_rad", "throttle",
    "ctrl_mu_rad", "ctrl_alpha_rad", "ctrl_beta_rad", "ctrl_bound_time_s",
    "s_mu", "s_alpha", "s_beta", "e_mu", "e_alpha", "e_beta",
    "d_hat_mu", "d_hat_alpha", "d_hat_beta", "nn_mu", "nn_alpha", "nn_beta", "w_norm",
    "controller_id", "bound_reached_bits", "saturated_bits", "plant_time_s",
]


def _status_columns(dialect: Any, payloads: list[bytes | None]) -> dict[str, np.ndarray]:
    """Decode every FTPPC_STATUS payload at once into named columns (NaN where one was missing)."""
    cls = dialect.MAVLink_ftppc_status_message
    unpack = struct.Struct(cls.unpacker.format).unpack
    width = sum(max(1, n) for n in cls.array_lengths)
    rows = np.full((len(payloads), width), np.nan)
    for k, payload in enumerate(payloads):
        if payload is not None:
            rows[k] = unpack(payload)
    col, out = 0, {}
    for name, n in zip(cls.ordered_fieldnames, cls.array_lengths):
        out[name] = rows[:, col:col + max(1, n)]
        col += max(1, n)
    return out


def _assemble(raw_plant: list[tuple[float, ...]], status: dict[str, np.ndarray],
              commands: list[tuple[float, float, float, float]], dt_s: float,
              surfaces_after_rad: tuple[float, float, float]) -> dict[str, np.ndarray]:
    plant = np.asarray(raw_plant, dtype=float).reshape(-1, len(PLANT_COLUMNS))
    cols = {name: plant[:, i] for i, name in enumerate(PLANT_COLUMNS)}
    n = plant.shape[0]
    # Row k holds the state at step k and the autopilot's answer to it, which the plant applies
    # during step k -> k+1: so the deflection applied in row k is what state k+1 shows.
    for i, s in enumerate(("da", "de", "dr")):
        cols[f"{s}_applied_rad"] = np.append(cols[f"{s}_applied_rad"][1:], surfaces_after_rad[i])
    # The run's clock is the step count (exact); JSBSim's own clock, which sums 1 ms steps in
    # floating point, is kept beside it.
    cols["plant_time_s"] = cols["time_s"]
    cols["time_s"] = np.arange(n) * dt_s
    cmd = np.asarray(commands[:n], dtype=float).reshape(-1, 4)
    # An autopilot that does not send FTPPC_STATUS (stock PX4) is judged against the command itself.
    x1d = status["x1d_rad"]
    x1d = np.where(np.isfinite(x1d), x1d, cmd[:, :3])
    for i, a in enumerate(AXES):
        cols[f"{a}_ref_rad"] = x1d[:, i]
        cols[f"{a}_cmd_rad"] = cmd[:, i]
        cols[f"ctrl_{a}_rad"] = status["x1_rad"][:, i]
        cols[f"s_{a}"] = status["s"][:, i]
        cols[f"e_{a}"] = status["e"][:, i]
        cols[f"d_hat_{a}"] = status["d_hat"][:, i]
        cols[f"nn_{a}"] = status["nn_out"][:, i]
    cols["airspeed_cmd_mps"] = cmd[:, 3]
    for i, s in enumerate(("da", "de", "dr")):
        cols[f"{s}_cmd_rad"] = status["u_cmd_rad"][:, i]
        cols[f"{s}_autopilot_rad"] = status["u_applied_rad"][:, i]
    cols["ctrl_bound_time_s"] = status["bound_time_s"][:, 0]
    cols["w_norm"] = status["w_norm"][:, 0]
    controller = status["controller"][:, 0]
    cols["controller_id"] = np.where(np.isfinite(controller), controller, -1)   # -1: no FTPPC_STATUS
    for name in ("bound_reached", "saturated"):
        v = status[name][:, 0]
        cols[f"{name}_bits"] = np.where(np.isfinite(v), v, 0)
    return cols


# ---------------------------------------------------------------- the lockstep loop

class _Lockstep:
    """Packs one step's frames from a plant state, pre-resolved (no per-step lookups or numpy)."""

    def __init__(self, dialect: Any, scenario: Scenario) -> None:
        from ftc_hil import sensors
        from ftc_hil.sim_link import Encoder, Specs

        self.specs = Specs.from_dialect(dialect)
        self.enc = Encoder(MAV_SYS_ID, MAV_COMP_ID)
        self.sensors = sensors
        self.wind = scenario.environment.wind_ned_mps
        # With no turbulence the total wind is the steady one: no need to send it every step.
        self.true_wind = scenario.environment.wind_estimate == "true" and scenario.environment.turbulence_severity > 0
        dt_s = 1.0 / scenario.run.controller_rate_hz
        self.dt_us = int(round(dt_s * 1e6))
        self.gps_every = max(1, int(round(scenario.run.controller_rate_hz / scenario.run.gps_rate_hz)))
        self.sent_steps = 0

    def frames(self, k: int, st: Any, cmd: tuple[float, float, float, float]) -> bytes:
        """Step k's frames; time_usec counts every step sent (held steps included, see _HoldFeeder)."""
        sp, enc, sensors = self.specs, self.enc, self.sensors
        self.sent_steps += 1
        # time_usec starts at one step, not zero: PX4 treats a zero timestamp as "no data".
        t_us = self.sent_steps * self.dt_us
        parts = [
            enc.frame(sp.hil_state_quaternion, t_us, *sensors.hil_state_quaternion_fields(st)),
            enc.frame(sp.reference, t_us, cmd[0], cmd[1], cmd[2], cmd[3]),
        ]
        if self.true_wind:
            w = st.wind_ned_mps
            parts.append(enc.frame(sp.wind_cov, t_us, w[0], w[1], w[2], 0.0, 0.0, st.alt_msl_m, 0.0, 0.0))
        if k % self.gps_every == 0:
            if not self.true_wind:
                # The steady wind only, as an estimator would know it; constant, so it goes out with
                # the GPS rather than every step (the autopilot keeps the latest).
                parts.append(enc.frame(sp.wind_cov, t_us, self.wind[0], self.wind[1], self.wind[2], 0.0, 0.0,
                                       st.alt_msl_m, 0.0, 0.0))
            parts.append(enc.frame(sp.hil_gps, t_us, *sensors.hil_gps_fields(st)))
        parts.append(enc.frame(sp.hil_sensor, t_us, *sensors.hil_sensor_fields(st)))
        return b"".join(parts)


def _plant_row(st: Any) -> tuple[float, ...]:
    q, w, v, s, wind = st.q_body_to_ned, st.rates_body_radps, st.vel_ned_mps, st.surfaces_rad, st.wind_ned_mps
    return (st.time_s, q[0], q[1], q[2], q[3], w[0], w[1], w[2], v[0], v[1], v[2],
            st.alpha_rad, st.beta_rad, st.gamma_rad, st.airspeed_mps, st.alt_msl_m,
            s[0], s[1], s[2], st.throttle, wind[0], wind[1], wind[2])


def _diverged(st: Any) -> str | None:
    w = st.rates_body_radps
    # One isfinite on a sum: a NaN or infinity anywhere makes the sum non-finite.
    if not math.isfinite(st.alt_msl_m + st.airspeed_mps + st.alpha_rad + st.beta_rad + w[0] + w[1] + w[2]):
        return "diverged: non-finite plant state"
    if st.alt_msl_m <= 0.0:
        return "crashed: altitude reached zero"
    return None


@dataclass(frozen=True)
class _Flight:
    raw_plant: list[tuple[float, ...]]
    status: list[bytes | None]
    sim_time_s: float
    wall_time_s: float
    end_reason: str
    surfaces_after_rad: tuple[float, float, float]


class _Silence:
    """Consecutive unanswered steps of an external autopilot, bounded in wall time."""

    ANSWER_WAIT_S = 0.2   # per step; only a step the autopilot really skips costs this

    def __init__(self, limit_s: float) -> None:
        self.limit_s = limit_s
        self.since: float | None = None
        self.unanswered = 0


def _lenient_exchange(link: Any, outgoing: bytes, time_usec: int,
                      silence: _Silence) -> tuple[bytes | None, bytes | None]:
    """External autopilots (PX4) may skip an answer: the previous controls stay, the plant goes on."""
    from ftc_hil.sim_link import LinkError

    status, actuators = link.offer(outgoing, time_usec, silence.ANSWER_WAIT_S)
    if actuators is not None:
        silence.since = None
        return status, actuators
    silence.unanswered += 1
    now = time.monotonic()
    silence.since = silence.since or now
    if now - silence.since > silence.limit_s:
        raise LinkError(f"no HIL_ACTUATOR_CONTROLS from the autopilot for {silence.limit_s:g} s")
    return status, None


def _fly(scenario: Scenario, plant: Any, link: Any, inject: Callable[[Any, Any, Any], None], lock: _Lockstep,
         commands: list[tuple[float, float, float, float]], lost_reason: Callable[[], str],
         progress: bool, strict: bool, silence: _Silence) -> _Flight:
    from ftc_hil.gcs import GcsError
    from ftc_hil.sim_link import LinkError

    n = scenario.n_steps
    sub = scenario.plant_steps_per_control
    dt_s = 1.0 / scenario.run.controller_rate_hz
    fault_steps = {}
    for f in scenario.faults:
        fault_steps.setdefault(int(math.ceil(f.time_s / dt_s - 1e-9)), []).append(f)
    act = struct.Struct(lock.specs.actuator_controls.payload.format).unpack_from
    raw_plant: list[tuple[float, ...]] = []
    status: list[bytes | None] = []
    bar = None
    if progress and scenario.run.duration_s > 5.0:
        from tqdm import tqdm
        bar = tqdm(total=n, unit="step", file=sys.stderr, leave=False, mininterval=0.5,
                   desc=f"{scenario.run.name}/{scenario.run.controller}")
    end_reason = "completed"
    t0 = time.perf_counter()
    k = 0
    try:
        for k in range(n):
            st = plant.state()
            reason = _diverged(st)
            if reason is not None:
                end_reason = reason
                break
            faults_now = fault_steps.get(k)
            if faults_now:
                # The plant waits here until each COMMAND_ACK: the fault acts from this step on.
                for f in faults_now:
                    inject(f, st, commands[k])
            if strict:
                status_payload, actuators = link.exchange(lock.frames(k, st, commands[k]))
            else:
                frames = lock.frames(k, st, commands[k])
                status_payload, actuators = _lenient_exchange(link, frames, lock.sent_steps * lock.dt_us, silence)
            raw_plant.append(_plant_row(st))
            status.append(status_payload)
            if actuators is not None:
                c = act(actuators)  # time_usec, flags, controls[16], mode
                plant.set_controls(c[2], c[3], c[4], c[5])
            plant.step(sub)
            if bar is not None and (k & 255) == 255:
                bar.update(k + 1 - bar.n)
        else:
            k = n
    except LinkError as err:
        raise RunNotPossible(f"{err} at t = {k * dt_s:.3f} s{lost_reason()}") from None
    except GcsError as err:
        raise RunNotPossible(f"{err}{lost_reason()}") from None
    finally:
        if bar is not None:
            bar.close()
    wall = time.perf_counter() - t0
    # The surfaces a state shows were applied during the step before it: the state after the last
    # logged step closes the series (see _assemble).
    final = plant.state() if end_reason == "completed" else st
    return _Flight(raw_plant, status, len(raw_plant) * dt_s, wall, end_reason, tuple(final.surfaces_rad))


# ---------------------------------------------------------------- set-up and reports

def _configure_autopilot(scenario: Scenario, gcs: Any) -> None:
    """Controller, prescribed performance, scenario params, failure injection enable: all by MAVLink."""
    from ftc_hil.gcs import ParamValueError, UnknownParamError

    settings: list[tuple[str, float, str]] = [("FTC_CTRL", float(CONTROLLERS.index(scenario.run.controller)),
                                               "scenario.controller")]
    settings += [(n, v, "performance") for n, v in performance_params(scenario.performance)]
    settings += [(n, v, f"params.{n}") for n, v in scenario.params]
    if scenario.faults:
        settings.append(("SYS_FAILURE_EN", 1.0, "fault"))
    for name, value, key in settings:
        try:
            gcs.set_param(name, value)
        except (UnknownParamError, ParamValueError) as err:
            raise ScenarioError(str(scenario.path), key, str(err)) from None


def _write_outputs(out_dir: Path, scenario: Scenario, columns: dict[str, np.ndarray], summary: dict[str, Any],
                   judgement: Any, figures: bool) -> None:
    from ftc_hil import figures as fig
    from ftc_hil import junit, log_csv

    out_dir.mkdir(parents=True, exist_ok=True)
    log_csv.write(out_dir / "log.csv", columns, LOG_ORDER)
    junit.write(out_dir / "junit.xml", f"ftc_hil.{scenario.run.name}.{scenario.run.controller}",
                judgement, summary["sim_time_s"])
    if figures:
        fig.plot(out_dir, scenario, [(scenario.run.controller, columns)])
    # summary.json last: its presence means the run's outputs are complete.
    tmp = out_dir / "summary.json.tmp"
    tmp.write_text(json.dumps(summary, indent=2) + "\n")
    os.replace(tmp, out_dir / "summary.json")


class _HoldFeeder:
    """Keeps an external autopilot's clock running while the harness waits on MAVLink.

    PX4 in lockstep runs its MAVLink threads on simulated time: with no HIL_SENSOR it never sends
    a heartbeat, answers a PARAM_SET or ACKs a command. While the harness waits for such an answer
    it keeps sending the plant's current state (the plant held, not stepped) with time advancing,
    at most at HOLD_RATE_FACTOR x real time. ftppc_sitl answers on wall time, so spawned runs never
    need this (and stay deterministic).
    """

    HOLD_RATE_FACTOR = 10.0

    def __init__(self, link: Any, lock: _Lockstep, state: Any, command: tuple[float, float, float, float]) -> None:
        self._link, self._lock, self._state, self._command = link, lock, state, command
        self._stop = threading.Event()
        self._error: BaseException | None = None
        self._thread = threading.Thread(target=self._feed, name="hold-feeder", daemon=True)
        self.held_steps = 0

    def _feed(self) -> None:
        pace_s = self._lock.dt_us * 1e-6 / self.HOLD_RATE_FACTOR
        try:
            while not self._stop.is_set():
                t0 = time.monotonic()
                frames = self._lock.frames(self.held_steps, self._state, self._command)
                self._link.offer(frames, self._lock.sent_steps * self._lock.dt_us, pace_s)
                self.held_steps += 1
                left = pace_s - (time.monotonic() - t0)
                if left > 0:
                    self._stop.wait(left)
        except BaseException as err:  # handed to the main thread in __exit__
            self._error = err

    def __enter__(self) -> "_HoldFeeder":
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(5.0)
        if self._error is not None and exc[0] is None:
            raise self._error


class _Session:
    """The links and the autopilot for one run; close() releases all of them, on every exit path."""

    def __init__(self, scenario: Scenario, options: RunOptions, lock: _Lockstep, initial_state: Any,
                 initial_command: tuple[float, float, float, float]) -> None:
        from ftc_hil.autopilot_process import AutopilotError, AutopilotProcess, find_binary, free_udp_port
        from ftc_hil.gcs import Gcs, GcsConfig, GcsError
        from ftc_hil.sim_link import LinkError, SerialTransport, SimLink, TcpServerTransport

        self.transport: Any = None
        self.autopilot: AutopilotProcess | None = None
        self.gcs: Gcs | None = None
        self._lock = lock
        self.spawned = options.spawn
        try:
            if options.serial_device is not None:
                if options.spawn:
                    raise RunNotPossible("a serial (HITL) link needs --no-spawn: the autopilot is the board")
                self.transport = SerialTransport(options.serial_device, options.serial_baud)
            else:
                self.transport = TcpServerTransport("127.0.0.1" if options.spawn else "0.0.0.0", options.sim_port)
            self.link = SimLink(self.transport, lock.specs, options.step_timeout_s)
            gcs_port = options.gcs_port or free_udp_port()
            url = options.gcs_url or f"udpin://{'127.0.0.1' if options.spawn else '0.0.0.0'}:{gcs_port}"
            self.gcs = Gcs(GcsConfig(url, options.connect_timeout_s))
            if options.spawn:
                # The autopilot's own link timeout is generous: simulated time is held (no HIL_SENSOR)
                # while faults are injected; a harness that dies takes it along anyway (PDEATHSIG).
                self.autopilot = AutopilotProcess(find_binary(options.build_dir), self.transport.port, gcs_port,
                                                  scenario.run.controller, options.connect_timeout_s,
                                                  max(10.0, options.step_timeout_s))
                self.autopilot.start()
                self.gcs.wait_autopilot()
                _configure_autopilot(scenario, self.gcs)
                self.transport.accept(options.connect_timeout_s, self.alive)
            else:
                # An external autopilot (PX4 SITL) connects first and boots on simulated time.
                if isinstance(self.transport, TcpServerTransport):
                    self.transport.accept(options.connect_timeout_s, self.alive)
                with _HoldFeeder(self.link, lock, initial_state, initial_command):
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

    def inject(self, fault: Any, state: Any, command: tuple[float, float, float, float]) -> None:
        """Inject with simulated time held (spawned ftppc_sitl), or with the plant held (external)."""
        assert self.gcs is not None
        if self.spawned:
            self.gcs.inject(fault)
            return
        with _HoldFeeder(self.link, self._lock, state, command):
            self.gcs.inject(fault)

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


def _start_plant(scenario: Scenario) -> tuple[Any, Any]:
    """JSBSim trimmed at the scenario's initial condition, then set off trim by its offsets."""
    from ftc_hil.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig

    plant = JsbsimPlant(PlantConfig(rate_hz=scenario.run.plant_rate_hz,
                                    turbulence_severity=scenario.environment.turbulence_severity,
                                    wind_ned_mps=scenario.environment.wind_ned_mps))
    ini = scenario.initial
    trim = plant.start(InitialCondition(
        airspeed_mps=ini.airspeed_mps, altitude_m=ini.altitude_m, gamma_rad=math.radians(ini.gamma_deg),
        heading_rad=math.radians(ini.heading_deg), lat_deg=ini.lat_deg, lon_deg=ini.lon_deg,
        mu_offset_rad=math.radians(ini.mu_offset_deg), alpha_offset_rad=math.radians(ini.alpha_offset_deg),
        beta_offset_rad=math.radians(ini.beta_offset_deg)))
    return plant, trim


def run(scenario: Scenario, options: RunOptions) -> RunResult:
    """Fly the scenario; raises ScenarioError (exit 2) or RunNotPossible (exit 3)."""
    from ftc_hil import judge, mavlink_dialect

    t_start = time.perf_counter()
    dialect = mavlink_dialect.load()
    lock = _Lockstep(dialect, scenario)
    plant, trim = _start_plant(scenario)
    commands = reference_commands(scenario, trim.alpha_rad)
    session = _Session(scenario, options, lock, plant.state(), commands[0])
    try:
        held_steps = lock.sent_steps
        # Strict lockstep (one answer per step, else the link is lost) with the spawned ftppc_sitl;
        # an external autopilot may skip answers (see _lenient_exchange).
        silence = _Silence(options.step_timeout_s)
        flight = _fly(scenario, plant, session.link, session.inject, lock, commands, session.lost_reason,
                      options.progress, strict=options.spawn, silence=silence)
    finally:
        session.close()

    if not flight.raw_plant:
        raise RunNotPossible(f"no step was flown ({flight.end_reason})")
    columns = _assemble(flight.raw_plant, _status_columns(dialect, flight.status), commands,
                        1.0 / scenario.run.controller_rate_hz, flight.surfaces_after_rad)
    judgement = judge.evaluate(scenario, columns, flight.sim_time_s)
    columns.update(judgement.derived)
    summary = judge.summary(scenario, scenario.run.controller, judgement, flight.sim_time_s,
                            flight.wall_time_s, flight.end_reason)
    summary["trim"] = {"alpha_deg": math.degrees(trim.alpha_rad), "elevator_deg": math.degrees(trim.elevator_rad),
                       "throttle": trim.throttle}
    summary["steps"] = len(flight.raw_plant)
    summary["held_steps_before_run"] = held_steps   # external autopilots only (see _HoldFeeder)
    summary["held_steps_total"] = lock.sent_steps - len(flight.raw_plant)
    summary["unanswered_steps"] = silence.unanswered   # external autopilots only
    n_status = sum(p is not None for p in flight.status)
    summary["reference_source"] = ("autopilot FTPPC_STATUS x1d" if n_status == len(flight.status)
                                   else f"command where FTPPC_STATUS was missing ({len(flight.status) - n_status} steps)")
    summary["setup_and_judge_wall_time_s"] = time.perf_counter() - t_start - flight.wall_time_s
    _write_outputs(options.out_dir, scenario, columns, summary, judgement, options.write_figures)
    return RunResult(EXIT_PASSED if judgement.passed else EXIT_FAILED, summary, columns)
