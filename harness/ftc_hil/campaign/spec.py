"""Campaign files (TOML): load and validate into typed frozen dataclasses.

Every field is documented in scenarios/campaigns/README.md. As with scenarios, an unknown key,
a wrong type or a value out of range raises ScenarioError, whose text is ONE line naming the
file and the key (the CLI exits 2 before anything runs).
"""
from __future__ import annotations

import math
import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ftc_hil.scenario.spec import CONTROLLERS, FAULT_TYPES, SURFACES, ScenarioError

SAMPLE_METHODS = ("random", "latin_hypercube")
DIM_KINDS = ("uniform", "integer", "signed_uniform", "factor", "choice")
AXIS_KINDS = ("values", "range", "linspace")
ENVELOPE_TYPES = tuple(t for t in FAULT_TYPES if t != "ok")   # "ok" clears a fault: nothing to search
MAX_RUNS = 100_000                                            # one campaign's grid, a sanity limit


@dataclass(frozen=True)
class Axis:
    """One grid axis: every key takes each value in turn (several keys move together)."""
    keys: tuple[str, ...]
    values: tuple[Any, ...]


@dataclass(frozen=True)
class Dim:
    """One sampled dimension: kind is one of DIM_KINDS, args its two bounds or its choices."""
    keys: tuple[str, ...]
    kind: str
    args: tuple[Any, ...]


@dataclass(frozen=True)
class Sample:
    method: str
    n: int
    seed: int
    dims: tuple[Dim, ...]


@dataclass(frozen=True)
class Envelope:
    """Bisection along rays of the (loss of effectiveness, bias) plane, one fault at a time."""
    surfaces: tuple[str, ...]
    types: tuple[str, ...]
    time_s: float
    rays: int
    max_loss: float
    max_bias_deg: float
    bias_sign: int
    iterations: int


@dataclass(frozen=True)
class Campaign:
    path: Path
    name: str
    description: str
    scenario: Path                 # the base scenario, resolved against the campaign file's folder
    controllers: tuple[str, ...]
    overrides: tuple[str, ...]     # `set`: --set KEY=VALUE strings for every run
    seed: int
    worst_runs: int
    keep_logs: bool
    axes: tuple[Axis, ...]
    sample: Sample | None
    envelopes: tuple[Envelope, ...]

    @property
    def has_grid(self) -> bool:
        """Grid runs (axes x sample x controllers); with neither and no envelope, the base scenario once."""
        return bool(self.axes) or self.sample is not None or not self.envelopes


_Check = Callable[[Any], Any]


class _Ctx:
    def __init__(self, file: str) -> None:
        self.file = file

    def fail(self, key: str, message: str) -> ScenarioError:
        return ScenarioError(self.file, key, message)

    def number(self, key: str, v: Any, lo: float = -math.inf, hi: float = math.inf, lo_open: bool = False) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise self.fail(key, f"expected a finite number, got {type(v).__name__} {v!r}")
        if (v <= lo if lo_open else v < lo) or v > hi:
            raise self.fail(key, f"{v!r} is outside {'(' if lo_open else '['}{lo:g}, {hi:g}]")
        return float(v)

    def integer(self, key: str, v: Any, lo: int, hi: int) -> int:
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.fail(key, f"expected an integer, got {type(v).__name__} {v!r}")
        if not lo <= v <= hi:
            raise self.fail(key, f"{v!r} is outside {lo}..{hi}")
        return v

    def string(self, key: str, v: Any, choices: tuple[str, ...] | None = None) -> str:
        if not isinstance(v, str):
            raise self.fail(key, f"expected a string, got {type(v).__name__} {v!r}")
        if choices is not None and v not in choices:
            raise self.fail(key, f"{v!r} is not one of {', '.join(choices)}")
        return v

    def boolean(self, key: str, v: Any) -> bool:
        if not isinstance(v, bool):
            raise self.fail(key, f"expected true or false, got {type(v).__name__} {v!r}")
        return v

    def strings(self, key: str, v: Any, choices: tuple[str, ...] | None = None, empty: bool = False) -> tuple[str, ...]:
        if not isinstance(v, list) or (not v and not empty):
            raise self.fail(key, f"expected a {'' if empty else 'non-empty '}list of strings, got {v!r}")
        out = tuple(self.string(f"{key}[{i}]", x, choices) for i, x in enumerate(v))
        if len(set(out)) != len(out):
            raise self.fail(key, f"{v!r} names an entry twice")
        return out

    def table(self, key: str, v: Any) -> dict[str, Any]:
        if not isinstance(v, dict):
            raise self.fail(key, f"expected a table, got {type(v).__name__} {v!r}")
        return v

    def tables(self, key: str, v: Any) -> list[dict[str, Any]]:
        if not isinstance(v, list):
            raise self.fail(key, f"expected an array of tables [[{key}]], got {v!r}")
        return [self.table(f"{key}[{i}]", t) for i, t in enumerate(v)]

    def fields(self, prefix: str, t: dict[str, Any], known: tuple[str, ...], required: tuple[str, ...] = ()) -> None:
        for k in t:
            if k not in known:
                raise self.fail(f"{prefix}.{k}", f"unknown key (known: {', '.join(known)})")
        for k in required:
            if k not in t:
                raise self.fail(f"{prefix}.{k}", "missing required key")

    def pair(self, key: str, v: Any, lo: float = -math.inf) -> tuple[float, float]:
        if not isinstance(v, list) or len(v) != 2:
            raise self.fail(key, f"expected [low, high], got {v!r}")
        a, b = self.number(f"{key}[0]", v[0], lo), self.number(f"{key}[1]", v[1], lo)
        if b < a:
            raise self.fail(key, f"high {b:g} is below low {a:g}")
        return a, b


