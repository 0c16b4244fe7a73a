"""ftppc_sitl's simulator link over real TCP (and a Unix-domain socket, --sim-unix): a small
Python simulator server sends the PX4-SITL messages (plus FTPPC_REFERENCE) and checks the
lockstep answers, the output-stage faults and the exits on a lost link."""
from __future__ import annotations

import math
import time
from dataclasses import replace

import pytest
from mavsdk import ComponentType, Configuration, Mavsdk
from mavsdk.plugins.failure import Failure, FailureType, FailureUnit
from mavsdk.plugins.param import Param
from test_sitl_support import (
    FlightState,
    SimServer,
    pick_ports,
    reference_for,
    sitl_binary,
    start_sitl,
    step_messages,
    stop,
)

from ftc_hil.scenario.spec import CONTROLLERS as SCENARIO_CONTROLLERS

DT_USEC = 4000  # 250 Hz
LIMIT_RAD = math.radians(25.0)  # FTC_SURF_LIM default
# A disturbed flight so that every controller commands all three surfaces.
DISTURBED = FlightState(alpha_rad=math.radians(6.5), rates_radps=(0.05, -0.03, 0.02))
# The ids the harness sends as FTC_CTRL (its CONTROLLERS order): the autopilot must report the same.
CONTROLLERS = {name: i for i, name in enumerate(SCENARIO_CONTROLLERS)}


class Session:
    """One ftppc_sitl connected to one SimServer."""

    def __init__(self, binary, *extra: str, unix_path: str | None = None):
        self.ports = pick_ports()
        self.sim = SimServer(self.ports.sim_tcp, unix_path)
        link = ("--sim-unix", unix_path) if unix_path is not None else ()
        self.proc = start_sitl(binary, self.ports, "--connect-timeout-s", "10", *link, *extra)
        self.sim.accept(timeout_s=10)
        self.time_usec = 5_000_000  # not zero: the bounds' clock must start at the first HIL_SENSOR

    def step(self, state: FlightState = DISTURBED, reference=None):
        self.time_usec += DT_USEC
        reference = reference or reference_for(FlightState())
        self.sim.send(*step_messages(self.sim.dialect, self.time_usec, state, reference))
        replies = self.sim.receive(2)
        assert [m.get_type() for m in replies] == ["FTPPC_STATUS", "HIL_ACTUATOR_CONTROLS"], replies
        return replies

    def close(self) -> tuple[int, str]:
        self.sim.close()
        return stop(self.proc)


@pytest.fixture()
def binary(cpp_build_dir):
    return sitl_binary(cpp_build_dir)


@pytest.fixture()
def session(binary):
    s = Session(binary)
    yield s
    s.close()


def assert_finite(values) -> None:
    assert all(math.isfinite(v) for v in values), values


def test_exactly_one_answer_per_hil_sensor(session):
    previous_time_s = None
    for _k in range(200):
        status, act = session.step()
        assert status.time_usec == act.time_usec == session.time_usec
        for field in ("x1_rad", "x1d_rad", "error_rad", "bound_lower_rad", "bound_upper_rad", "s", "e", "d_hat",
                      "nn_out", "u_cmd_rad", "u_applied_rad"):
            assert_finite(getattr(status, field))
        assert_finite([status.w_norm, status.throttle, status.bound_time_s, *act.controls])
        assert all(-1.0 <= c <= 1.0 for c in act.controls[:3])
        assert 0.0 <= act.controls[3] <= 1.0 and act.controls[4:] == [0.0] * 12
        # Channel map: controls[0..2] = applied surface / limit, controls[3] = throttle.
        for i in range(3):
            assert act.controls[i] * LIMIT_RAD == pytest.approx(status.u_applied_rad[i], abs=1e-6)
        assert act.controls[3] == pytest.approx(status.throttle)
        assert act.flags & 1  # HIL_ACTUATOR_CONTROLS_FLAGS_LOCKSTEP
        # The bounds' clock starts at the first HIL_SENSOR and advances by its dt.
        if previous_time_s is None:
            assert status.bound_time_s < 0.0041
        else:
            assert status.bound_time_s - previous_time_s == pytest.approx(DT_USEC * 1e-6, rel=1e-3)
        previous_time_s = status.bound_time_s
    assert status.u_cmd_rad != [0.0, 0.0, 0.0]
    # Messages without a HIL_SENSOR never trigger a step.
    state_msg, wind, ref, _ = step_messages(session.sim.dialect, session.time_usec + DT_USEC, DISTURBED,
                                            reference_for(FlightState()))
    session.sim.send(state_msg, wind, ref)
    assert session.sim.drain(0.3) == []


