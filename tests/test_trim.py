"""Trim: the eq. 5 model at the book's density, JSBSim's trim at its own atmosphere, and the
two against each other at the same density and the same apparent gravity."""
from __future__ import annotations

import math

import pytest

from ftc_hil.plant import trim
from ftc_hil.plant.airframe import AEROSONDE, RHO_BOOK_KGPM3
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig
from ftc_hil.plant.wind_axes import wind_axes_angles


def test_eq5_trim_at_book_density_matches_the_documented_numbers() -> None:
    # docs/airframe.md: about 5.36 deg, -6.75 deg, 0.334 (25 m/s, level, 1.2682 kg/m^3)
    r = trim.trim_eq5(AEROSONDE, 25.0, 0.0, RHO_BOOK_KGPM3)
    assert math.degrees(r.alpha_rad) == pytest.approx(5.356, abs=1e-3)
    assert math.degrees(r.elevator_rad) == pytest.approx(-6.749, abs=1e-3)
    assert r.throttle == pytest.approx(0.3340, abs=1e-4)
    assert r.aileron_rad == 0.0 and r.rudder_rad == 0.0
    # docs/control-law.md's independent simulation (g = 9.81): 5.359 deg, -6.752 deg, 0.334
    r981 = trim.trim_eq5(AEROSONDE, 25.0, 0.0, RHO_BOOK_KGPM3, gravity_mps2=9.81)
    assert math.degrees(r981.alpha_rad) == pytest.approx(5.359, abs=1e-3)
    assert math.degrees(r981.elevator_rad) == pytest.approx(-6.752, abs=1e-3)


@pytest.fixture(scope="module")
def jsbsim_trim():
    plant = JsbsimPlant(PlantConfig())
    result = plant.start(InitialCondition())
    return plant, result, plant.state()


def test_jsbsim_trim_uses_its_atmosphere_and_zeroes_its_accelerations(jsbsim_trim) -> None:
    plant, r, st = jsbsim_trim
    assert r.density_kgpm3 == pytest.approx(1.1901, abs=1e-4)  # ISA at 300 m, not 1.2682
    assert r.residual < 1e-8
    fdm = plant.fdm
    for name in ("udot-ft_sec2", "wdot-ft_sec2", "pdot-rad_sec2", "qdot-rad_sec2", "rdot-rad_sec2"):
        assert abs(fdm[f"accelerations/{name}"]) < 1e-7, name
    # Wings level is asked for, so the one acceleration left is the Coriolis drift to the right
    # of a northbound path on the rotating Earth: 2 Omega V sin(lat) = 2.68e-3 m/s^2.
    coriolis_mps2 = 2 * 7.292115e-5 * 25.0 * math.sin(math.radians(InitialCondition().lat_deg))
    assert fdm["accelerations/vdot-ft_sec2"] * 0.3048 == pytest.approx(coriolis_mps2, rel=1e-2)
    w = wind_axes_angles(st.q_body_to_ned, st.vel_ned_mps)
    assert float(w.airspeed_mps) == pytest.approx(25.0, abs=1e-9)
    assert float(w.alpha_rad) == pytest.approx(r.alpha_rad, abs=1e-12)
    assert abs(float(w.mu_rad)) < 1e-12 and abs(float(w.beta_rad)) < 1e-12 and abs(float(w.gamma_rad)) < 1e-12
    assert abs(r.aileron_rad) < 1e-9 and abs(r.rudder_rad) < 1e-9  # symmetric airframe, Cl0 = Cn0 = 0


