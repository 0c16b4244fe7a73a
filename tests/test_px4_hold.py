"""The plant PX4 sees while it boots (ftc_hil.run.px4_runner.HeldPlant): the start state moving
on at its velocity. No PX4 needed: what is checked is the GNSS position the hold sends.

EKF2 reads the GNSS position on the WGS-84 ellipsoid. A hold whose latitude and longitude move
at its velocity on a sphere would send a position that runs 0.1-0.2 % slower or faster than
the velocity it sends with it (3-5 cm/s at 25 m/s), an inconsistency EKF2 carries into the
flight as a position innovation along the track.
"""
from __future__ import annotations

import math

import pytest

from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig
from ftc_hil.run.px4_runner import WGS84_A_M, WGS84_E2, HeldPlant


def _ecef_m(lat_deg: float, lon_deg: float, alt_m: float) -> tuple[float, float, float]:
    """Geodetic WGS-84 to Earth-centred Earth-fixed, in closed form (no radii of curvature)."""
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    n = WGS84_A_M / math.sqrt(1.0 - WGS84_E2 * math.sin(lat) ** 2)
    return ((n + alt_m) * math.cos(lat) * math.cos(lon), (n + alt_m) * math.cos(lat) * math.sin(lon),
            (n * (1.0 - WGS84_E2) + alt_m) * math.sin(lat))


def _ned_m(lat_deg: float, lon_deg: float, d: tuple[float, float, float]) -> tuple[float, float, float]:
    """An ECEF displacement in the north-east-down axes at (lat, lon)."""
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    sl, cl, so, co = math.sin(lat), math.cos(lat), math.sin(lon), math.cos(lon)
    return (-sl * co * d[0] - sl * so * d[1] + cl * d[2], -so * d[0] + co * d[1],
            -cl * co * d[0] - cl * so * d[1] - sl * d[2])


@pytest.mark.parametrize("heading_deg", [0.0, 30.0, 90.0])
def test_the_held_position_moves_at_the_held_velocity_on_the_wgs84_ellipsoid(heading_deg: float) -> None:
    plant = JsbsimPlant(PlantConfig())
    plant.start(InitialCondition(airspeed_mps=25.0, heading_rad=math.radians(heading_deg)))
    start = plant.state()
    held = HeldPlant(start, 0.004)
    k = 2500                                         # 10 s of hold at 250 Hz, 250 m flown
    st = held.state(k)
    p0 = _ecef_m(start.lat_deg, start.lon_deg, start.alt_msl_m)
    p1 = _ecef_m(st.lat_deg, st.lon_deg, st.alt_msl_m)
    # Midpoint axes: over 250 m the chord and the local axes agree to well below a millimetre.
    moved = _ned_m(0.5 * (start.lat_deg + st.lat_deg), 0.5 * (start.lon_deg + st.lon_deg),
                   tuple(b - a for a, b in zip(p0, p1, strict=True)))
    t_s = k * 0.004
    v = start.vel_ned_mps
    assert moved[0] == pytest.approx(v[0] * t_s, abs=0.002)   # m: a sphere is 0.1-0.3 m off here
    assert moved[1] == pytest.approx(v[1] * t_s, abs=0.002)
    assert st.vel_ned_mps == start.vel_ned_mps and st.rates_body_radps == (0.0, 0.0, 0.0)
