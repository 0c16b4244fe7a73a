"""run_log.status_columns: every FTPPC_STATUS payload of a run decoded at once gives the numbers
unpacking each payload on its own gives, NaN rows where a step had none."""
from __future__ import annotations

import random
import re
import struct

import numpy as np

from ftc_hil.link import mavlink_dialect
from ftc_hil.run.run_log import status_columns

INT_RANGES = {"B": (0, 255), "H": (0, 65535), "I": (0, 2**32 - 1), "Q": (0, 2**40)}


def payloads(n: int, missing_every: int, seed: int) -> list[bytes | None]:
    """n payloads of random field values (None every missing_every-th when > 0)."""
    cls = mavlink_dialect.load().MAVLink_ftppc_status_message
    layout = struct.Struct(cls.unpacker.format)
    rnd = random.Random(seed)
    out: list[bytes | None] = []
    for k in range(n):
        if missing_every and k % missing_every == 0:
            out.append(None)
            continue
        values: list[float | int] = []
        for count, code in re.findall(r"(\d*)(\D)", layout.format[1:]):
            for _ in range(int(count or 1)):
                values.append(rnd.randint(*INT_RANGES[code]) if code in INT_RANGES else rnd.uniform(-1e3, 1e3))
        out.append(layout.pack(*values))
    return out


def unpacked_one_by_one(data: list[bytes | None]) -> np.ndarray:
    cls = mavlink_dialect.load().MAVLink_ftppc_status_message
    layout = struct.Struct(cls.unpacker.format)
    rows = np.full((len(data), sum(max(1, n) for n in cls.array_lengths)), np.nan)
    for k, p in enumerate(data):
        if p is not None:
            rows[k] = layout.unpack(p)
    return rows


def as_arrays(data: list[bytes | None]) -> tuple[np.ndarray, np.ndarray]:
    """The payloads as the plant stepper logs them: one zero-filled row a step, and whether it had one."""
    size = struct.calcsize(mavlink_dialect.load().MAVLink_ftppc_status_message.unpacker.format)
    rows = np.zeros((len(data), size), dtype=np.uint8)
    for k, p in enumerate(data):
        if p is not None:
            rows[k] = np.frombuffer(p, dtype=np.uint8)
    return rows, np.array([p is not None for p in data], dtype=np.uint8)


def joined(columns: dict[str, np.ndarray]) -> np.ndarray:
    cls = mavlink_dialect.load().MAVLink_ftppc_status_message
    return np.column_stack([columns[name] for name in cls.ordered_fieldnames])


def test_status_columns_are_the_payloads_unpacked_one_by_one() -> None:
    for n, missing_every in ((500, 0), (500, 7), (3, 1), (1, 0), (0, 0)):
        data = payloads(n, missing_every, seed=n + missing_every)
        got = status_columns(mavlink_dialect.load(), *as_arrays(data))
        want = unpacked_one_by_one(data)
        assert joined(got).shape == want.shape
        assert joined(got).tobytes() == want.tobytes(), (n, missing_every)   # bit for bit, NaN rows included


def test_status_columns_name_every_field_with_its_width() -> None:
    cls = mavlink_dialect.load().MAVLink_ftppc_status_message
    got = status_columns(mavlink_dialect.load(), *as_arrays(payloads(4, 0, seed=1)))
    assert list(got) == list(cls.ordered_fieldnames)
    assert [got[name].shape for name in cls.ordered_fieldnames] == [(4, max(1, n)) for n in cls.array_lengths]
