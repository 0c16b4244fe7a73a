"""Open loop: the trimmed airframe (25 m/s, level, 300 m) flies 60 s with the controls fixed.

It is a stable airframe: trimmed, it holds its state; disturbed, its short-period and phugoid
modes damp out and a bank angle decays slowly (spiral mode stable: Clb Cnr - Cnb Clr > 0).
Bounds (60 s at the lockstep pattern, 1 kHz plant, controls held at trim):
- airspeed within 0.01 m/s, alpha within 0.01 deg, altitude within 0.2 m. Measured (`make open-loop`
  prints them as open_loop_max_*_dev): 2e-4 m/s, < 1e-4 deg, 0.011 m; what moves it is the
  rotating, curved Earth (Coriolis, the path bending away from the local level), which the
  wings-level trim cannot null.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from ftc_hil.plant.airframe import AEROSONDE
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig


def _fly(ic: InitialCondition, seconds: float) -> tuple[object, np.ndarray]:
    plant = JsbsimPlant(PlantConfig())
    trim = plant.start(ic)
    controls = trim.norm_controls(AEROSONDE.surface_limit_rad)
    rows = []
    for _ in range(int(seconds * 250)):
        plant.set_controls(*controls)
        plant.step(4)
        s = plant.state()
        rows.append((s.time_s, s.airspeed_mps, s.alpha_rad, s.alt_msl_m, s.euler_rad[0], s.beta_rad))
    return trim, np.array(rows)


def test_trimmed_airframe_holds_airspeed_alpha_altitude_for_60_s() -> None:
    trim, log = _fly(InitialCondition(), 60.0)
    assert log[-1, 0] == pytest.approx(60.0, abs=1e-6)
    assert np.abs(log[:, 1] - 25.0).max() < 0.01
    assert np.degrees(np.abs(log[:, 2] - trim.alpha_rad)).max() < 0.01
    assert np.abs(log[:, 3] - 300.0).max() < 0.2
    assert np.degrees(np.abs(log[:, 4])).max() < 0.05 and np.degrees(np.abs(log[:, 5])).max() < 0.01


def test_alpha_disturbance_damps_out() -> None:
    """+1 deg alpha (same velocity vector): short period gone in 2 s, phugoid within 20 s."""
    trim, log = _fly(InitialCondition(alpha_offset_rad=math.radians(1.0)), 30.0)
    t = log[:, 0]
    assert math.degrees(log[0, 2] - trim.alpha_rad) == pytest.approx(1.0, abs=0.02)
    assert np.degrees(np.abs(log[t > 2.0, 2] - trim.alpha_rad)).max() < 0.05
    assert np.abs(log[t > 20.0, 1] - 25.0).max() < 0.005
    assert np.degrees(np.abs(log[t > 20.0, 2] - trim.alpha_rad)).max() < 0.01


def test_bank_disturbance_decays_slowly() -> None:
    """+5 deg bank about the velocity: the spiral mode is stable, so the bank shrinks."""
    _trim, log = _fly(InitialCondition(mu_offset_rad=math.radians(5.0)), 60.0)
    phi_deg = np.degrees(log[:, 4])
    t = log[:, 0]
    assert phi_deg[0] == pytest.approx(5.0, abs=0.5)
    assert 0.0 < phi_deg[t > 59.0].max() < phi_deg[(t > 5.0) & (t < 6.0)].min()
    assert np.abs(log[:, 1] - 25.0).max() < 0.2  # no divergence in speed either


def test_open_loop_writes_log_and_figure(tmp_path) -> None:
    import csv
    import subprocess
    import sys

    out = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "ftc_hil.plant.open_loop", "--out", str(out), "--duration-s", "2"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "open_loop_max_airspeed_dev" in proc.stdout
    with (out / "log.csv").open() as f:
        rows = list(csv.reader(f))
    header, data = rows[0], np.array(rows[1:], dtype=float)
    assert header[0] == "time_s" and {"mu_rad", "alpha_rad", "beta_rad", "airspeed_mps", "elevator_rad"} <= set(header)
    assert len(data) == 2 * 250 + 1 and data[0, 0] == 0.0 and data[-1, 0] == pytest.approx(2.0)
    assert np.abs(data[:, header.index("airspeed_mps")] - 25.0).max() < 0.01
    assert (out / "open_loop.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in out.iterdir()) == ["log.csv", "open_loop.png"]  # no temp left


def test_open_loop_bad_input_exits_2_and_writes_nothing(tmp_path) -> None:
    import subprocess
    import sys

    out = tmp_path / "never"
    proc = subprocess.run([sys.executable, "-m", "ftc_hil.plant.open_loop", "--out", str(out), "--duration-s", "nan"],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "--duration-s" in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert not out.exists()
