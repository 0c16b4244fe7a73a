"""What PX4 needs from a simulator, computed from one plant state (ftc_hil.plant.state.PlantState).

Each *_fields function returns the values of one MAVLink message after time_usec, in the
order of the message's wire layout (pymavlink's ordered_fieldnames, the order of
`cls.unpacker.format`), so `struct.pack` / `Encoder.frame(spec, time_usec, *fields)` takes
them as they are:

- HIL_SENSOR: accelerometer = specific force (what an IMU at the CG reads), gyro = body
  rates against inertial space (the plant's Earth-relative rates plus the Earth's rotation),
  sent so that PX4's count of it is the rounded one (see hil_sensor_fields), magnetometer = a
  fixed Earth field at the home location rotated into the body,
  absolute pressure [hPa], differential pressure = dynamic pressure qbar [hPa] (what a pitot
  tube reads at these speeds), ISA pressure altitude, temperature [degC], fields_updated;
- HIL_GPS: lat/lon [degE7], alt MSL [mm], ground speed and NED velocity [cm/s], course
  over ground [cdeg], fix 3 (3-D), satellites;
- HIL_STATE_QUATERNION: attitude, rates, position, velocity [cm/s], indicated and true
  airspeed [cm/s], acceleration [mG].

Sensor noise is optional (a seeded random.Random passed in): PX4 needs it, because it
declares a sensor whose readings repeat exactly as failed (DataValidator: baro "STALE";
airspeed_selector: "data stuck" after 2 s of constant airspeed), and a trimmed JSBSim
flight is exactly steady. Without a generator the fields are the plant's exact values.

Pure Python (math only): it runs 250 times per simulated second, so each function unpacks the
PlantState (a NamedTuple) once instead of reading its fields one by one.
"""
from __future__ import annotations

import math
import random
from dataclasses import dataclass
from math import copysign

from ftc_hil.plant.airframe import STANDARD_GRAVITY_MPS2 as G0_MPS2
from ftc_hil.plant.state import PlantState

# ISA (ICAO Doc 7488) troposphere, the model PX4's baro altitude uses.
ISA_P0_PA = 101325.0
ISA_T0_K = 288.15
ISA_LAPSE_KPM = 0.0065
ISA_R_JPKGK = 287.05287
ISA_RHO0_KGPM3 = 1.225
ISA_EXPONENT = ISA_R_JPKGK * ISA_LAPSE_KPM / G0_MPS2  # 0.190263

# HIL_SENSOR.fields_updated bits (MAVLink HIL_SENSOR_UPDATED_FLAGS): accel 0-2, gyro 3-5,
# mag 6-8, abs pressure 9, diff pressure 10, pressure altitude 11, temperature 12.
FIELDS_IMU = 0x003F
FIELDS_MAG = 0x01C0
FIELDS_BARO = 0x0200 | 0x0800 | 0x1000
FIELDS_DIFF_PRESSURE = 0x0400
FIELDS_ALL = FIELDS_IMU | FIELDS_MAG | FIELDS_BARO | FIELDS_DIFF_PRESSURE

GPS_FIX_3D = 3
_MG_PER_MPS2 = 1000.0 / G0_MPS2
INT16_MAX = 32767
UINT16_MAX = 65535


@dataclass(frozen=True)
class SensorConfig:
    # Earth field at PX4's SITL home (47.3977 N, 8.5456 E) as PX4's own world magnetic model
    # gives it (src/lib/world_magnetic_model: 0.4824 G, inclination 63.157 deg, declination
    # 3.406 deg), as NED components. EKF2 takes the declination from that model: a field
    # declined otherwise is a yaw error of the difference.
    mag_field_ned_gauss: tuple[float, float, float] = (0.2174, 0.0129, 0.4304)
    # A gyro measures rotation against inertial space; EKF2 subtracts the Earth's rotation
    # (WGS-84 rate, 0.0042 deg/s) from it. JSBSim's body rates are relative to the Earth.
    earth_rate_radps: float = 7.292115e-5
    # PX4's simulator (simulator_mavlink) keeps HIL_SENSOR's gyro 0 as int16 FIFO counts of
    # 2000 deg/s / 32768 each, converting by truncation toward zero: every rate would lose up
    # to half a count (0.03 deg/s), which EKF2 integrates into a yaw error of about a degree
    # a minute that its magnetometer fusion corrects only slowly. Zero sends the rates as they are.
    gyro_count_radps: float = math.radians(2000.0 / 32768.0)
    satellites: int = 10
    eph: int = 100  # HDOP x 100 (1.0)
    epv: int = 100  # VDOP x 100
    sensor_id: int = 0


