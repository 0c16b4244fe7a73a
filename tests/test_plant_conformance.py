"""Conformance: the JSBSim airframe equals the paper's eq. 5 with aircraft-model.md's numbers,
and its body-rate derivatives equal f2 + g2 u (eqs. 7, 9, 11), over random states.

States are drawn inside the flight envelope: V 15..35 m/s, alpha -6..14 deg, beta -12..12 deg,
p +-2 rad/s, q, r +-1 rad/s, altitude 0..3000 m (JSBSim's density is the input rho), any
attitude (pitch within +-70 deg), surfaces anywhere in +-25 deg, throttle 0..1.

Tolerances and why:
- Forces and moments: relative 1e-6 of the state's scale (qbar S for forces, qbar S b for
  moments). Both sides compute the same formula; the only differences are JSBSim's unit
  constants (m <-> ft, kg <-> slug, given to 7-10 digits) and the wind-to-body rotation.
  Measured worst: about 1e-9.
- Body-rate derivatives: 1e-3 rad/s^2 absolute + 1e-6 relative. JSBSim integrates the
  inertial rates, so its pdot, qdot, rdot carry Earth-rotation cross terms (Earth rate
  7.3e-5 rad/s times rates up to 2 rad/s times inertia ratios near 1, twice: a few 1e-4 rad/s^2)
  that the paper's flat-Earth eq. 1 leaves out. Typical |x2'| here is 10..100 rad/s^2.
  Measured worst: about 3e-4 rad/s^2.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from ftc_hil import plant_model
from ftc_hil.airframe import AEROSONDE
from ftc_hil.jsbsim_plant import FT_M, LBS_N, SLUGFT3_KGPM3, JsbsimPlant, PlantConfig
from ftc_hil.wind_axes import rot_y, rot_z

N_SAMPLES = 1200
FT_LBF_NM = FT_M * LBS_N


def _random_states(rng: np.random.Generator, n: int) -> dict[str, np.ndarray]:
    return {
        "V": rng.uniform(15.0, 35.0, n),
        "alpha": np.radians(rng.uniform(-6.0, 14.0, n)),
        "beta": np.radians(rng.uniform(-12.0, 12.0, n)),
        "alt": rng.uniform(0.0, 3000.0, n),
        "phi": rng.uniform(-math.pi, math.pi, n),
        "theta": np.radians(rng.uniform(-70.0, 70.0, n)),
        "psi": rng.uniform(0.0, 2 * math.pi, n),
        "rates": rng.uniform(-1.0, 1.0, (n, 3)) * np.array([2.0, 1.0, 1.0]),
        "cmd_norm": rng.uniform(-1.0, 1.0, (n, 3)),
        "throttle": rng.uniform(0.0, 1.0, n),
    }


def _jsbsim_at(fdm, s: dict[str, np.ndarray], i: int) -> dict[str, np.ndarray]:
    v, a, b = s["V"][i], s["alpha"][i], s["beta"][i]
    fdm["ic/h-sl-ft"] = s["alt"][i] / FT_M
    fdm["ic/phi-rad"], fdm["ic/theta-rad"], fdm["ic/psi-true-rad"] = s["phi"][i], s["theta"][i], s["psi"][i]
    fdm["ic/u-fps"] = v * math.cos(a) * math.cos(b) / FT_M
    fdm["ic/v-fps"] = v * math.sin(b) / FT_M
    fdm["ic/w-fps"] = v * math.sin(a) * math.cos(b) / FT_M
    fdm["ic/p-rad_sec"], fdm["ic/q-rad_sec"], fdm["ic/r-rad_sec"] = s["rates"][i]
    for name, c in zip(("aileron", "elevator", "rudder"), s["cmd_norm"][i]):
        fdm[f"fcs/{name}-cmd-norm"] = c
    fdm["fcs/throttle-cmd-norm"] = s["throttle"][i]
    assert fdm.run_ic()
    g = lambda *names: np.array([fdm[n] for n in names])  # noqa: E731
    return {
        "alpha": fdm["aero/alpha-rad"], "beta": fdm["aero/beta-rad"], "V": fdm["velocities/vt-fps"] * FT_M,
        "rho": fdm["atmosphere/rho-slugs_ft3"] * SLUGFT3_KGPM3,
        "rates_aero": g("velocities/p-aero-rad_sec", "velocities/q-aero-rad_sec", "velocities/r-aero-rad_sec"),
        "surfaces": g("fcs/aileron-pos-rad", "fcs/elevator-pos-rad", "fcs/rudder-pos-rad"),
        "f_aero_n": g("forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs") * LBS_N,
        "f_ext_n": g("forces/fbx-external-lbs", "forces/fby-external-lbs", "forces/fbz-external-lbs") * LBS_N,
        "m_aero_nm": g("moments/l-aero-lbsft", "moments/m-aero-lbsft", "moments/n-aero-lbsft") * FT_LBF_NM,
        "rate_dot": g("accelerations/pdot-rad_sec2", "accelerations/qdot-rad_sec2", "accelerations/rdot-rad_sec2"),
    }


@pytest.fixture(scope="module")
def samples() -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    fdm = JsbsimPlant(PlantConfig()).fdm
    fdm["ic/lat-geod-deg"], fdm["ic/long-gc-deg"] = 47.397742, 8.545594
    s = _random_states(np.random.default_rng(20261212), N_SAMPLES)
    rows = [_jsbsim_at(fdm, s, i) for i in range(N_SAMPLES)]
    j = {k: np.array([r[k] for r in rows]) for k in rows[0]}
    return s, j


def test_jsbsim_sees_the_requested_state(samples) -> None:
    s, j = samples
    np.testing.assert_allclose(j["V"], s["V"], rtol=1e-9)
    np.testing.assert_allclose(j["alpha"], s["alpha"], atol=1e-9)
    np.testing.assert_allclose(j["beta"], s["beta"], atol=1e-9)
    np.testing.assert_allclose(j["rates_aero"], s["rates"], atol=1e-9)  # no wind, no turbulence
    np.testing.assert_allclose(j["surfaces"], s["cmd_norm"] * math.radians(25.0), atol=1e-9)


def test_aero_forces_equal_eq5(samples) -> None:
    s, j = samples
    f = plant_model.aero_forces(AEROSONDE, j["rho"], s["V"], s["alpha"], s["beta"])
    wind = np.stack([-f.drag_n, f.side_n, -f.lift_n], -1)  # wind axes: x along V, z down
    r_bw = np.einsum("nij,njk->nik", rot_y(s["alpha"]), rot_z(-s["beta"]))  # body-from-wind
    expected_body = np.einsum("nij,nj->ni", r_bw, wind)
    scale = 0.5 * j["rho"] * s["V"] ** 2 * AEROSONDE.wing_area_m2
    err = np.abs(j["f_aero_n"] - expected_body) / scale[:, None]
    assert err.max() < 1e-6, f"worst relative force error {err.max():.3g}"


def test_thrust_equals_propeller_model(samples) -> None:
    s, j = samples
    t = plant_model.thrust_n(AEROSONDE, j["rho"], s["V"], s["throttle"])
    np.testing.assert_allclose(j["f_ext_n"][:, 0], t, rtol=1e-6, atol=1e-6 * np.abs(t).max())
    np.testing.assert_array_equal(j["f_ext_n"][:, 1:], 0.0)  # along body x through the CG


def test_aero_moments_equal_eq5(samples) -> None:
    s, j = samples
    u = s["cmd_norm"] * math.radians(25.0)
    m = plant_model.aero_moments(AEROSONDE, j["rho"], s["V"], s["alpha"], s["beta"], s["rates"], u)
    expected = np.stack([m.roll_nm, m.pitch_nm, m.yaw_nm], -1)
    scale = 0.5 * j["rho"] * s["V"] ** 2 * AEROSONDE.wing_area_m2 * AEROSONDE.span_m
    err = np.abs(j["m_aero_nm"] - expected) / scale[:, None]
    assert err.max() < 1e-6, f"worst relative moment error {err.max():.3g}"


def test_body_rate_derivatives_equal_f2_plus_g2_u(samples) -> None:
    s, j = samples
    u = s["cmd_norm"] * math.radians(25.0)
    expected = plant_model.rate_derivative(AEROSONDE, j["rho"], s["V"], s["alpha"], s["beta"], s["rates"], u)
    err = np.abs(j["rate_dot"] - expected)
    tol = 1e-3 + 1e-6 * np.abs(expected)
    worst = int(np.argmax((err / tol).max(axis=1)))
    assert np.all(err < tol), f"sample {worst}: JSBSim {j['rate_dot'][worst]} vs f2+g2u {expected[worst]}"
    assert np.abs(expected).max() > 10.0  # the test spans real dynamics, not a trivial zero


def test_conformance_catches_a_wrong_coefficient(samples) -> None:
    """The comparison is sharp: a 1 % change of one coefficient is far outside the tolerance."""
    s, j = samples
    from dataclasses import replace
    wrong = replace(AEROSONDE, Cndr=AEROSONDE.Cndr * 1.01)
    u = s["cmd_norm"] * math.radians(25.0)
    expected = plant_model.rate_derivative(wrong, j["rho"], s["V"], s["alpha"], s["beta"], s["rates"], u)
    assert np.abs(j["rate_dot"] - expected).max() > 1e-2
