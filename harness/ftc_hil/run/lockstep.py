"""The lockstep loop: one exchange with the autopilot per controller step, plant stepped between.

The hot loop does only what each step needs: read the plant, pack the step's MAVLink frames
from pre-resolved structs, one send, wait for HIL_ACTUATOR_CONTROLS, apply, step the plant.
"""
from __future__ import annotations

import gc
import math
import random
import struct
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from types import ModuleType
from typing import Protocol

from ftc_hil.link.sim_link import Encoder, FrameLayout, Link, LinkError, MessageSpec, Specs
from ftc_hil.plant.sensors import DEFAULT_CONFIG as DEFAULT_SENSORS
from ftc_hil.plant.sensors import hil_gps_fields, hil_sensor_fields, hil_state_quaternion_fields
from ftc_hil.plant.state import Plant, PlantError, PlantState
from ftc_hil.run.run_log import plant_row
from ftc_hil.scenario.spec import Command, Fault, Scenario, step_at

MAV_SYS_ID, MAV_COMP_ID = 1, 51           # the simulator's own ids on the sim link (not the autopilot's)
WINDOW_STEPS = 512                        # steps per speed check (2 s simulated at 250 Hz)
WINDOW_MASK = WINDOW_STEPS - 1


class RunNotPossible(Exception):
    """Exit 3: the autopilot did not connect, died, or the link went silent."""


class StepFrames:
    """Packs one step's frames from a plant state, pre-resolved (no per-step lookups or numpy).

    A step sends HIL_STATE_QUATERNION, FTPPC_REFERENCE, WIND_COV where due, HIL_SENSOR and, on
    GPS steps, HIL_GPS, in that order: two fixed layouts (a GPS step and any other), each framed
    by one pack of all its payloads (Encoder.pack). HIL_GPS comes after HIL_SENSOR because PX4's
    simulator stamps a GPS sample with its clock when it reads it, and in lockstep HIL_SENSOR
    moves that clock to the step's time: before it, the sample would be stamped one step (4 ms)
    early, a lead EKF2 turns into a heading error in every turn (yaw rate x lead)."""

    def __init__(self, dialect: ModuleType, scenario: Scenario) -> None:
        self.specs = sp = Specs.from_dialect(dialect)
        self.enc = Encoder(MAV_SYS_ID, MAV_COMP_ID)
        self.wind = scenario.environment.wind_ned_mps
        # With no turbulence the total wind is the steady one: no need to send it every step.
        env = scenario.environment
        self.true_wind = env.wind_estimate == "true" and env.turbulence_severity > 0
        # The steady wind only, as an estimator would know it, is constant: it goes out with the
        # GPS rather than every step (the autopilot keeps the latest).
        every_step = (sp.hil_state_quaternion, sp.reference) + ((sp.wind_cov,) if self.true_wind else ())
        self.layout = FrameLayout(self.enc, (*every_step, sp.hil_sensor))
        self.gps_layout = FrameLayout(self.enc, (sp.hil_state_quaternion, sp.reference, sp.wind_cov, sp.hil_sensor,
                                                 sp.hil_gps))
        dt_s = 1.0 / scenario.run.controller_rate_hz
        self.dt_us = round(dt_s * 1e6)
        self.gps_every = max(1, round(scenario.run.controller_rate_hz / scenario.run.gps_rate_hz))
        self.sent_steps = 0
        # Seeded: a noisy run repeats exactly too (PX4 rejects exactly repeating baro/pitot samples).
        self.rng = random.Random(scenario.sensors.seed) if scenario.sensors.noise else None

    @property
    def time_usec(self) -> int:
        """time_usec of the last step sent; it starts at one step, not zero: PX4 treats a zero
        timestamp as "no data"."""
        return self.sent_steps * self.dt_us

    def frames(self, k: int, st: PlantState, cmd: Command) -> bytes:
        """Step k's frames; time_usec counts every step sent (held steps included, see HoldFeeder)."""
        self.sent_steps += 1
        t = self.sent_steps * self.dt_us
        a = hil_state_quaternion_fields(st)
        s = hil_sensor_fields(st, DEFAULT_SENSORS, self.rng)
        # Each frame: its header, then its payload (time_usec first), in one pack (FrameLayout).
        if k % self.gps_every:
            layout = self.layout
            if self.true_wind:
                w = st.wind_ned_mps
                h_a, h_r, h_w, h_s = self.enc.claim(layout)
                layout.pack(layout.buffer, 0, h_a, t, *a, h_r, t, *cmd,
                            h_w, t, w[0], w[1], w[2], 0.0, 0.0, st.alt_msl_m, 0.0, 0.0, h_s, t, *s)
            else:
                h_a, h_r, h_s = self.enc.claim(layout)
                layout.pack(layout.buffer, 0, h_a, t, *a, h_r, t, *cmd, h_s, t, *s)
        else:
            layout = self.gps_layout
            w = st.wind_ned_mps if self.true_wind else self.wind
            h_a, h_r, h_w, h_s, h_g = self.enc.claim(layout)
            layout.pack(layout.buffer, 0, h_a, t, *a, h_r, t, *cmd,
                        h_w, t, w[0], w[1], w[2], 0.0, 0.0, st.alt_msl_m, 0.0, 0.0,
                        h_s, t, *s, h_g, t, *hil_gps_fields(st))
        return layout.seal()


