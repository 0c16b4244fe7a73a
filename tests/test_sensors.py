"""Physical consistency of the simulator messages PX4 reads against JSBSim states: the sensor
model as it runs, the compiled plant stepper's (ftc_hil.plant.stepper), its frames decoded."""
from __future__ import annotations

import math
import os
import random
import statistics
import struct
from dataclasses import replace

import numpy as np
import pytest

os.environ.setdefault("MAVLINK20", "1")

from pymavlink.dialects.v20 import common as mavlink

from ftc_hil.link import mavlink_dialect
from ftc_hil.link.sim_link import Decoder, Specs
from ftc_hil.plant import sensors
from ftc_hil.plant.airframe import STANDARD_GRAVITY_MPS2 as G
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig
from ftc_hil.plant.state import PlantState
from ftc_hil.plant.stepper import FrameSettings, PlantStepper

EARTH_RADIUS_GEOPOTENTIAL_M = 6356766.0  # ISA's radius for geopotential altitude
WGS84_A_M = 6378137.0
WGS84_E2 = 6.69437999014e-3
# ISA (ICAO Doc 7488) troposphere
ISA_P0_PA, ISA_T0_K, ISA_LAPSE_KPM, ISA_R_JPKGK, ISA_RHO0_KGPM3 = 101325.0, 288.15, 0.0065, 287.05287, 1.225
ISA_EXPONENT = ISA_R_JPKGK * ISA_LAPSE_KPM / G
SPECS = Specs.from_dialect(mavlink_dialect.load())
COMMAND = (0.0, 0.05, 0.0, 25.0)


def isa_pressure_altitude_m(pressure_pa: float) -> float:
    return ISA_T0_K / ISA_LAPSE_KPM * (1.0 - (pressure_pa / ISA_P0_PA) ** ISA_EXPONENT)


def _plant(**ic: float) -> tuple[JsbsimPlant, PlantState]:
    plant = JsbsimPlant(PlantConfig())
    plant.start(InitialCondition(**ic))
    return plant, plant.state()


def _stepper(plant: JsbsimPlant, cfg: sensors.SensorConfig = sensors.DEFAULT_CONFIG, noise: bool = False,
             seed: int = 1, noise_sd: sensors.NoiseConfig = sensors.DEFAULT_NOISE) -> PlantStepper:
    settings = FrameSettings(dt_us=4000, gps_every=1, wind_every_step=False, steady_wind_ned_mps=(0.0, 0.0, 0.0),
                             noise=noise, seed=seed, sensors=cfg, noise_sd=noise_sd)
    return PlantStepper(plant, settings, [], 4, SPECS.status.payload.size)


def _messages(stepper: PlantStepper, st: PlantState) -> dict[str, tuple]:
    """One step's messages from st (a GPS step), each as its fields after time_usec (wire order),
    from the frames as sent: CRC-checked and unpacked by the harness's decoder."""
    specs = {s.msg_id: (name, s) for name, s in (("HIL_SENSOR", SPECS.hil_sensor), ("HIL_GPS", SPECS.hil_gps),
                                                ("HIL_STATE_QUATERNION", SPECS.hil_state_quaternion),
                                                ("WIND_COV", SPECS.wind_cov), ("FTPPC_REFERENCE", SPECS.reference))}
    decoder = Decoder([s for _, s in specs.values()])
    out = {}
    for msg_id, payload in decoder.feed(stepper.frames(0, COMMAND, st)):
        name, spec = specs[msg_id]
        out[name] = spec.payload.unpack(payload)[1:]
    assert decoder.crc_errors == 0 and len(out) == 5
    return out


def _sensor(stepper: PlantStepper, st: PlantState) -> tuple:
    return _messages(stepper, st)["HIL_SENSOR"]


