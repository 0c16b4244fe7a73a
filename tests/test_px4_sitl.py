"""ftppc_control flying inside real PX4 SITL, through `ftc-hil run --autopilot px4`.

Needs a PX4 SITL build that contains the module (px4_module/README.md, "PX4 SITL step by
step"); CI has none, so these tests are skipped unless FTPPC_PX4_BUILD names that build dir:

    FTPPC_PX4_BUILD=<PX4 tree>/build/px4_sitl_default .venv/bin/python -m pytest -q tests/test_px4_sitl.py

The paper's scenario goes the way every scenario goes through PX4: PX4 boots on the held plant,
the harness sets the parameters over MAVLink, selects OFFBOARD with attitude set-points
streaming on simulated time, tells EKF2 the scenario's wind before arming, arms at the
hand-over, and injects the three faults with
MAV_CMD_INJECT_FAILURE. The run is then held to the criteria the judge holds every scenario
run to, and to the airframe's own airspeed limits around the hand-over.
"""
from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ftc_hil import paths

PX4_BUILD = os.environ.get("FTPPC_PX4_BUILD", "")
FTC_HIL = Path(sys.executable).with_name("ftc-hil")
PAPER = str(paths.SCENARIO_DIR / "paper.toml")
BANKS = str(paths.SCENARIO_DIR / "bank_manoeuvres_faults.toml")
FW_AIRSPD_MAX_MPS = 32.0      # airframes/22100_ftc_aerosonde
ALTITUDE_BAND_M = 10.0        # around the 300 m start, through the hand-over and the faults

pytestmark = pytest.mark.skipif(
    not (PX4_BUILD and (Path(PX4_BUILD) / "bin" / "px4").exists()),
    reason="needs a PX4 SITL build with ftppc_control: set FTPPC_PX4_BUILD (the --px4-build dir of "
           "`ftc-hil run --autopilot px4`, px4_module/README.md)")


def _columns(out_dir: Path) -> dict[str, np.ndarray]:
    with (out_dir / "log.csv").open() as f:
        rows = list(csv.reader(f))
    data = np.asarray(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(rows[0])}


def _run(scenario: str, out: Path) -> tuple[subprocess.CompletedProcess, Path]:
    p = subprocess.run([str(FTC_HIL), "run", scenario, "--autopilot", "px4", "--px4-build", PX4_BUILD,
                        "--out", str(out), "--no-progress", "--no-figures"], capture_output=True, text=True,
                       timeout=1800, cwd=paths.REPO_ROOT, env={**os.environ, "MAVLINK20": "1"}, check=False)
    return p, out


@pytest.fixture(scope="module")
def paper(tmp_path_factory: pytest.TempPathFactory) -> tuple[subprocess.CompletedProcess, Path]:
    return _run(PAPER, tmp_path_factory.mktemp("px4_paper"))


@pytest.fixture(scope="module")
def banks(tmp_path_factory: pytest.TempPathFactory) -> tuple[subprocess.CompletedProcess, Path]:
    return _run(BANKS, tmp_path_factory.mktemp("px4_banks"))


def test_paper_through_px4_holds_every_criterion_of_a_scenario_run(paper: tuple) -> None:
    p, out = paper
    s = json.loads((out / "summary.json").read_text())
    assert p.returncode == 0, (p.stdout, p.stderr, [c for c in s["criteria"] if not c["passed"]])
    assert s["passed"] and all(c["passed"] for c in s["criteria"]) and s["autopilot"] == "px4"
    assert [e["phase"] for e in s["px4_startup"]][-1] == "RELEASED"


def test_the_module_engages_at_the_hand_over_and_flies_it_smoothly(paper: tuple) -> None:
    _, out = paper
    s = json.loads((out / "summary.json").read_text())
    assert s["px4_engaged_at_s"] is not None and abs(s["px4_engaged_at_s"]) < 0.1
    log = _columns(out)
    assert np.all(np.abs(log["alt_m"] - 300.0) < ALTITUDE_BAND_M), (log["alt_m"].min(), log["alt_m"].max())
    assert log["airspeed_mps"].max() < FW_AIRSPD_MAX_MPS and log["airspeed_mps"].min() > 20.0
    assert np.all(np.isfinite(log["ctrl_mu_rad"][1:]))   # the module's status, read from PX4's ULog


def test_each_fault_is_acknowledged_once_and_accepted(paper: tuple) -> None:
    _, out = paper
    s = json.loads((out / "summary.json").read_text())
    assert [f["surface"] for f in s["fault_acks"]] == ["aileron", "elevator", "rudder"]
    assert all(f["results"] == ["ACCEPTED"] for f in s["fault_acks"])
    px4_log = (out / "px4.log").read_text(errors="replace")
    for servo in (1, 2, 3):
        assert px4_log.count(f"servo {servo} wrong") == 1