DEFAULT_CONFIG = SensorConfig()


@dataclass(frozen=True)
class NoiseConfig:
    """Standard deviations of white noise added per sample (zero turns a channel off).
    Sizes of a small-UAV MEMS IMU, baro and pitot at 250 Hz; large enough that no two
    samples are equal in float32, small against what the controller is judged on."""
    accel_mps2: float = 0.02
    gyro_radps: float = 0.001
    mag_gauss: float = 0.0005
    abs_pressure_pa: float = 0.5
    diff_pressure_pa: float = 0.5
    temperature_k: float = 0.01


DEFAULT_NOISE = NoiseConfig()


Matrix3 = tuple[float, float, float, float, float, float, float, float, float]


def ned_to_body_matrix(q: tuple[float, float, float, float]) -> Matrix3:
    """R^T for a body-to-NED quaternion (w, x, y, z), row by row (v_body = R^T v_ned); one per
    step serves every vector the sensors turn into body axes."""
    w, x, y, z = q
    n = w * w + x * x + y * y + z * z
    s = 2.0 / n if n > 0.0 else 0.0
    return (1.0 - s * (y * y + z * z), s * (x * y + w * z), s * (x * z - w * y),
            s * (x * y - w * z), 1.0 - s * (x * x + z * z), s * (y * z + w * x),
            s * (x * z + w * y), s * (y * z - w * x), 1.0 - s * (x * x + y * y))


def rotate(m: Matrix3, v: tuple[float, float, float]) -> tuple[float, float, float]:
    """m v for a row-by-row 3x3 matrix m."""
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = m
    a, b, c = v
    return (m00 * a + m01 * b + m02 * c, m10 * a + m11 * b + m12 * c, m20 * a + m21 * b + m22 * c)


def ned_to_body(q: tuple[float, float, float, float], v: tuple[float, float, float]) -> tuple[float, float, float]:
    """v in body axes for a body-to-NED quaternion (w, x, y, z): R^T v."""
    return rotate(ned_to_body_matrix(q), v)


def earth_rate_ned_radps(lat_deg: float, rate_radps: float) -> tuple[float, float, float]:
    """The Earth's rotation at this latitude in NED axes: (Omega cos(lat), 0, -Omega sin(lat))."""
    lat = math.radians(lat_deg)
    return (rate_radps * math.cos(lat), 0.0, -rate_radps * math.sin(lat))


def earth_rate_body_radps(q: tuple[float, float, float, float], lat_deg: float,
                          rate_radps: float) -> tuple[float, float, float]:
    """The Earth's rotation at this latitude in body axes."""
    return ned_to_body(q, earth_rate_ned_radps(lat_deg, rate_radps))


def isa_pressure_altitude_m(pressure_pa: float) -> float:
    """Altitude of the ISA troposphere at this static pressure."""
    ratio: float = (pressure_pa / ISA_P0_PA) ** ISA_EXPONENT  # a positive base: a float, not complex
    return ISA_T0_K / ISA_LAPSE_KPM * (1.0 - ratio)


def indicated_airspeed_mps(true_airspeed_mps: float, density_kgpm3: float) -> float:
    """Equivalent airspeed (what a pitot calibrated at sea level shows at these speeds)."""
    return true_airspeed_mps * math.sqrt(max(density_kgpm3, 0.0) / ISA_RHO0_KGPM3)


def _i16(v: float) -> int:
    """Nearest integer (half to even), clamped to +-INT16_MAX."""
    r = round(v)
    return r if -INT16_MAX <= r <= INT16_MAX else (INT16_MAX if r > 0 else -INT16_MAX)


def _u16(v: float) -> int:
    """Nearest integer (half to even), clamped to 0..UINT16_MAX - 1 (UINT16_MAX means "unknown")."""
    r = round(v)
    return r if 0 <= r < UINT16_MAX else (0 if r < 0 else UINT16_MAX - 1)


