"""Physical consistency of the simulator messages PX4 reads (ftc_hil.plant.sensors) against JSBSim states."""
from __future__ import annotations

import math
import os
from dataclasses import replace

import numpy as np
import pytest

os.environ.setdefault("MAVLINK20", "1")

from pymavlink.dialects.v20 import common as mavlink

from ftc_hil.plant import sensors
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig

G = sensors.G0_MPS2
EARTH_RADIUS_GEOPOTENTIAL_M = 6356766.0  # ISA's radius for geopotential altitude
WGS84_A_M = 6378137.0
WGS84_E2 = 6.69437999014e-3


def _plant(**ic: float) -> tuple[JsbsimPlant, object]:
    plant = JsbsimPlant(PlantConfig())
    plant.start(InitialCondition(**ic))
    return plant, plant.state()


def _manoeuvre_states(n_states: int = 40) -> list:
    """States of a flight with the surfaces moving (rolling, pitching, yawing), 1 per 0.1 s."""
    plant, _ = _plant()
    states = []
    for k in range(n_states):
        t = 0.1 * k
        plant.set_controls(0.3 * math.sin(1.3 * t), -0.27 + 0.15 * math.sin(0.9 * t), 0.2 * math.sin(2.1 * t), 0.4)
        plant.step(100)
        states.append(plant.state())
    return states


@pytest.fixture(scope="module")
def manoeuvre() -> list:
    return _manoeuvre_states()


def _body_minus_gravity(st) -> tuple[float, float, float]:
    a = st.accel_ned_mps2
    return sensors.ned_to_body(st.q_body_to_ned, (a[0], a[1], a[2] - G))


def test_accelerometer_in_steady_level_flight_is_gravity_only() -> None:
    _, st = _plant(airspeed_mps=25.0)
    f = sensors.hil_sensor_fields(st)[0:3]
    theta = st.euler_rad[1]
    assert math.sqrt(sum(x * x for x in f)) == pytest.approx(G, rel=2e-3)
    assert f[0] == pytest.approx(G * math.sin(theta), abs=0.03)
    assert f[1] == pytest.approx(0.0, abs=0.01)
    assert f[2] == pytest.approx(-G * math.cos(theta), abs=0.03)


def test_accelerometer_is_kinematic_acceleration_minus_gravity(manoeuvre: list) -> None:
    worst = 0.0
    for st in manoeuvre:
        f = sensors.hil_sensor_fields(st)[0:3]
        expected = _body_minus_gravity(st)
        worst = max(worst, max(abs(a - b) for a, b in zip(f, expected, strict=True)))
    assert worst < 0.05  # m/s^2; JSBSim's Earth-rate and transport terms are ~1e-3
    spread = max(abs(sensors.hil_sensor_fields(st)[2] + G) for st in manoeuvre)
    assert spread > 0.5  # the manoeuvre really loaded the airframe


def _px4_gyro_counts(sent: float) -> int:
    """What PX4's simulator_mavlink keeps of a HIL_SENSOR gyro 0 value: float32 divided by its
    FIFO scale (math::radians(2000.f / 32768.f)), truncated toward zero into an int16."""
    scale = np.float32(np.float32(2000.0 / 32768.0) * np.float32(math.pi / 180.0))
    return int(np.float32(sent) / scale)


def _inertial_rates(st) -> tuple[float, float, float]:
    e = sensors.earth_rate_body_radps(st.q_body_to_ned, st.lat_deg, sensors.DEFAULT_CONFIG.earth_rate_radps)
    w = st.rates_body_radps
    return (w[0] + e[0], w[1] + e[1], w[2] + e[2])


def test_gyro_and_state_quaternion_agree_with_state(manoeuvre: list) -> None:
    count = sensors.DEFAULT_CONFIG.gyro_count_radps
    for st in manoeuvre:
        s = sensors.hil_sensor_fields(st)
        q = sensors.hil_state_quaternion_fields(st)
        # The gyro reads inertial rates; what PX4 keeps of them is the nearest count.
        assert [_px4_gyro_counts(v) for v in s[3:6]] == [round(w / count) for w in _inertial_rates(st)]
        assert q[0:4] == st.q_body_to_ned
        assert q[4:7] == st.rates_body_radps
        for i in range(3):  # mG, rounded
            assert q[15 + i] == pytest.approx(s[i] * 1000.0 / G, abs=0.51)
            assert q[10 + i] == pytest.approx(st.vel_ned_mps[i] * 100.0, abs=0.51)
        assert q[14] == pytest.approx(st.airspeed_mps * 100.0, abs=0.51)
        assert q[13] < q[14]  # indicated below true at 300 m