def _keys(ctx: _Ctx, prefix: str, t: dict[str, Any]) -> tuple[str, ...]:
    """`key = "K"` or `keys = ["K1", "K2"]` (moved together), exactly one of them."""
    if ("key" in t) == ("keys" in t):
        raise ctx.fail(prefix, "give exactly one of key or keys")
    keys = (ctx.string(f"{prefix}.key", t["key"]),) if "key" in t else ctx.strings(f"{prefix}.keys", t["keys"])
    for k in keys:
        if not k or "=" in k or k.strip() != k:
            raise ctx.fail(f"{prefix}.key", f"{k!r} is not a --set key (e.g. fault[0].time_s)")
    return keys


def _one_kind(ctx: _Ctx, prefix: str, t: dict[str, Any], kinds: tuple[str, ...]) -> str:
    given = [k for k in kinds if k in t]
    if len(given) != 1:
        raise ctx.fail(prefix, f"give exactly one of {', '.join(kinds)}")
    return given[0]


def _axis_values(ctx: _Ctx, key: str, kind: str, v: Any) -> tuple[Any, ...]:
    if kind == "values":
        if not isinstance(v, list) or not v:
            raise ctx.fail(key, f"expected a non-empty list of values, got {v!r}")
        return tuple(v)
    if not isinstance(v, list) or len(v) != 3:
        raise ctx.fail(key, f"expected [start, stop, {'step' if kind == 'range' else 'count'}], got {v!r}")
    start, stop = ctx.number(f"{key}[0]", v[0]), ctx.number(f"{key}[1]", v[1])
    if stop < start:
        raise ctx.fail(key, f"stop {stop:g} is below start {start:g}")
    if kind == "range":
        step = ctx.number(f"{key}[2]", v[2], 0.0, lo_open=True)
        n = math.floor((stop - start) / step + 1e-9) + 1
        if n > MAX_RUNS:
            raise ctx.fail(key, f"{n} values (at most {MAX_RUNS})")
        return tuple(_clean(start + i * step) for i in range(n))
    n = ctx.integer(f"{key}[2]", v[2], 1, MAX_RUNS)
    if n == 1:
        return (_clean(start),)
    return tuple(_clean(start + (stop - start) * i / (n - 1)) for i in range(n))


def _clean(x: float) -> float:
    """Round away float noise (0.1 * 3) so values, keys and --set lines read as written."""
    return float(f"{x:.12g}")


def _axis(ctx: _Ctx, i: int, t: dict[str, Any]) -> Axis:
    p = f"axis[{i}]"
    ctx.fields(p, t, ("key", "keys", *AXIS_KINDS))
    keys = _keys(ctx, p, t)
    kind = _one_kind(ctx, p, t, AXIS_KINDS)
    return Axis(keys, _axis_values(ctx, f"{p}.{kind}", kind, t[kind]))


def _dim(ctx: _Ctx, p: str, t: dict[str, Any]) -> Dim:
    ctx.fields(p, t, ("key", "keys", *DIM_KINDS))
    keys = _keys(ctx, p, t)
    kind = _one_kind(ctx, p, t, DIM_KINDS)
    key, v = f"{p}.{kind}", t[kind]
    if kind == "choice":
        if not isinstance(v, list) or not v:
            raise ctx.fail(key, f"expected a non-empty list of values, got {v!r}")
        return Dim(keys, kind, tuple(v))
    if kind == "integer":
        if not isinstance(v, list) or len(v) != 2:
            raise ctx.fail(key, f"expected [low, high], got {v!r}")
        lo, hi = ctx.integer(f"{key}[0]", v[0], -2**31, 2**31 - 1), ctx.integer(f"{key}[1]", v[1], -2**31, 2**31 - 1)
        if hi < lo:
            raise ctx.fail(key, f"high {hi} is below low {lo}")
        return Dim(keys, kind, (lo, hi))
    lo_limit = 0.0 if kind in ("signed_uniform", "factor") else -math.inf
    return Dim(keys, kind, ctx.pair(key, v, lo_limit))


