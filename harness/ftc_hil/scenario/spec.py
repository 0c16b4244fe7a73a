"""Scenario files (TOML): load, validate, override, into typed frozen dataclasses.

Every field is documented in scenarios/README.md. Unknown keys, wrong types, values out of
range, faults on surfaces that do not exist and times outside the run are all errors: they
raise ScenarioError whose text is ONE line naming the file and the key (the CLI exits 2).
"""
from __future__ import annotations

import math
import os
import re
import reprlib
import stat
import tomllib
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeVar

from ftc_hil.plant.airframe import STANDARD_GRAVITY_MPS2

SURFACES = ("aileron", "elevator", "rudder")
AXES = ("mu", "alpha", "beta")
# MAVLink FAILURE_TYPE names (common.xml), lower case; their codes come from MAVLink itself (gcs.py).
FAULT_TYPES = ("ok", "off", "stuck", "wrong")
WIND_ESTIMATES = ("true", "mean")
# Output-stage fault-size parameters of the autopilot, per surface (core table).
FAULT_PARAM_PREFIX = {"aileron": "FTC_FLT_A", "elevator": "FTC_FLT_E", "rudder": "FTC_FLT_R"}
# Prescribed-performance parameters of the autopilot, per axis: they come from [performance]
# (one source for the controller and the judge), never from [params].
AXIS_PARAM_SUFFIX = {"mu": "MU", "alpha": "AL", "beta": "BE"}
PERFORMANCE_PARAMS = {"eta_per_s": "FTC_ETA", "kl": "FTC_KL", "ku": "FTC_KU",
                      "eps0_deg": "FTC_EPS0", "epsinf_deg": "FTC_EPSI"}
CONTROLLERS = ("pidftppc", "pidftppc_literal", "bsc", "bsc_soft", "cascade")  # core ControllerType order

# What the autopilot is commanded at one controller step: (mu_rad, alpha_rad, beta_rad, airspeed_mps).
Command = tuple[float, float, float, float]


class ScenarioError(Exception):
    """Bad input: str(err) is one line naming file and key."""

    def __init__(self, file: str, key: str, message: str) -> None:
        # One line whatever the parts hold (a file name or a TOML error may carry a newline).
        super().__init__(" ".join(f"{file}: {key}: {message}".splitlines()))
        self.file = file
        self.key = key


@dataclass(frozen=True)
class RunSection:
    name: str
    description: str
    duration_s: float
    controller: str = "pidftppc"
    controller_rate_hz: float = 250.0
    plant_rate_hz: float = 1000.0
    gps_rate_hz: float = 10.0


@dataclass(frozen=True)
class InitialSection:
    airspeed_mps: float = 25.0
    altitude_m: float = 300.0
    gamma_deg: float = 0.0
    heading_deg: float = 0.0
    lat_deg: float = 47.397742
    lon_deg: float = 8.545594
    mu_offset_deg: float = 0.0
    alpha_offset_deg: float = 0.0
    beta_offset_deg: float = 0.0


@dataclass(frozen=True)
class EnvironmentSection:
    wind_ned_mps: tuple[float, float, float] = (0.0, 0.0, 0.0)
    turbulence_severity: int = 0
    turbulence_seed: int = 0          # JSBSim's random seed (simulation/randomseed): 0 is its own default
    # What the autopilot is told the wind is (WIND_COV): "true" = the plant's total wind, gusts
    # included (as if it had air-data vanes); "mean" = the steady wind only (an estimator's view).
    wind_estimate: str = "true"


@dataclass(frozen=True)
class SensorsSection:
    """HIL_SENSOR white noise (ftc_hil.plant.sensors.NoiseConfig sizes), seeded so runs still repeat."""
    noise: bool = False
    seed: int = 1


@dataclass(frozen=True)
class PerformanceSection:
    """Prescribed performance functions, per axis (mu, alpha, beta)."""
    eta_per_s: tuple[float, float, float] = (0.2, 0.2, 0.2)
    kl: tuple[float, float, float] = (0.6, 0.6, 0.6)
    ku: tuple[float, float, float] = (0.6, 0.6, 0.6)
    eps0_deg: tuple[float, float, float] = (1.72, 4.58, 1.72)
    epsinf_deg: tuple[float, float, float] = (0.57, 2.29, 0.29)


