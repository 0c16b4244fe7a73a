"""The simulator-link codec and transports against pymavlink's own encoder/parser, on real fds."""
from __future__ import annotations

import math
import os
import socket
import threading

import pytest

os.environ.setdefault("MAVLINK20", "1")

from ftc_hil.link import mavlink_dialect
from ftc_hil.link.sim_link import (
    Decoder,
    LinkError,
    SerialTransport,
    SimLink,
    Specs,
    TcpServerTransport,
    UnixServerTransport,
)


@pytest.fixture(scope="module")
def dialect():
    return mavlink_dialect.load()


def _sensor_frame(dialect, time_usec: int, xacc: float = 0.0) -> bytes:
    """A HIL_SENSOR frame as a simulator sends it (pymavlink's packing)."""
    mav = dialect.MAVLink(None, srcSystem=1, srcComponent=51)
    return dialect.MAVLink_hil_sensor_message(time_usec, xacc, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0).pack(mav)


def _reference_frame(dialect, time_usec: int) -> bytes:
    mav = dialect.MAVLink(None, srcSystem=1, srcComponent=51)
    return dialect.MAVLink_ftppc_reference_message(time_usec, 0.1, 0.2, 0.3, 25.0).pack(mav)


def test_decoder_reads_pymavlink_frames_split_anywhere(dialect) -> None:
    specs = Specs.from_dialect(dialect)
    mav = dialect.MAVLink(None, srcSystem=1, srcComponent=1)
    controls = [0.1 * i for i in range(16)]
    status = dialect.MAVLink_ftppc_status_message(
        4000, 0.004, [0.01, 0.09, 0.0], [0.0, 0.09, 0.0], [0.01, 0.0, 0.0], [-0.01] * 3, [0.01] * 3,
        [1.0, 2.0, 3.0], [0.0] * 3, [0.0] * 3, [0.0] * 3, 0.0, [0.0, -0.1, 0.0], [0.0, -0.1, 0.0], 0.33, 0, 0, 2, 0)
    act = dialect.MAVLink_hil_actuator_controls_message(4000, controls, 0, 1)
    hb = dialect.MAVLink_heartbeat_message(1, 3, 0, 0, 4, 3)  # unknown to the decoder: skipped
    stream = b"\x00garbage" + hb.pack(mav) + status.pack(mav) + act.pack(mav)
    dec = Decoder([specs.status, specs.actuator_controls])
    out = []
    for i in range(0, len(stream), 7):
        out += dec.feed(stream[i:i + 7])
    assert [m for m, _ in out] == [specs.status.msg_id, specs.actuator_controls.msg_id]
    values = specs.actuator_controls.payload.unpack(out[1][1])
    assert values[0] == 4000 and values[2:18] == pytest.approx(controls)
    st = specs.status.payload.unpack(out[0][1])
    assert st[-2] == 2  # saturated bits survive MAVLink 2 zero trimming (payload zero-extended)
    corrupt = bytearray(act.pack(mav))
    corrupt[20] ^= 0xFF
    assert dec.feed(bytes(corrupt)) == [] and dec.crc_errors == 1


def _connect(address: int | str) -> socket.socket:
    """A client of a TcpServerTransport (its port) or a UnixServerTransport (its path)."""
    if isinstance(address, int):
        return socket.create_connection(("127.0.0.1", address), timeout=5)
    s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    s.settimeout(5)
    s.connect(address)
    return s


def _fake_autopilot(address: int | str, dialect, n_steps: int, close_after: bool,
                    aileron: float | None = None) -> None:
    """A socket client that answers each HIL_SENSOR with HIL_ACTUATOR_CONTROLS (aileron = xacc
    unless given)."""
    mav = dialect.MAVLink(None, srcSystem=1, srcComponent=1)
    with _connect(address) as s:
        answered = 0
        while answered < n_steps:
            data = s.recv(4096)
            if not data:
                return
            for m in mav.parse_buffer(data) or []:
                if m.get_type() == "HIL_SENSOR":
                    s.sendall(dialect.MAVLink_hil_actuator_controls_message(
                        m.time_usec, [m.xacc if aileron is None else aileron] + [0.0] * 15, 0, 1).pack(mav))
                    answered += 1
        if not close_after:
            threading.Event().wait(3.0)