def actuator_controls(spec: MessageSpec) -> tuple[Callable[[bytes, int], tuple[float, ...]], int]:
    """An unpack of a HIL_ACTUATOR_CONTROLS payload's first four controls (aileron, elevator,
    rudder, throttle) and where they start: after time_usec and flags, uint64 each."""
    if not spec.payload.format.startswith("<QQ16f"):
        raise ValueError(f"HIL_ACTUATOR_CONTROLS has the wire format {spec.payload.format}, not time_usec, "
                         "flags, controls[16], ...")
    return struct.Struct("<4f").unpack_from, struct.calcsize("<QQ")


def diverged(st: PlantState) -> str | None:
    """Why the run must stop here (crash or divergence), or None."""
    w = st.rates_body_radps
    # One isfinite on a sum: a NaN or infinity anywhere makes the sum non-finite.
    if not math.isfinite(st.alt_msl_m + st.airspeed_mps + st.alpha_rad + st.beta_rad + w[0] + w[1] + w[2]):
        return "diverged: non-finite plant state"
    if st.alt_msl_m <= 0.0:
        return "crashed: altitude reached zero"
    return None


@dataclass(frozen=True)
class Flight:
    raw_plant: list[tuple[float, ...]]
    status: list[bytes | None]
    sim_time_s: float
    wall_time_s: float
    end_reason: str
    surfaces_after_rad: tuple[float, float, float]
    cpu_time_s: float   # this process's CPU time in the loop (all its threads)


class Silence:
    """Consecutive unanswered steps of an external autopilot, bounded in wall time."""

    ANSWER_WAIT_S = 0.2   # per step; only a step the autopilot really skips costs this

    def __init__(self, limit_s: float) -> None:
        self.limit_s = limit_s
        self.since: float | None = None
        self.unanswered = 0


def lenient_exchange(link: Link, outgoing: bytes, time_usec: int,
                      silence: Silence) -> tuple[bytes | None, bytes | None]:
    """External autopilots (PX4) may skip an answer: the previous controls stay, the plant goes on."""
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


class Autopilot(Protocol):
    """The autopilot's side of a flight between exchanges (the runners' sessions implement it)."""

    def inject(self, fault: Fault, state: PlantState, command: Command) -> None:
        """Inject the fault before this step; raises RunNotPossible if the autopilot cannot be told."""

    def lost_reason(self) -> str:
        """Why the link went down, appended to the error ("" if nothing is known)."""

    def on_window(self, us_per_step: float) -> None:
        """Called after every WINDOW_STEPS steps with the wall time per step."""

    def on_step(self, k: int, state: PlantState) -> None:
        """Called after each step's exchange (a ground station on simulated time); raises
        RunNotPossible if the autopilot cannot be reached."""


@dataclass(frozen=True)
class FlightPlan:
    """What one flight flies: the scenario, its command per step, how strictly the link answers."""

    scenario: Scenario
    commands: Sequence[Command]
    step_frames: StepFrames
    strict: bool        # one answer per step, else the link is lost (spawned ftppc_sitl); else lenient_exchange
    silence: Silence
    progress: bool = False


