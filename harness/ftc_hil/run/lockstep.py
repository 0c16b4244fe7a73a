"""The lockstep loop: one exchange with the autopilot per controller step, plant stepped between.

The step's plant side is compiled (ftc_hil.plant.stepper): it reads the plant, checks it, packs
the step's MAVLink frames, applies the answer and steps the plant. An autopilot in this process
is exchanged with from the compiled loop, which returns to Python only at fault steps, window
ends and the end; any other goes through the link here, step by step.
"""
from __future__ import annotations

import gc
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType
from typing import Any, Protocol

import numpy as np

from ftc_hil import paths
from ftc_hil.link.sim_link import Link, LinkError, LinkSilent, Specs
from ftc_hil.plant.jsbsim_plant import JsbsimPlant
from ftc_hil.plant.state import PlantError, PlantState
from ftc_hil.plant.stepper import (
    CRASHED,
    JSBSIM_ERROR,
    LINK_ERROR,
    LINK_SILENT,
    NON_FINITE,
    OK,
    PLANT_DIVERGED,
    FrameSettings,
    PlantStepper,
)
from ftc_hil.plant.stepper import find_library as find_stepper
from ftc_hil.scenario.spec import Command, Fault, Scenario, step_at

MAV_SYS_ID, MAV_COMP_ID = 1, 51           # the simulator's own ids on the sim link (not the autopilot's)
WINDOW_STEPS = 512                        # steps per speed check (2 s simulated at 250 Hz)
WINDOW_MASK = WINDOW_STEPS - 1


class RunNotPossible(Exception):
    """Exit 3: the autopilot did not connect, died, or the link went silent."""


class StepFrames:
    """A flight's frames and plant side: the compiled plant stepper (ftc_hil.plant.stepper) set up
    from the scenario, which packs every step's frames, held steps' too.

    A step sends HIL_STATE_QUATERNION, FTPPC_REFERENCE, WIND_COV where due, HIL_SENSOR and, on
    GPS steps, HIL_GPS, in that order. HIL_GPS comes after HIL_SENSOR because PX4's simulator
    stamps a GPS sample with its clock when it reads it, and in lockstep HIL_SENSOR moves that
    clock to the step's time: before it, the sample would be stamped one step (4 ms) early, a
    lead EKF2 turns into a heading error in every turn (yaw rate x lead). The steady wind only,
    as an estimator would know it, is constant: it goes out with the GPS rather than every step
    (the autopilot keeps the latest); with turbulence and a true wind estimate the total wind
    goes out every step. Sensor noise is seeded: a noisy run repeats exactly too (PX4 rejects
    exactly repeating baro/pitot samples)."""

    def __init__(self, dialect: ModuleType, scenario: Scenario, plant: JsbsimPlant, commands: Sequence[Command],
                 build_dir: Path = paths.CPP_BUILD_DIR) -> None:
        self.specs = Specs.from_dialect(dialect)
        run, env = scenario.run, scenario.environment
        self.dt_us = round(1.0 / run.controller_rate_hz * 1e6)
        self.gps_every = max(1, round(run.controller_rate_hz / run.gps_rate_hz))
        settings = FrameSettings(
            dt_us=self.dt_us, gps_every=self.gps_every,
            wind_every_step=env.wind_estimate == "true" and env.turbulence_severity > 0,
            steady_wind_ned_mps=env.wind_ned_mps, noise=scenario.sensors.noise, seed=scenario.sensors.seed,
            system_id=MAV_SYS_ID, component_id=MAV_COMP_ID)
        self.stepper = PlantStepper(plant, settings, commands, scenario.plant_steps_per_control,
                                    self.specs.status.payload.size, find_stepper(build_dir))

    @property
    def sent_steps(self) -> int:
        """Steps sent so far, held ones included."""
        return self.stepper.sent_steps

    @property
    def time_usec(self) -> int:
        """time_usec of the last step sent; it starts at one step, not zero: PX4 treats a zero
        timestamp as "no data"."""
        return self.stepper.sent_steps * self.dt_us

    def frames(self, k: int, st: PlantState, cmd: Command) -> bytes:
        """Step k's frames from st; time_usec counts every step sent (held steps included, see HoldFeeder)."""
        return self.stepper.frames(k, cmd, st)