def _manoeuvre_states(n_states: int = 40) -> tuple[JsbsimPlant, list[PlantState]]:
    """States of a flight with the surfaces moving (rolling, pitching, yawing), 1 per 0.1 s."""
    plant, _ = _plant()
    states = []
    for k in range(n_states):
        t = 0.1 * k
        plant.set_controls(0.3 * math.sin(1.3 * t), -0.27 + 0.15 * math.sin(0.9 * t), 0.2 * math.sin(2.1 * t), 0.4)
        plant.step(100)
        states.append(plant.state())
    return plant, states


@pytest.fixture(scope="module")
def manoeuvre() -> tuple[PlantStepper, list[PlantState]]:
    plant, states = _manoeuvre_states()
    return _stepper(plant), states


def _body_minus_gravity(st) -> tuple[float, float, float]:
    a = st.accel_ned_mps2
    return sensors.ned_to_body(st.q_body_to_ned, (a[0], a[1], a[2] - G))


def test_the_stepper_reads_the_plant_state_bit_for_bit() -> None:
    """The stepper's state (what the loop frames and logs) is JsbsimPlant.state(), to the bit."""
    plant, _ = _manoeuvre_states(5)
    stepper = _stepper(plant)
    for _ in range(5):
        plant.set_controls(0.2, -0.3, 0.1, 0.5)
        plant.step(37)
        assert stepper.read() == 0
        assert stepper.state() == plant.state()


def test_accelerometer_in_steady_level_flight_is_gravity_only() -> None:
    plant, st = _plant(airspeed_mps=25.0)
    f = _sensor(_stepper(plant), st)[0:3]
    theta = st.euler_rad[1]
    assert math.sqrt(sum(x * x for x in f)) == pytest.approx(G, rel=2e-3)
    assert f[0] == pytest.approx(G * math.sin(theta), abs=0.03)
    assert f[1] == pytest.approx(0.0, abs=0.01)
    assert f[2] == pytest.approx(-G * math.cos(theta), abs=0.03)


def test_accelerometer_is_kinematic_acceleration_minus_gravity(manoeuvre) -> None:
    stepper, states = manoeuvre
    worst = 0.0
    for st in states:
        f = _sensor(stepper, st)[0:3]
        expected = _body_minus_gravity(st)
        worst = max(worst, max(abs(a - b) for a, b in zip(f, expected, strict=True)))
    assert worst < 0.05  # m/s^2; JSBSim's Earth-rate and transport terms are ~1e-3
    spread = max(abs(_sensor(stepper, st)[2] + G) for st in states)
    assert spread > 0.5  # the manoeuvre really loaded the airframe


def _px4_gyro_counts(sent: float) -> int:
    """What PX4's simulator_mavlink keeps of a HIL_SENSOR gyro 0 value: float32 divided by its
    FIFO scale (math::radians(2000.f / 32768.f)), truncated toward zero into an int16."""
    scale = np.float32(np.float32(2000.0 / 32768.0) * np.float32(math.pi / 180.0))
    return int(np.float32(sent) / scale)


def _earth_rate_body_radps(st) -> tuple[float, float, float]:
    lat, omega = math.radians(st.lat_deg), sensors.DEFAULT_CONFIG.earth_rate_radps
    return sensors.ned_to_body(st.q_body_to_ned, (omega * math.cos(lat), 0.0, -omega * math.sin(lat)))


def _inertial_rates(st) -> tuple[float, float, float]:
    e = _earth_rate_body_radps(st)
    w = st.rates_body_radps
    return (w[0] + e[0], w[1] + e[1], w[2] + e[2])


def _f32(values) -> list[float]:
    return [float(np.float32(v)) for v in values]


