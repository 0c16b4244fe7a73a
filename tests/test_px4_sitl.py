"""ftppc_control flying inside real PX4 SITL, with the JSBSim plant and ftc_hil.plant.sensors as its simulator.

Needs a PX4 build that contains the module (px4_module/README.md, "Building it in a real PX4
tree"); CI has none, so the test is skipped unless FTPPC_PX4_BUILD names that build directory:

    FTPPC_PX4_BUILD=$PX4_TREE/build/px4_sitl_default .venv/bin/python -m pytest -q tests/test_px4_sitl.py

The rudder fault goes the way a scenario's faults go: the harness's MAVSDK ground station
(ftc_hil.link.gcs.Gcs) over PX4's MAVLink onboard link sets FTC_FLT_R_* and sends
MAV_CMD_INJECT_FAILURE, and waits for ftppc_control's COMMAND_ACK.

PX4 boots "landed" while the harness's aircraft is already flying, so the plant is held on its
trim controls until PX4 is armed and its estimators have settled (HOLD_S); ftppc_control, which
engaged on outputs that were not applied meanwhile, is restarted at the hand-over. Then PX4
loiters with the core flying, and the three surfaces get WRONG faults (effectiveness 0.5,
bias 2 deg) over MAVLink's path inside PX4 (the `failure` command -> vehicle_command).
"""
from __future__ import annotations

import math
import os
import random
import shutil
import signal
import struct
import subprocess
import threading
import time
from pathlib import Path

import pytest

os.environ.setdefault("MAVLINK20", "1")

from ftc_hil.plant import sensors  # noqa: E402
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig  # noqa: E402
from ftc_hil.link.mavlink_dialect import load as load_dialect  # noqa: E402
from ftc_hil.link.gcs import Gcs, GcsConfig  # noqa: E402
from ftc_hil.scenario.spec import Fault  # noqa: E402
from ftc_hil.link.sim_link import Decoder, Encoder, LinkError, Specs, TcpServerTransport  # noqa: E402

PX4_BUILD = os.environ.get("FTPPC_PX4_BUILD", "")
INSTANCE = 7  # PX4 SITL instance: simulator TCP port 4560 + 7, MAVLink ports offset by 7
RATE_HZ = 250
HOLD_S = 40.0
DURATION_S = 200.0
ARMED_FLAG = 128  # MAV_MODE_FLAG_SAFETY_ARMED in HIL_ACTUATOR_CONTROLS.mode

# (simulated time, px4 command): what a ground station would do during the flight.
SCHEDULE = [
    (5.0, "param set SYS_FAILURE_EN 1"),
    (10.0, "commander arm -f"),
    (25.0, "commander mode auto:rtl"),      # leave the mode PX4 booted in while "landed",
    (30.0, "commander mode auto:loiter"),   # so the loiter point is set in flight
    (HOLD_S - 0.5, "ftppc_control stop"),
    (HOLD_S - 0.1, "ftppc_control start"),
    (70.0, "failure servo wrong -i 1"),
    (110.0, "failure servo wrong -i 2"),
    (DURATION_S - 2.0, "ftppc_control status"),
]

pytestmark = pytest.mark.skipif(
    not (PX4_BUILD and (Path(PX4_BUILD) / "bin" / "px4").exists()),
    reason="needs a PX4 SITL build with ftppc_control: set FTPPC_PX4_BUILD (px4_module/README.md)")


def _rootfs(tmp: Path, repo_root: Path) -> Path:
    """The build's etc/ with this repository's airframe added, so the PX4 tree stays untouched."""
    etc = tmp / "etc"
    shutil.copytree(Path(PX4_BUILD) / "etc", etc, symlinks=True)
    for f in (repo_root / "px4_module" / "airframes").glob("22100_ftc_aerosonde*"):
        shutil.copy(f, etc / "init.d-posix" / "airframes" / f.name)
    return etc


def _px4_command(cmd: str, log: Path) -> subprocess.Popen:
    words = cmd.split()
    exe = Path(PX4_BUILD) / "bin" / f"px4-{words[0]}"
    return subprocess.Popen([str(exe), "--instance", str(INSTANCE), *words[1:]],
                            stdout=log.open("w"), stderr=subprocess.STDOUT)


GCS_START_S = 100.0  # the MAVSDK ground station connects here and injects the rudder fault
GCS_URL = f"udpin://0.0.0.0:{14540 + INSTANCE}"  # PX4's onboard link sends to 14540 + instance


def _gcs_inject_rudder(result: dict) -> None:
    """Runs beside the lockstep loop: PX4 answers only while simulated time moves on."""
    gcs = None
    try:
        gcs = Gcs(GcsConfig(GCS_URL, connect_timeout_s=30.0))
        gcs.wait_autopilot()
        gcs.inject(Fault(time_s=0.0, surface="rudder", type="wrong", effectiveness=0.5, bias_deg=2.0))
        result["ok"] = True
    except Exception as err:  # reported by the test, which fails on it
        result["error"] = f"{type(err).__name__}: {err}"
    finally:
        if gcs is not None:
            gcs.close()