@dataclass(frozen=True)
class Flight:
    plant_rows: np.ndarray       # (steps, run_log.PLANT_COLUMNS)
    status_rows: np.ndarray      # (steps, FTPPC_STATUS length): each step's payload, zero-extended
    status_present: np.ndarray   # (steps,): 1 where the step's answer held an FTPPC_STATUS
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
        """Called after each step's exchange (a ground station on simulated time; never with an
        InProcess autopilot, whose loop is compiled); raises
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
    in_process: InProcess | None = None   # an autopilot the compiled loop calls itself (strict)


@dataclass(frozen=True)
class InProcess:
    """An autopilot in this process (the embedded ftppc_sitl): the compiled loop calls its
    exchange itself, Python only at fault steps and window ends. Its session does nothing
    between steps (Autopilot.on_step is not called)."""

    exchange: int                # ftppc_sitl_embedded_exchange's address
    handle: int                  # its instance
    error: Callable[[], str]     # why the last exchange failed


_END_REASONS = {CRASHED: "crashed: altitude reached zero", NON_FINITE: "diverged: non-finite plant state"}


def fly(plan: FlightPlan, link: Link, autopilot: Autopilot) -> Flight:
    """Fly every step; inject faults at their step; stop early if the plant crashed or diverged."""
    scenario, step_frames = plan.scenario, plan.step_frames
    stepper = step_frames.stepper
    n = scenario.n_steps
    dt_s = 1.0 / scenario.run.controller_rate_hz
    fault_steps: dict[int, list[Fault]] = {}
    for f in scenario.faults:
        fault_steps.setdefault(step_at(f.time_s, scenario.run.controller_rate_hz), []).append(f)
    bar = None
    if plan.progress and scenario.run.duration_s > 5.0:
        # tqdm loads only for a bar: it imports logging, whose at-fork hooks run Python code in
        # every later fork (the autopilot, MAVSDK's server), where a SIGTERM handled inside one
        # loses its KeyboardInterrupt (see cli._terminate)
        from tqdm import tqdm

        bar = tqdm(total=n, unit="step", file=sys.stderr, leave=False, mininterval=0.5,
                   desc=f"{scenario.run.name}/{scenario.run.controller}")
    window = _Window(autopilot, bar)
    # The loop makes no reference cycles, but its small tuples a step would start the cyclic
    # collector every few steps, each pass walking the growing log: collected after the loop.
    gc_was_enabled = gc.isenabled()
    gc.disable()
    t0 = time.perf_counter()
    cpu0_s = time.process_time()
    k = 0
    try:
        if plan.in_process is not None:
            k, event = _fly_in_process(plan, plan.in_process, fault_steps, autopilot, window)
        else:
            k, event = _fly_stepwise(plan, link, fault_steps, autopilot, window)
    except LinkError as err:
        raise RunNotPossible(f"{err} at t = {k * dt_s:.3f} s{autopilot.lost_reason()}") from None
    finally:
        if gc_was_enabled:
            gc.enable()
        if bar is not None:
            bar.close()
    wall = time.perf_counter() - t0
    cpu_s = time.process_time() - cpu0_s
    end_reason = "completed"
    if event == PLANT_DIVERGED:   # JSBSim went non-finite: a judged failure, like a diverged state
        end_reason = f"diverged: JSBSim state diverged (airspeed not finite) at t = {stepper.sim_time():.3f} s"
    elif event != OK:
        end_reason = _END_REASONS[event]
    # The surfaces a state shows were applied during the step before it: the state after the last
    # logged step closes the series (see run_log.assemble); a flight ended early closes with the
    # state it ended at.
    if event == OK:
        stepper.read()
        final = stepper.state()
    else:
        final = stepper.last_state()
    rows = stepper.logged_rows
    return Flight(stepper.rows[:rows], stepper.status_rows[:rows], stepper.status_present[:rows], rows * dt_s,
                  wall, end_reason, final.surfaces_rad, cpu_s)


class _Window:
    """Every WINDOW_STEPS steps: the autopilot told the wall time per step, the bar moved on."""

    def __init__(self, autopilot: Autopilot, bar: Any) -> None:
        self._autopilot, self._bar = autopilot, bar
        self._t = time.perf_counter()

    def end(self, steps_done: int) -> None:
        now = time.perf_counter()
        self._autopilot.on_window((now - self._t) / WINDOW_STEPS * 1e6)
        self._t = now
        if self._bar is not None:
            self._bar.update(steps_done - self._bar.n)


def _fly_in_process(plan: FlightPlan, autopilot_in: InProcess, fault_steps: dict[int, list[Fault]],
                    autopilot: Autopilot, window: _Window) -> tuple[int, int]:
    """The compiled loop flies from event to event: fault steps (injected first, the plant held)
    and window ends. Returns (the step it stopped at, the event there)."""
    stepper, commands, n = plan.step_frames.stepper, plan.commands, plan.scenario.n_steps
    faults_ahead = sorted(k for k in fault_steps if k < n)
    k = 0
    while k < n:
        faults_now = fault_steps.get(k)
        if faults_now:
            event = stepper.read()
            if event != OK:
                return k, event
            st = stepper.state()
            # The plant waits here until each COMMAND_ACK: the fault acts from this step on.
            for f in faults_now:
                autopilot.inject(f, st, commands[k])
        while faults_ahead and faults_ahead[0] <= k:
            faults_ahead.pop(0)
        k_to = min(n, (k | WINDOW_MASK) + 1, faults_ahead[0] if faults_ahead else n)
        k, event = stepper.fly(k, k_to, autopilot_in.exchange, autopilot_in.handle)
        if event == LINK_ERROR:
            raise LinkError(f"embedded ftppc_sitl: {autopilot_in.error()}")
        if event == LINK_SILENT:
            raise LinkSilent(f"no answer from the autopilot within {plan.silence.limit_s:g} s (link silent)")
        _raise_jsbsim_error(event, k)
        if event != OK:
            return k, event
        if (k & WINDOW_MASK) == 0:
            window.end(k)
    return n, OK


def _fly_stepwise(plan: FlightPlan, link: Link, fault_steps: dict[int, list[Fault]], autopilot: Autopilot,
                  window: _Window) -> tuple[int, int]:
    """Each step through Python: the stepper's frames, the exchange over the link, its answer
    applied by the stepper. Returns (the step it stopped at, the event there)."""
    step_frames, commands, strict, silence = plan.step_frames, plan.commands, plan.strict, plan.silence
    stepper = step_frames.stepper
    # Bound once: the loop body runs 250 times per simulated second.
    read, state, frames_of, apply, exchange = stepper.read, stepper.state, stepper.frames, stepper.apply, link.exchange
    inject, on_step = autopilot.inject, autopilot.on_step
    actuators: bytes | None
    for k in range(plan.scenario.n_steps):
        event = read()
        if event != OK:
            return k, event
        st = state()
        faults_now = fault_steps.get(k)
        if faults_now:
            # The plant waits here until each COMMAND_ACK: the fault acts from this step on.
            for f in faults_now:
                inject(f, st, commands[k])
        frames = frames_of(k, commands[k])
        if strict:
            status_payload, actuators = exchange(frames)
        else:
            status_payload, actuators = lenient_exchange(link, frames, step_frames.time_usec, silence)
        on_step(k, st)
        event = apply(k, status_payload, actuators)
        _raise_jsbsim_error(event, k)
        if event != OK:
            return k, event
        if (k & WINDOW_MASK) == WINDOW_MASK:
            window.end(k + 1)
    return plan.scenario.n_steps, OK


def _raise_jsbsim_error(event: int, k: int) -> None:
    if event == JSBSIM_ERROR:
        raise PlantError(f"JSBSim failed (an exception in FGFDMExec::Run) in step {k}")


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