def test_gyro_and_state_quaternion_agree_with_state(manoeuvre) -> None:
    stepper, states = manoeuvre
    count = sensors.DEFAULT_CONFIG.gyro_count_radps
    for st in states:
        m = _messages(stepper, st)
        s, q = m["HIL_SENSOR"], m["HIL_STATE_QUATERNION"]
        # The gyro reads inertial rates; what PX4 keeps of them is the nearest count.
        assert [_px4_gyro_counts(v) for v in s[3:6]] == [round(w / count) for w in _inertial_rates(st)]
        assert list(q[0:4]) == _f32(st.q_body_to_ned)
        assert list(q[4:7]) == _f32(st.rates_body_radps)
        for i in range(3):  # mG, rounded
            assert q[15 + i] == pytest.approx(s[i] * 1000.0 / G, abs=0.51)
            assert q[10 + i] == pytest.approx(st.vel_ned_mps[i] * 100.0, abs=0.51)
        assert q[14] == pytest.approx(st.airspeed_mps * 100.0, abs=0.51)
        assert q[13] < q[14]  # indicated below true at 300 m


def test_gyro_reads_the_earths_rotation() -> None:
    """EKF2 subtracts the Earth's rotation from the gyro; JSBSim's rates are Earth-relative."""
    plant, st = _plant(airspeed_mps=25.0)
    still = st._replace(rates_body_radps=(0.0, 0.0, 0.0))
    cfg = replace(sensors.DEFAULT_CONFIG, gyro_count_radps=0.0)
    w = _sensor(_stepper(plant, cfg), still)[3:6]
    lat = math.radians(st.lat_deg)
    omega = cfg.earth_rate_radps
    assert math.sqrt(sum(x * x for x in w)) == pytest.approx(omega, rel=1e-6)   # float32 on the wire
    # Rotated back to NED it is (Omega cos(lat), 0, -Omega sin(lat)).
    ned = sensors.ned_to_body(_conjugate(st.q_body_to_ned), w)
    assert ned == pytest.approx((omega * math.cos(lat), 0.0, -omega * math.sin(lat)), abs=1e-10)


def _conjugate(q: tuple[float, float, float, float]) -> tuple[float, float, float, float]:
    return (q[0], -q[1], -q[2], -q[3])


@pytest.mark.parametrize("rate_dps", [0.05, -0.3, 0.65, -1.5])
def test_the_rate_px4_integrates_is_unbiased(rate_dps: float) -> None:
    """PX4 truncates each gyro sample to a FIFO count: sent as it is, a rate loses half a count
    (0.03 deg/s) toward zero, which EKF2 integrates into yaw. The harness sends it so that the
    count PX4 keeps is unbiased, also for rates below one count, which the noise dithers."""
    plant, st = _plant(airspeed_mps=25.0)
    rate = math.radians(rate_dps)
    st = st._replace(rates_body_radps=(rate, rate, rate))
    count = sensors.DEFAULT_CONFIG.gyro_count_radps
    raw_cfg = replace(sensors.DEFAULT_CONFIG, gyro_count_radps=0.0)
    mean = {}
    n = 20000
    for name, cfg in (("sent", sensors.DEFAULT_CONFIG), ("raw", raw_cfg)):
        stepper = _stepper(plant, cfg, noise=True, seed=11)
        seen = sum(_px4_gyro_counts(_sensor(stepper, st)[5]) for _ in range(n)) * count / n
        mean[name] = math.degrees(seen - _inertial_rates(st)[2])
    assert abs(mean["sent"]) < 0.003, mean                      # deg/s
    assert abs(mean["raw"]) > 0.006 and mean["raw"] * rate_dps < 0, mean   # what PX4 would otherwise see


@pytest.mark.parametrize("alt_m", [100.0, 1000.0, 3000.0])
def test_baro_is_isa_and_pressure_altitude_matches(alt_m: float) -> None:
    plant, st = _plant(altitude_m=alt_m)
    s = _sensor(_stepper(plant), st)
    h_geopotential = EARTH_RADIUS_GEOPOTENTIAL_M * st.alt_msl_m / (EARTH_RADIUS_GEOPOTENTIAL_M + st.alt_msl_m)
    t_isa = ISA_T0_K - ISA_LAPSE_KPM * h_geopotential
    p_isa = ISA_P0_PA * (t_isa / ISA_T0_K) ** (1.0 / ISA_EXPONENT)
    assert s[9] * 100.0 == pytest.approx(p_isa, rel=2e-3)       # abs_pressure, hPa
    assert s[12] == pytest.approx(t_isa - 273.15, abs=0.3)      # temperature, degC
    assert s[11] == pytest.approx(h_geopotential, abs=5.0)      # pressure_alt, m
    assert s[11] == pytest.approx(isa_pressure_altitude_m(st.pressure_pa))