def fly(plan: FlightPlan, plant: Plant, link: Link, autopilot: Autopilot) -> Flight:
    """Fly every step; inject faults at their step; stop early if the plant crashed or diverged."""
    scenario, commands, step_frames = plan.scenario, plan.commands, plan.step_frames
    strict, silence = plan.strict, plan.silence
    inject, on_step = autopilot.inject, autopilot.on_step
    n = scenario.n_steps
    sub = scenario.plant_steps_per_control
    dt_s = 1.0 / scenario.run.controller_rate_hz
    fault_steps: dict[int, list[Fault]] = {}
    for f in scenario.faults:
        fault_steps.setdefault(step_at(f.time_s, scenario.run.controller_rate_hz), []).append(f)
    controls, controls_at = actuator_controls(step_frames.specs.actuator_controls)
    raw_plant: list[tuple[float, ...]] = []
    status: list[bytes | None] = []
    bar = None
    if plan.progress and scenario.run.duration_s > 5.0:
        # tqdm loads only for a bar: it imports logging, whose at-fork hooks run Python code in
        # every later fork (the autopilot, MAVSDK's server), where a SIGTERM handled inside one
        # loses its KeyboardInterrupt (see cli._terminate)
        from tqdm import tqdm

        bar = tqdm(total=n, unit="step", file=sys.stderr, leave=False, mininterval=0.5,
                   desc=f"{scenario.run.name}/{scenario.run.controller}")
    end_reason = "completed"
    # The loop makes no reference cycles, but its thousands of small tuples a step would start the
    # cyclic collector every few steps, each pass walking the growing log: collected after the loop.
    gc_was_enabled = gc.isenabled()
    gc.disable()
    actuators: bytes | None
    t0 = t_window = time.perf_counter()
    cpu0_s = time.process_time()
    k = 0
    # Bound once: the loop body runs 250 times per simulated second.
    state, frames_of, exchange, set_controls, step = (plant.state, step_frames.frames, link.exchange,
                                                      plant.set_controls, plant.step)
    log_row, log_status = raw_plant.append, status.append
    try:
        for k in range(n):
            st = state()
            reason = diverged(st)
            if reason is not None:
                end_reason = reason
                break
            faults_now = fault_steps.get(k)
            if faults_now:
                # The plant waits here until each COMMAND_ACK: the fault acts from this step on.
                for f in faults_now:
                    inject(f, st, commands[k])
            frames = frames_of(k, st, commands[k])
            if strict:
                status_payload, actuators = exchange(frames)
            else:
                status_payload, actuators = lenient_exchange(link, frames, step_frames.time_usec, silence)
            log_row(plant_row(st))
            log_status(status_payload)
            on_step(k, st)
            if actuators is not None:
                set_controls(*controls(actuators, controls_at))
            try:
                step(sub)
            except PlantError as err:  # JSBSim went non-finite: a judged failure, like diverged()
                end_reason = f"diverged: {err}"
                break
            if (k & WINDOW_MASK) == WINDOW_MASK:
                now = time.perf_counter()
                autopilot.on_window((now - t_window) / WINDOW_STEPS * 1e6)
                t_window = now
                if bar is not None:
                    bar.update(k + 1 - bar.n)
        else:
            k = n
    except LinkError as err:
        raise RunNotPossible(f"{err} at t = {k * dt_s:.3f} s{autopilot.lost_reason()}") from None
    finally:
        if gc_was_enabled:
            gc.enable()
        if bar is not None:
            bar.close()
    wall = time.perf_counter() - t0
    cpu_s = time.process_time() - cpu0_s
    # The surfaces a state shows were applied during the step before it: the state after the last
    # logged step closes the series (see run_log.assemble).
    final = plant.state() if end_reason == "completed" else st
    return Flight(raw_plant, status, len(raw_plant) * dt_s, wall, end_reason, final.surfaces_rad, cpu_s)


class HoldFeeder:
    """Keeps an external autopilot's clock running while the harness waits on MAVLink.

    PX4 in lockstep runs its MAVLink threads on simulated time: with no HIL_SENSOR it never sends
    a heartbeat, answers a PARAM_SET or ACKs a command. While the harness waits for such an answer
    it keeps sending the plant's current state (the plant held, not stepped) with time advancing,
    at most at HOLD_RATE_FACTOR x real time. ftppc_sitl answers on wall time, so spawned runs never
    need this (and stay deterministic).
    """

    HOLD_RATE_FACTOR = 10.0

    def __init__(self, link: Link, step_frames: StepFrames, state: PlantState, command: Command) -> None:
        self._link, self._step_frames, self._state, self._command = link, step_frames, state, command
        self._stop = threading.Event()
        self._error: BaseException | None = None
        self._thread = threading.Thread(target=self._feed, name="hold-feeder", daemon=True)
        self.held_steps = 0

    def _feed(self) -> None:
        pace_s = self._step_frames.dt_us * 1e-6 / self.HOLD_RATE_FACTOR
        try:
            while not self._stop.is_set():
                t0 = time.monotonic()
                frames = self._step_frames.frames(self.held_steps, self._state, self._command)
                self._link.offer(frames, self._step_frames.time_usec, pace_s)
                self.held_steps += 1
                left = pace_s - (time.monotonic() - t0)
                if left > 0:
                    self._stop.wait(left)
        except BaseException as err:  # handed to the main thread in __exit__
            self._error = err

    def __enter__(self) -> HoldFeeder:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(5.0)
        if self._error is not None and exc[0] is None:
            raise self._error
