"""Conformance: the JSBSim airframe equals the paper's eq. 5 with docs/airframe.md's numbers,
and its body-rate derivatives equal f2 + g2 u (eqs. 7, 9, 11), over 1200 random states.

States (ftc_hil.bench.plant.random_states): V 15..35 m/s, alpha -6..14 deg, beta -12..12 deg,
p +-2 rad/s, q, r +-1 rad/s, altitude 0..3000 m (JSBSim's density is the input rho), any
attitude (pitch within +-70 deg), surfaces anywhere in +-25 deg, throttle 0..1. JSBSim is put
at each state with run_ic (no time passes) and its forces/f*-aero-lbs, moments/*-aero-lbsft,
accelerations/[pqr]dot-rad_sec2 are converted to SI.

Tolerances and why (`make bench` prints the measured worst values, plant_conformance_*):
- Forces and moments: 1e-6 of the state's scale (qbar S for forces, qbar S b for moments).
  Both sides evaluate the same formula; what differs is JSBSim's unit constants (m <-> ft
  given to 7-10 digits) and the wind-to-body rotation. Measured worst: 4e-9.
- Body-rate derivatives: 1e-3 rad/s^2 absolute + 1e-6 relative. JSBSim integrates the
  inertial rates on a rotating Earth, so its pdot, qdot, rdot carry Earth-rate cross terms
  (7.3e-5 rad/s times rates up to 2 rad/s times inertia ratios near 1, a few 1e-4 rad/s^2)
  that the paper's flat-Earth eq. 1 leaves out. |x2'| here reaches 115 rad/s^2.
  Measured worst: 1.6e-4 rad/s^2. (Before the inertia went in as SLUG*FT2 it was 1e-2:
  JSBSim's KG*M2 factor is 9e-5 off; this test is what found it.)
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from ftc_hil.bench.plant import CONFORMANCE_SAMPLES, conformance_errors, conformance_samples
from ftc_hil.plant import plant_model
from ftc_hil.plant.airframe import AEROSONDE

LIM = AEROSONDE.surface_limit_rad


@pytest.fixture(scope="module")
def samples():
    return conformance_samples()


@pytest.fixture(scope="module")
def errors(samples):
    return conformance_errors(*samples)


def test_enough_samples(samples) -> None:
    _s, j = samples
    assert CONFORMANCE_SAMPLES >= 1000 and len(j["V"]) == CONFORMANCE_SAMPLES


def test_jsbsim_sees_the_requested_state(samples) -> None:
    s, j = samples
    np.testing.assert_allclose(j["V"], s["V"], rtol=1e-9)
    np.testing.assert_allclose(j["alpha"], s["alpha"], atol=1e-9)
    np.testing.assert_allclose(j["beta"], s["beta"], atol=1e-9)
    np.testing.assert_allclose(j["rates_aero"], s["rates"], atol=1e-9)  # no wind, no turbulence
    np.testing.assert_allclose(j["surfaces"], s["cmd_norm"] * LIM, atol=1e-12)


def test_aero_forces_equal_eq5(errors) -> None:
    worst = np.abs(errors["force_rel"]).max()
    assert worst < 1e-6, f"worst force error {worst:.3g} of qbar S"


def test_aero_moments_equal_eq5(errors) -> None:
    worst = np.abs(errors["moment_rel"]).max()
    assert worst < 1e-6, f"worst moment error {worst:.3g} of qbar S b"


def test_thrust_equals_propeller_model(samples) -> None:
    s, j = samples
    t = plant_model.thrust_n(AEROSONDE, j["rho"], s["V"], s["throttle"])
    np.testing.assert_allclose(j["f_ext_n"][:, 0], t, rtol=1e-6, atol=1e-6 * np.abs(t).max())
    np.testing.assert_array_equal(j["f_ext_n"][:, 1:], 0.0)  # along body x through the CG
    assert t.min() < 0.0 < t.max()  # the model's windmilling drag at low throttle is kept
    # the zero-power motor that carries the trimmer's throttle adds nothing
    np.testing.assert_array_equal(j["f_prop_n"], 0.0)
    np.testing.assert_array_equal(j["m_prop_nm"], 0.0)


def test_body_rate_derivatives_equal_f2_plus_g2_u(errors) -> None:
    err = np.abs(errors["rate_dot_radps2"])
    expected = errors["rate_dot_expected_radps2"]
    tol = 1e-3 + 1e-6 * np.abs(expected)
    worst = int(np.argmax((err / tol).max(axis=1)))
    assert np.all(err < tol), f"sample {worst}: error {err[worst]} rad/s^2"
    assert np.abs(expected).max() > 10.0  # the samples span real dynamics, not a trivial zero


def test_conformance_catches_a_wrong_coefficient(samples) -> None:
    """The comparison is sharp: 1 % on the smallest control coefficient is far outside it."""
    s, j = samples
    wrong = replace(AEROSONDE, Cndr=AEROSONDE.Cndr * 1.01)
    x2_dot = plant_model.rate_derivative(wrong, j["rho"], s["V"], s["alpha"], s["beta"], s["rates"],
                                         s["cmd_norm"] * LIM)
    assert np.abs(j["rate_dot"] - x2_dot).max() > 1e-2


def _eq1_error_along_a_flight(rotational_integrator: int | None) -> tuple[float, float]:
    """(max |x1' - (f1 + g1 x2)|, max |x1'|) in rad/s along a manoeuvring JSBSim flight: x1'
    by central differences of the reconstructed (mu, alpha, beta), chi' and gamma' from the
    measured kinematics."""
    from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig
    from ftc_hil.plant.wind_axes import wind_axes_angles
    plant = JsbsimPlant(PlantConfig())
    if rotational_integrator is not None:
        plant.fdm["simulation/integrator/rate/rotational"] = rotational_integrator
        plant.fdm["simulation/integrator/position/rotational"] = rotational_integrator
    plant.start(InitialCondition(mu_offset_rad=0.3))
    states = []
    for k in range(750):
        t = k / 250.0
        plant.set_controls(0.3 * math.sin(2 * t), -0.25 + 0.15 * math.sin(3 * t), 0.2 * math.cos(1.7 * t), 0.5)
        plant.step(4)
        states.append(plant.state())
    q = np.array([s.q_body_to_ned for s in states])
    v = np.array([s.vel_ned_mps for s in states])
    acc = np.array([s.accel_ned_mps2 for s in states])
    w = wind_axes_angles(q, v)
    x1 = np.stack([w.mu_rad, w.alpha_rad, w.beta_rad], -1)
    x1_dot_fd = (x1[2:] - x1[:-2]) / 0.008
    chi_dot, gamma_dot = plant_model.path_rates_from_kinematics(v, acc)
    rates = np.array([s.rates_body_radps for s in states])
    model = (plant_model.f1(w.mu_rad, w.beta_rad, w.gamma_rad, chi_dot, gamma_dot)
             + np.einsum("nij,nj->ni", plant_model.g1(w.alpha_rad, w.beta_rad), rates))
    return float(np.abs(x1_dot_fd - model[1:-1]).max()), float(np.abs(x1_dot_fd).max())


def test_wind_axes_kinematics_eq1_along_a_jsbsim_flight() -> None:
    """x1' = f1 + g1 x2 (eq. 1) holds along the plant's flight to within the central-difference
    error at 4 ms (h^2/6 times the third derivative: below 2e-4 rad/s here)."""
    err, x1_dot_max = _eq1_error_along_a_flight(None)
    assert x1_dot_max > 0.1  # it manoeuvres (mu' reaches 2 rad/s)
    assert err < 2e-4


def test_jsbsim_default_rotational_integrator_lags() -> None:
    """Why JsbsimPlant switches rotation to Adams-Bashforth 2: with JSBSim's default rectangular
    Euler the attitude lags the rates by half a step and eq. 1 is off by more than 1e-3 rad/s."""
    err, _ = _eq1_error_along_a_flight(1)
    assert err > 1e-3