@pytest.mark.parametrize("airspeed_mps", [18.0, 25.0, 32.0])
def test_diff_pressure_is_dynamic_pressure(airspeed_mps: float) -> None:
    plant, st = _plant(airspeed_mps=airspeed_mps)
    m = _messages(_stepper(plant), st)
    s = m["HIL_SENSOR"]
    rho_isa = st.pressure_pa / (ISA_R_JPKGK * st.temperature_k)
    assert st.density_kgpm3 == pytest.approx(rho_isa, rel=3e-3)
    assert s[10] * 100.0 == pytest.approx(0.5 * st.density_kgpm3 * airspeed_mps**2, rel=2e-3)
    # What PX4's airspeed module derives from it (sea-level density) is the indicated airspeed.
    ias = math.sqrt(2.0 * s[10] * 100.0 / ISA_RHO0_KGPM3)
    assert ias == pytest.approx(m["HIL_STATE_QUATERNION"][13] / 100.0, abs=0.02)


def test_magnetometer_is_the_earth_field_in_body_axes(manoeuvre) -> None:
    stepper, states = manoeuvre
    b = sensors.DEFAULT_CONFIG.mag_field_ned_gauss
    b_norm = math.sqrt(sum(x * x for x in b))
    inclination = math.atan2(b[2], math.hypot(b[0], b[1]))
    for st in states:
        m = _sensor(stepper, st)[6:9]
        assert math.sqrt(sum(x * x for x in m)) == pytest.approx(b_norm, rel=1e-6)   # float32 on the wire
        # The dip seen between the field and the local vertical does not depend on attitude.
        down_body = sensors.ned_to_body(st.q_body_to_ned, (0.0, 0.0, 1.0))
        dip = math.asin(sum(x * y for x, y in zip(m, down_body, strict=True)) / b_norm)
        assert dip == pytest.approx(inclination, abs=1e-6)


@pytest.mark.parametrize("heading_deg", [0.0, 90.0, 225.0])
def test_magnetometer_heading_in_level_flight(heading_deg: float) -> None:
    plant, st = _plant(heading_rad=math.radians(heading_deg))
    m = _sensor(_stepper(plant), st)[6:9]
    # Level the body reading by pitch (roll is zero in trim), then read the magnetic heading.
    theta = st.euler_rad[1]
    mx = m[0] * math.cos(theta) + m[2] * math.sin(theta)
    b = sensors.DEFAULT_CONFIG.mag_field_ned_gauss
    declination = math.atan2(b[1], b[0])
    heading = math.degrees(math.atan2(-m[1], mx) + declination)
    assert (heading - heading_deg + 180.0) % 360.0 - 180.0 == pytest.approx(0.0, abs=0.01)