def test_the_modules_sideslip_error_is_ekf2s_yaw_and_wind(paper: tuple) -> None:
    """Where the module's sideslip error comes from: EKF2's heading and its wind across the
    track, from PX4's ULog against JSBSim's truth, make the same error. The gyro PX4 integrates
    is unbiased (ftc_hil.plant.sensors), so EKF2's yaw does not run off at the turn rate, and
    EKF2's wind starts from the scenario's (MAV_CMD_EXTERNAL_WIND_ESTIMATE before arming), not
    from its zero-sideslip reset at take-off, which turned the release's sideslip into a wind
    error across the track (0.5 m/s by the first fault, 0.75 deg of sideslip error)."""
    _, out = paper
    s = json.loads((out / "summary.json").read_text())
    assert "WIND" in [e["phase"] for e in s["px4_startup"]]
    module, ekf2 = s["controller_angle_error_deg"]["beta"], s["px4_estimator_error"]
    assert ekf2["beta_deg"]["median"] == pytest.approx(module["median"], abs=0.1), (module, ekf2)
    assert ekf2["yaw_deg"]["p99_abs"] < 0.3 and ekf2["wind_lateral_mps"]["p99_abs"] < 0.1, ekf2


def test_the_angles_the_module_flies_on_are_the_plants(paper: tuple) -> None:
    """The estimator's air angles against JSBSim's truth: bank, alpha and sideslip agree to well
    inside the late sideslip bound (+-0.17 deg)."""
    _, out = paper
    errors = json.loads((out / "summary.json").read_text())["controller_angle_error_deg"]
    assert abs(errors["beta"]["median"]) < 0.1 and errors["beta"]["p99_abs"] < 0.3, errors
    assert abs(errors["alpha"]["median"]) < 0.3, errors


def test_the_plant_applies_the_surfaces_the_module_computed_for_the_same_step(paper: tuple) -> None:
    """No step of delay through PX4 (torque set-point -> control_allocator -> actuator outputs ->
    HIL_ACTUATOR_CONTROLS): on the steps whose ftppc_status PX4's logger kept, the surfaces the
    plant applies are the module's to PX4's output quantisation (0.05 deg steps), and one step
    earlier or later they differ several times more."""
    _, out = paper
    log = _columns(out)
    logged = np.flatnonzero(np.diff(log["ctrl_bound_time_s"]) > 0) + 1    # a new sample at this step
    logged = logged[(log["time_s"][logged] > 1.0) & (logged < len(log["time_s"]) - 1)]
    assert logged.size > 0.6 * len(log["time_s"]), logged.size          # the logger keeps most samples
    for surface in ("da", "de", "dr"):
        module, applied = log[f"{surface}_autopilot_rad"], log[f"{surface}_applied_rad"]
        rms_deg = {lag: float(np.degrees(np.sqrt(np.mean((module[logged] - applied[logged + lag]) ** 2))))
                   for lag in (-1, 0, 1)}
        assert rms_deg[0] < 0.03 and rms_deg[0] < 0.5 * min(rms_deg[-1], rms_deg[1]), (surface, rms_deg)


def test_ekf2_finds_the_gnss_position_moving_at_the_gnss_velocity(paper: tuple) -> None:
    """The paper's flight heads north: EKF2's GNSS position innovation along the track stays at
    centimetres. PX4's LatLonAlt without px4_module/patches/0002-lat-lon-alt-meridian-radius.patch
    has 0.36 % too many metres per degree of latitude here, and EKF2 sits 0.3 m behind the GNSS
    position; a hold on a sphere (0.13 %) leaves a like offset from before the release."""
    _, out = paper
    innov = json.loads((out / "summary.json").read_text())["px4_estimator_error"]
    assert abs(innov["gnss_pos_innov_along_m"]["median"]) < 0.1, innov
    assert innov["gnss_pos_innov_across_m"]["p99_abs"] < 0.2, innov


def test_the_banks_through_px4_hold_every_criterion(banks: tuple) -> None:
    """Rolling into and out of 20 deg banks: EKF2's heading stays within a tenth of a degree or
    two of the plant's, and the module holds the late sideslip bound (+-0.17 deg). A GNSS track
    ahead of EKF2's in time (a GPS delay the simulator does not have, a GPS sample stamped a
    step early) or one that moves at another speed than its velocity (the meridian radius)
    each showed as a heading error after every roll-in, flown as sideslip."""
    p, out = banks
    s = json.loads((out / "summary.json").read_text())
    assert p.returncode == 0, (p.stdout, p.stderr, [c for c in s["criteria"] if not c["passed"]])
    ekf2 = s["px4_estimator_error"]
    assert ekf2["yaw_deg"]["p99_abs"] < 0.25 and abs(ekf2["gnss_pos_innov_along_m"]["median"]) < 0.1, ekf2