def _sample(ctx: _Ctx, t: dict[str, Any], seed: int) -> Sample:
    p = "sample"
    ctx.fields(p, t, ("method", "n", "seed", "dim"), ("method", "n", "dim"))
    dims = ctx.tables(f"{p}.dim", t["dim"])
    if not dims:
        raise ctx.fail(f"{p}.dim", "at least one [[sample.dim]]")
    return Sample(method=ctx.string(f"{p}.method", t["method"], SAMPLE_METHODS),
                  n=ctx.integer(f"{p}.n", t["n"], 1, MAX_RUNS),
                  seed=ctx.integer(f"{p}.seed", t["seed"], 0, 2**31 - 1) if "seed" in t else seed,
                  dims=tuple(_dim(ctx, f"{p}.dim[{i}]", d) for i, d in enumerate(dims)))


def _envelope(ctx: _Ctx, i: int, t: dict[str, Any]) -> Envelope:
    p = f"envelope[{i}]"
    known = ("surfaces", "types", "time_s", "rays", "max_loss", "max_bias_deg", "bias_sign", "iterations")
    ctx.fields(p, t, known, ("time_s",))
    sign = ctx.integer(f"{p}.bias_sign", t.get("bias_sign", 1), -1, 1)
    if sign == 0:
        raise ctx.fail(f"{p}.bias_sign", "expected 1 or -1, got 0")
    return Envelope(
        surfaces=ctx.strings(f"{p}.surfaces", t["surfaces"], SURFACES) if "surfaces" in t else SURFACES,
        types=ctx.strings(f"{p}.types", t["types"], ENVELOPE_TYPES) if "types" in t else ("wrong",),
        time_s=ctx.number(f"{p}.time_s", t["time_s"], 0.0),
        rays=ctx.integer(f"{p}.rays", t.get("rays", 5), 2, 33),
        max_loss=ctx.number(f"{p}.max_loss", t.get("max_loss", 1.0), 0.0, 1.0, lo_open=True),
        max_bias_deg=ctx.number(f"{p}.max_bias_deg", t.get("max_bias_deg", 10.0), 0.0, 25.0, lo_open=True),
        bias_sign=sign,
        iterations=ctx.integer(f"{p}.iterations", t.get("iterations", 4), 1, 10))


def _read(path: Path, ctx: _Ctx) -> dict[str, Any]:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ctx.fail("(file)", "no such file") from None
    except (OSError, UnicodeDecodeError) as err:
        raise ctx.fail("(file)", f"cannot read: {err}") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise ctx.fail("(syntax)", f"TOML syntax error: {err}") from None


def load(path: Path | str) -> Campaign:
    path = Path(path)
    ctx = _Ctx(str(path))
    raw = _read(path, ctx)
    ctx.fields("(top)", raw, ("campaign", "axis", "sample", "envelope"), ("campaign",))
    c = ctx.table("campaign", raw["campaign"])
    p = "campaign"
    ctx.fields(p, c, ("name", "description", "scenario", "controllers", "set", "seed", "worst_runs", "keep_logs"),
               ("name", "description", "scenario", "controllers"))
    name = ctx.string(f"{p}.name", c["name"])
    if not name or not all(ch.isalnum() or ch in "_-" for ch in name):
        raise ctx.fail(f"{p}.name", f"{name!r}: letters, digits, _ and - only (it names output folders)")
    scenario = path.parent / ctx.string(f"{p}.scenario", c["scenario"])
    if not scenario.is_file():
        raise ctx.fail(f"{p}.scenario", f"{c['scenario']!r}: no such file (relative to the campaign file)")
    seed = ctx.integer(f"{p}.seed", c.get("seed", 1), 0, 2**31 - 1)
    overrides = ctx.strings(f"{p}.set", c.get("set", []), empty=True)
    for i, item in enumerate(overrides):
        if "=" not in item:
            raise ctx.fail(f"{p}.set[{i}]", f"{item!r}: expected KEY=VALUE")
    envelopes = tuple(_envelope(ctx, i, t) for i, t in enumerate(ctx.tables("envelope", raw.get("envelope", []))))
    return Campaign(
        path=path, name=name, description=ctx.string(f"{p}.description", c["description"]), scenario=scenario,
        controllers=ctx.strings(f"{p}.controllers", c["controllers"], CONTROLLERS),
        overrides=overrides, seed=seed,
        worst_runs=ctx.integer(f"{p}.worst_runs", c.get("worst_runs", 5), 0, 50),
        keep_logs=ctx.boolean(f"{p}.keep_logs", c.get("keep_logs", False)),
        axes=tuple(_axis(ctx, i, t) for i, t in enumerate(ctx.tables("axis", raw.get("axis", [])))),
        sample=_sample(ctx, ctx.table("sample", raw["sample"]), seed) if "sample" in raw else None,
        envelopes=envelopes)