def test_gps_is_position_and_velocity() -> None:
    plant, st0 = _plant(heading_rad=math.radians(30.0))
    stepper = _stepper(plant)
    g0 = _messages(stepper, st0)["HIL_GPS"]
    plant.step(10000)  # 10 s at 1 kHz
    st = plant.state()
    g = _messages(stepper, st)["HIL_GPS"]
    assert g[0] == round(st.lat_deg * 1e7) and g[1] == round(st.lon_deg * 1e7)
    assert g[2] == round(st.alt_msl_m * 1000.0)
    assert g[5] == pytest.approx(math.hypot(st.vel_ned_mps[0], st.vel_ned_mps[1]) * 100.0, abs=0.51)
    assert g[9] == pytest.approx(math.degrees(math.atan2(st.vel_ned_mps[1], st.vel_ned_mps[0])) * 100.0, abs=1.0)
    assert g[10] == mavlink.GPS_FIX_TYPE_3D_FIX and g[11] >= 6
    # Distance flown from the GPS positions, on the WGS-84 ellipsoid, against the speed flown.
    lat = math.radians(st0.lat_deg)
    den = math.sqrt(1.0 - WGS84_E2 * math.sin(lat) ** 2)
    north_m = math.radians((g[0] - g0[0]) * 1e-7) * WGS84_A_M * (1.0 - WGS84_E2) / den**3
    east_m = math.radians((g[1] - g0[1]) * 1e-7) * WGS84_A_M / den * math.cos(lat)
    assert math.hypot(north_m, east_m) == pytest.approx(10.0 * g0[5] / 100.0, rel=0.02)
    assert math.degrees(math.atan2(east_m, north_m)) == pytest.approx(30.0, abs=1.0)


def test_gps_ground_speed_and_course_are_pythons_hypot_and_atan2() -> None:
    """The compiled hypot is CPython's (math.hypot is not libm's), and the course's rounding
    Python's: on speeds straddling the roundings, the wire values are Python's."""
    plant, st = _plant()
    stepper = _stepper(plant)
    rng = random.Random(5)
    for _ in range(300):
        vn, ve = rng.uniform(-40.0, 40.0), rng.uniform(-40.0, 40.0)
        g = _messages(stepper, st._replace(vel_ned_mps=(vn, ve, 0.5)))["HIL_GPS"]
        assert g[5] == round(math.hypot(vn, ve) * 100.0)
        assert g[9] == round(math.degrees(math.atan2(ve, vn)) % 360.0 * 100.0) % 36000


def test_frames_decode_by_name_through_pymavlink() -> None:
    """The step's frames as PX4 gets them: parsed by pymavlink (its CRC extras, lengths, names)."""
    plant, st = _plant(heading_rad=math.radians(60.0))
    mav = mavlink.MAVLink(None, srcSystem=1, srcComponent=1)
    mav.robust_parsing = False
    msgs = {m.get_type(): m for m in mav.parse_buffer(_stepper(plant).frames(0, COMMAND, st)) or []}
    assert sorted(msgs) == ["HIL_GPS", "HIL_SENSOR", "HIL_STATE_QUATERNION", "UNKNOWN_52500", "WIND_COV"] or \
        sorted(msgs) == ["FTPPC_REFERENCE", "HIL_GPS", "HIL_SENSOR", "HIL_STATE_QUATERNION", "WIND_COV"]
    s, g, q = msgs["HIL_SENSOR"], msgs["HIL_GPS"], msgs["HIL_STATE_QUATERNION"]
    assert s.time_usec == g.time_usec == q.time_usec == 4000
    assert s.abs_pressure == pytest.approx(st.pressure_pa / 100.0, rel=1e-6)
    assert s.diff_pressure == pytest.approx(st.qbar_pa / 100.0, rel=1e-6)
    assert s.zacc == pytest.approx(st.specific_force_body_mps2[2], rel=1e-6)
    assert s.fields_updated == sum(getattr(mavlink, n) for n in dir(mavlink)
                                   if n.startswith("HIL_SENSOR_UPDATED_") and n not in
                                   ("HIL_SENSOR_UPDATED_RESET", "HIL_SENSOR_UPDATED_FLAGS_ENUM_END"))
    assert g.lat == round(st.lat_deg * 1e7) and g.fix_type == 3
    assert g.cog == pytest.approx(6000, abs=5)
    assert q.true_airspeed == round(st.airspeed_mps * 100.0)
    assert list(q.attitude_quaternion) == pytest.approx(list(st.q_body_to_ned), abs=1e-7)


