"""The run's log in memory: raw rows from the loop, then named SI columns for judge and files.

The loop keeps only plain tuples and the raw FTPPC_STATUS payloads (cheap per step); this module
turns them into columns once, after the run.
"""
from __future__ import annotations

import re
import struct
from typing import Any

import numpy as np
from numpy.lib import recfunctions

from ftc_hil.scenario.spec import AXES

PLANT_COLUMNS = ("time_s", "qw", "qx", "qy", "qz", "p_radps", "q_radps", "r_radps",
                 "vn_mps", "ve_mps", "vd_mps", "alpha_rad", "beta_rad", "gamma_rad", "airspeed_mps", "alt_m",
                 "da_applied_rad", "de_applied_rad", "dr_applied_rad", "throttle",
                 "wind_n_mps", "wind_e_mps", "wind_d_mps")

LOG_ORDER = [
    "time_s",
    "mu_rad", "alpha_rad", "beta_rad",
    "mu_ref_rad", "alpha_ref_rad", "beta_ref_rad",
    "mu_err_rad", "alpha_err_rad", "beta_err_rad",
    "mu_lower_rad", "mu_upper_rad", "alpha_lower_rad", "alpha_upper_rad", "beta_lower_rad", "beta_upper_rad",
    "mu_cmd_rad", "alpha_cmd_rad", "beta_cmd_rad", "airspeed_cmd_mps",
    "p_radps", "q_radps", "r_radps", "airspeed_mps", "alt_m", "gamma_rad",
    "qw", "qx", "qy", "qz", "vn_mps", "ve_mps", "vd_mps", "wind_n_mps", "wind_e_mps", "wind_d_mps",
    "da_cmd_rad", "de_cmd_rad", "dr_cmd_rad",
    "da_autopilot_rad", "de_autopilot_rad", "dr_autopilot_rad",
    "da_applied_rad", "de_applied_rad", "dr_applied_rad", "throttle",
    "ctrl_mu_rad", "ctrl_alpha_rad", "ctrl_beta_rad", "ctrl_mu_ref_rad", "ctrl_alpha_ref_rad", "ctrl_beta_ref_rad",
    "ctrl_bound_time_s",
    "s_mu", "s_alpha", "s_beta", "e_mu", "e_alpha", "e_beta",
    "d_hat_mu", "d_hat_alpha", "d_hat_beta", "nn_mu", "nn_alpha", "nn_beta", "w_norm",
    "controller_id", "bound_reached_bits", "saturated_bits", "plant_time_s",
]


_NUMPY_CODES = {"B": "u1", "b": "i1", "H": "u2", "h": "i2", "I": "u4", "i": "i4", "Q": "u8", "q": "i8",
                "f": "f4", "d": "f8"}


def _record_dtype(fmt: str) -> np.dtype[Any] | None:
    """The numpy record of a little-endian struct format ("<Qf3f..."), one field per format item;
    None for a format with anything else (a char array)."""
    if not fmt.startswith("<"):
        return None
    fields = []
    for i, (count, code) in enumerate(re.findall(r"(\d*)(\D)", fmt[1:])):
        if code not in _NUMPY_CODES:
            return None
        fields.append((f"f{i}", f"<{_NUMPY_CODES[code]}", (int(count),) if count else ()))
    return np.dtype(fields)