def test_measurement_reaches_the_controller(session):
    """x1 in FTPPC_STATUS is what the sent state implies: level, alpha = pitch, no sideslip."""
    status, _ = session.step(state=FlightState(alpha_rad=math.radians(4.0)))
    assert status.x1_rad[0] == pytest.approx(0.0, abs=1e-4)
    assert status.x1_rad[1] == pytest.approx(math.radians(4.0), abs=5e-4)  # velocity arrives in cm/s
    assert status.x1_rad[2] == pytest.approx(0.0, abs=1e-4)


@pytest.mark.parametrize("name", sorted(CONTROLLERS))
def test_controller_selected_by_name(binary, name):
    s = Session(binary, "--controller", name)
    try:
        for _ in range(5):
            status, act = s.step()
            assert status.controller == CONTROLLERS[name]
            assert_finite(list(act.controls))
    finally:
        s.close()


def test_same_inputs_give_identical_outputs(binary):
    """Lockstep is deterministic: two fresh autopilots, the same 300 steps, the same bytes."""
    runs = []
    for _ in range(2):
        s = Session(binary)
        try:
            runs.append([m.get_payload() for _ in range(300) for m in s.step()])
        finally:
            s.close()
    assert runs[0] == runs[1]


def inject(ports, kind: FailureType, instance: int) -> None:
    mavsdk = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
    try:
        mavsdk.add_any_connection(f"udpin://0.0.0.0:{ports.gcs_remote_udp}")
        system = mavsdk.first_autopilot(5.0)
        assert system is not None, "MAVSDK found no autopilot"
        Failure(system).inject(FailureUnit.SYSTEM_SERVO, kind, instance)
    finally:
        mavsdk.destroy()


def test_output_stage_faults(binary):
    """WRONG: u = rho u0 + b on the chosen surface only; STUCK holds; OFF centres; OK clears."""
    rho = (0.7, 0.5, 0.6)
    bias_deg = (1.5, -2.0, 3.0)
    s = Session(binary, "--param", "SYS_FAILURE_EN=1",
                f"FTC_FLT_A_EFF={rho[0]}", f"FTC_FLT_A_BIAS={bias_deg[0]}",
                f"FTC_FLT_E_EFF={rho[1]}", f"FTC_FLT_E_BIAS={bias_deg[1]}",
                f"FTC_FLT_R_EFF={rho[2]}", f"FTC_FLT_R_BIAS={bias_deg[2]}")
    try:
        for _ in range(20):
            status, _ = s.step()
            assert status.u_applied_rad == status.u_cmd_rad and status.faulted == 0

        inject(s.ports, FailureType.WRONG, 2)  # elevator only
        for _ in range(20):
            status, act = s.step()
            expected = rho[1] * status.u_cmd_rad[1] + math.radians(bias_deg[1])
            expected = max(-LIMIT_RAD, min(LIMIT_RAD, expected))
            assert status.u_applied_rad[1] == pytest.approx(expected, abs=1e-6)
            assert status.u_applied_rad[0] == status.u_cmd_rad[0]
            assert status.u_applied_rad[2] == status.u_cmd_rad[2]
            assert status.faulted == 0b010
            assert act.controls[1] * LIMIT_RAD == pytest.approx(status.u_applied_rad[1], abs=1e-6)

        inject(s.ports, FailureType.WRONG, 0)  # all three
        for _ in range(10):
            status, _ = s.step()
            for i in range(3):
                expected = max(-LIMIT_RAD, min(LIMIT_RAD, rho[i] * status.u_cmd_rad[i] + math.radians(bias_deg[i])))
                assert status.u_applied_rad[i] == pytest.approx(expected, abs=1e-6)
            assert status.faulted == 0b111

        inject(s.ports, FailureType.OK, 0)
        inject(s.ports, FailureType.STUCK, 3)  # rudder held where it is
        held = [s.step()[0] for _ in range(20)]
        assert len({st.u_applied_rad[2] for st in held}) == 1
        assert len({st.u_cmd_rad[2] for st in held}) > 1  # the controller keeps moving it

        inject(s.ports, FailureType.OFF, 1)  # aileron floats to neutral
        status, _ = s.step()
        assert status.u_applied_rad[0] == 0.0 and status.faulted == 0b101

        inject(s.ports, FailureType.OK, 0)
        status, _ = s.step()
        assert status.u_applied_rad == status.u_cmd_rad and status.faulted == 0
    finally:
        s.close()


