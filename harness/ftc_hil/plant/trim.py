"""Trim: for an airspeed, altitude and flight-path angle find alpha, elevator, throttle
(and aileron/rudder for zero sideslip, wings level).

Two answers, kept apart because they use different densities:
- `trim_eq5`: the paper's model (plant_model) at a density you give (the book's 1.2682 kg/m^3
  gives alpha 5.36 deg, elevator -6.75 deg, throttle 0.334 at 25 m/s level).
- `trim_jsbsim`: the JSBSim airframe itself at JSBSim's standard-atmosphere density at the
  altitude (1.1901 kg/m^3 at 300 m). JSBSim's own trimmer runs first (longitudinal mode,
  `simulation/do_simple_trim = 0`: alpha, throttle, pitch trim for wdot, udot, qdot; the
  airframe's zero-power motor gives it a throttle to move), started from the eq. 5 answer at
  JSBSim's density. Its tolerance is loose (udot to 1e-3 ft/s^2) and it leaves pdot, rdot
  alone, so a Newton iteration on JSBSim's own accelerations (udot, wdot, qdot, pdot, rdot
  from run_ic, unknowns alpha, elevator, throttle, aileron, rudder, wings level) polishes
  it to 1e-9. If JSBSim's trimmer fails, the Newton iteration starts from the eq. 5 answer.
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import jsbsim
import numpy as np

from ftc_hil.plant import plant_model
from ftc_hil.plant.airframe import STANDARD_GRAVITY_MPS2, AirframeParams
from ftc_hil.plant.units import FT_M, SLUGFT3_KGPM3
from ftc_hil.plant.wind_axes import body_euler_from_wind_axes, rot_x, rot_y, rot_z

_NEWTON_MAX_ITER = 20


class TrimError(RuntimeError):
    """The trim did not converge: the request is outside what the airframe can fly."""


@dataclass(frozen=True)
class FlightCondition:
    """A full initial state for JSBSim (air-relative angles; wind is added to get ground speed)."""

    airspeed_mps: float
    altitude_m: float
    lat_deg: float
    lon_deg: float
    heading_rad: float  # chi, air-relative course
    gamma_rad: float  # air-relative flight-path angle
    mu_rad: float
    alpha_rad: float
    beta_rad: float
    wind_ned_mps: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rates_radps: tuple[float, float, float] = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class TrimResult:
    airspeed_mps: float
    altitude_m: float
    gamma_rad: float
    alpha_rad: float
    beta_rad: float
    aileron_rad: float
    elevator_rad: float
    rudder_rad: float
    throttle: float
    density_kgpm3: float
    method: str  # "eq5", "jsbsim-trimmer+newton" or "jsbsim-newton" (JSBSim's trimmer failed)
    iterations: int  # Newton iterations
    residual: float  # largest |acceleration| left: m/s^2 (translational) or rad/s^2 (rotational)
    # JSBSim's own trimmer's answer (alpha rad, elevator rad, throttle) before the polish, if it converged
    jsbsim_trimmer: tuple[float, float, float] | None = None

    def norm_controls(self, surface_limit_rad: float) -> tuple[float, float, float, float]:
        """(aileron, elevator, rudder) in [-1, 1] at +-surface_limit_rad, and throttle."""
        return (self.aileron_rad / surface_limit_rad, self.elevator_rad / surface_limit_rad,
                self.rudder_rad / surface_limit_rad, self.throttle)


def _newton(residual_fn: Callable[[np.ndarray], np.ndarray], x0: np.ndarray, steps: np.ndarray,
            tol: float) -> tuple[np.ndarray, int, float]:
    """Newton with a forward-difference Jacobian; returns (x, iterations, max |residual|)."""
    x = np.array(x0, dtype=float)
    r = residual_fn(x)
    for it in range(1, _NEWTON_MAX_ITER + 1):
        if np.max(np.abs(r)) < tol:
            return x, it - 1, float(np.max(np.abs(r)))
        jac = np.empty((r.size, x.size))
        for j in range(x.size):
            xp = x.copy()
            xp[j] += steps[j]
            jac[:, j] = (residual_fn(xp) - r) / steps[j]
        try:
            x = x - np.linalg.solve(jac, r)
        except np.linalg.LinAlgError:
            raise TrimError(f"trim failed: singular Jacobian at iteration {it} "
                            f"(x = {np.round(x, 4).tolist()})") from None
        r = residual_fn(x)
        if not np.all(np.isfinite(r)):
            raise TrimError(f"trim failed: non-finite residual at iteration {it}")
    if np.max(np.abs(r)) < tol:
        return x, _NEWTON_MAX_ITER, float(np.max(np.abs(r)))
    raise TrimError(f"trim did not converge: residual {np.max(np.abs(r)):.3g} after {_NEWTON_MAX_ITER} iterations")


def trim_eq5(ap: AirframeParams, airspeed_mps: float, gamma_rad: float, density_kgpm3: float,
             altitude_m: float = float("nan"), gravity_mps2: float = STANDARD_GRAVITY_MPS2) -> TrimResult:
    """Trim of the paper's model (eqs. 1-12): V' = gamma' = q' = 0 and p' = r' = 0 at beta = 0,
    mu = 0, p = q = r = 0."""
    rates = np.zeros(3)

    def residual(x: np.ndarray) -> np.ndarray:
        alpha, de, thr, da, dr = x
        v_dot, _chi_dot, gamma_dot = plant_model.path_rates(ap, density_kgpm3, airspeed_mps, 0.0, alpha, 0.0,
                                                            gamma_rad, thr, gravity_mps2)
        w_dot = plant_model.rate_derivative(ap, density_kgpm3, airspeed_mps, alpha, 0.0, rates,
                                            np.array([da, de, dr]))
        return np.array([v_dot, gamma_dot * airspeed_mps, w_dot[1], w_dot[0], w_dot[2]])

    x0 = np.array([0.05, -0.1, 0.4, 0.0, 0.0])
    try:
        x, its, res = _newton(residual, x0, np.full(5, 1e-6), 1e-10)
    except TrimError as e:
        raise TrimError(f"eq. 5 model: no trim at {airspeed_mps} m/s, "
                        f"gamma {math.degrees(gamma_rad):.3g} deg ({e})") from None
    return TrimResult(airspeed_mps=airspeed_mps, altitude_m=altitude_m, gamma_rad=gamma_rad, alpha_rad=float(x[0]),
                      beta_rad=0.0, aileron_rad=float(x[3]), elevator_rad=float(x[1]), rudder_rad=float(x[4]),
                      throttle=float(x[2]), density_kgpm3=density_kgpm3, method="eq5", iterations=its, residual=res)


def set_flight_condition(fdm: jsbsim.FGFDMExec, fc: FlightCondition) -> None:
    """Write `fc` into JSBSim's initial conditions and run_ic (no time passes)."""
    euler = body_euler_from_wind_axes(fc.mu_rad, fc.alpha_rad, fc.beta_rad, fc.heading_rad, fc.gamma_rad)
    phi, theta, psi = float(euler[0]), float(euler[1]), float(euler[2])
    ca, sa, cb, sb = math.cos(fc.alpha_rad), math.sin(fc.alpha_rad), math.cos(fc.beta_rad), math.sin(fc.beta_rad)
    v_air_body = np.array([ca * cb, sb, sa * cb]) * fc.airspeed_mps
    # ground velocity in body axes = air velocity + wind (rotated into body)
    r_bn = rot_x(phi) @ rot_y(theta) @ rot_z(psi)
    v_ground_body = v_air_body + r_bn @ np.asarray(fc.wind_ned_mps, dtype=float)
    fdm["ic/lat-geod-deg"] = fc.lat_deg
    fdm["ic/long-gc-deg"] = fc.lon_deg
    fdm["ic/h-sl-ft"] = fc.altitude_m / FT_M
    fdm["ic/phi-rad"] = phi
    fdm["ic/theta-rad"] = theta
    fdm["ic/psi-true-rad"] = psi % (2 * math.pi)
    fdm["ic/u-fps"] = v_ground_body[0] / FT_M
    fdm["ic/v-fps"] = v_ground_body[1] / FT_M
    fdm["ic/w-fps"] = v_ground_body[2] / FT_M
    fdm["ic/p-rad_sec"] = fc.rates_radps[0]
    fdm["ic/q-rad_sec"] = fc.rates_radps[1]
    fdm["ic/r-rad_sec"] = fc.rates_radps[2]
    if not fdm.run_ic():
        raise TrimError("JSBSim rejected the initial condition (run_ic returned false)")
    # run_ic copies the IC's wind (horizontal only, ic/vw-* are read-only) into the atmosphere,
    # so the wind goes in afterwards, then one zero-length step recomputes alpha, beta, forces
    # and accelerations with it (what run_ic itself does, without resetting the wind).
    wn, we, wd = fc.wind_ned_mps
    fdm["atmosphere/wind-north-fps"] = wn / FT_M
    fdm["atmosphere/wind-east-fps"] = we / FT_M
    fdm["atmosphere/wind-down-fps"] = wd / FT_M
    fdm.suspend_integration()
    fdm.run()
    fdm.resume_integration()


