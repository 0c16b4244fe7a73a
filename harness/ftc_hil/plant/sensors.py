"""What PX4 needs from a simulator, computed from one plant state: the sensor model's parameters.

The model itself is compiled, in the plant stepper (px4_module/plant_stepper/plant_stepper.cpp,
ftc_hil.plant.stepper), the one implementation every path's frames come from:

- HIL_SENSOR: accelerometer = specific force (what an IMU at the CG reads), gyro = body
  rates against inertial space (the plant's Earth-relative rates plus the Earth's rotation),
  sent so that PX4's count of it is the rounded one (SensorConfig.gyro_count_radps),
  magnetometer = a fixed Earth field at the home location rotated into the body,
  absolute pressure [hPa], differential pressure = dynamic pressure qbar [hPa] (what a pitot
  tube reads at these speeds), ISA pressure altitude, temperature [degC], fields_updated;
- HIL_GPS: lat/lon [degE7], alt MSL [mm], ground speed and NED velocity [cm/s], course
  over ground [cdeg], fix 3 (3-D), satellites;
- HIL_STATE_QUATERNION: attitude, rates, position, velocity [cm/s], indicated (equivalent)
  and true airspeed [cm/s], acceleration [mG].

Sensor noise is optional (seeded, CPython's random.Random(seed).gauss reproduced): PX4 needs it,
because it declares a sensor whose readings repeat exactly as failed (DataValidator: baro
"STALE"; airspeed_selector: "data stuck" after 2 s of constant airspeed), and a trimmed JSBSim
flight is exactly steady. Without it the fields are the plant's exact values.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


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
    """R^T for a body-to-NED quaternion (w, x, y, z), row by row (v_body = R^T v_ned)."""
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