def wait_exit(proc, timeout_s: float) -> tuple[int | None, float]:
    start = time.monotonic()
    try:
        proc.wait(timeout_s)
    except Exception:  # TimeoutExpired: report None, the caller asserts
        return None, time.monotonic() - start
    return proc.returncode, time.monotonic() - start


def test_link_closed_exits_3(binary):
    s = Session(binary)
    for _ in range(10):
        s.step()
    s.sim.close()
    code, waited_s = wait_exit(s.proc, 5.0)
    _, err = stop(s.proc)
    assert code == 3 and waited_s < 3.0  # immediate; slack for a loaded CI machine
    assert "simulator link lost after 10 steps" in err


def test_silent_link_exits_3_after_link_timeout(binary):
    s = Session(binary, "--link-timeout-s", "1")
    try:
        s.step()
        code, waited_s = wait_exit(s.proc, 5.0)
        _, err = stop(s.proc)
        assert code == 3 and 0.9 < waited_s < 3.0
        assert "silent for more than 1 s" in err
    finally:
        s.close()


def test_never_connects_exits_3_within_connect_timeout(binary):
    ports = pick_ports()  # nobody listens on ports.sim_tcp
    start = time.monotonic()
    proc = start_sitl(binary, ports, "--connect-timeout-s", "1.5")
    code, _ = wait_exit(proc, 6.0)
    elapsed_s = time.monotonic() - start
    _, err = stop(proc)
    assert code == 3 and 1.4 < elapsed_s < 4.0  # includes process start
    assert f"no simulator at tcp 127.0.0.1:{ports.sim_tcp} within 1.5 s" in err


def test_unix_socket_link_answers_as_tcp_does(binary, tmp_path):
    """--sim-unix: the same lockstep over a Unix-domain socket gives the same answers as over TCP,
    and a closed link exits 3 as it does there."""
    answers = []
    for unix_path in (None, str(tmp_path / "sim.sock")):
        s = Session(binary, unix_path=unix_path)
        answers.append([m.get_payload() for _ in range(20) for m in s.step()])
        s.sim.close()
        code, _ = wait_exit(s.proc, 5.0)
        _, err = stop(s.proc)
        assert code == 3 and "simulator link lost after 20 steps" in err
    assert answers[0] == answers[1]


def test_never_connects_over_unix_exits_3(binary, tmp_path):
    path = tmp_path / "nobody.sock"  # nobody listens there
    proc = start_sitl(binary, pick_ports(), "--sim-unix", str(path), "--connect-timeout-s", "1.5")
    code, _ = wait_exit(proc, 6.0)
    _, err = stop(proc)
    assert code == 3 and f"no simulator at unix {path} within 1.5 s" in err


