"""Open loop: the trimmed airframe (25 m/s, level, 300 m) flies 60 s with the controls fixed.

It is a stable airframe: trimmed, it holds its state; disturbed, its short-period and phugoid
modes damp out and a bank angle decays slowly (spiral mode stable: Clb Cnr - Cnb Clr > 0).
Bounds (60 s at the lockstep pattern, 1 kHz plant, controls held at trim):
- airspeed within 0.01 m/s, alpha within 0.01 deg, altitude within 0.2 m. Measured: 2e-4 m/s,
  < 1e-4 deg, 0.011 m; what moves it is the rotating, curved Earth (Coriolis, the path
  bending away from the local level), which the wings-level trim cannot null.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from ftc_hil.airframe import AEROSONDE
from ftc_hil.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig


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
