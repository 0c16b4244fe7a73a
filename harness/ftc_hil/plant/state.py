"""The plant as the rest of the harness sees it: one state sample and the plant's error.
Nothing here needs JSBSim, so the loop, the sensors and the log know what a state is without
loading it.
"""
from __future__ import annotations

import math
from typing import NamedTuple


class PlantError(RuntimeError):
    """The plant could not be built or run (bad airframe path, diverged state)."""


class PlantState(NamedTuple):
    """One sample after a step, all of it at time_s: each JSBSim step integrates first and then
    evaluates the models, so forces and accelerations belong to the state they are read with
    (and already see controls set before the step).

    A NamedTuple, not a dataclass: the lockstep loop builds one per control step, and a tuple
    builds about ten times faster than a frozen dataclass (`make bench`: plant_state_read);
    it is as immutable."""

    time_s: float
    q_body_to_ned: tuple[float, float, float, float]  # (w, x, y, z)
    rates_body_radps: tuple[float, float, float]  # (p, q, r), relative to the Earth
    vel_ned_mps: tuple[float, float, float]  # ground velocity
    specific_force_body_mps2: tuple[float, float, float]  # what an accelerometer at the CG reads
    lat_deg: float
    lon_deg: float
    alt_msl_m: float
    airspeed_mps: float  # true airspeed
    alpha_rad: float
    beta_rad: float
    gamma_rad: float  # JSBSim's flight-path angle (ground-relative)
    euler_rad: tuple[float, float, float]  # (phi, theta, psi)
    surfaces_rad: tuple[float, float, float]  # applied (aileron, elevator, rudder)
    throttle: float
    pressure_pa: float
    temperature_k: float
    density_kgpm3: float
    qbar_pa: float
    wind_ned_mps: tuple[float, float, float]  # mean wind + turbulence
    vel_body_mps: tuple[float, float, float]  # ground velocity in body axes (u, v, w)
    vel_body_dot_mps2: tuple[float, float, float]  # JSBSim's body-frame derivative (u', v', w')

    @property
    def accel_ned_mps2(self) -> tuple[float, float, float]:
        """Kinematic acceleration, d/dt of vel_ned_mps (the NED frame's transport rate, ~1e-4, left
        out): d/dt (R_nb v_b) = R_nb (v_b' + w x v_b), with JSBSim's own body-frame v_b' (it holds
        gravity, Coriolis and centrifugal terms). Computed on demand: the loop never needs it."""
        p_, q_, r_ = self.rates_body_radps
        ub, vb, wb = self.vel_body_mps
        udot, vdot, wdot = self.vel_body_dot_mps2
        dx = udot + q_ * wb - r_ * vb
        dy = vdot + r_ * ub - p_ * wb
        dz = wdot + p_ * vb - q_ * ub
        phi, theta, psi = self.euler_rad
        cph, sph, cth, sth = math.cos(phi), math.sin(phi), math.cos(theta), math.sin(theta)
        cps, sps = math.cos(psi), math.sin(psi)
        an = cth * cps * dx + (sph * sth * cps - cph * sps) * dy + (cph * sth * cps + sph * sps) * dz
        ae = cth * sps * dx + (sph * sth * sps + cph * cps) * dy + (cph * sth * sps - sph * cps) * dz
        ad = -sth * dx + sph * cth * dy + cph * cth * dz
        return (an, ae, ad)
