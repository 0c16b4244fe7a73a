"""PX4's ULog of a run: the module's `ftppc_status` samples, as the columns FTPPC_STATUS gives.

PX4 sends no FTPPC_STATUS; its logger records the module's status topic instead (the harness
lists it in the run's logger_topics.txt, ftc_hil.autopilot.px4). After the run the samples are matched to
the harness's steps by time: in lockstep PX4's clock is the simulator's HIL_SENSOR time_usec,
so each step takes the latest sample at or before its own time_usec. The columns have the
names and shapes ftc_hil.run.run_log.status_columns gives, so one assemble() serves both autopilots.

The same log holds what the module flies on: EKF2's attitude and wind estimate. Against the
plant's truth they tell where the module's sideslip error comes from (estimator_errors).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from pyulog import ULog

TOPIC = "ftppc_status"
ATTITUDE_TOPIC, WIND_TOPIC = "vehicle_attitude", "wind"
GNSS_POS_TOPIC = "estimator_aid_src_gnss_pos"
# status column -> (ftppc_status field, width)
FIELDS = {
    "x1_rad": ("x1", 3), "x1d_rad": ("x1_ref", 3), "error_rad": ("error", 3),
    "bound_lower_rad": ("bound_lower", 3), "bound_upper_rad": ("bound_upper", 3),
    "s": ("s", 3), "e": ("e", 3), "d_hat": ("d_hat", 3), "nn_out": ("nn_out", 3),
    "u_cmd_rad": ("surfaces_cmd", 3), "u_applied_rad": ("surfaces_applied", 3),
    "bound_time_s": ("time_s", 1), "w_norm": ("w_norm", 1), "controller": ("controller", 1),
}
BITS = {"bound_reached": "bound_reached", "saturated": "saturated", "faulted": "fault_type"}


class UlogError(Exception):
    """The ULog is missing, unreadable, or holds no ftppc_status."""


def read_status(path: Path) -> dict[str, np.ndarray]:
    """Every ftppc_status sample: 'timestamp_sample_us', 'engaged' and the FIELDS/BITS columns."""
    try:
        log = ULog(str(path), message_name_filter_list=[TOPIC])
    except (OSError, ValueError, IndexError) as err:
        raise UlogError(f"{path}: cannot read the ULog: {err}") from None
    sets = [d for d in log.data_list if d.name == TOPIC]
    if not sets:
        raise UlogError(f"{path}: no {TOPIC} samples (is the topic in logger_topics.txt?)")
    data = sets[0].data
    out: dict[str, np.ndarray] = {"timestamp_sample_us": data["timestamp_sample"].astype(np.int64),
                                  "engaged": data["engaged"].astype(bool)}
    for name, (fld, width) in FIELDS.items():
        if width == 1:
            out[name] = data[fld].astype(float).reshape(-1, 1)
        else:
            out[name] = np.column_stack([data[f"{fld}[{i}]"].astype(float) for i in range(width)])
    for name, fld in BITS.items():
        flags = np.column_stack([data[f"{fld}[{i}]"].astype(np.int64) != 0 for i in range(3)])
        out[name] = (flags @ np.array([1, 2, 4])).astype(float).reshape(-1, 1)
    return out


def at_steps(samples: dict[str, np.ndarray], step_time_us: np.ndarray) -> dict[str, np.ndarray]:
    """The latest engaged sample at or before each step's time (NaN where there is none): the
    status the controller had when it answered that step."""
    t = samples["timestamp_sample_us"]
    engaged = samples["engaged"]
    keep = np.flatnonzero(engaged)
    t_eng = t[keep]
    idx = np.searchsorted(t_eng, np.asarray(step_time_us, dtype=np.int64), side="right") - 1
    have = idx >= 0
    out: dict[str, np.ndarray] = {}
    for name, values in samples.items():
        if name in ("timestamp_sample_us", "engaged"):
            continue
        col = np.full((len(idx), values.shape[1]), np.nan)
        col[have] = values[keep[idx[have]]]
        out[name] = col
    return out


def engaged_from_us(samples: dict[str, np.ndarray]) -> int | None:
    """time_usec of the first engaged sample of the last engagement (None: never engaged)."""
    engaged = samples["engaged"]
    if not engaged.any():
        return None
    last_off = np.flatnonzero(~engaged)
    start = 0
    if last_off.size:
        after = last_off[last_off < np.flatnonzero(engaged)[-1]]
        start = int(after[-1]) + 1 if after.size else 0
    return int(samples["timestamp_sample_us"][start])


def read_estimator(path: Path) -> dict[str, np.ndarray]:
    """EKF2's heading, horizontal wind and GNSS position innovation (its position minus the
    GNSS position, north and east) as PX4 logged them: 'attitude_us', 'yaw_rad', 'wind_us',
    'wind_ne_mps' (n x 2), 'gnss_pos_us', 'gnss_pos_innov_ne_m' (n x 2)."""
    topics = (ATTITUDE_TOPIC, WIND_TOPIC, GNSS_POS_TOPIC)
    try:
        log = ULog(str(path), message_name_filter_list=list(topics))
    except (OSError, ValueError, IndexError) as err:
        raise UlogError(f"{path}: cannot read the ULog: {err}") from None
    sets = {d.name: d.data for d in log.data_list if d.multi_id == 0}
    missing = [t for t in topics if t not in sets]
    if missing:
        raise UlogError(f"{path}: no {', '.join(missing)} samples (are they in logger_topics.txt?)")
    att, wind, gnss = sets[ATTITUDE_TOPIC], sets[WIND_TOPIC], sets[GNSS_POS_TOPIC]
    return {"attitude_us": att["timestamp_sample"].astype(np.int64),
            "yaw_rad": _yaw_rad(*(att[f"q[{i}]"].astype(float) for i in range(4))),
            "wind_us": wind["timestamp_sample"].astype(np.int64),
            "wind_ne_mps": np.column_stack([wind["windspeed_north"].astype(float),
                                            wind["windspeed_east"].astype(float)]),
            "gnss_pos_us": gnss["timestamp_sample"].astype(np.int64),
            "gnss_pos_innov_ne_m": np.column_stack([gnss["innovation[0]"].astype(float),
                                                    gnss["innovation[1]"].astype(float)])}


def _yaw_rad(qw: np.ndarray, qx: np.ndarray, qy: np.ndarray, qz: np.ndarray) -> np.ndarray:
    yaw: np.ndarray = np.arctan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
    return yaw


def _latest(t_us: np.ndarray, values: np.ndarray, step_time_us: np.ndarray) -> np.ndarray:
    """values[latest sample at or before each step] (NaN before the first)."""
    idx = np.searchsorted(t_us, step_time_us, side="right") - 1
    out = np.full((len(idx), *values.shape[1:]), np.nan)
    out[idx >= 0] = values[idx[idx >= 0]]
    return out


def _spread(x: np.ndarray) -> dict[str, float]:
    x = x[np.isfinite(x)]
    return {"median": float(np.median(x)), "p99_abs": float(np.percentile(np.abs(x), 99))} if x.size else {}


def estimator_errors(est: dict[str, np.ndarray], step_time_us: np.ndarray,
                     columns: dict[str, np.ndarray]) -> dict[str, dict[str, float]]:
    """EKF2 against the plant at each step (its latest sample at or before the step): the yaw
    error [deg], the wind error across the plant's air velocity [m/s, positive to the right],
    and the sideslip error the two make for a controller that takes its sideslip from them,
    -(yaw error + lateral wind error / airspeed) [deg]; and EKF2's GNSS position innovation
    along and across the plant's ground track [m]: with GNSS data that agree with themselves it
    stays at centimetres, and an offset along the track is a position that EKF2 finds moving
    at another speed than the velocity (a wrong radius of curvature, a timing lead). Median
    and 99th percentile of |.|; a diagnostic of the estimator, never judged."""
    steps = np.asarray(step_time_us, dtype=np.int64)
    yaw_true = _yaw_rad(columns["qw"], columns["qx"], columns["qy"], columns["qz"])
    yaw_err = (_latest(est["attitude_us"], est["yaw_rad"], steps) - yaw_true + np.pi) % (2.0 * np.pi) - np.pi
    wind_true = np.column_stack([columns["wind_n_mps"], columns["wind_e_mps"]])
    wind_err = _latest(est["wind_us"], est["wind_ne_mps"], steps) - wind_true
    chi = np.arctan2(columns["ve_mps"] - wind_true[:, 1], columns["vn_mps"] - wind_true[:, 0])
    lateral_mps = -wind_err[:, 0] * np.sin(chi) + wind_err[:, 1] * np.cos(chi)
    beta_err = -(yaw_err + lateral_mps / columns["airspeed_mps"])
    innov = _latest(est["gnss_pos_us"], est["gnss_pos_innov_ne_m"], steps)
    track = np.arctan2(columns["ve_mps"], columns["vn_mps"])
    along_m = innov[:, 0] * np.cos(track) + innov[:, 1] * np.sin(track)
    across_m = -innov[:, 0] * np.sin(track) + innov[:, 1] * np.cos(track)
    return {"yaw_deg": _spread(np.degrees(yaw_err)), "wind_lateral_mps": _spread(lateral_mps),
            "beta_deg": _spread(np.degrees(beta_err)), "gnss_pos_innov_along_m": _spread(along_m),
            "gnss_pos_innov_across_m": _spread(across_m)}
