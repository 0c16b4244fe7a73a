"""ftppc_sitl's GCS/API link over real UDP: heartbeat, the parameter protocol and
failure injection, with MAVSDK (4.x native) as the client, as the harness uses it."""
from __future__ import annotations

import itertools
import os
import socket
import subprocess
import time

import pytest

os.environ.setdefault("MAVLINK20", "1")

from mavsdk import ComponentType, Configuration, Mavsdk
from mavsdk.plugins.failure import Failure, FailureError, FailureResult, FailureType, FailureUnit
from mavsdk.plugins.param import Param, ParamError
from test_sitl_support import pick_ports, sitl_binary, start_sitl, stop

from ftc_hil.link import mavlink_dialect
from ftc_hil.link.gcs import GcsConfig

DISCOVERY_TIMEOUT_S = GcsConfig.connect_timeout_s  # what the harness allows (5 s failed once on a loaded machine)


def list_params(binary) -> list[dict]:
    out = subprocess.run([str(binary), "--list-params"], capture_output=True, text=True, timeout=10, check=True)
    header, *rows = out.stdout.strip().splitlines()
    keys = header.split("\t")
    return [dict(zip(keys, row.split("\t"), strict=True)) for row in rows]


@pytest.fixture()
def autopilot(cpp_build_dir):
    """A running ftppc_sitl (no simulator needed for the GCS link) and its ports."""
    ports = pick_ports()
    proc = start_sitl(sitl_binary(cpp_build_dir), ports, "--connect-timeout-s", "30")
    yield ports, proc
    stop(proc)


@pytest.fixture()
def mavsdk_system(autopilot):
    ports, _ = autopilot
    mavsdk = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
    mavsdk.add_any_connection(f"udpin://0.0.0.0:{ports.gcs_remote_udp}")
    system = mavsdk.first_autopilot(DISCOVERY_TIMEOUT_S)
    if system is None:
        mavsdk.destroy()
        pytest.fail(f"MAVSDK found no autopilot on udp {ports.gcs_remote_udp} within {DISCOVERY_TIMEOUT_S} s")
    yield system
    mavsdk.destroy()


def test_heartbeat_as_fixed_wing_at_1hz(autopilot):
    ports, _ = autopilot
    dialect = mavlink_dialect.load()
    mav = dialect.MAVLink(None)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind(("127.0.0.1", ports.gcs_remote_udp))
        sock.settimeout(3.0)
        beats = []
        deadline = time.monotonic() + 3.5
        while len(beats) < 3 and time.monotonic() < deadline:
            for msg in mav.parse_buffer(sock.recv(2048)) or []:
                if msg.get_type() == "HEARTBEAT":
                    beats.append((time.monotonic(), msg))
    assert len(beats) >= 3, "fewer than 3 heartbeats in 3.5 s"
    _, hb = beats[0]
    assert hb.type == dialect.MAV_TYPE_FIXED_WING
    assert hb.get_srcSystem() == 1 and hb.get_srcComponent() == dialect.MAV_COMP_ID_AUTOPILOT1
    periods = [b[0] - a[0] for a, b in itertools.pairwise(beats)]
    assert all(0.6 < p < 1.4 for p in periods), periods  # 1 Hz; slack for a loaded CI machine


def test_mavsdk_lists_every_parameter(cpp_build_dir, mavsdk_system):
    table = list_params(sitl_binary(cpp_build_dir))
    every = Param(mavsdk_system).get_all_params()
    got_int = {p.name: p.value for p in every.int_params}
    got_float = {p.name: p.value for p in every.float_params}
    for row in table:
        if row["type"] == "int32":
            assert got_int[row["name"]] == int(row["default"]), row
        else:
            assert got_float[row["name"]] == pytest.approx(float(row["default"]), rel=1e-6), row
    assert len(got_int) + len(got_float) == len(table)
    assert got_int["SYS_FAILURE_EN"] == 0


def test_mavsdk_reads_and_writes_float_and_int(mavsdk_system):
    param = Param(mavsdk_system)
    assert param.get_param_float("FTC_K1") == pytest.approx(20.0)
    param.set_param_float("FTC_K1", 12.5)
    assert param.get_param_float("FTC_K1") == pytest.approx(12.5)
    # Int32 travels bytewise: 3 must come back as 3, not as the float whose bits are 3.
    assert param.get_param_int("FTC_CTRL") == 0
    param.set_param_int("FTC_CTRL", 3)
    assert param.get_param_int("FTC_CTRL") == 3
    param.set_param_int("FTC_NN_NODES", 49)
    assert param.get_param_int("FTC_NN_NODES") == 49