@dataclass(frozen=True)
class ReferencePoint:
    """From time_s the command moves to these values (smoothly over ramp_s, 0 = a step)."""
    time_s: float
    mu_deg: float = 0.0
    alpha_from_trim_deg: float = 0.0
    beta_deg: float = 0.0
    airspeed_mps: float | None = None
    ramp_s: float = 0.0


@dataclass(frozen=True)
class Fault:
    time_s: float
    surface: str
    type: str
    effectiveness: float = 0.5
    bias_deg: float = 0.0


@dataclass(frozen=True)
class CriteriaSection:
    bounds_axes: tuple[str, ...] = AXES
    min_altitude_m: float = 30.0
    min_airspeed_mps: float = 12.0
    max_airspeed_mps: float = 45.0
    max_abs_rate_radps: float = 10.0


@dataclass(frozen=True)
class Scenario:
    path: Path
    run: RunSection
    initial: InitialSection
    environment: EnvironmentSection
    performance: PerformanceSection
    reference: tuple[ReferencePoint, ...]
    faults: tuple[Fault, ...]
    params: tuple[tuple[str, float], ...]
    criteria: CriteriaSection = field(default_factory=CriteriaSection)
    sensors: SensorsSection = field(default_factory=SensorsSection)

    @property
    def n_steps(self) -> int:
        return round(self.run.duration_s * self.run.controller_rate_hz)

    @property
    def plant_steps_per_control(self) -> int:
        return round(self.run.plant_rate_hz / self.run.controller_rate_hz)


# ---------------------------------------------------------------- the schema: every key, its kind and range

@dataclass(frozen=True)
class Number:
    """A finite number in lo..hi (lo excluded when lo_open)."""
    lo: float
    hi: float
    lo_open: bool = False


@dataclass(frozen=True)
class RunTime:
    """A time within the run: 0 <= t <= the last step's time (anything later is never reached)."""


@dataclass(frozen=True)
class Integer:
    lo: int
    hi: int


@dataclass(frozen=True)
class Text:
    """One line of printable text; one of choices when given; a safe file name when path_safe."""
    choices: tuple[str, ...] = ()
    path_safe: bool = False
    max_len: int = 200


@dataclass(frozen=True)
class Flag:
    """true or false."""


@dataclass(frozen=True)
class Triple:
    """Three numbers, one per axis (mu, alpha, beta) or per component (north, east, down)."""
    item: Number


@dataclass(frozen=True)
class NameList:
    """A list of distinct names out of choices."""
    choices: tuple[str, ...]


Kind = Number | RunTime | Integer | Text | Flag | Triple | NameList


@dataclass(frozen=True)
class Key:
    name: str
    kind: Kind
    required: bool = False


@dataclass(frozen=True)
class Section:
    name: str                       # the TOML table: [name], or [[name]] when array
    keys: tuple[Key, ...]
    array: bool = False
    required: bool = False