def hil_sensor_fields(st: PlantState, cfg: SensorConfig = DEFAULT_CONFIG, rng: random.Random | None = None,
                      noise: NoiseConfig = DEFAULT_NOISE) -> tuple[float | int, ...]:
    """HIL_SENSOR after time_usec: xacc yacc zacc xgyro ygyro zgyro xmag ymag zmag
    abs_pressure diff_pressure pressure_alt temperature fields_updated id.
    With rng, white noise of `noise` is added (pressure altitude follows the noisy pressure).

    The vectors stay in scalars and the rotations are written out (rotate's products, in its
    order): this runs every step, where each call and each small tuple costs more than the math."""
    (_t, q, (wx, wy, wz), _v, (fx, fy, fz), lat_deg, _lon, _alt, _vt, _a, _b, _g, _e, _s, _thr,
     p_pa, t_k, _rho, qbar_pa, _wind, _vb, _vbd) = st
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = ned_to_body_matrix(q)
    a, b, c = cfg.mag_field_ned_gauss
    mx, my, mz = m00 * a + m01 * b + m02 * c, m10 * a + m11 * b + m12 * c, m20 * a + m21 * b + m22 * c
    if cfg.earth_rate_radps:
        a, b, c = earth_rate_ned_radps(lat_deg, cfg.earth_rate_radps)
        wx += m00 * a + m01 * b + m02 * c
        wy += m10 * a + m11 * b + m12 * c
        wz += m20 * a + m21 * b + m22 * c
    if rng is not None:
        g = rng.gauss
        na, ng, nm = noise.accel_mps2, noise.gyro_radps, noise.mag_gauss
        fx, fy, fz = fx + g(0.0, na), fy + g(0.0, na), fz + g(0.0, na)
        wx, wy, wz = wx + g(0.0, ng), wy + g(0.0, ng), wz + g(0.0, ng)
        mx, my, mz = mx + g(0.0, nm), my + g(0.0, nm), mz + g(0.0, nm)
        p_pa += g(0.0, noise.abs_pressure_pa)
        qbar_pa += g(0.0, noise.diff_pressure_pa)
        t_k += g(0.0, noise.temperature_k)
    count = cfg.gyro_count_radps
    if count > 0.0:
        # Each rate moved half a count away from zero: PX4's truncation of it to a count is then
        # the rounded count (an unbiased reading, as an IMU's converter gives).
        h = 0.5 * count
        wx, wy, wz = wx + copysign(h, wx), wy + copysign(h, wy), wz + copysign(h, wz)
    return (fx, fy, fz, wx, wy, wz, mx, my, mz,
            p_pa * 0.01, qbar_pa * 0.01, isa_pressure_altitude_m(p_pa),
            t_k - 273.15, FIELDS_ALL, cfg.sensor_id)


def hil_gps_fields(st: PlantState, cfg: SensorConfig = DEFAULT_CONFIG) -> tuple[int, ...]:
    """HIL_GPS after time_usec: lat lon alt eph epv vel vn ve vd cog fix_type
    satellites_visible id yaw (yaw 0: not available)."""
    (_t, _q, _w, (vn, ve, vd), _f, lat_deg, lon_deg, alt_m, _vt, _a, _b, _g, _e, _s, _thr,
     _p, _tk, _rho, _qbar, _wind, _vb, _vbd) = st
    ground_mps = math.hypot(vn, ve)
    cog_cdeg = math.degrees(math.atan2(ve, vn)) % 360.0 * 100.0
    return (round(lat_deg * 1e7), round(lon_deg * 1e7), round(alt_m * 1000.0),
            cfg.eph, cfg.epv, _u16(ground_mps * 100.0), _i16(vn * 100.0), _i16(ve * 100.0), _i16(vd * 100.0),
            _u16(cog_cdeg) % 36000, GPS_FIX_3D, cfg.satellites, cfg.sensor_id, 0)


def hil_state_quaternion_fields(st: PlantState, cfg: SensorConfig = DEFAULT_CONFIG) -> tuple[float | int, ...]:
    """HIL_STATE_QUATERNION after time_usec: q[4] rollspeed pitchspeed yawspeed lat lon alt
    vx vy vz ind_airspeed true_airspeed xacc yacc zacc (acceleration = specific force, mG)."""
    (_t, q, w, v, f, lat_deg, lon_deg, alt_m, vt, _a, _b, _g, _e, _s, _thr,
     _p, _tk, rho, _qbar, _wind, _vb, _vbd) = st
    to_mg = _MG_PER_MPS2
    return (q[0], q[1], q[2], q[3], w[0], w[1], w[2],
            round(lat_deg * 1e7), round(lon_deg * 1e7), round(alt_m * 1000.0),
            _i16(v[0] * 100.0), _i16(v[1] * 100.0), _i16(v[2] * 100.0),
            _u16(indicated_airspeed_mps(vt, rho) * 100.0), _u16(vt * 100.0),
            _i16(f[0] * to_mg), _i16(f[1] * to_mg), _i16(f[2] * to_mg))
