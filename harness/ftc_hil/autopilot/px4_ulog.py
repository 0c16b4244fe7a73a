"""PX4's ULog of a run: the module's `ftppc_status` samples, as the columns FTPPC_STATUS gives.

PX4 sends no FTPPC_STATUS; its logger records the module's status topic instead (the harness
lists it in the run's logger_topics.txt, ftc_hil.autopilot.px4). After the run the samples are matched to
the harness's steps by time: in lockstep PX4's clock is the simulator's HIL_SENSOR time_usec,
so each step takes the latest sample at or before its own time_usec. The columns have the
names and shapes ftc_hil.run.run_log.status_columns gives, so one assemble() serves both autopilots.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
from pyulog import ULog

TOPIC = "ftppc_status"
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