@pytest.mark.parametrize("kind", ["tcp", "unix"])
def test_lockstep_exchange_and_lost_link(dialect, kind: str) -> None:
    specs = Specs.from_dialect(dialect)
    transport: TcpServerTransport | UnixServerTransport
    if kind == "tcp":
        transport = TcpServerTransport("127.0.0.1", 0)
        address: int | str = transport.port
    else:
        transport = UnixServerTransport()
        address = transport.path
    th = threading.Thread(target=_fake_autopilot, args=(address, dialect, 3, True), daemon=True)
    th.start()
    transport.accept(5.0)
    if isinstance(transport, UnixServerTransport):   # connected: the socket's directory is gone
        assert not os.path.exists(os.path.dirname(transport.path))
    link = SimLink(transport, specs, step_timeout_s=2.0)
    for k in range(3):
        status, act = link.exchange(_sensor_frame(dialect, 4000 * (k + 1), float(k)))
        values = specs.actuator_controls.payload.unpack(act)
        assert status is None and values[0] == 4000 * (k + 1) and values[2] == float(k)
    th.join(5)
    with pytest.raises(LinkError, match=r"closed|lost"):
        link.exchange(_sensor_frame(dialect, 16000))
    link.close()


def test_offer_tolerates_silence_but_not_a_closed_link(dialect) -> None:
    """offer(): a step the autopilot leaves unanswered is (None, None); a closed link still raises."""
    specs = Specs.from_dialect(dialect)
    transport = TcpServerTransport("127.0.0.1", 0)
    peer = socket.create_connection(("127.0.0.1", transport.port), timeout=5)
    transport.accept(5.0)
    link = SimLink(transport, specs, step_timeout_s=2.0)
    frame = _reference_frame(dialect, 4000)
    assert link.offer(frame, 4000, 0.05) == (None, None)
    peer.close()
    with pytest.raises(LinkError, match=r"closed|lost"):
        link.offer(frame, 8000, 1.0)
    link.close()


def test_unix_transport_is_private_and_removed_on_close() -> None:
    transport = UnixServerTransport()
    socket_dir = os.path.dirname(transport.path)
    assert os.stat(socket_dir).st_mode & 0o077 == 0   # mkdtemp: only this user reaches the socket
    with pytest.raises(LinkError, match="did not connect to Unix socket"):
        transport.accept(0.3)
    transport.close()
    assert not os.path.exists(socket_dir)


def test_tcp_accept_times_out() -> None:
    transport = TcpServerTransport("127.0.0.1", 0)
    with pytest.raises(LinkError, match="did not connect"):
        transport.accept(0.3)
    with pytest.raises(LinkError, match="exited"):
        transport.accept(5.0, alive=lambda: False)
    transport.close()


def test_serial_transport_over_a_pty(dialect) -> None:
    """The HITL transport on a real tty (a pseudo-terminal pair stands in for the USB serial port)."""
    master, slave = os.openpty()
    try:
        port = SerialTransport(os.ttyname(slave), 921600)
        frame = _reference_frame(dialect, 8000)
        port.send(frame)
        got = os.read(master, 1024)
        assert dialect.MAVLink(None).parse_buffer(got)[0].mu_rad == pytest.approx(0.1)
        os.write(master, frame)
        assert port.recv(1.0) == frame
        with pytest.raises(LinkError, match="silent"):
            port.recv(0.1)
        port.close()
    finally:
        os.close(master)
        os.close(slave)
    with pytest.raises(LinkError, match="cannot open"):
        SerialTransport("/dev/does-not-exist", 921600)


class _NoGroundStation:
    """The autopilot side of a flight with no fault and no ground station (lockstep.Autopilot)."""

    def inject(self, fault, state, command) -> None:
        raise AssertionError(f"the flight has no fault, yet {fault} was injected")

    def lost_reason(self) -> str:
        return ""

    def on_window(self, us_per_step: float) -> None:
        pass

    def on_step(self, k: int, state) -> None:
        pass


