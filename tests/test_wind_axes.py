"""Wind-axes reconstruction (ftc_hil.plant.wind_axes) against JSBSim's own angles.

JSBSim's aero/alpha-rad and aero/beta-rad are air-relative (they see the wind);
flight-path/gamma-rad is ground-relative. Random attitudes, velocities and winds.
Tolerance 1e-9 rad: both sides are exact formulas in double precision on the same state
(the only losses are unit conversions ft <-> m, exact both ways).
"""
from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from ftc_hil.plant.jsbsim_plant import JsbsimPlant, PlantConfig
from ftc_hil.plant.trim import FlightCondition, set_flight_condition
from ftc_hil.plant.units import FT_M
from ftc_hil.plant.wind_axes import body_euler_from_wind_axes, euler_to_quat, quat_to_dcm_nb, wind_axes_angles

N = 400


def _dcm_to_quat(r: np.ndarray) -> np.ndarray:
    """Body-to-NED quaternion of R_nb (Shepperd, w >= 0), independent of euler_to_quat."""
    w = 0.5 * math.sqrt(max(0.0, 1 + r[0, 0] + r[1, 1] + r[2, 2]))
    x = 0.5 * math.copysign(math.sqrt(max(0.0, 1 + r[0, 0] - r[1, 1] - r[2, 2])), r[2, 1] - r[1, 2])
    y = 0.5 * math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] + r[1, 1] - r[2, 2])), r[0, 2] - r[2, 0])
    z = 0.5 * math.copysign(math.sqrt(max(0.0, 1 - r[0, 0] - r[1, 1] + r[2, 2])), r[1, 0] - r[0, 1])
    return np.array([w, x, y, z])


def _jsbsim_r_nb(fdm) -> np.ndarray:
    with warnings.catch_warnings():  # the binding returns np.matrix
        warnings.simplefilter("ignore", PendingDeprecationWarning)
        return np.asarray(fdm.get_propagate().get_Tl2b()).T


@pytest.fixture(scope="module")
def random_flight():
    rng = np.random.default_rng(7)
    plant = JsbsimPlant(PlantConfig())
    fdm = plant.fdm
    rows = []
    for _ in range(N):
        wind = rng.uniform(-8.0, 8.0, 3) * np.array([1.0, 1.0, 0.3])
        fdm["ic/h-sl-ft"] = 300.0 / FT_M
        fdm["ic/phi-rad"] = rng.uniform(-math.pi, math.pi)
        fdm["ic/theta-rad"] = math.radians(rng.uniform(-75.0, 75.0))
        fdm["ic/psi-true-rad"] = rng.uniform(0.0, 2 * math.pi)
        v_body = rng.uniform(-1.0, 1.0, 3) * np.array([6.0, 6.0, 6.0]) + np.array([25.0, 0.0, 2.0])
        fdm["ic/u-fps"], fdm["ic/v-fps"], fdm["ic/w-fps"] = v_body / FT_M
        assert fdm.run_ic()
        # JSBSim's IC wind is read-only: set the atmosphere's wind and recompute with dt = 0
        fdm["atmosphere/wind-north-fps"], fdm["atmosphere/wind-east-fps"], fdm["atmosphere/wind-down-fps"] = wind / FT_M
        fdm.suspend_integration()
        fdm.run()
        fdm.resume_integration()
        st = plant.state()
        rows.append({
            "q": np.array(st.q_body_to_ned), "q_jsbsim": _dcm_to_quat(_jsbsim_r_nb(fdm)),
            "v": np.array(st.vel_ned_mps), "wind": np.array(st.wind_ned_mps),
            "alpha": fdm["aero/alpha-rad"], "beta": fdm["aero/beta-rad"], "gamma": fdm["flight-path/gamma-rad"],
            "V": fdm["velocities/vt-fps"] * FT_M, "vg": fdm["velocities/vg-fps"] * FT_M,
        })
    return {k: np.array([r[k] for r in rows]) for k in rows[0]}


def test_state_quaternion_is_jsbsims_attitude(random_flight) -> None:
    d = random_flight
    np.testing.assert_allclose(d["q"], d["q_jsbsim"], atol=1e-9)


def test_alpha_beta_airspeed_match_jsbsim(random_flight) -> None:
    d = random_flight
    w = wind_axes_angles(d["q"], d["v"], d["wind"])
    np.testing.assert_allclose(w.alpha_rad, d["alpha"], atol=1e-9)
    np.testing.assert_allclose(w.beta_rad, d["beta"], atol=1e-9)
    np.testing.assert_allclose(w.airspeed_mps, d["V"], rtol=1e-9)
    assert np.abs(d["wind"]).max() > 5.0  # the winds were really there