def test_jsbsim_trim_equals_eq5_trim_at_the_same_density_and_apparent_gravity(jsbsim_trim) -> None:
    """JSBSim flies on a rotating Earth: in steady flight the accelerometer reads the apparent
    gravity (gravitation minus centrifugal, 9.8075 m/s^2 here), and with that g eq. 5 gives
    JSBSim's trim. With JSBSim's gravitation (9.823) alone alpha would differ by 0.017 deg."""
    plant, r, st = jsbsim_trim
    g_apparent = math.sqrt(sum(f * f for f in st.specific_force_body_mps2))
    assert g_apparent == pytest.approx(9.8075, abs=1e-3)
    e = trim.trim_eq5(AEROSONDE, 25.0, 0.0, r.density_kgpm3, gravity_mps2=g_apparent)
    assert math.degrees(e.alpha_rad - r.alpha_rad) == pytest.approx(0.0, abs=1e-3)
    assert math.degrees(e.elevator_rad - r.elevator_rad) == pytest.approx(0.0, abs=1e-3)
    assert e.throttle - r.throttle == pytest.approx(0.0, abs=1e-5)
    g_gravitation = plant.fdm["accelerations/gravity-ft_sec2"] * 0.3048
    e_grav = trim.trim_eq5(AEROSONDE, 25.0, 0.0, r.density_kgpm3, gravity_mps2=g_gravitation)
    assert g_gravitation == pytest.approx(9.823, abs=1e-3)
    assert math.degrees(e_grav.alpha_rad - r.alpha_rad) == pytest.approx(0.017, abs=1e-3)


@pytest.mark.parametrize("airspeed_mps,gamma_rad", [(20.0, 0.0), (30.0, 0.1), (25.0, -0.1)])
def test_jsbsim_trim_other_conditions_hold_their_flight_path(airspeed_mps, gamma_rad) -> None:
    plant = JsbsimPlant(PlantConfig())
    r = plant.start(InitialCondition(airspeed_mps=airspeed_mps, gamma_rad=gamma_rad, heading_rad=1.0))
    plant.set_controls(*r.norm_controls(AEROSONDE.surface_limit_rad))
    h0 = plant.state().alt_msl_m
    plant.step(2000)  # 2 s
    st = plant.state()
    # climbing or descending 5 m changes the density by 0.05 %: the trim drifts that little
    assert st.airspeed_mps == pytest.approx(airspeed_mps, abs=5e-3)
    assert st.gamma_rad == pytest.approx(gamma_rad, abs=5e-4)
    assert st.alt_msl_m - h0 == pytest.approx(2.0 * airspeed_mps * math.sin(gamma_rad), abs=0.02)


def test_trim_with_wind_is_air_relative() -> None:
    plant = JsbsimPlant(PlantConfig(wind_ned_mps=(4.0, -3.0, 0.0)))
    r = plant.start(InitialCondition())
    st = plant.state()
    w = wind_axes_angles(st.q_body_to_ned, st.vel_ned_mps, st.wind_ned_mps)
    assert float(w.airspeed_mps) == pytest.approx(25.0, abs=1e-9)
    assert st.vel_ned_mps[0] == pytest.approx(29.0, abs=1e-6) and st.vel_ned_mps[1] == pytest.approx(-3.0, abs=1e-6)
    assert r.residual < 1e-8
    calm = JsbsimPlant(PlantConfig()).start(InitialCondition())
    assert r.method == "jsbsim-trimmer+newton"
    assert math.degrees(r.alpha_rad - calm.alpha_rad) == pytest.approx(0.0, abs=1e-3)  # air-relative trim
    assert r.throttle == pytest.approx(calm.throttle, abs=1e-5)


def test_impossible_trim_raises_a_clear_error() -> None:
    plant = JsbsimPlant(PlantConfig())
    with pytest.raises(trim.TrimError):
        plant.start(InitialCondition(airspeed_mps=12.0))  # needs more than 25 deg of elevator


def test_jsbsims_own_trimmer_converges_and_agrees(jsbsim_trim) -> None:
    """JSBSim's trimmer (longitudinal) runs first; the Newton polish moves it only within its
    tolerance (udot 1e-3 ft/s^2 is about 1e-4 deg of alpha)."""
    _plant, r, _st = jsbsim_trim
    assert r.method == "jsbsim-trimmer+newton" and r.jsbsim_trimmer is not None
    alpha, elevator, throttle = r.jsbsim_trimmer
    assert math.degrees(alpha - r.alpha_rad) == pytest.approx(0.0, abs=2e-3)
    assert math.degrees(elevator - r.elevator_rad) == pytest.approx(0.0, abs=2e-3)
    assert throttle - r.throttle == pytest.approx(0.0, abs=1e-4)
    assert r.iterations <= 3
