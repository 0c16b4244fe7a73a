"""The JSBSim plant the lockstep loop drives: trim, controls, fault points, fast state reads.

Units at this interface are SI (m, m/s, rad, Pa, K, kg/m^3); JSBSim's slug-ft-s stays inside.
Every property the loop touches is resolved once to a node (`make bench`: plant_state_read).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from math import cos, sin
from pathlib import Path

import jsbsim

from ftc_hil import paths
from ftc_hil.plant.airframe import AEROSONDE, AirframeParams
from ftc_hil.plant.state import PlantError, PlantState
from ftc_hil.plant.trim import FlightCondition, TrimResult, set_flight_condition, trim_jsbsim
from ftc_hil.plant.units import FT_M, KNOT_MPS, PSF_PA, RANKINE_K, SLUGFT3_KGPM3

SURFACES = ("aileron", "elevator", "rudder")
TURBULENCE_TUSTIN = 4  # JSBSim atmosphere/turb-type: 3 = Milspec Dryden, 4 = Milspec Tustin
INTEGRATOR_AB2 = 3  # JSBSim simulation/integrator/*: 1 Euler, 2 trapezoidal, 3 AB2, 4 AB3


def milspec_wind_at_20ft_mps(severity: int) -> float:
    """MIL-F-8785C low-altitude reference wind W20 for a JSBSim severity index (1-2 light
    15 kt, 3-4 moderate 30 kt, 5-7 severe 45 kt). JSBSim scales turbulence below 1000 ft
    by W20 alone, so with no mean wind the severity must bring its own W20."""
    if severity <= 0:
        return 0.0
    return (15.0 if severity <= 2 else 30.0 if severity <= 4 else 45.0) * KNOT_MPS


@dataclass(frozen=True)
class PlantConfig:
    jsbsim_root: Path = paths.JSBSIM_ROOT
    aircraft: str = "ftc_aerosonde"
    rate_hz: float = 1000.0
    turbulence_severity: int = 0  # JSBSim Milspec/Tustin severity 0..7 (0 = off)
    turbulence_seed: int = 0      # JSBSim's random seed (simulation/randomseed); 0 is JSBSim's own default
    wind_ned_mps: tuple[float, float, float] = (0.0, 0.0, 0.0)
    airframe: AirframeParams = AEROSONDE  # the numbers the XML carries (for trim and limits)


@dataclass(frozen=True)
class InitialCondition:
    airspeed_mps: float = 25.0
    altitude_m: float = 300.0
    gamma_rad: float = 0.0
    heading_rad: float = 0.0
    lat_deg: float = 47.397742  # PX4 SITL home
    lon_deg: float = 8.545594
    mu_offset_rad: float = 0.0  # start off trim by these (air-relative, velocity vector kept)
    alpha_offset_rad: float = 0.0
    beta_offset_rad: float = 0.0


_STATE_PROPS = (
    "simulation/sim-time-sec",
    "attitude/phi-rad", "attitude/theta-rad", "attitude/psi-rad",
    "velocities/p-rad_sec", "velocities/q-rad_sec", "velocities/r-rad_sec",
    "velocities/v-north-fps", "velocities/v-east-fps", "velocities/v-down-fps",
    "forces/fbx-total-lbs", "forces/fby-total-lbs", "forces/fbz-total-lbs",  # all but weight
    "inertia/mass-slugs", "accelerations/udot-ft_sec2", "accelerations/vdot-ft_sec2", "accelerations/wdot-ft_sec2",
    "velocities/u-fps", "velocities/v-fps", "velocities/w-fps",
    "position/lat-geod-deg", "position/long-gc-deg", "position/h-sl-meters",
    "velocities/vt-fps", "aero/alpha-rad", "aero/beta-rad", "flight-path/gamma-rad",
    "fcs/aileron-pos-rad", "fcs/elevator-pos-rad", "fcs/rudder-pos-rad", "fcs/throttle-pos-norm",
    "atmosphere/P-psf", "atmosphere/T-R", "atmosphere/rho-slugs_ft3", "aero/qbar-psf",
    "atmosphere/total-wind-north-fps", "atmosphere/total-wind-east-fps", "atmosphere/total-wind-down-fps",
)
_CONTROL_PROPS = ("fcs/aileron-cmd-norm", "fcs/elevator-cmd-norm", "fcs/rudder-cmd-norm", "fcs/throttle-cmd-norm")


_new_state = PlantState._make


def _check_surface(surface: str) -> None:
    if surface not in SURFACES:
        raise ValueError(f"unknown surface {surface!r}: expected one of {', '.join(SURFACES)}")


def _node(pm: jsbsim.FGPropertyManager, path: str) -> jsbsim.FGPropertyNode:
    """The property node at path; the airframe defines every one the plant reads or sets."""
    node = pm.get_node(path)
    if node is None:
        raise PlantError(f"JSBSim property {path} does not exist in the airframe")
    return node


class JsbsimPlant:
    def __init__(self, config: PlantConfig) -> None:
        if not (config.rate_hz > 0 and math.isfinite(config.rate_hz)):
            raise ValueError(f"PlantConfig.rate_hz = {config.rate_hz!r}: must be a positive number")
        severity = config.turbulence_severity
        if not 0 <= int(severity) <= 7 or int(severity) != severity:
            raise ValueError(f"PlantConfig.turbulence_severity = {severity!r}: must be an integer 0..7")
        model = Path(config.jsbsim_root) / "aircraft" / config.aircraft / f"{config.aircraft}.xml"
        if not model.is_file():
            raise PlantError(f"JSBSim airframe not found: {model}")
        self._config = config
        # keep JSBSim quiet; its stub leaves FGJSBBase.__init__ unannotated
        jsbsim.FGJSBBase().debug_lvl = 0  # type: ignore[no-untyped-call]
        self._fdm = jsbsim.FGFDMExec(str(config.jsbsim_root), None)
        self._fdm.set_debug_level(0)
        self._fdm.disable_output()  # no output directives: nothing written to the cwd
        if not self._fdm.load_model(config.aircraft):
            raise PlantError(f"JSBSim could not load {model}")
        self._fdm.set_dt(1.0 / config.rate_hz)
        self._fdm["simulation/randomseed"] = config.turbulence_seed   # the gusts' sequence
        # JSBSim integrates rotation with rectangular Euler by default: the attitude then lags
        # the rates by half a step (eq. 1 then off by more than 1e-3 rad/s in a doublet, see the tests in
        # tests/test_plant_conformance.py). Adams-Bashforth 2, its default for the translational
        # rates, makes it second order at the same cost.
        self._fdm["simulation/integrator/rate/rotational"] = INTEGRATOR_AB2
        self._fdm["simulation/integrator/position/rotational"] = INTEGRATOR_AB2
        pm = self._fdm.get_property_manager()
        self._state_nodes = tuple(_node(pm, p) for p in _STATE_PROPS)
        self._control_nodes = tuple(_node(pm, p) for p in _CONTROL_PROPS)
        self._get = tuple(n.get_double_value for n in self._state_nodes)
        self._set_controls = tuple(n.set_double_value for n in self._control_nodes)
        self._run = self._fdm.run
        self._vt_node = _node(pm, "velocities/vt-fps")
        self._started = False

    @property
    def fdm(self) -> jsbsim.FGFDMExec:
        """The JSBSim executive, for tests and tools that need a property this class does not carry."""
        return self._fdm

    @property
    def state_nodes(self) -> tuple[jsbsim.FGPropertyNode, ...]:
        """The nodes state() reads, in its order (_STATE_PROPS): the plant stepper reads them too."""
        return self._state_nodes

    @property
    def control_nodes(self) -> tuple[jsbsim.FGPropertyNode, ...]:
        """The aileron, elevator, rudder and throttle command nodes set_controls sets."""
        return self._control_nodes

    def start(self, ic: InitialCondition) -> TrimResult:
        """Trim at ic (turbulence off), then start there, off trim by ic's offsets."""
        fdm, ap = self._fdm, self._config.airframe
        fdm["atmosphere/turb-type"] = 0
        for s in SURFACES:
            self.set_surface_fault(s, 1.0, 0.0)
            self.set_surface_stuck(s, False)
            self.set_surface_off(s, False)
        result = trim_jsbsim(fdm, ap, ic.airspeed_mps, ic.altitude_m, ic.gamma_rad, ic.lat_deg, ic.lon_deg,
                             ic.heading_rad, self._config.wind_ned_mps)
        self._start_condition = FlightCondition(
            airspeed_mps=ic.airspeed_mps, altitude_m=ic.altitude_m, lat_deg=ic.lat_deg, lon_deg=ic.lon_deg,
            heading_rad=ic.heading_rad, gamma_rad=ic.gamma_rad, mu_rad=ic.mu_offset_rad,
            alpha_rad=result.alpha_rad + ic.alpha_offset_rad, beta_rad=ic.beta_offset_rad,
            wind_ned_mps=self._config.wind_ned_mps)
        if ic.mu_offset_rad or ic.alpha_offset_rad or ic.beta_offset_rad:
            set_flight_condition(fdm, self._start_condition)
        if self._config.turbulence_severity:
            fdm["atmosphere/turb-type"] = TURBULENCE_TUSTIN
            fdm["atmosphere/turbulence/milspec/severity"] = self._config.turbulence_severity
            w20_mps = max(math.hypot(*self._config.wind_ned_mps[:2]),
                          milspec_wind_at_20ft_mps(self._config.turbulence_severity))
            fdm["atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps"] = w20_mps / FT_M
        self._started = True
        return result

    def relocate(self, lat_deg: float, lon_deg: float, altitude_m: float) -> None:
        """The start condition again (attitude, air velocity, offsets), at another place: an
        autopilot that needs time to boot sees the plant held there, moving, while it waits
        (ftc_hil.run.px4_runner), and the flight starts where that hold has brought it."""
        if not self._started:
            raise PlantError("JsbsimPlant.relocate before start(): trim first")
        set_flight_condition(self._fdm, replace(self._start_condition, lat_deg=lat_deg, lon_deg=lon_deg,
                                                altitude_m=altitude_m))

    def set_controls(self, aileron_norm: float, elevator_norm: float, rudder_norm: float, throttle: float) -> None:
        """Commands u0: surfaces in [-1, 1] (1 = 25 deg, clipped there), throttle in [0, 1]."""
        sa, se, sr, st = self._set_controls
        sa(aileron_norm)
        se(elevator_norm)
        sr(rudder_norm)
        st(throttle)

    def set_surface_fault(self, surface: str, effectiveness: float, bias_rad: float) -> None:
        """Plant-side fault point (paper eq. 13): applied = effectiveness * commanded + bias."""
        _check_surface(surface)
        if not (0.0 <= effectiveness <= 1.0):
            raise ValueError(f"{surface} effectiveness = {effectiveness!r}: must be in [0, 1]")
        if not math.isfinite(bias_rad):
            raise ValueError(f"{surface} bias_rad = {bias_rad!r}: must be finite")
        self._fdm[f"fcs/{surface}-effectiveness"] = effectiveness
        self._fdm[f"fcs/{surface}-bias-rad"] = bias_rad

    def set_surface_stuck(self, surface: str, stuck: bool) -> None:
        """JSBSim's own malfunction: the surface holds its present position."""
        _check_surface(surface)
        self._fdm[f"fcs/{surface}-actuator/malfunction/fail_stuck"] = 1.0 if stuck else 0.0

    def set_surface_off(self, surface: str, off: bool) -> None:
        """JSBSim's own malfunction: the surface goes to neutral (fail_zero)."""
        _check_surface(surface)
        self._fdm[f"fcs/{surface}-actuator/malfunction/fail_zero"] = 1.0 if off else 0.0

    def step(self, n: int = 1) -> None:
        if not self._started:
            raise PlantError("JsbsimPlant.step before start(): trim first")
        run = self._run
        for _ in range(n):
            run()
        if not math.isfinite(self._vt_node.get_double_value()):
            raise PlantError(f"JSBSim state diverged (airspeed not finite) at t = {self.time_s:.3f} s")

    @property
    def time_s(self) -> float:
        return self._get[0]()

    def state(self) -> PlantState:
        (t_s, phi, theta, psi, p, q, r, vn, ve, vd, fx, fy, fz, mass, udot, vdot, wdot, u, v, w, lat, lon, h,
         vt, alpha, beta, gamma, da, de, dr, thr, pressure, temperature, rho, qbar, wind_n, wind_e,
         wind_d) = self._get
        phi_rad, theta_rad, psi_rad = phi(), theta(), psi()
        hp, ht, hs = 0.5 * phi_rad, 0.5 * theta_rad, 0.5 * psi_rad
        cp, sp, ct, st, cs, ss = cos(hp), sin(hp), cos(ht), sin(ht), cos(hs), sin(hs)
        qw, qx, qy, qz = (cp * ct * cs + sp * st * ss, sp * ct * cs - cp * st * ss,
                          cp * st * cs + sp * ct * ss, cp * ct * ss - sp * st * cs)
        if qw < 0.0:  # psi comes in 0..2 pi; keep the quaternion in the w >= 0 hemisphere
            qw, qx, qy, qz = -qw, -qx, -qy, -qz
        ft = FT_M
        # JSBSim's total body force leaves weight out (gravity enters in FGAccelerations): it is
        # exactly what an accelerometer at the CG measures. lbf / slug = ft/s^2.
        k = ft / mass()
        psf = PSF_PA
        # Positional, in field order: no keyword matching per step. Each getter is called once,
        # unrolled (a loop over them costs more than the calls).
        return _new_state((
            t_s(), (qw, qx, qy, qz), (p(), q(), r()), (vn() * ft, ve() * ft, vd() * ft),
            (fx() * k, fy() * k, fz() * k), lat(), lon(), h(),
            vt() * ft, alpha(), beta(), gamma(), (phi_rad, theta_rad, psi_rad),
            (da(), de(), dr()), thr(), pressure() * psf,
            temperature() * RANKINE_K, rho() * SLUGFT3_KGPM3, qbar() * psf,
            (wind_n() * ft, wind_e() * ft, wind_d() * ft),
            (u() * ft, v() * ft, w() * ft), (udot() * ft, vdot() * ft, wdot() * ft)))