def test_out_of_range_set_is_refused_and_value_kept(mavsdk_system):
    param = Param(mavsdk_system)
    with pytest.raises(ParamError):
        param.set_param_float("FTC_K1", 1e6)  # max 200: the autopilot answers with the old value
    assert param.get_param_float("FTC_K1") == pytest.approx(20.0)
    with pytest.raises(ParamError):
        param.set_param_int("FTC_CTRL", 7)
    assert param.get_param_int("FTC_CTRL") == 0


def test_unknown_parameter_is_not_answered(mavsdk_system):
    with pytest.raises(ParamError):
        Param(mavsdk_system).get_param_float("NO_SUCH_PARAM")


def test_failure_injection_denied_until_enabled(mavsdk_system):
    failure = Failure(mavsdk_system)
    with pytest.raises(FailureError) as refused:
        failure.inject(FailureUnit.SYSTEM_SERVO, FailureType.WRONG, 1)
    # The autopilot announces PX4, so MAVSDK's plugin reads SYS_FAILURE_EN itself and refuses
    # (DISABLED) once it has the value; before that it sends, and the autopilot answers DENIED.
    assert refused.value.result in (FailureResult.DISABLED, FailureResult.DENIED)
    Param(mavsdk_system).set_param_int("SYS_FAILURE_EN", 1)
    failure = Failure(mavsdk_system)  # MAVSDK's plugin reads SYS_FAILURE_EN when it is made
    for instance in (1, 2, 3, 0):
        for kind in (FailureType.WRONG, FailureType.STUCK, FailureType.OFF, FailureType.OK):
            assert failure.inject(FailureUnit.SYSTEM_SERVO, kind, instance) == FailureResult.SUCCESS


@pytest.mark.parametrize(
    ("unit", "kind", "instance"),
    [
        (FailureUnit.SENSOR_GYRO, FailureType.OFF, 0),       # not a servo
        (FailureUnit.SYSTEM_MOTOR, FailureType.OFF, 1),
        (FailureUnit.SYSTEM_SERVO, FailureType.GARBAGE, 1),  # type we do not model
        (FailureUnit.SYSTEM_SERVO, FailureType.SLOW, 2),
        (FailureUnit.SYSTEM_SERVO, FailureType.WRONG, 4),    # no fourth surface
    ],
)
def test_failure_injection_unsupported_cases(mavsdk_system, unit, kind, instance):
    Param(mavsdk_system).set_param_int("SYS_FAILURE_EN", 1)
    with pytest.raises(FailureError) as refused:
        Failure(mavsdk_system).inject(unit, kind, instance)
    assert refused.value.result == FailureResult.UNSUPPORTED


def test_other_commands_acked_unsupported(autopilot):
    ports, _ = autopilot
    dialect = mavlink_dialect.load()
    mav = dialect.MAVLink(None, srcSystem=255, srcComponent=190)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind(("127.0.0.1", ports.gcs_remote_udp))
        sock.settimeout(3.0)
        # The first heartbeat proves the autopilot's socket is bound before we send.
        while not any(m.get_type() == "HEARTBEAT" for m in mav.parse_buffer(sock.recv(2048)) or []):
            pass
        cmd = dialect.MAVLink_command_long_message(1, 1, dialect.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 0, 10)
        sock.sendto(cmd.pack(mav), ("127.0.0.1", ports.gcs_local_udp))
        acks = []
        deadline = time.monotonic() + 2.0
        while not acks and time.monotonic() < deadline:
            acks = [m for m in mav.parse_buffer(sock.recv(2048)) or [] if m.get_type() == "COMMAND_ACK"]
    assert acks, "no COMMAND_ACK within 2 s"
    assert acks[0].command == dialect.MAV_CMD_NAV_TAKEOFF
    assert acks[0].result == dialect.MAV_RESULT_UNSUPPORTED
    assert acks[0].target_system == 255 and acks[0].target_component == 190