def test_unix_path_too_long_is_bad_input(binary):
    proc = start_sitl(binary, pick_ports(), "--sim-unix", "/" + "x" * 200)
    code, _ = wait_exit(proc, 6.0)
    _, err = stop(proc)
    assert code == 2 and "--sim-unix" in err and len(err.strip().splitlines()) == 1


def test_hil_sensor_before_any_state_exits_3(binary):
    s = Session(binary)
    try:
        *_, sensor = step_messages(s.sim.dialect, 1000, DISTURBED, reference_for(FlightState()))
        s.sim.send(sensor)
        code, _ = wait_exit(s.proc, 3.0)
        _, err = stop(s.proc)
        assert code == 3 and "before any HIL_STATE_QUATERNION" in err
    finally:
        s.close()


def test_time_going_backwards_exits_3(binary):
    s = Session(binary)
    try:
        s.step()
        s.time_usec -= 2 * DT_USEC
        s.sim.send(*step_messages(s.sim.dialect, s.time_usec, DISTURBED, reference_for(FlightState())))
        code, _ = wait_exit(s.proc, 3.0)
        _, err = stop(s.proc)
        assert code == 3 and "lockstep broken" in err
    finally:
        s.close()


def test_wind_estimate_is_used(session):
    """WIND_COV enters the air-relative velocity: tracking north at 25 m/s in a 5 m/s wind
    from the east, with the nose 11.3 deg into it, is flight with zero sideslip."""
    crab_rad = math.atan2(5.0, 25.0)
    dialect = session.sim.dialect
    base = replace(FlightState(), alpha_rad=0.0)
    state_msg, _, ref, sensor = step_messages(dialect, session.time_usec + DT_USEC, base, reference_for(base))
    # Wind (0, -5, 0) NED: air velocity = ground - wind = (25, 5, 0), along a heading of +crab.
    state_msg.attitude_quaternion = [math.cos(crab_rad / 2), 0.0, 0.0, math.sin(crab_rad / 2)]
    airspeed = math.hypot(25.0, 5.0)
    state_msg.vx, state_msg.vy = round(25.0 * 100), 0
    state_msg.true_airspeed = round(airspeed * 100)
    wind = dialect.MAVLink_wind_cov_message(0, 0.0, -5.0, 0.0, 0.0, 0.0, 100.0, 0.0, 0.0)
    session.time_usec += DT_USEC
    session.sim.send(state_msg, wind, ref, sensor)
    status, _ = session.sim.receive(2)
    assert status.x1_rad[2] == pytest.approx(0.0, abs=1e-3)
    # The same state with a calm-air estimate reads as 11.3 deg of sideslip.
    calm = dialect.MAVLink_wind_cov_message(0, 0.0, 0.0, 0.0, 0.0, 0.0, 100.0, 0.0, 0.0)
    session.time_usec += DT_USEC
    sensor.time_usec = state_msg.time_usec = session.time_usec
    session.sim.send(state_msg, calm, ref, sensor)
    status, _ = session.sim.receive(2)
    assert status.x1_rad[2] == pytest.approx(-crab_rad, abs=2e-3)


def test_fault_size_change_mid_run_keeps_controller_state(binary):
    """Setting FTC_FLT_* between steps (as a harness does before an injection) must not
    re-initialise the controller: its learned weights carry on."""
    s = Session(binary)
    mavsdk = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
    try:
        mavsdk.add_any_connection(f"udpin://0.0.0.0:{s.ports.gcs_remote_udp}")
        system = mavsdk.first_autopilot(5.0)
        assert system is not None, "MAVSDK found no autopilot"
        before = [s.step()[0] for _ in range(50)][-1]
        assert before.w_norm > 0.0
        Param(system).set_param_float("FTC_FLT_E_EFF", 0.3)
        after, _ = s.step()
        assert after.w_norm == pytest.approx(before.w_norm, rel=0.05)
        assert Param(system).get_param_float("FTC_FLT_E_EFF") == pytest.approx(0.3)
    finally:
        mavsdk.destroy()
        s.close()
