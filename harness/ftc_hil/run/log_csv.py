"""log.csv: one row per controller step, SI units, a header row; written once, at the end.

Deterministic by construction: the columns come from simulated time and values only (no wall
clock), and every float is printed with the same fixed format, so two identical runs give
byte-identical files.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

FLOAT_FORMAT = "%.10g"
INT_COLUMNS = frozenset({"step", "saturated_bits", "bound_reached_bits", "controller_id"})


def write(path: Path, columns: dict[str, np.ndarray], order: list[str]) -> None:
    """Write the named columns in `order` to path (via a temporary file, so nothing is half-written)."""
    fmt = ",".join("%d" if name in INT_COLUMNS else FLOAT_FORMAT for name in order) + "\n"
    data = [np.asarray(columns[name]).astype(np.int64 if name in INT_COLUMNS else np.float64).tolist()
            for name in order]
    # Checked before anything is written: zip() would silently cut every column to the shortest.
    lengths = {name: len(d) for name, d in zip(order, data, strict=True)}
    if len(set(lengths.values())) > 1:
        raise ValueError(f"log columns differ in length: {lengths}")
    tmp = path.with_suffix(".csv.tmp")
    with tmp.open("w", encoding="ascii", newline="") as f:
        f.write(",".join(order) + "\n")
        f.writelines(fmt % row for row in zip(*data, strict=True))
    os.replace(tmp, path)