def test_noise_is_zero_mean_with_the_configured_spread() -> None:
    plant, st = _plant()
    cfg = replace(sensors.DEFAULT_CONFIG, gyro_count_radps=0.0)   # the gyro's values before PX4's counting
    exact = _sensor(_stepper(plant, cfg), st)
    noise = sensors.NoiseConfig()
    noisy = _stepper(plant, cfg, noise=True, seed=7, noise_sd=noise)
    samples = [_sensor(noisy, st) for _ in range(4000)]
    for index, sigma in ((0, noise.accel_mps2), (3, noise.gyro_radps), (6, noise.mag_gauss),
                         (9, noise.abs_pressure_pa / 100.0), (10, noise.diff_pressure_pa / 100.0)):
        values = [s[index] - exact[index] for s in samples]
        assert abs(statistics.fmean(values)) < 4.0 * sigma / math.sqrt(len(values))
        assert statistics.pstdev(values) == pytest.approx(sigma, rel=0.06)
    # Pressure altitude follows the pressure that was sent, not the exact one.
    assert all(s[11] == pytest.approx(isa_pressure_altitude_m(s[9] * 100.0), abs=0.01) for s in samples[:50])
    assert samples[0][13:] == exact[13:]  # fields_updated and id untouched


def test_noise_is_cpythons_random_gauss() -> None:
    """The compiled noise draws are random.Random(seed).gauss's, in the model's order (accel,
    gyro, mag, pressure, diff pressure, temperature), so a noisy run repeats the same everywhere."""
    plant, st = _plant()
    cfg = replace(sensors.DEFAULT_CONFIG, gyro_count_radps=0.0)
    exact_stepper, noise = _stepper(plant, cfg), sensors.NoiseConfig()
    noisy = _stepper(plant, cfg, noise=True, seed=123456, noise_sd=noise)
    rng = random.Random(123456)
    sd = (noise.accel_mps2,) * 3 + (noise.gyro_radps,) * 3 + (noise.mag_gauss,) * 3
    for _ in range(50):
        got = _sensor(noisy, st)[0:9]
        # The exact reading before float32, as the model adds noise to it.
        f, w, m = st.specific_force_body_mps2, _inertial_rates(st), _sensor(exact_stepper, st)[6:9]
        draws = [rng.gauss(0.0, s) for s in sd]
        for _ in range(3):
            rng.gauss(0.0, 1.0)   # pressure, diff pressure, temperature
        assert list(got[0:3]) == _f32(f[i] + draws[i] for i in range(3))   # to the bit
        assert got[3:6] == pytest.approx([w[i] + draws[3 + i] for i in range(3)], abs=1e-9)
        assert got[6:9] == pytest.approx([m[i] + draws[6 + i] for i in range(3)], abs=1e-6)


def test_noise_keeps_steady_flight_readings_from_repeating() -> None:
    """PX4 fails a baro or pitot whose value repeats exactly (DataValidator STALE, airspeed
    data-stuck); a trimmed JSBSim flight is exactly steady, so the noise must break ties."""
    plant, _ = _plant()
    stepper = _stepper(plant, noise=True, seed=3)
    f32 = struct.Struct("<f")
    previous = None
    longest_run = [0, 0, 0]
    run = [0, 0, 0]
    for _ in range(500):
        plant.step(4)
        s = _sensor(stepper, plant.state())
        packed = tuple(f32.pack(v) for v in (s[9], s[10], s[6]))  # as float32 on the wire
        if previous is not None:
            for i, (a, b) in enumerate(zip(packed, previous, strict=True)):
                run[i] = run[i] + 1 if a == b else 0
                longest_run[i] = max(longest_run[i], run[i])
        previous = packed
    # DataValidator flags 100 equal values in a row (VALUE_EQUAL_COUNT_DEFAULT); an occasional
    # float32 tie of the ~977 hPa baro is harmless.
    assert max(longest_run) <= 2
    exact_stepper = _stepper(plant)
    exact = [_sensor(exact_stepper, plant.state())[9] for _ in range(2)]
    assert exact[0] == exact[1]  # without noise the steady flight does repeat