def test_gamma_matches_jsbsim_ground_relative(random_flight) -> None:
    d = random_flight
    w = wind_axes_angles(d["q"], d["v"])  # no wind: ground-relative, as JSBSim's gamma
    np.testing.assert_allclose(w.gamma_rad, d["gamma"], atol=1e-9)
    np.testing.assert_allclose(w.airspeed_mps, np.linalg.norm(d["v"], axis=1), rtol=1e-12)


def test_single_sample_equals_vectorised(random_flight) -> None:
    d = random_flight
    w = wind_axes_angles(d["q"], d["v"], d["wind"])
    for i in (0, 17, N - 1):
        one = wind_axes_angles(d["q"][i], d["v"][i], d["wind"][i])
        for name in ("mu_rad", "alpha_rad", "beta_rad", "chi_rad", "gamma_rad", "airspeed_mps"):
            assert np.ndim(getattr(one, name)) == 0
            assert float(getattr(one, name)) == pytest.approx(float(getattr(w, name)[i]), abs=1e-12)


def test_mu_equals_roll_wings_level_zero_sideslip() -> None:
    rng = np.random.default_rng(3)
    theta = np.radians(rng.uniform(-30, 30, 200))
    psi = rng.uniform(-math.pi, math.pi, 200)
    alpha = np.radians(rng.uniform(-5, 15, 200))
    q = euler_to_quat(np.zeros(200), theta, psi)
    r_nb = quat_to_dcm_nb(q)
    v_body = np.stack([np.cos(alpha), np.zeros(200), np.sin(alpha)], -1) * 25.0  # beta = 0
    w = wind_axes_angles(q, np.einsum("nij,nj->ni", r_nb, v_body))
    np.testing.assert_allclose(w.mu_rad, 0.0, atol=1e-12)
    np.testing.assert_allclose(w.beta_rad, 0.0, atol=1e-12)
    np.testing.assert_allclose(w.gamma_rad, theta - alpha, atol=1e-12)
    # and banked: with the velocity along body x (alpha = beta = 0) mu is the roll angle
    phi = rng.uniform(-3.0, 3.0, 200)
    q = euler_to_quat(phi, theta, psi)
    w = wind_axes_angles(q, np.einsum("nij,j->ni", quat_to_dcm_nb(q), np.array([25.0, 0.0, 0.0])))
    np.testing.assert_allclose(w.mu_rad, phi, atol=1e-12)


def test_jsbsim_started_at_wind_axes_angles_reads_them_back() -> None:
    """set_flight_condition builds the body attitude from (mu, alpha, beta, chi, gamma)."""
    rng = np.random.default_rng(11)
    plant = JsbsimPlant(PlantConfig())
    for _ in range(50):
        fc = FlightCondition(airspeed_mps=rng.uniform(15, 35), altitude_m=500.0, lat_deg=47.4, lon_deg=8.5,
                             heading_rad=rng.uniform(-3, 3), gamma_rad=rng.uniform(-0.4, 0.4),
                             mu_rad=rng.uniform(-1.2, 1.2), alpha_rad=rng.uniform(-0.1, 0.25),
                             beta_rad=rng.uniform(-0.2, 0.2), wind_ned_mps=tuple(rng.uniform(-5, 5, 3)))
        set_flight_condition(plant.fdm, fc)
        st = plant.state()
        w = wind_axes_angles(st.q_body_to_ned, st.vel_ned_mps, st.wind_ned_mps)
        got = (float(w.mu_rad), float(w.alpha_rad), float(w.beta_rad), float(w.chi_rad), float(w.gamma_rad))
        want = (fc.mu_rad, fc.alpha_rad, fc.beta_rad, fc.heading_rad, fc.gamma_rad)
        np.testing.assert_allclose(got, want, atol=1e-9)
        assert float(w.airspeed_mps) == pytest.approx(fc.airspeed_mps, rel=1e-9)
        assert st.alpha_rad == pytest.approx(fc.alpha_rad, abs=1e-9)


def test_body_euler_inverse_of_wind_axes() -> None:
    rng = np.random.default_rng(5)
    mu, a, b = rng.uniform(-1, 1, 100), rng.uniform(-0.1, 0.3, 100), rng.uniform(-0.3, 0.3, 100)
    chi, g = rng.uniform(-3, 3, 100), rng.uniform(-0.5, 0.5, 100)
    phi, theta, psi = body_euler_from_wind_axes(mu, a, b, chi, g)
    q = euler_to_quat(phi, theta, psi)
    v_ned = 20.0 * np.stack([np.cos(g) * np.cos(chi), np.cos(g) * np.sin(chi), -np.sin(g)], -1)
    w = wind_axes_angles(q, v_ned)
    for got, want in ((w.mu_rad, mu), (w.alpha_rad, a), (w.beta_rad, b), (w.chi_rad, chi), (w.gamma_rad, g)):
        np.testing.assert_allclose(got, want, atol=1e-12)
