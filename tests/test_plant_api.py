"""JsbsimPlant as the lockstep loop sees it: time, state semantics (kinematic acceleration,
accelerometer, atmosphere, units), start offsets, wind and turbulence, misuse."""
from __future__ import annotations

import math

import numpy as np
import pytest

from ftc_hil.plant.airframe import AEROSONDE
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig
from ftc_hil.plant.state import PlantError
from ftc_hil.plant.wind_axes import quat_to_dcm_nb, wind_axes_angles


def _manoeuvre(plant: JsbsimPlant, seconds: float) -> list:
    """Fly a doublet-like input so every state moves; one state per 4 ms."""
    states = []
    for k in range(int(seconds * 250)):
        t = k / 250.0
        plant.set_controls(0.3 * math.sin(2.0 * t), -0.25 + 0.2 * math.sin(3.0 * t), 0.2 * math.cos(1.5 * t), 0.5)
        plant.step(4)
        states.append(plant.state())
    return states


@pytest.fixture(scope="module")
def flown():
    plant = JsbsimPlant(PlantConfig(rate_hz=1000.0))
    plant.start(InitialCondition())
    return plant, _manoeuvre(plant, 4.0)


def test_time_advances_by_steps(flown) -> None:
    plant, states = flown
    t = np.array([s.time_s for s in states])
    np.testing.assert_allclose(np.diff(t), 0.004, atol=1e-9)
    assert plant.time_s == pytest.approx(4.0, abs=1e-9)


def test_accel_ned_is_the_derivative_of_vel_ned(flown) -> None:
    _plant, states = flown
    v = np.array([s.vel_ned_mps for s in states])
    a = np.array([s.accel_ned_mps2 for s in states])
    dv = (v[2:] - v[:-2]) / 0.008  # central difference at the middle sample
    assert np.abs(a[1:-1]).max() > 1.0  # the manoeuvre really accelerates
    # central-difference error ~ h^2/6 * jerk: below 0.01 m/s^2 here
    assert np.abs(dv - a[1:-1]).max() < 0.01


def test_specific_force_is_kinematic_accel_minus_gravity(flown) -> None:
    _plant, states = flown
    for s in states[::50]:
        r_nb = quat_to_dcm_nb(np.array(s.q_body_to_ned))
        f_ned = r_nb @ np.array(s.specific_force_body_mps2)
        g_apparent = np.array(s.accel_ned_mps2) - f_ned
        # apparent gravity straight down within the rotating-Earth terms (Coriolis ~3e-3 m/s^2)
        assert g_apparent[2] == pytest.approx(9.807, abs=0.01)
        assert abs(g_apparent[0]) < 0.02 and abs(g_apparent[1]) < 0.02


def test_state_units_and_consistency(flown) -> None:
    _plant, states = flown
    s = states[-1]
    assert np.linalg.norm(s.q_body_to_ned) == pytest.approx(1.0, abs=1e-12) and s.q_body_to_ned[0] >= 0
    w = wind_axes_angles(s.q_body_to_ned, s.vel_ned_mps, s.wind_ned_mps)
    assert float(w.alpha_rad) == pytest.approx(s.alpha_rad, abs=1e-9)
    assert float(w.beta_rad) == pytest.approx(s.beta_rad, abs=1e-9)
    assert float(w.airspeed_mps) == pytest.approx(s.airspeed_mps, rel=1e-9)
    assert s.qbar_pa == pytest.approx(0.5 * s.density_kgpm3 * s.airspeed_mps**2, rel=1e-9)
    assert s.pressure_pa == pytest.approx(s.density_kgpm3 * 287.053 * s.temperature_k, rel=1e-3)  # ideal gas
    assert 280.0 < s.temperature_k < 290.0 and 1.1 < s.density_kgpm3 < 1.25
    assert 250.0 < s.alt_msl_m < 350.0 and abs(s.lat_deg - 47.4) < 0.01 and abs(s.lon_deg - 8.55) < 0.01
    assert all(abs(x) <= AEROSONDE.surface_limit_rad + 1e-12 for x in s.surfaces_rad)
    assert s.throttle == 0.5


def test_start_offsets_put_the_airframe_off_trim() -> None:
    plant = JsbsimPlant(PlantConfig())
    ic = InitialCondition(mu_offset_rad=math.radians(0.57), alpha_offset_rad=math.radians(-1.43),
                          beta_offset_rad=math.radians(0.57), heading_rad=0.7)
    trim = plant.start(ic)
    s = plant.state()
    w = wind_axes_angles(s.q_body_to_ned, s.vel_ned_mps)
    assert math.degrees(float(w.mu_rad)) == pytest.approx(0.57, abs=1e-9)
    assert math.degrees(float(w.alpha_rad) - trim.alpha_rad) == pytest.approx(-1.43, abs=1e-9)
    assert math.degrees(float(w.beta_rad)) == pytest.approx(0.57, abs=1e-9)
    assert float(w.chi_rad) == pytest.approx(0.7, abs=1e-9) and abs(float(w.gamma_rad)) < 1e-9
    assert s.airspeed_mps == pytest.approx(25.0, abs=1e-9)
    # a second start trims again and clears the offsets and any fault
    plant.set_surface_fault("elevator", 0.5, 0.02)
    plant.start(InitialCondition())
    assert plant.fdm["fcs/elevator-effectiveness"] == 1.0 and plant.fdm["fcs/elevator-bias-rad"] == 0.0
    assert abs(plant.state().beta_rad) < 1e-12


def test_turbulence_moves_the_wind_and_the_airframe_survives() -> None:
    calm = JsbsimPlant(PlantConfig(wind_ned_mps=(3.0, 0.0, 0.0)))
    rough = JsbsimPlant(PlantConfig(wind_ned_mps=(3.0, 0.0, 0.0), turbulence_severity=3))
    for p in (calm, rough):
        tr = p.start(InitialCondition())
        p.set_controls(*tr.norm_controls(AEROSONDE.surface_limit_rad))
    calm_w, rough_w, rough_beta = [], [], []
    for _ in range(250 * 5):
        for p in (calm, rough):
            p.step(4)
        calm_w.append(calm.state().wind_ned_mps)
        s = rough.state()
        rough_w.append(s.wind_ned_mps)
        rough_beta.append(s.beta_rad)
    calm_w, rough_w = np.array(calm_w), np.array(rough_w)
    np.testing.assert_allclose(calm_w, [[3.0, 0.0, 0.0]] * len(calm_w), atol=1e-9)
    assert np.std(rough_w, axis=0).min() > 0.05  # every component fluctuates
    assert np.degrees(np.abs(rough_beta)).max() > 0.1
    assert 15.0 < rough.state().airspeed_mps < 35.0


def test_step_before_start_is_an_error() -> None:
    with pytest.raises(PlantError, match="start"):
        JsbsimPlant(PlantConfig()).step(1)


def test_plant_rate_sets_the_step() -> None:
    plant = JsbsimPlant(PlantConfig(rate_hz=250.0))
    plant.start(InitialCondition())
    plant.step(10)
    assert plant.time_s == pytest.approx(0.04, abs=1e-12)