def _fly(tmp: Path, etc: Path) -> tuple[list[tuple], str, dict]:
    dialect = load_dialect()
    specs = Specs.from_dialect(dialect)
    act = struct.Struct(dialect.MAVLink_hil_actuator_controls_message.unpacker.format)
    plant = JsbsimPlant(PlantConfig())
    trim_result = plant.start(InitialCondition(altitude_m=300.0))
    lim = math.radians(25.0)
    trim = (trim_result.aileron_rad / lim, trim_result.elevator_rad / lim, trim_result.rudder_rad / lim,
            trim_result.throttle)
    link = TcpServerTransport(port=4560 + INSTANCE)
    env = dict(os.environ, PX4_SIM_MODEL="ftc_aerosonde", HEADLESS="1")
    px4_log = (tmp / "px4.log").open("w")
    px4 = subprocess.Popen([str(Path(PX4_BUILD) / "bin" / "px4"), "-d", "-i", str(INSTANCE), str(etc)],
                           cwd=tmp, env=env, stdout=px4_log, stderr=subprocess.STDOUT, start_new_session=True)
    rng = random.Random(1)
    enc, dec = Encoder(1, 1), Decoder([specs.actuator_controls, specs.heartbeat])
    schedule = list(SCHEDULE)
    procs, rows = [], []
    controls, armed = trim, False
    gcs_result: dict = {}
    gcs_thread = threading.Thread(target=_gcs_inject_rudder, args=(gcs_result,), daemon=True)
    try:
        link.accept(60.0, alive=lambda: px4.poll() is None)
        dt_us = 1_000_000 // RATE_HZ
        for k in range(int(DURATION_S * RATE_HZ)):
            st = plant.state()
            while schedule and st.time_s >= schedule[0][0]:
                when, cmd = schedule.pop(0)
                procs.append(_px4_command(cmd, tmp / f"cmd_{when:06.1f}.txt"))
            if st.time_s >= GCS_START_S and not gcs_thread.is_alive() and not gcs_result:
                gcs_thread.start()
            if "ok" in gcs_result and "t_s" not in gcs_result:
                gcs_result["t_s"] = st.time_s
            t_us = (k + 1) * dt_us
            frames = [enc.frame(specs.hil_sensor, t_us, *sensors.hil_sensor_fields(st, rng=rng)),
                      enc.frame(specs.hil_state_quaternion, t_us, *sensors.hil_state_quaternion_fields(st))]
            if k % 25 == 0:
                frames.append(enc.frame(specs.hil_gps, t_us, *sensors.hil_gps_fields(st)))
            link.send(b"".join(frames))
            deadline = time.monotonic() + 0.5
            answer = None
            while answer is None and time.monotonic() < deadline:
                try:
                    data = link.recv(max(0.001, deadline - time.monotonic()))
                except LinkError:
                    break  # PX4 sends nothing until its first outputs: keep the clock going
                for msg_id, payload in dec.feed(data):
                    if msg_id == specs.actuator_controls.msg_id:
                        answer = act.unpack(payload)
            if answer is not None:
                armed = bool(answer[18] & ARMED_FLAG)
                if armed and st.time_s >= HOLD_S:
                    controls = tuple(answer[2:6])
            flying_px4 = armed and st.time_s >= HOLD_S
            plant.set_controls(*(controls if flying_px4 else trim))
            plant.step(1000 // RATE_HZ)
            if k % 25 == 0:
                rows.append((st.time_s, flying_px4, st.alt_msl_m, st.airspeed_mps, math.degrees(st.euler_rad[0])))
            if st.alt_msl_m <= 0.0:
                break
        for p in procs:
            p.wait(timeout=30)
        gcs_thread.join(timeout=30)
    finally:
        link.close()
        if px4.poll() is None:
            os.killpg(px4.pid, signal.SIGTERM)
            try:
                px4.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(px4.pid, signal.SIGKILL)
        px4_log.close()
    return rows, (tmp / "px4.log").read_text(errors="replace"), gcs_result


def test_ftppc_control_flies_px4_sitl_through_three_surface_faults(tmp_path: Path, repo_root: Path) -> None:
    rows, px4_out, gcs = _fly(tmp_path, _rootfs(tmp_path, repo_root))
    assert gcs.get("ok"), f"MAVSDK rudder fault: {gcs.get('error', 'never sent')}"
    assert gcs["t_s"] < 150.0  # acknowledged in flight, before the checked loiter
    (tmp_path / "flight.csv").write_text("t_s,px4_flying,alt_m,airspeed_mps,roll_deg\n" + "".join(
        f"{t:.2f},{int(f)},{a:.2f},{v:.2f},{r:.2f}\n" for t, f, a, v, r in rows))
    assert rows and rows[-1][0] >= DURATION_S - 1.0, f"flight ended at {rows[-1][0] if rows else 0:.1f} s"
    after = [r for r in rows if r[0] >= HOLD_S + 1.0]
    assert all(r[1] for r in after), "PX4 stopped flying (disarmed) after the hand-over"
    # PX4's TECS takes about a minute to recover from the hold (it "flew" without effect);
    # through it the aircraft must neither stall nor come near the ground.
    assert min(r[2] for r in after) > 100.0
    assert min(r[3] for r in after) > 15.0
    # Loitering with all three surfaces faulted.
    late = [r for r in rows if r[0] >= 150.0]
    assert all(250.0 < r[2] < 350.0 for r in late)
    assert all(20.0 < r[3] < 32.0 for r in late)
    assert max(abs(r[4]) for r in late) > 20.0  # banked turns: it really loiters
    for servo in (1, 2, 3):
        assert f"CMD_INJECT_FAILURE, servo {servo} wrong" in px4_out
    status = (tmp_path / f"cmd_{DURATION_S - 2.0:06.1f}.txt").read_text()
    assert "ENGAGED" in status and "pidftppc" in status
    assert status.count("fault wrong") == 3