NAME_MAX_LEN = 64
SCHEMA: tuple[Section, ...] = (
    Section("scenario", (
        Key("name", Text(path_safe=True, max_len=NAME_MAX_LEN), required=True),
        Key("description", Text(), required=True),
        Key("duration_s", Number(0.0, 3600.0, lo_open=True), required=True),
        Key("controller", Text(CONTROLLERS)),
        Key("controller_rate_hz", Number(10.0, 2000.0)),
        Key("plant_rate_hz", Number(10.0, 10000.0)),
        Key("gps_rate_hz", Number(1.0, 100.0)),
    ), required=True),
    Section("initial", (
        Key("airspeed_mps", Number(10.0, 60.0)),
        Key("altitude_m", Number(10.0, 10000.0)),
        Key("gamma_deg", Number(-30.0, 30.0)),
        Key("heading_deg", Number(-360.0, 360.0)),
        Key("lat_deg", Number(-89.0, 89.0)),
        Key("lon_deg", Number(-180.0, 180.0)),
        Key("mu_offset_deg", Number(-60.0, 60.0)),
        Key("alpha_offset_deg", Number(-10.0, 10.0)),
        Key("beta_offset_deg", Number(-20.0, 20.0)),
    )),
    Section("environment", (
        Key("wind_ned_mps", Triple(Number(-20.0, 20.0))),
        # JSBSim's Milspec/Tustin severity table has 7 levels above "off".
        Key("turbulence_severity", Integer(0, 7)),
        Key("turbulence_seed", Integer(0, 2**31 - 1)),
        Key("wind_estimate", Text(WIND_ESTIMATES)),
    )),
    Section("sensors", (
        Key("noise", Flag()),
        Key("seed", Integer(0, 2**31 - 1)),
    )),
    Section("performance", (
        Key("eta_per_s", Triple(Number(0.0, 100.0))),
        Key("kl", Triple(Number(0.0, 10.0, lo_open=True))),
        Key("ku", Triple(Number(0.0, 10.0, lo_open=True))),
        Key("eps0_deg", Triple(Number(0.0, 90.0, lo_open=True))),
        Key("epsinf_deg", Triple(Number(0.0, 90.0, lo_open=True))),
    )),
    Section("reference", (
        Key("time_s", RunTime(), required=True),
        Key("mu_deg", Number(-60.0, 60.0)),
        Key("alpha_from_trim_deg", Number(-10.0, 10.0)),
        Key("beta_deg", Number(-20.0, 20.0)),
        Key("airspeed_mps", Number(10.0, 60.0)),
        Key("ramp_s", Number(0.0, 600.0)),
    ), array=True),
    Section("fault", (
        Key("time_s", RunTime(), required=True),
        Key("surface", Text(SURFACES), required=True),
        Key("type", Text(FAULT_TYPES), required=True),
        Key("effectiveness", Number(0.0, 1.0)),
        Key("bias_deg", Number(-25.0, 25.0)),
    ), array=True),
    Section("criteria", (
        Key("bounds_axes", NameList(AXES)),
        Key("min_altitude_m", Number(-1000.0, 10000.0)),
        Key("min_airspeed_mps", Number(0.0, 100.0)),
        Key("max_airspeed_mps", Number(0.0, 200.0)),
        Key("max_abs_rate_radps", Number(0.0, 100.0, lo_open=True)),
    )),
)
PARAMS = "params"       # [params]: NAME = number, free names (the autopilot's table decides)
SECTIONS = {s.name: s for s in SCHEMA}
FILE_MAX_BYTES = 1 << 20


def step_at(time_s: float, controller_rate_hz: float) -> int:
    """The first controller step at or after time_s (where a fault is injected, a point starts)."""
    return math.ceil(time_s * controller_rate_hz - 1e-9)


# ---------------------------------------------------------------- checking values against the schema

_SHOW = reprlib.Repr()
_SHOW.maxstring = _SHOW.maxother = 40
_SHOW.maxlist = _SHOW.maxdict = 4
_SHOW.maxlevel = 2
_PATH_SAFE = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.-]*")


def show(value: object) -> str:
    """A value in an error line: short, whatever its size or depth."""
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) >= 10**15:
        return f"an integer of {len(str(abs(value)))} digits"
    return _SHOW.repr(value)


def clip(text: str, limit: int = 60) -> str:
    """A name from the input in an error line: control characters escaped, long ones cut."""
    if not text.isprintable():
        text = text.encode("unicode_escape").decode("ascii")
    return text if len(text) <= limit else text[:limit - 3] + "..."


# What TOML gives before it is checked: any value, tables keyed by name.
Table = dict[str, object]
# A value once checked against its Kind (Number, RunTime -> float; Integer -> int; Text -> str;
# Flag -> bool; Triple -> three floats; NameList -> names).
FieldValue = float | int | str | bool | tuple[float, float, float] | tuple[str, ...]
_Built = TypeVar("_Built")


class _Source:
    """The scenario file being read: its name for error lines; once [scenario] is read, the
    controller rate and last step that bound every RunTime."""

    def __init__(self, file: str) -> None:
        self.file = file
        self.rate_hz = 1.0
        self.last_step = 2**62

    def fail(self, key: str, message: str) -> ScenarioError:
        return ScenarioError(self.file, key, message)