def status_columns(dialect: Any, payloads: np.ndarray, present: np.ndarray) -> dict[str, np.ndarray]:
    """Decode every FTPPC_STATUS payload (rows of payloads, zero-extended) at once into named
    columns, NaN where present is 0 (the step's answer held none)."""
    cls = dialect.MAVLink_ftppc_status_message
    layout = struct.Struct(cls.unpacker.format)
    width = sum(max(1, n) for n in cls.array_lengths)
    n = len(present)
    data = np.ascontiguousarray(payloads, dtype=np.uint8).reshape(n, layout.size).tobytes()
    record = _record_dtype(cls.unpacker.format)
    if record is not None and record.itemsize == layout.size:
        # One read of every payload as a record array: the same numbers as unpacking each
        # (every field is exact in float64), many times faster.
        values = recfunctions.structured_to_unstructured(np.frombuffer(data, dtype=record), dtype=np.float64)
        rows = np.array(values, dtype=np.float64).reshape(n, width)
    else:
        rows = np.array(list(layout.iter_unpack(data)), dtype=np.float64).reshape(n, width)
    rows[np.asarray(present) == 0] = np.nan
    col, out = 0, {}
    for name, n in zip(cls.ordered_fieldnames, cls.array_lengths, strict=True):
        out[name] = rows[:, col:col + max(1, n)]
        col += max(1, n)
    return out


def no_status(dialect: Any, n: int) -> dict[str, np.ndarray]:
    """status_columns of n steps none of whose answers held an FTPPC_STATUS."""
    size = struct.calcsize(dialect.MAVLink_ftppc_status_message.unpacker.format)
    return status_columns(dialect, np.zeros((n, size), dtype=np.uint8), np.zeros(n, dtype=np.uint8))


def assemble(raw_plant: np.ndarray, status: dict[str, np.ndarray],
              commands: list[tuple[float, float, float, float]], dt_s: float,
              surfaces_after_rad: tuple[float, float, float], reference_rad: np.ndarray) -> dict[str, np.ndarray]:
    """Named columns. reference_rad (N, 3): the judge's own x1d (ftc_hil.scenario.reference); what the
    controller reports it tracks goes to ctrl_*_ref_rad beside its other internals, never to *_ref_rad."""
    plant = np.asarray(raw_plant, dtype=float).reshape(-1, len(PLANT_COLUMNS))
    cols = {name: plant[:, i] for i, name in enumerate(PLANT_COLUMNS)}
    n = plant.shape[0]
    # Row k holds the state at step k and the autopilot's answer to it, which the plant applies
    # during step k -> k+1: so the deflection applied in row k is what state k+1 shows.
    for i, s in enumerate(("da", "de", "dr")):
        cols[f"{s}_applied_rad"] = np.append(cols[f"{s}_applied_rad"][1:], surfaces_after_rad[i])
    # The run's clock is the step count (exact); JSBSim's own clock, which sums 1 ms steps in
    # floating point, is kept beside it.
    cols["plant_time_s"] = cols["time_s"]
    cols["time_s"] = np.arange(n) * dt_s
    cmd = np.asarray(commands[:n], dtype=float).reshape(-1, 4)
    for i, a in enumerate(AXES):
        cols[f"{a}_ref_rad"] = reference_rad[:n, i]
        cols[f"{a}_cmd_rad"] = cmd[:, i]
        cols[f"ctrl_{a}_rad"] = status["x1_rad"][:, i]
        cols[f"ctrl_{a}_ref_rad"] = status["x1d_rad"][:, i]
        cols[f"s_{a}"] = status["s"][:, i]
        cols[f"e_{a}"] = status["e"][:, i]
        cols[f"d_hat_{a}"] = status["d_hat"][:, i]
        cols[f"nn_{a}"] = status["nn_out"][:, i]
    cols["airspeed_cmd_mps"] = cmd[:, 3]
    for i, s in enumerate(("da", "de", "dr")):
        cols[f"{s}_cmd_rad"] = status["u_cmd_rad"][:, i]
        cols[f"{s}_autopilot_rad"] = status["u_applied_rad"][:, i]
    cols["ctrl_bound_time_s"] = status["bound_time_s"][:, 0]
    cols["w_norm"] = status["w_norm"][:, 0]
    controller = status["controller"][:, 0]
    cols["controller_id"] = np.where(np.isfinite(controller), controller, -1)   # -1: no FTPPC_STATUS
    for name in ("bound_reached", "saturated"):
        v = status[name][:, 0]
        cols[f"{name}_bits"] = np.where(np.isfinite(v), v, 0)
    return cols
