"""The paper's plant (eqs. 1-12) in numpy: the judge's and the conformance tests' truth.

x1 = [mu, alpha, beta], x2 = [p, q, r], u = [da, de, dr] (rad). Every function
broadcasts: scalars for one sample, arrays (N,) / (N, 3) for many. The control law is
not here (it lives only in the C++ core); this is the model it is designed against.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ftc_hil.plant.airframe import STANDARD_GRAVITY_MPS2, AirframeParams

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class AeroForces:
    """Wind-axes aerodynamic forces (N): lift (up, -z_w), drag (back, -x_w), side (+y_w)."""

    lift_n: FloatArray
    drag_n: FloatArray
    side_n: FloatArray


@dataclass(frozen=True)
class AeroMoments:
    """Body-axes aerodynamic moments about the CG (N m): roll L, pitch M, yaw N."""

    roll_nm: FloatArray
    pitch_nm: FloatArray
    yaw_nm: FloatArray


def _a(x: ArrayLike) -> FloatArray:
    return np.asarray(x, dtype=float)


def dynamic_pressure_pa(rho_kgpm3: ArrayLike, airspeed_mps: ArrayLike) -> FloatArray:
    return 0.5 * _a(rho_kgpm3) * _a(airspeed_mps) ** 2


def aero_forces(ap: AirframeParams, rho_kgpm3: ArrayLike, airspeed_mps: ArrayLike,
                alpha_rad: ArrayLike, beta_rad: ArrayLike) -> AeroForces:
    """Eq. 5: L = qbar S CL, D = qbar S CD, Y = qbar S CY."""
    qs = dynamic_pressure_pa(rho_kgpm3, airspeed_mps) * ap.wing_area_m2
    a, b = _a(alpha_rad), _a(beta_rad)
    return AeroForces(
        lift_n=qs * (ap.CL0 + ap.CLa * a),
        drag_n=qs * (ap.CD0 + ap.CDa * a + ap.CDa2 * a * a),
        side_n=qs * (ap.CY0 + ap.CYb * b),
    )


def aero_moments(ap: AirframeParams, rho_kgpm3: ArrayLike, airspeed_mps: ArrayLike,
                 alpha_rad: ArrayLike, beta_rad: ArrayLike, rates_radps: ArrayLike,
                 surfaces_rad: ArrayLike) -> AeroMoments:
    """Eq. 5: L = qbar S b Cl, M = qbar S c Cm, N = qbar S b Cn (rates, surfaces: (..., 3))."""
    v = _a(airspeed_mps)
    qs = dynamic_pressure_pa(rho_kgpm3, v) * ap.wing_area_m2
    w, u = _a(rates_radps), _a(surfaces_rad)
    p, q, r = w[..., 0], w[..., 1], w[..., 2]
    da, de, dr = u[..., 0], u[..., 1], u[..., 2]
    a, b = _a(alpha_rad), _a(beta_rad)
    bi2v = ap.span_m / (2 * v)
    ci2v = ap.chord_m / (2 * v)
    cl = ap.Cl0 + ap.Clb * b + ap.Clda * da + ap.Cldr * dr + ap.Clp * bi2v * p + ap.Clr * bi2v * r
    cm = ap.Cm0 + ap.Cma * a + ap.Cmde * de + ap.Cmq * ci2v * q
    cn = ap.Cn0 + ap.Cnb * b + ap.Cnda * da + ap.Cndr * dr + ap.Cnp * bi2v * p + ap.Cnr * bi2v * r
    return AeroMoments(roll_nm=qs * ap.span_m * cl, pitch_nm=qs * ap.chord_m * cm, yaw_nm=qs * ap.span_m * cn)


def thrust_n(ap: AirframeParams, rho_kgpm3: ArrayLike, airspeed_mps: ArrayLike, throttle: ArrayLike) -> FloatArray:
    """Propeller (Beard & McLain 1st ed.): T = 0.5 rho S_prop C_prop ((k_motor dt)^2 - V^2)."""
    dt = np.clip(_a(throttle), 0.0, 1.0)
    return 0.5 * _a(rho_kgpm3) * ap.prop_area_m2 * ap.prop_coeff * ((ap.motor_k_mps * dt) ** 2 - _a(airspeed_mps) ** 2)


def g1(alpha_rad: ArrayLike, beta_rad: ArrayLike) -> FloatArray:
    """Eq. 10, shape (..., 3, 3)."""
    a, b = _a(alpha_rad), _a(beta_rad)
    ca, sa, cb, tb = np.cos(a), np.sin(a), np.cos(b), np.tan(b)
    z, o = np.zeros_like(a + b), np.ones_like(a + b)
    return np.stack([
        np.stack([ca / cb, z, sa / cb], -1),
        np.stack([-ca * tb, o, -sa * tb], -1),
        np.stack([sa + z, z, -ca + z], -1),
    ], -2)


def f1(mu_rad: ArrayLike, beta_rad: ArrayLike, gamma_rad: ArrayLike,
       chi_dot_radps: ArrayLike, gamma_dot_radps: ArrayLike) -> FloatArray:
    """Eq. 8 with d1 = chi', d2 = gamma', shape (..., 3)."""
    m, b, g = _a(mu_rad), _a(beta_rad), _a(gamma_rad)
    d1, d2 = _a(chi_dot_radps), _a(gamma_dot_radps)
    tb, cb = np.tan(b), np.cos(b)
    return np.stack([
        d1 * (np.sin(g) + np.cos(g) * np.sin(m) * tb) + d2 * np.cos(m) * tb,
        -(d1 * np.cos(g) * np.sin(m) + d2 * np.cos(m)) / cb,
        d1 * np.cos(g) * np.cos(m) - d2 * np.sin(m),
    ], -1)


def f2(ap: AirframeParams, rho_kgpm3: ArrayLike, airspeed_mps: ArrayLike, alpha_rad: ArrayLike,
       beta_rad: ArrayLike, rates_radps: ArrayLike) -> FloatArray:
    """Eq. 9: the body-rate derivative with the surfaces at zero, shape (..., 3)."""
    c = ap.inertia_terms()
    w = _a(rates_radps)
    p, q, r = w[..., 0], w[..., 1], w[..., 2]
    mom = aero_moments(ap, rho_kgpm3, airspeed_mps, alpha_rad, beta_rad, w, np.zeros_like(w))
    return np.stack([
        c.c1 * q * r + c.c2 * p * q + c.c3 * mom.roll_nm + c.c4 * mom.yaw_nm,
        c.c5 * p * r - c.c6 * (p * p - r * r) + c.c7 * mom.pitch_nm,
        c.c8 * p * q - c.c2 * q * r + c.c4 * mom.roll_nm + c.c9 * mom.yaw_nm,
    ], -1)


def g2(ap: AirframeParams, rho_kgpm3: ArrayLike, airspeed_mps: ArrayLike) -> FloatArray:
    """Eq. 11, shape (..., 3, 3): body-rate derivative per radian of (da, de, dr)."""
    c = ap.inertia_terms()
    qs = dynamic_pressure_pa(rho_kgpm3, airspeed_mps) * ap.wing_area_m2
    qsb, qsc, z = qs * ap.span_m, qs * ap.chord_m, np.zeros_like(qs)
    return np.stack([
        np.stack([qsb * (c.c3 * ap.Clda + c.c4 * ap.Cnda), z, qsb * (c.c3 * ap.Cldr + c.c4 * ap.Cndr)], -1),
        np.stack([z, qsc * c.c7 * ap.Cmde, z], -1),
        np.stack([qsb * (c.c4 * ap.Clda + c.c9 * ap.Cnda), z, qsb * (c.c4 * ap.Cldr + c.c9 * ap.Cndr)], -1),
    ], -2)


def rate_derivative(ap: AirframeParams, rho_kgpm3: ArrayLike, airspeed_mps: ArrayLike, alpha_rad: ArrayLike,
                    beta_rad: ArrayLike, rates_radps: ArrayLike, surfaces_rad: ArrayLike) -> FloatArray:
    """Eq. 7: x2' = f2 + g2 u."""
    x2_dot: FloatArray = (f2(ap, rho_kgpm3, airspeed_mps, alpha_rad, beta_rad, rates_radps)
                          + np.einsum("...ij,...j->...i", g2(ap, rho_kgpm3, airspeed_mps), _a(surfaces_rad)))
    return x2_dot