def _number(src: _Source, key: str, value: object, kind: Number | None = None) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise src.fail(key, f"expected a number, got {type(value).__name__} {show(value)}")
    try:
        v = float(value)
    except OverflowError:
        raise src.fail(key, f"{show(value)} is too large for a number") from None
    if not math.isfinite(v):
        raise src.fail(key, f"expected a finite number, got {value!r}")
    if kind is not None:
        if v <= kind.lo if kind.lo_open else v < kind.lo:
            raise src.fail(key, f"{show(value)} is below the allowed range "
                                f"({'>' if kind.lo_open else '>='} {kind.lo:g})")
        if v > kind.hi:
            raise src.fail(key, f"{show(value)} is above the allowed range (<= {kind.hi:g})")
    return v


def _run_time(src: _Source, key: str, value: object) -> float:
    v = _number(src, key, value)
    if not (v >= 0.0 and step_at(v, src.rate_hz) <= src.last_step):
        raise src.fail(key, f"{show(value)} is outside the run (0 <= t <= {src.last_step / src.rate_hz:g} s, "
                            "the last controller step)")
    return v


def _integer(src: _Source, key: str, value: object, kind: Integer) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise src.fail(key, f"expected an integer, got {type(value).__name__} {show(value)}")
    if not kind.lo <= value <= kind.hi:
        raise src.fail(key, f"{show(value)} is outside {kind.lo}..{kind.hi}")
    return value


def _string(src: _Source, key: str, value: object, kind: Text) -> str:
    if not isinstance(value, str):
        raise src.fail(key, f"expected a string, got {type(value).__name__} {show(value)}")
    if kind.choices:
        if value not in kind.choices:
            raise src.fail(key, f"{show(value)} is not one of {', '.join(kind.choices)}")
        return value
    if not 1 <= len(value) <= kind.max_len:
        raise src.fail(key, f"expected 1 to {kind.max_len} characters, got {len(value)}")
    if not value.isprintable():
        raise src.fail(key, f"{show(value)} holds a control character (one printable line expected)")
    if kind.path_safe and (not _PATH_SAFE.fullmatch(value) or value in (".", "..")):
        raise src.fail(key, f"{show(value)} is not a safe file name (letters, digits, _ . -; "
                            "not starting with . or -): it names output directories")
    return value


def _flag(src: _Source, key: str, value: object) -> bool:
    if not isinstance(value, bool):
        raise src.fail(key, f"expected true or false, got {type(value).__name__} {show(value)}")
    return value


def _triple(src: _Source, key: str, value: object, kind: Triple) -> tuple[float, float, float]:
    if not isinstance(value, list) or len(value) != 3:
        raise src.fail(key, f"expected a list of 3 numbers, got {show(value)}")
    a, b, c = (_number(src, f"{key}[{i}]", v, kind.item) for i, v in enumerate(value))
    return (a, b, c)


def _names(src: _Source, key: str, value: object, kind: NameList) -> tuple[str, ...]:
    if not isinstance(value, list):
        raise src.fail(key, f"expected a list of names, got {show(value)}")
    names = tuple(_string(src, f"{key}[{i}]", a, Text(kind.choices)) for i, a in enumerate(value))
    if len(set(names)) != len(names):
        raise src.fail(key, f"{show(value)} names an entry twice")
    return names


def check_value(src: _Source, key: str, kind: Kind, value: object) -> FieldValue:
    """One value against its kind in the schema; raises ScenarioError naming key."""
    if isinstance(kind, Number):
        return _number(src, key, value, kind)
    if isinstance(kind, RunTime):
        return _run_time(src, key, value)
    if isinstance(kind, Integer):
        return _integer(src, key, value, kind)
    if isinstance(kind, Text):
        return _string(src, key, value, kind)
    if isinstance(kind, Flag):
        return _flag(src, key, value)
    if isinstance(kind, Triple):
        return _triple(src, key, value, kind)
    return _names(src, key, value, kind)


