"""A campaign's grid and samples as points: each point is the (--set key, value) pairs of one run.

Grid axes multiply (itertools.product); a sample of n points (seeded random or Latin hypercube)
multiplies with the grid. Values become `--set KEY=VALUE` text through toml_value, so the run a
campaign flies is exactly the one `ftc-hil run ... --set ...` flies.
"""
from __future__ import annotations

import itertools
import json
import math
import re
from collections.abc import Callable
from typing import Any

import numpy as np

from ftc_hil.campaign.spec import Campaign, Dim, Sample

Point = tuple[tuple[str, Any], ...]
BaseValue = Callable[[str], float]          # a key's value in the base scenario (for `factor`)

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def toml_value(v: Any) -> str:
    """v as a TOML value (what --set parses back to v)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)   # a TOML basic string for everything a scenario holds
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        items = (f"{k if _BARE_KEY.match(k) else json.dumps(k)} = {toml_value(x)}" for k, x in v.items())
        return "{" + ", ".join(items) + "}"
    raise TypeError(f"no TOML form for {type(v).__name__} {v!r}")


def set_lines(point: Point) -> tuple[str, ...]:
    return tuple(f"{k}={toml_value(v)}" for k, v in point)


def _clean(x: float) -> float:
    return float(f"{x:.12g}")


def grid_points(campaign: Campaign) -> list[Point]:
    """Every combination of the axes' values (one empty point when there are no axes)."""
    per_axis = [[tuple((k, v) for k in axis.keys) for v in axis.values] for axis in campaign.axes]
    return [tuple(pair for part in combo for pair in part) for combo in itertools.product(*per_axis)]


def unit_draws(sample: Sample) -> np.ndarray:
    """(n, dims) in [0, 1): independent uniform draws, or one Latin-hypercube stratum per run and dim."""
    rng = np.random.default_rng(sample.seed)
    n, d = sample.n, len(sample.dims)
    if sample.method == "random":
        return rng.random((n, d))
    strata = np.column_stack([rng.permutation(n) for _ in range(d)]) if d else np.zeros((n, 0))
    return (strata + rng.random((n, d))) / n


def _dim_value(dim: Dim, u: float, key: str, base: BaseValue) -> Any:
    if dim.kind == "choice":
        return dim.args[min(int(u * len(dim.args)), len(dim.args) - 1)]
    if dim.kind == "integer":
        lo, hi = dim.args
        return int(min(lo + math.floor(u * (hi - lo + 1)), hi))
    lo, hi = float(dim.args[0]), float(dim.args[1])
    if dim.kind == "uniform":
        return _clean(lo + u * (hi - lo))
    if dim.kind == "signed_uniform":
        # One draw covers sign and size: the lower half of [0, 1) is negative, so a Latin
        # hypercube stratifies both.
        v = 2.0 * u - 1.0
        return _clean(math.copysign(lo + abs(v) * (hi - lo), v))
    return _clean(base(key) * (lo + u * (hi - lo)))   # factor: relative to the base scenario's value


def sample_points(sample: Sample, base: BaseValue) -> list[Point]:
    draws = unit_draws(sample)
    return [tuple((k, _dim_value(dim, float(row[j]), k, base)) for j, dim in enumerate(sample.dims) for k in dim.keys)
            for row in draws]


def points(campaign: Campaign, base: BaseValue) -> list[Point]:
    """The grid runs' points: grid x sample (no runs when the campaign has only envelopes)."""
    if not campaign.has_grid:
        return []
    grid = grid_points(campaign)
    if campaign.sample is None:
        return grid
    samples = sample_points(campaign.sample, base)
    return [g + s for g in grid for s in samples]