def set_surfaces_rad(fdm: jsbsim.FGFDMExec, ap: AirframeParams, aileron_rad: float, elevator_rad: float,
                     rudder_rad: float, throttle: float) -> None:
    lim = ap.surface_limit_rad
    fdm["fcs/aileron-cmd-norm"] = aileron_rad / lim
    fdm["fcs/elevator-cmd-norm"] = elevator_rad / lim
    fdm["fcs/rudder-cmd-norm"] = rudder_rad / lim
    fdm["fcs/throttle-cmd-norm"] = throttle


def trim_jsbsim(fdm: jsbsim.FGFDMExec, ap: AirframeParams, airspeed_mps: float, altitude_m: float, gamma_rad: float,
                lat_deg: float, lon_deg: float, heading_rad: float,
                wind_ned_mps: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> TrimResult:
    """Trim the loaded JSBSim airframe (mu = beta = 0, p = q = r = 0) and leave it there."""

    def condition(alpha: float) -> FlightCondition:
        return FlightCondition(airspeed_mps=airspeed_mps, altitude_m=altitude_m, lat_deg=lat_deg, lon_deg=lon_deg,
                               heading_rad=heading_rad, gamma_rad=gamma_rad, mu_rad=0.0, alpha_rad=alpha,
                               beta_rad=0.0, wind_ned_mps=wind_ned_mps)

    def residual(x: np.ndarray) -> np.ndarray:
        alpha, de, thr, da, dr = (float(v) for v in x)
        set_surfaces_rad(fdm, ap, da, de, dr, thr)
        set_flight_condition(fdm, condition(alpha))
        return np.array([fdm["accelerations/udot-ft_sec2"] * FT_M, fdm["accelerations/wdot-ft_sec2"] * FT_M,
                         fdm["accelerations/qdot-rad_sec2"], fdm["accelerations/pdot-rad_sec2"],
                         fdm["accelerations/rdot-rad_sec2"]])

    set_flight_condition(fdm, condition(0.0))
    rho = fdm["atmosphere/rho-slugs_ft3"] * SLUGFT3_KGPM3
    gravity = fdm["accelerations/gravity-ft_sec2"] * FT_M
    guess = trim_eq5(ap, airspeed_mps, gamma_rad, rho, altitude_m, gravity)
    x0 = np.array([guess.alpha_rad, guess.elevator_rad, guess.throttle, guess.aileron_rad, guess.rudder_rad])
    # JSBSim's trimmer re-runs run_ic, which resets the wind to the IC's (none): run it in still
    # air, where a uniform wind changes nothing air-relative; the polish then adds the wind.
    set_surfaces_rad(fdm, ap, guess.aileron_rad, guess.elevator_rad, guess.rudder_rad, guess.throttle)
    set_flight_condition(fdm, replace(condition(guess.alpha_rad), wind_ned_mps=(0.0, 0.0, 0.0)))
    trimmer = _jsbsim_trimmer(fdm, ap)
    if trimmer is not None:
        x0[:3] = trimmer
    try:
        x, its, res = _newton(residual, x0, np.full(5, 1e-6), 1e-9)
    except TrimError as e:
        raise TrimError(f"JSBSim: no trim at {airspeed_mps} m/s, "
                        f"gamma {math.degrees(gamma_rad):.3g} deg ({e})") from None
    alpha, de, thr, da, dr = (float(v) for v in x)
    if not (abs(de) <= ap.surface_limit_rad and abs(da) <= ap.surface_limit_rad
            and abs(dr) <= ap.surface_limit_rad and 0.0 <= thr <= 1.0):
        raise TrimError(f"no trim inside the limits at {airspeed_mps} m/s, gamma {math.degrees(gamma_rad):.3g} deg: "
                        f"elevator {math.degrees(de):.2f} deg, throttle {thr:.3f}")
    residual(x)  # leave JSBSim at the trimmed point
    return TrimResult(airspeed_mps=airspeed_mps, altitude_m=altitude_m, gamma_rad=gamma_rad, alpha_rad=alpha,
                      beta_rad=0.0, aileron_rad=da, elevator_rad=de, rudder_rad=dr, throttle=thr,
                      density_kgpm3=rho, method="jsbsim-newton" if trimmer is None else "jsbsim-trimmer+newton",
                      iterations=its, residual=res, jsbsim_trimmer=trimmer)


def _jsbsim_trimmer(fdm: jsbsim.FGFDMExec, ap: AirframeParams) -> tuple[float, float, float] | None:
    """JSBSim's own longitudinal trim from the present state: (alpha, elevator rad, throttle),
    or None if it does not converge. Pitch trim is folded back into the elevator command."""
    fdm["fcs/pitch-trim-cmd-norm"] = 0.0
    try:
        fdm["simulation/do_simple_trim"] = 0
    except jsbsim.TrimFailureError:
        fdm["fcs/pitch-trim-cmd-norm"] = 0.0
        return None
    elevator_norm = fdm["fcs/elevator-cmd-norm"] + fdm["fcs/pitch-trim-cmd-norm"]
    fdm["fcs/pitch-trim-cmd-norm"] = 0.0
    return (fdm["aero/alpha-rad"], elevator_norm * ap.surface_limit_rad, fdm["fcs/throttle-cmd-norm"])