def test_plant_gone_non_finite_ends_the_flight_as_diverged(dialect) -> None:
    """An autopilot that sends NaN: JSBSim goes non-finite, and the flight ends judged as
    diverged (not with an exception out of the loop)."""
    from ftc_hil import paths
    from ftc_hil.run.lockstep import FlightPlan, Silence, StepFrames, fly
    from ftc_hil.run.runner import _start_plant
    from ftc_hil.scenario.spec import load, reference_commands

    scenario = load(paths.SCENARIO_DIR / "paper.toml", ("scenario.duration_s=1", "fault=[]"))
    plant, trim = _start_plant(scenario)
    commands = reference_commands(scenario, trim.alpha_rad)
    step_frames = StepFrames(dialect, scenario, plant, commands)
    transport = TcpServerTransport("127.0.0.1", 0)
    th = threading.Thread(target=_fake_autopilot, args=(transport.port, dialect, 5, True, float("nan")), daemon=True)
    th.start()
    transport.accept(5.0)
    link = SimLink(transport, step_frames.specs, step_timeout_s=2.0)
    try:
        plan = FlightPlan(scenario, commands, step_frames, strict=True, silence=Silence(2.0))
        flight = fly(plan, link, _NoGroundStation())
    finally:
        link.close()
    assert flight.end_reason.startswith("diverged: ") and "not finite" in flight.end_reason
    assert len(flight.plant_rows) == 1    # the first answer already made the plant non-finite


@pytest.mark.parametrize("scenario_file", ["paper.toml", "turbulence.toml"])
def test_step_frames_parse_in_pymavlink(dialect, scenario_file: str) -> None:
    """A step's frames, packed in place into reused buffers, parse in pymavlink with valid CRCs, one
    sequence number after the other across wrap-around, the messages and values of the step."""
    from ftc_hil import paths
    from ftc_hil.run.lockstep import StepFrames
    from ftc_hil.run.runner import _start_plant
    from ftc_hil.scenario.spec import load, reference_commands

    scenario = load(paths.SCENARIO_DIR / scenario_file)
    plant, trim = _start_plant(scenario)
    step_frames = StepFrames(dialect, scenario, plant, reference_commands(scenario, trim.alpha_rad))
    env = scenario.environment
    true_wind = env.wind_estimate == "true" and env.turbulence_severity > 0
    mav = dialect.MAVLink(None)
    seqs: list[int] = []
    for k in range(120):   # 120 steps of 3 to 5 frames: the sequence number wraps
        st = plant.state()
        msgs = mav.parse_buffer(step_frames.frames(k, st, (0.01 * k, 0.05, -0.01, 25.0)))
        names = [m.get_type() for m in msgs]
        gps = k % step_frames.gps_every == 0
        wind = ["WIND_COV"] if gps or true_wind else []
        # HIL_GPS after HIL_SENSOR: PX4 stamps the GPS sample with the clock HIL_SENSOR has set
        assert names == ["HIL_STATE_QUATERNION", "FTPPC_REFERENCE", *wind, "HIL_SENSOR", *(["HIL_GPS"] if gps else [])]
        assert all(m.time_usec == step_frames.time_usec for m in msgs)
        assert msgs[1].mu_rad == pytest.approx(0.01 * k)
        hil_sensor = msgs[names.index("HIL_SENSOR")]
        assert hil_sensor.abs_pressure == pytest.approx(st.pressure_pa / 100.0, rel=1e-6)
        assert hil_sensor.xacc == pytest.approx(st.specific_force_body_mps2[0], rel=1e-6)
        if gps:
            assert msgs[-1].lat == round(st.lat_deg * 1e7)
            assert msgs[-1].vel == round(math.hypot(*st.vel_ned_mps[:2]) * 100.0)
        if true_wind:
            assert [msgs[2].wind_x, msgs[2].wind_y] == pytest.approx(list(st.wind_ned_mps[:2]), rel=1e-6)
        seqs += [m.get_seq() for m in msgs]
        plant.step(4)
    assert mav.total_receive_errors == 0
    assert seqs == [i % 256 for i in range(len(seqs))] and len(seqs) > 256