def _table(src: _Source, key: str, value: object) -> Table:
    if not isinstance(value, dict):
        raise src.fail(key, f"expected a table, got {type(value).__name__} {show(value)}")
    return value


def _fields(src: _Source, prefix: str, table: Table, section: Section) -> dict[str, FieldValue]:
    keys = {k.name: k for k in section.keys}
    for k in table:
        if k not in keys:
            raise src.fail(f"{prefix}.{clip(k)}",
                           f"unknown key (known: {', '.join(keys)})")
    for key in section.keys:
        if key.required and key.name not in table:
            raise src.fail(f"{prefix}.{key.name}", "missing required key")
    return {k: check_value(src, f"{prefix}.{k}", keys[k].kind, v) for k, v in table.items()}


def _entries(src: _Source, section: Section, value: object) -> list[tuple[str, dict[str, FieldValue]]]:
    """[[name]] tables: (key prefix, checked fields) per entry."""
    if not isinstance(value, list):
        raise src.fail(section.name, f"expected an array of tables [[{section.name}]], got {show(value)}")
    out = []
    for i, item in enumerate(value):
        p = f"{section.name}[{i}]"
        out.append((p, _fields(src, p, _table(src, p, item), section)))
    return out


# ---------------------------------------------------------------- sections

def _build(section: Callable[..., _Built], fields: dict[str, FieldValue]) -> _Built:
    """A section's dataclass from its checked fields: SECTIONS gives each key the Kind of its
    field's type, and keys left out keep the dataclass's defaults."""
    return section(**fields)


def _run_section(src: _Source, t: Table) -> RunSection:
    p = "scenario"
    r = _build(RunSection, _fields(src, p, t, SECTIONS[p]))
    ratio = r.plant_rate_hz / r.controller_rate_hz
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        raise src.fail(f"{p}.plant_rate_hz",
                       f"{r.plant_rate_hz:g} is not a whole multiple of controller_rate_hz {r.controller_rate_hz:g}")
    steps = round(r.duration_s * r.controller_rate_hz)
    if steps < 1:
        raise src.fail(f"{p}.duration_s", f"{r.duration_s:g} s is shorter than one controller step "
                                          f"({1.0 / r.controller_rate_hz:g} s at {r.controller_rate_hz:g} Hz)")
    src.rate_hz, src.last_step = r.controller_rate_hz, steps - 1
    return r


def _initial_section(src: _Source, t: Table) -> InitialSection:
    return _build(InitialSection, _fields(src, "initial", t, SECTIONS["initial"]))


def _environment_section(src: _Source, t: Table) -> EnvironmentSection:
    return _build(EnvironmentSection, _fields(src, "environment", t, SECTIONS["environment"]))


def _sensors_section(src: _Source, t: Table) -> SensorsSection:
    return _build(SensorsSection, _fields(src, "sensors", t, SECTIONS["sensors"]))


def _performance_section(src: _Source, t: Table) -> PerformanceSection:
    p = "performance"
    perf = _build(PerformanceSection, _fields(src, p, t, SECTIONS[p]))
    for i, axis in enumerate(AXES):
        if perf.epsinf_deg[i] > perf.eps0_deg[i]:
            raise src.fail(f"{p}.epsinf_deg[{i}]",
                           f"{perf.epsinf_deg[i]:g} exceeds eps0_deg[{i}] {perf.eps0_deg[i]:g} ({axis})")
    return perf


def _reference_points(src: _Source, value: object) -> tuple[ReferencePoint, ...]:
    points: list[ReferencePoint] = []
    for p, fields in _entries(src, SECTIONS["reference"], value):
        pt = _build(ReferencePoint, fields)
        if points and pt.time_s < points[-1].time_s + points[-1].ramp_s:
            raise src.fail(f"{p}.time_s", f"{pt.time_s:g} starts before the previous point's ramp ends")
        points.append(pt)
    return tuple(points)