def test_gyro_reads_the_earths_rotation() -> None:
    """EKF2 subtracts the Earth's rotation from the gyro; JSBSim's rates are Earth-relative."""
    _, st = _plant(airspeed_mps=25.0)
    still = st._replace(rates_body_radps=(0.0, 0.0, 0.0))
    cfg = replace(sensors.DEFAULT_CONFIG, gyro_count_radps=0.0)
    w = sensors.hil_sensor_fields(still, cfg)[3:6]
    lat = math.radians(st.lat_deg)
    omega = cfg.earth_rate_radps
    assert math.sqrt(sum(x * x for x in w)) == pytest.approx(omega, rel=1e-9)
    # Rotated back to NED it is (Omega cos(lat), 0, -Omega sin(lat)).
    ned = sensors.ned_to_body(_conjugate(st.q_body_to_ned), w)
    assert ned == pytest.approx((omega * math.cos(lat), 0.0, -omega * math.sin(lat)), abs=1e-12)


def _conjugate(q: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
    return (q[0], -q[1], -q[2], -q[3])


@pytest.mark.parametrize("rate_dps", [0.05, -0.3, 0.65, -1.5])
def test_the_rate_px4_integrates_is_unbiased(rate_dps: float) -> None:
    """PX4 truncates each gyro sample to a FIFO count: sent as it is, a rate loses half a count
    (0.03 deg/s) toward zero, which EKF2 integrates into yaw. The harness sends it so that the
    count PX4 keeps is unbiased, also for rates below one count, which the noise dithers."""
    import random
    _, st = _plant(airspeed_mps=25.0)
    rate = math.radians(rate_dps)
    st = st._replace(rates_body_radps=(rate, rate, rate))
    count = sensors.DEFAULT_CONFIG.gyro_count_radps
    raw_cfg = replace(sensors.DEFAULT_CONFIG, gyro_count_radps=0.0)
    mean = {}
    for name, cfg in (("sent", sensors.DEFAULT_CONFIG), ("raw", raw_cfg)):
        rng = random.Random(11)
        n = 20000
        seen = sum(_px4_gyro_counts(sensors.hil_sensor_fields(st, cfg, rng)[5]) for _ in range(n)) * count / n
        mean[name] = math.degrees(seen - _inertial_rates(st)[2])
    assert abs(mean["sent"]) < 0.003, mean                      # deg/s
    assert abs(mean["raw"]) > 0.006 and mean["raw"] * rate_dps < 0, mean   # what PX4 would otherwise see


@pytest.mark.parametrize("alt_m", [100.0, 1000.0, 3000.0])
def test_baro_is_isa_and_pressure_altitude_matches(alt_m: float) -> None:
    _, st = _plant(altitude_m=alt_m)
    s = sensors.hil_sensor_fields(st)
    h_geopotential = EARTH_RADIUS_GEOPOTENTIAL_M * st.alt_msl_m / (EARTH_RADIUS_GEOPOTENTIAL_M + st.alt_msl_m)
    t_isa = sensors.ISA_T0_K - sensors.ISA_LAPSE_KPM * h_geopotential
    p_isa = sensors.ISA_P0_PA * (t_isa / sensors.ISA_T0_K) ** (1.0 / sensors.ISA_EXPONENT)
    assert s[9] * 100.0 == pytest.approx(p_isa, rel=2e-3)       # abs_pressure, hPa
    assert s[12] == pytest.approx(t_isa - 273.15, abs=0.3)      # temperature, degC
    assert s[11] == pytest.approx(h_geopotential, abs=5.0)      # pressure_alt, m
    assert s[11] == pytest.approx(sensors.isa_pressure_altitude_m(st.pressure_pa))


@pytest.mark.parametrize("airspeed_mps", [18.0, 25.0, 32.0])
def test_diff_pressure_is_dynamic_pressure(airspeed_mps: float) -> None:
    _, st = _plant(airspeed_mps=airspeed_mps)
    s = sensors.hil_sensor_fields(st)
    rho_isa = st.pressure_pa / (sensors.ISA_R_JPKGK * st.temperature_k)
    assert st.density_kgpm3 == pytest.approx(rho_isa, rel=3e-3)
    assert s[10] * 100.0 == pytest.approx(0.5 * st.density_kgpm3 * airspeed_mps**2, rel=2e-3)
    # What PX4's airspeed module derives from it (sea-level density) is the indicated airspeed.
    ias = math.sqrt(2.0 * s[10] * 100.0 / sensors.ISA_RHO0_KGPM3)
    assert ias == pytest.approx(sensors.hil_state_quaternion_fields(st)[13] / 100.0, abs=0.02)


def test_magnetometer_is_the_earth_field_in_body_axes(manoeuvre: list) -> None:
    b = sensors.DEFAULT_CONFIG.mag_field_ned_gauss
    b_norm = math.sqrt(sum(x * x for x in b))
    inclination = math.atan2(b[2], math.hypot(b[0], b[1]))
    for st in manoeuvre:
        m = sensors.hil_sensor_fields(st)[6:9]
        assert math.sqrt(sum(x * x for x in m)) == pytest.approx(b_norm, rel=1e-9)
        # The dip seen between the field and the local vertical does not depend on attitude.
        down_body = sensors.ned_to_body(st.q_body_to_ned, (0.0, 0.0, 1.0))
        dip = math.asin(sum(x * y for x, y in zip(m, down_body, strict=True)) / b_norm)
        assert dip == pytest.approx(inclination, abs=1e-9)


@pytest.mark.parametrize("heading_deg", [0.0, 90.0, 225.0])
def test_magnetometer_heading_in_level_flight(heading_deg: float) -> None:
    _, st = _plant(heading_rad=math.radians(heading_deg))
    m = sensors.hil_sensor_fields(st)[6:9]
    # Level the body reading by pitch (roll is zero in trim), then read the magnetic heading.
    theta = st.euler_rad[1]
    mx = m[0] * math.cos(theta) + m[2] * math.sin(theta)
    b = sensors.DEFAULT_CONFIG.mag_field_ned_gauss
    declination = math.atan2(b[1], b[0])
    heading = math.degrees(math.atan2(-m[1], mx) + declination)
    assert (heading - heading_deg + 180.0) % 360.0 - 180.0 == pytest.approx(0.0, abs=0.01)


def test_gps_is_position_and_velocity() -> None:
    plant, st0 = _plant(heading_rad=math.radians(30.0))
    g0 = sensors.hil_gps_fields(st0)
    plant.step(10000)  # 10 s at 1 kHz
    st = plant.state()
    g = sensors.hil_gps_fields(st)
    assert g[0] == round(st.lat_deg * 1e7) and g[1] == round(st.lon_deg * 1e7)
    assert g[2] == round(st.alt_msl_m * 1000.0)
    assert g[5] == pytest.approx(math.hypot(st.vel_ned_mps[0], st.vel_ned_mps[1]) * 100.0, abs=0.51)
    assert g[9] == pytest.approx(math.degrees(math.atan2(st.vel_ned_mps[1], st.vel_ned_mps[0])) * 100.0, abs=1.0)
    assert g[10] == sensors.GPS_FIX_3D and g[11] >= 6
    # Distance flown from the GPS positions, on the WGS-84 ellipsoid, against the speed flown.
    lat = math.radians(st0.lat_deg)
    den = math.sqrt(1.0 - WGS84_E2 * math.sin(lat) ** 2)
    north_m = math.radians((g[0] - g0[0]) * 1e-7) * WGS84_A_M * (1.0 - WGS84_E2) / den**3
    east_m = math.radians((g[1] - g0[1]) * 1e-7) * WGS84_A_M / den * math.cos(lat)
    assert math.hypot(north_m, east_m) == pytest.approx(10.0 * g0[5] / 100.0, rel=0.02)
    assert math.degrees(math.atan2(east_m, north_m)) == pytest.approx(30.0, abs=1.0)


@pytest.mark.parametrize("name, fields", [
    ("HIL_SENSOR", sensors.hil_sensor_fields),
    ("HIL_GPS", sensors.hil_gps_fields),
    ("HIL_STATE_QUATERNION", sensors.hil_state_quaternion_fields),
])
def test_fields_decode_by_name_through_pymavlink(name: str, fields) -> None:
    """The tuples are in wire order: packed as bytes and parsed by pymavlink, names carry the right values."""
    _, st = _plant(heading_rad=math.radians(60.0))
    cls = getattr(mavlink, f"MAVLink_{name.lower()}_message")
    values = list(fields(st))
    kwargs: dict = {"time_usec": 4000}
    for fname, length in zip(cls.ordered_fieldnames[1:], cls.array_lengths[1:], strict=True):
        kwargs[fname] = values[:length] if length else values[0]
        values = values[length or 1:]
    assert values == []
    mav = mavlink.MAVLink(None, srcSystem=1, srcComponent=1)
    msg = mav.parse_char(cls(**kwargs).pack(mav))
    assert msg.get_type() == name
    if name == "HIL_SENSOR":
        assert msg.abs_pressure == pytest.approx(st.pressure_pa / 100.0, rel=1e-6)
        assert msg.diff_pressure == pytest.approx(st.qbar_pa / 100.0, rel=1e-6)
        assert msg.zacc == pytest.approx(st.specific_force_body_mps2[2], rel=1e-6)
        assert msg.fields_updated == sensors.FIELDS_ALL
    elif name == "HIL_GPS":
        assert msg.lat == round(st.lat_deg * 1e7) and msg.fix_type == 3
        assert msg.cog == pytest.approx(6000, abs=5)
    else:
        assert msg.true_airspeed == round(st.airspeed_mps * 100.0)
        assert list(msg.attitude_quaternion) == pytest.approx(list(st.q_body_to_ned), abs=1e-7)


def test_noise_is_zero_mean_with_the_configured_spread() -> None:
    import random
    import statistics
    _, st = _plant()
    cfg = replace(sensors.DEFAULT_CONFIG, gyro_count_radps=0.0)   # the gyro's values before PX4's counting
    exact = sensors.hil_sensor_fields(st, cfg)
    rng = random.Random(7)
    noise = sensors.NoiseConfig()
    samples = [sensors.hil_sensor_fields(st, cfg, rng=rng, noise=noise) for _ in range(4000)]
    for index, sigma in ((0, noise.accel_mps2), (3, noise.gyro_radps), (6, noise.mag_gauss),
                         (9, noise.abs_pressure_pa / 100.0), (10, noise.diff_pressure_pa / 100.0)):
        values = [s[index] - exact[index] for s in samples]
        assert abs(statistics.fmean(values)) < 4.0 * sigma / math.sqrt(len(values))
        assert statistics.pstdev(values) == pytest.approx(sigma, rel=0.06)
    # Pressure altitude follows the pressure that was sent, not the exact one.
    assert all(s[11] == pytest.approx(sensors.isa_pressure_altitude_m(s[9] * 100.0)) for s in samples[:50])
    assert samples[0][13:] == exact[13:]  # fields_updated and id untouched


def test_noise_keeps_steady_flight_readings_from_repeating() -> None:
    """PX4 fails a baro or pitot whose value repeats exactly (DataValidator STALE, airspeed
    data-stuck); a trimmed JSBSim flight is exactly steady, so the noise must break ties."""
    import random
    import struct
    plant, _ = _plant()
    rng = random.Random(3)
    f32 = struct.Struct("<f")
    previous = None
    longest_run = [0, 0, 0]
    run = [0, 0, 0]
    for _ in range(500):
        plant.step(4)
        s = sensors.hil_sensor_fields(plant.state(), rng=rng)
        packed = tuple(f32.pack(v) for v in (s[9], s[10], s[6]))  # as float32 on the wire
        if previous is not None:
            for i, (a, b) in enumerate(zip(packed, previous, strict=True)):
                run[i] = run[i] + 1 if a == b else 0
                longest_run[i] = max(longest_run[i], run[i])
        previous = packed
    # DataValidator flags 100 equal values in a row (VALUE_EQUAL_COUNT_DEFAULT); an occasional
    # float32 tie of the ~977 hPa baro is harmless.
    assert max(longest_run) <= 2
    exact = [sensors.hil_sensor_fields(plant.state())[9] for _ in range(2)]
    assert exact[0] == exact[1]  # without noise the steady flight does repeat