def path_rates(ap: AirframeParams, rho_kgpm3: ArrayLike, airspeed_mps: ArrayLike, mu_rad: ArrayLike,
               alpha_rad: ArrayLike, beta_rad: ArrayLike, gamma_rad: ArrayLike, throttle: ArrayLike,
               gravity_mps2: float = STANDARD_GRAVITY_MPS2) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Eqs. 3/12 and 4: (V', chi', gamma') from the forces, thrust and gravity."""
    v, m, a, b, g = (_a(x) for x in (airspeed_mps, mu_rad, alpha_rad, beta_rad, gamma_rad))
    f = aero_forces(ap, rho_kgpm3, v, a, b)
    t = thrust_n(ap, rho_kgpm3, v, throttle)
    mv = ap.mass_kg * v
    sm, cm, sa, ca, sb, cb = np.sin(m), np.cos(m), np.sin(a), np.cos(a), np.sin(b), np.cos(b)
    chi_dot = ((f.lift_n * sm + f.side_n * cm) + t * sa * sm - t * ca * sb * cm) / (mv * np.cos(g))
    gamma_dot = ((f.lift_n * cm - f.side_n * sm) + t * ca * sb * sm + t * sa * cm) / mv - gravity_mps2 * np.cos(g) / v
    v_dot = (-f.drag_n + t * ca * cb) / ap.mass_kg - gravity_mps2 * np.sin(g)
    return v_dot, chi_dot, gamma_dot


def path_rates_from_kinematics(v_air_ned_mps: ArrayLike, accel_ned_mps2: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """(chi', gamma') from measured air-relative velocity and acceleration (docs/control-law.md 1)."""
    v, acc = _a(v_air_ned_mps), _a(accel_ned_mps2)
    vn, ve, vd = v[..., 0], v[..., 1], v[..., 2]
    an, ae, ad = acc[..., 0], acc[..., 1], acc[..., 2]
    vh2 = vn * vn + ve * ve
    vh = np.sqrt(vh2)
    chi_dot = (vn * ae - ve * an) / vh2
    gamma_dot = (-ad * vh + vd * (vn * an + ve * ae) / vh) / (vh2 + vd * vd)
    return chi_dot, gamma_dot