def _faults(src: _Source, value: object) -> tuple[Fault, ...]:
    faults = []
    for p, fields in _entries(src, SECTIONS["fault"], value):
        if fields["type"] != "wrong":
            for k in ("effectiveness", "bias_deg"):
                if k in fields:
                    raise src.fail(f"{p}.{k}", f"only a 'wrong' fault has a size (type is {fields['type']!r})")
        faults.append(_build(Fault, fields))
    times = [f.time_s for f in faults]
    if times != sorted(times):
        raise src.fail("fault", "faults must be listed in time order")
    return tuple(faults)


def _params(src: _Source, value: object) -> tuple[tuple[str, float], ...]:
    t = _table(src, PARAMS, value)
    out = []
    for name, v in t.items():
        key = f"{PARAMS}.{clip(name)}"
        if not (1 <= len(name) <= 16 and name.replace("_", "").isalnum() and name.isascii()
                and name.upper() == name):
            raise src.fail(key, "parameter names are upper case, at most 16 characters (PX4 rule)")
        if any(name.startswith(pre) for pre in FAULT_PARAM_PREFIX.values()) or name == "SYS_FAILURE_EN":
            raise src.fail(key, "fault sizes and SYS_FAILURE_EN come from [[fault]] entries, not [params]")
        if any(name.startswith(pre + "_") for pre in PERFORMANCE_PARAMS.values()):
            raise src.fail(key, "prescribed-performance parameters come from [performance], not [params]")
        if name == "FTC_CTRL":
            raise src.fail(key, "the controller is chosen by scenario.controller or --controller, not [params]")
        out.append((name, _number(src, key, v)))
    return tuple(out)


def _criteria_section(src: _Source, t: Table) -> CriteriaSection:
    p = "criteria"
    c = _build(CriteriaSection, _fields(src, p, t, SECTIONS[p]))
    if c.min_airspeed_mps >= c.max_airspeed_mps:
        raise src.fail(f"{p}.min_airspeed_mps", f"{c.min_airspeed_mps:g} is not below max_airspeed_mps "
                                                f"{c.max_airspeed_mps:g}")
    return c


# ---------------------------------------------------------------- overrides (--set KEY=VALUE)

_INDEXED = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)\[([0-9]{1,9})\]")


def _toml(src: _Source, key: str, text: str) -> Table:
    """tomllib.loads, with nesting too deep for its recursive parser as bad input too."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise src.fail(key, f"TOML syntax error: {err}") from None
    except RecursionError:
        raise src.fail(key, "arrays or tables nested too deeply") from None


def _parse_override_value(src: _Source, key: str, text: str) -> object:
    """A TOML value (number, bool, array, quoted string); a bare word is taken as a string."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text
    except RecursionError:
        raise src.fail(f"--set {clip(key)}", "arrays or tables nested too deeply") from None


def _step_into(src: _Source, key: str, node: Table, part: str) -> object:
    """One dotted part of an override's key: a table, or entry N of an array of tables."""
    indexed = _INDEXED.fullmatch(part)
    if indexed is None:
        if "[" in part or "]" in part:
            raise src.fail(f"--set {clip(key)}", f"{clip(part)!r}: an entry is written NAME[N], N = 0, 1, ...")
        return node.setdefault(part, {})
    name, index = indexed.group(1), int(indexed.group(2))
    array = node.get(name)
    if not isinstance(array, list) or index >= len(array):
        have = len(array) if isinstance(array, list) else 0
        raise src.fail(f"--set {clip(key)}", f"no entry {clip(part)} in the scenario ({name} has {have})")
    return array[index]


def apply_overrides(src: _Source, raw: Table, overrides: tuple[str, ...]) -> None:
    """--set section.key=value, --set fault[1].time_s=20, --set params.FTC_K1=5 (in place)."""
    for item in overrides:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise src.fail(f"--set {clip(item)}", "expected KEY=VALUE")
        if not key.isprintable():
            raise src.fail(f"--set {clip(key)}", "the key holds a control character")
        parts = key.split(".")
        node = raw
        for depth, part in enumerate(parts[:-1]):
            inner = _step_into(src, key, node, part)
            if not isinstance(inner, dict):
                raise src.fail(f"--set {clip(key)}", f"{clip('.'.join(parts[:depth + 1]))} is not a table")
            node = inner
        node[parts[-1]] = _parse_override_value(src, key, text.strip())


# ---------------------------------------------------------------- entry point

TOP_LEVEL = (*(s.name for s in SCHEMA[:5]), "reference", "fault", PARAMS, "criteria")


def _read(src: _Source, path: Path) -> str:
    """The file's text; only a regular file of sane size (a FIFO or a device would block or never end)."""
    try:
        info = os.stat(path)
    except FileNotFoundError:
        raise src.fail("(file)", "no such file") from None
    except (OSError, ValueError) as err:
        raise src.fail("(file)", f"cannot read: {err}") from None
    if not stat.S_ISREG(info.st_mode):
        raise src.fail("(file)", "not a regular file")
    if info.st_size > FILE_MAX_BYTES:
        raise src.fail("(file)", f"{info.st_size} bytes: larger than a scenario can be ({FILE_MAX_BYTES} bytes)")
    try:
        with open(path, "rb") as f:
            return f.read(FILE_MAX_BYTES + 1).decode("utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise src.fail("(file)", f"cannot read: {err}") from None


def load(path: Path | str, overrides: tuple[str, ...] = ()) -> Scenario:
    path = Path(path)
    src = _Source(clip(str(path), 1000))
    raw = _toml(src, "(syntax)", _read(src, path))
    apply_overrides(src, raw, overrides)
    for k in raw:
        if k not in TOP_LEVEL:
            raise src.fail(clip(k), f"unknown key (known: {', '.join(TOP_LEVEL)})")
    if "scenario" not in raw:
        raise src.fail("scenario", "missing required table [scenario]")
    run = _run_section(src, _table(src, "scenario", raw["scenario"]))
    scenario = Scenario(
        path=path,
        run=run,
        initial=_initial_section(src, _table(src, "initial", raw.get("initial", {}))),
        environment=_environment_section(src, _table(src, "environment", raw.get("environment", {}))),
        performance=_performance_section(src, _table(src, "performance", raw.get("performance", {}))),
        reference=_reference_points(src, raw.get("reference", [])),
        faults=_faults(src, raw.get("fault", [])),
        params=_params(src, raw.get(PARAMS, {})),
        criteria=_criteria_section(src, _table(src, "criteria", raw.get("criteria", {}))),
        sensors=_sensors_section(src, _table(src, "sensors", raw.get("sensors", {}))),
    )
    return scenario

def performance_params(perf: PerformanceSection) -> tuple[tuple[str, float], ...]:
    """The autopilot parameters that carry the scenario's prescribed-performance functions."""
    out = []
    for attr, prefix in PERFORMANCE_PARAMS.items():
        values = getattr(perf, attr)
        for i, axis in enumerate(AXES):
            out.append((f"{prefix}_{AXIS_PARAM_SUFFIX[axis]}", float(values[i])))
    return tuple(out)


# ---------------------------------------------------------------- the commanded reference

def _smooth01(x: float) -> float:
    """Quintic smooth step: zero slope and curvature at both ends."""
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    return x * x * x * (10.0 + x * (-15.0 + 6.0 * x))


COMMANDS_KEPT = 4          # command schedules a process keeps (a campaign's runs mostly share one)
_commands_kept: OrderedDict[str, tuple[Command, ...]] = OrderedDict()


def reference_commands(scenario: Scenario, trim_alpha_rad: float) -> list[Command]:
    """(mu_rad, alpha_rad, beta_rad, airspeed_mps) commanded at each controller step.

    Before the first point (or with none) the command is wings level, trim alpha, zero sideslip
    and the initial airspeed: the paper's "desired attitude" for straight flight. A process keeps
    the last few schedules, keyed by everything they are made of (repr tells -0.0 from 0.0), and
    hands out copies: building one is a Python loop over every step.
    """
    key = repr((scenario.reference, scenario.run.controller_rate_hz, scenario.n_steps,
                scenario.initial.airspeed_mps, trim_alpha_rad))
    kept = _commands_kept.get(key)
    if kept is None:
        kept = _commands_kept[key] = tuple(_schedule(scenario, trim_alpha_rad))
        while len(_commands_kept) > COMMANDS_KEPT:
            _commands_kept.popitem(last=False)
    else:
        _commands_kept.move_to_end(key)
    return list(kept)


def _schedule(scenario: Scenario, trim_alpha_rad: float) -> list[Command]:
    dt_s = 1.0 / scenario.run.controller_rate_hz
    start = (0.0, trim_alpha_rad, 0.0, scenario.initial.airspeed_mps)
    targets = []
    previous = start
    for p in scenario.reference:
        target = (math.radians(p.mu_deg), trim_alpha_rad + math.radians(p.alpha_from_trim_deg),
                  math.radians(p.beta_deg), p.airspeed_mps if p.airspeed_mps is not None else previous[3])
        targets.append((p.time_s, p.ramp_s, previous, target))
        previous = target
    out = []
    seg = -1
    for k in range(scenario.n_steps):
        t = k * dt_s
        while seg + 1 < len(targets) and t >= targets[seg + 1][0] - 1e-9:
            seg += 1
        if seg < 0:
            out.append(start)
            continue
        t0, ramp_s, a, b = targets[seg]
        w = 1.0 if ramp_s <= 0.0 else _smooth01((t - t0) / ramp_s)
        out.append(tuple(ai + w * (bi - ai) for ai, bi in zip(a, b, strict=True)))  # type: ignore[arg-type]
    return out


# ---------------------------------------------------------------- how long the reference can be flown

# The largest growth of a flight-path disturbance a run may see: a 0.1 deg disturbance (a
# fault's transient, a gust) becomes 10 deg, beyond which the attitude reference no longer
# describes the flight the scenario meant.
FLIGHT_PATH_GROWTH_LIMIT = 100.0


def flight_path_growth_per_s(alpha_rad: float, gamma_rad: float, airspeed_mps: float) -> float:
    """Growth rate of a flight-path-angle disturbance while angle of attack and airspeed are held.

    The reference fixes alpha and the throttle holds airspeed; nothing holds the flight path. A
    climb dgamma then needs thrust W sin(dgamma) more, and thrust turns with the body, so its part
    normal to the velocity, T sin(alpha), lifts the path further; gravity's normal part W cos(gamma)
    falls off on a climbing trim. From m V dgamma/dt = T sin(alpha) + L - W cos(gamma) with
    T = D + W sin(gamma): dgamma/dt = lambda dgamma, lambda = g (sin(alpha) cos(gamma) + sin(gamma)) / V.
    """
    return STANDARD_GRAVITY_MPS2 * (math.sin(alpha_rad) * math.cos(gamma_rad) + math.sin(gamma_rad)) / airspeed_mps


def flyable_duration_s(scenario: Scenario, trim_alpha_rad: float) -> tuple[float, float]:
    """(longest duration, growth rate 1/s) for the reference's worst point: its largest angle of
    attack and lowest airspeed command, from the initial flight path."""
    alpha_rad = trim_alpha_rad + math.radians(max([0.0, *(p.alpha_from_trim_deg for p in scenario.reference)]))
    speeds = [p.airspeed_mps for p in scenario.reference if p.airspeed_mps is not None]
    airspeed_mps = min([scenario.initial.airspeed_mps, *speeds])
    rate = flight_path_growth_per_s(alpha_rad, math.radians(scenario.initial.gamma_deg), airspeed_mps)
    return (math.log(FLIGHT_PATH_GROWTH_LIMIT) / rate if rate > 0.0 else math.inf), rate


def check_flyable(scenario: Scenario, trim_alpha_rad: float) -> None:
    """Bad input: a duration longer than the attitude reference can be flown (see flyable_duration_s)."""
    limit_s, rate = flyable_duration_s(scenario, trim_alpha_rad)
    if scenario.run.duration_s > limit_s:
        raise ScenarioError(str(scenario.path), "scenario.duration_s",
                            f"{scenario.run.duration_s:g} s is longer than the attitude reference can be flown: "
                            f"at most {limit_s:.0f} s here (with alpha and airspeed held a flight-path "
                            f"disturbance grows as exp({rate:.4f}/s t), {FLIGHT_PATH_GROWTH_LIMIT:g}-fold by then; "
                            "scenarios/README.md, long runs)")
