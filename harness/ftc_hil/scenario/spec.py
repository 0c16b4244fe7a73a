"""Scenario files (TOML): load, validate, override, into typed frozen dataclasses.

Every field is documented in scenarios/README.md. Unknown keys, wrong types, values out of
range, faults on surfaces that do not exist and times outside the run are all errors: they
raise ScenarioError whose text is ONE line naming the file and the key (the CLI exits 2).
"""
from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

SURFACES = ("aileron", "elevator", "rudder")
AXES = ("mu", "alpha", "beta")
FAULT_TYPES = ("ok", "off", "stuck", "wrong")
WIND_ESTIMATES = ("true", "mean")
# MAVLink FAILURE_TYPE values (common.xml): OK 0, OFF 1, STUCK 2, WRONG 4.
FAULT_TYPE_MAVLINK = {"ok": 0, "off": 1, "stuck": 2, "wrong": 4}
# Output-stage fault-size parameters of the autopilot, per surface (core table).
FAULT_PARAM_PREFIX = {"aileron": "FTC_FLT_A", "elevator": "FTC_FLT_E", "rudder": "FTC_FLT_R"}
# Prescribed-performance parameters of the autopilot, per axis: they come from [performance]
# (one source for the controller and the judge), never from [params].
AXIS_PARAM_SUFFIX = {"mu": "MU", "alpha": "AL", "beta": "BE"}
PERFORMANCE_PARAMS = {"eta_per_s": "FTC_ETA", "kl": "FTC_KL", "ku": "FTC_KU",
                      "eps0_deg": "FTC_EPS0", "epsinf_deg": "FTC_EPSI"}
CONTROLLERS = ("pidftppc", "pidftppc_literal", "bsc", "bsc_soft", "cascade")  # core ControllerType order


class ScenarioError(Exception):
    """Bad input: str(err) is one line naming file and key."""

    def __init__(self, file: str, key: str, message: str) -> None:
        super().__init__(f"{file}: {key}: {message}")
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
        return int(round(self.run.duration_s * self.run.controller_rate_hz))

    @property
    def plant_steps_per_control(self) -> int:
        return int(round(self.run.plant_rate_hz / self.run.controller_rate_hz))


# ---------------------------------------------------------------- field checking helpers

_Check = Callable[[Any], Any]


class _Ctx:
    """Where we are in the file, so errors name the key."""

    def __init__(self, file: str) -> None:
        self.file = file

    def fail(self, key: str, message: str) -> ScenarioError:
        return ScenarioError(self.file, key, message)


def _number(ctx: _Ctx, key: str, value: Any, lo: float | None = None, hi: float | None = None,
            lo_open: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ctx.fail(key, f"expected a number, got {type(value).__name__} {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise ctx.fail(key, f"expected a finite number, got {value!r}")
    if lo is not None and (v <= lo if lo_open else v < lo):
        raise ctx.fail(key, f"{value!r} is below the allowed range ({'>' if lo_open else '>='} {lo:g})")
    if hi is not None and v > hi:
        raise ctx.fail(key, f"{value!r} is above the allowed range (<= {hi:g})")
    return v


def _integer(ctx: _Ctx, key: str, value: Any, lo: int, hi: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise ctx.fail(key, f"expected an integer, got {type(value).__name__} {value!r}")
    if not lo <= value <= hi:
        raise ctx.fail(key, f"{value!r} is outside {lo}..{hi}")
    return value


def _string(ctx: _Ctx, key: str, value: Any, choices: tuple[str, ...] | None = None) -> str:
    if not isinstance(value, str):
        raise ctx.fail(key, f"expected a string, got {type(value).__name__} {value!r}")
    if choices is not None and value not in choices:
        raise ctx.fail(key, f"{value!r} is not one of {', '.join(choices)}")
    return value


def _triple(ctx: _Ctx, key: str, value: Any, lo: float | None = None, lo_open: bool = False,
            hi: float | None = None) -> tuple[float, float, float]:
    if not isinstance(value, list) or len(value) != 3:
        raise ctx.fail(key, f"expected a list of 3 numbers, got {value!r}")
    a, b, c = (_number(ctx, f"{key}[{i}]", v, lo, hi, lo_open) for i, v in enumerate(value))
    return (a, b, c)


def _table(ctx: _Ctx, key: str, value: Any) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise ctx.fail(key, f"expected a table, got {type(value).__name__} {value!r}")
    return value


def _fields(ctx: _Ctx, prefix: str, table: dict[str, Any], spec: dict[str, _Check],
            required: tuple[str, ...] = ()) -> dict[str, Any]:
    for k in table:
        if k not in spec:
            raise ctx.fail(f"{prefix}.{k}", f"unknown key (known: {', '.join(spec)})")
    for k in required:
        if k not in table:
            raise ctx.fail(f"{prefix}.{k}", "missing required key")
    return {k: spec[k](table[k]) for k in table}


# ---------------------------------------------------------------- sections

def _run_section(ctx: _Ctx, t: dict[str, Any]) -> RunSection:
    p = "scenario"
    spec: dict[str, _Check] = {
        "name": lambda v: _string(ctx, f"{p}.name", v),
        "description": lambda v: _string(ctx, f"{p}.description", v),
        "duration_s": lambda v: _number(ctx, f"{p}.duration_s", v, 0.0, 3600.0, lo_open=True),
        "controller": lambda v: _string(ctx, f"{p}.controller", v, CONTROLLERS),
        "controller_rate_hz": lambda v: _number(ctx, f"{p}.controller_rate_hz", v, 10.0, 2000.0),
        "plant_rate_hz": lambda v: _number(ctx, f"{p}.plant_rate_hz", v, 10.0, 10000.0),
        "gps_rate_hz": lambda v: _number(ctx, f"{p}.gps_rate_hz", v, 1.0, 100.0),
    }
    r = RunSection(**_fields(ctx, p, t, spec, ("name", "description", "duration_s")))
    ratio = r.plant_rate_hz / r.controller_rate_hz
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        raise ctx.fail(f"{p}.plant_rate_hz",
                       f"{r.plant_rate_hz:g} is not a whole multiple of controller_rate_hz {r.controller_rate_hz:g}")
    return r


def _initial_section(ctx: _Ctx, t: dict[str, Any]) -> InitialSection:
    p = "initial"
    spec: dict[str, _Check] = {
        "airspeed_mps": lambda v: _number(ctx, f"{p}.airspeed_mps", v, 10.0, 60.0),
        "altitude_m": lambda v: _number(ctx, f"{p}.altitude_m", v, 10.0, 10000.0),
        "gamma_deg": lambda v: _number(ctx, f"{p}.gamma_deg", v, -30.0, 30.0),
        "heading_deg": lambda v: _number(ctx, f"{p}.heading_deg", v, -360.0, 360.0),
        "lat_deg": lambda v: _number(ctx, f"{p}.lat_deg", v, -89.0, 89.0),
        "lon_deg": lambda v: _number(ctx, f"{p}.lon_deg", v, -180.0, 180.0),
        "mu_offset_deg": lambda v: _number(ctx, f"{p}.mu_offset_deg", v, -60.0, 60.0),
        "alpha_offset_deg": lambda v: _number(ctx, f"{p}.alpha_offset_deg", v, -10.0, 10.0),
        "beta_offset_deg": lambda v: _number(ctx, f"{p}.beta_offset_deg", v, -20.0, 20.0),
    }
    return InitialSection(**_fields(ctx, p, t, spec))


def _environment_section(ctx: _Ctx, t: dict[str, Any]) -> EnvironmentSection:
    p = "environment"
    spec: dict[str, _Check] = {
        "wind_ned_mps": lambda v: _triple(ctx, f"{p}.wind_ned_mps", v, -20.0, hi=20.0),
        # JSBSim's Milspec/Tustin severity table has 7 levels above "off".
        "turbulence_severity": lambda v: _integer(ctx, f"{p}.turbulence_severity", v, 0, 7),
        "wind_estimate": lambda v: _string(ctx, f"{p}.wind_estimate", v, WIND_ESTIMATES),
    }
    return EnvironmentSection(**_fields(ctx, p, t, spec))


def _sensors_section(ctx: _Ctx, t: dict[str, Any]) -> SensorsSection:
    p = "sensors"

    def flag(v: Any) -> bool:
        if not isinstance(v, bool):
            raise ctx.fail(f"{p}.noise", f"expected true or false, got {type(v).__name__} {v!r}")
        return v

    spec: dict[str, _Check] = {
        "noise": flag,
        "seed": lambda v: _integer(ctx, f"{p}.seed", v, 0, 2**31 - 1),
    }
    return SensorsSection(**_fields(ctx, p, t, spec))


def _performance_section(ctx: _Ctx, t: dict[str, Any]) -> PerformanceSection:
    p = "performance"
    spec: dict[str, _Check] = {
        "eta_per_s": lambda v: _triple(ctx, f"{p}.eta_per_s", v, 0.0, hi=100.0),
        "kl": lambda v: _triple(ctx, f"{p}.kl", v, 0.0, lo_open=True, hi=10.0),
        "ku": lambda v: _triple(ctx, f"{p}.ku", v, 0.0, lo_open=True, hi=10.0),
        "eps0_deg": lambda v: _triple(ctx, f"{p}.eps0_deg", v, 0.0, lo_open=True, hi=90.0),
        "epsinf_deg": lambda v: _triple(ctx, f"{p}.epsinf_deg", v, 0.0, lo_open=True, hi=90.0),
    }
    perf = PerformanceSection(**_fields(ctx, p, t, spec))
    for i, axis in enumerate(AXES):
        if perf.epsinf_deg[i] > perf.eps0_deg[i]:
            raise ctx.fail(f"{p}.epsinf_deg[{i}]",
                           f"{perf.epsinf_deg[i]:g} exceeds eps0_deg[{i}] {perf.eps0_deg[i]:g} ({axis})")
    return perf


def _reference_points(ctx: _Ctx, value: Any, duration_s: float) -> tuple[ReferencePoint, ...]:
    if not isinstance(value, list):
        raise ctx.fail("reference", f"expected an array of tables [[reference]], got {value!r}")
    points = []
    for i, item in enumerate(value):
        p = f"reference[{i}]"
        t = _table(ctx, p, item)
        spec: dict[str, _Check] = {
            "time_s": lambda v, p=p: _time_in_run(ctx, f"{p}.time_s", v, duration_s),
            "mu_deg": lambda v, p=p: _number(ctx, f"{p}.mu_deg", v, -60.0, 60.0),
            "alpha_from_trim_deg": lambda v, p=p: _number(ctx, f"{p}.alpha_from_trim_deg", v, -10.0, 10.0),
            "beta_deg": lambda v, p=p: _number(ctx, f"{p}.beta_deg", v, -20.0, 20.0),
            "airspeed_mps": lambda v, p=p: _number(ctx, f"{p}.airspeed_mps", v, 10.0, 60.0),
            "ramp_s": lambda v, p=p: _number(ctx, f"{p}.ramp_s", v, 0.0, 600.0),
        }
        pt = ReferencePoint(**_fields(ctx, p, t, spec, ("time_s",)))
        if points and pt.time_s < points[-1].time_s + points[-1].ramp_s:
            raise ctx.fail(f"{p}.time_s", f"{pt.time_s:g} starts before the previous point's ramp ends")
        points.append(pt)
    return tuple(points)


def _time_in_run(ctx: _Ctx, key: str, value: Any, duration_s: float) -> float:
    v = _number(ctx, key, value)
    if not 0.0 <= v < duration_s:
        raise ctx.fail(key, f"{value!r} is outside the run (0 <= t < duration_s = {duration_s:g})")
    return v


def _faults(ctx: _Ctx, value: Any, duration_s: float) -> tuple[Fault, ...]:
    if not isinstance(value, list):
        raise ctx.fail("fault", f"expected an array of tables [[fault]], got {value!r}")
    faults = []
    for i, item in enumerate(value):
        p = f"fault[{i}]"
        t = _table(ctx, p, item)
        spec: dict[str, _Check] = {
            "time_s": lambda v, p=p: _time_in_run(ctx, f"{p}.time_s", v, duration_s),
            "surface": lambda v, p=p: _string(ctx, f"{p}.surface", v, SURFACES),
            "type": lambda v, p=p: _string(ctx, f"{p}.type", v, FAULT_TYPES),
            "effectiveness": lambda v, p=p: _number(ctx, f"{p}.effectiveness", v, 0.0, 1.0),
            "bias_deg": lambda v, p=p: _number(ctx, f"{p}.bias_deg", v, -25.0, 25.0),
        }
        fields = _fields(ctx, p, t, spec, ("time_s", "surface", "type"))
        if fields["type"] != "wrong":
            for k in ("effectiveness", "bias_deg"):
                if k in fields:
                    raise ctx.fail(f"{p}.{k}", f"only a 'wrong' fault has a size (type is {fields['type']!r})")
        faults.append(Fault(**fields))
    times = [f.time_s for f in faults]
    if times != sorted(times):
        raise ctx.fail("fault", "faults must be listed in time order")
    return tuple(faults)


def _params(ctx: _Ctx, value: Any) -> tuple[tuple[str, float], ...]:
    t = _table(ctx, "params", value)
    out = []
    for name, v in t.items():
        key = f"params.{name}"
        if not (1 <= len(name) <= 16 and name.replace("_", "").isalnum() and name.upper() == name):
            raise ctx.fail(key, "parameter names are upper case, at most 16 characters (PX4 rule)")
        if any(name.startswith(pre) for pre in FAULT_PARAM_PREFIX.values()) or name == "SYS_FAILURE_EN":
            raise ctx.fail(key, "fault sizes and SYS_FAILURE_EN come from [[fault]] entries, not [params]")
        if any(name.startswith(pre + "_") for pre in PERFORMANCE_PARAMS.values()):
            raise ctx.fail(key, "prescribed-performance parameters come from [performance], not [params]")
        if name == "FTC_CTRL":
            raise ctx.fail(key, "the controller is chosen by scenario.controller or --controller, not [params]")
        out.append((name, _number(ctx, key, v)))
    return tuple(out)


def _criteria_section(ctx: _Ctx, t: dict[str, Any]) -> CriteriaSection:
    p = "criteria"

    def axes(v: Any) -> tuple[str, ...]:
        if not isinstance(v, list):
            raise ctx.fail(f"{p}.bounds_axes", f"expected a list of axis names, got {v!r}")
        return tuple(_string(ctx, f"{p}.bounds_axes[{i}]", a, AXES) for i, a in enumerate(v))

    spec: dict[str, _Check] = {
        "bounds_axes": axes,
        "min_altitude_m": lambda v: _number(ctx, f"{p}.min_altitude_m", v, -1000.0, 10000.0),
        "min_airspeed_mps": lambda v: _number(ctx, f"{p}.min_airspeed_mps", v, 0.0, 100.0),
        "max_airspeed_mps": lambda v: _number(ctx, f"{p}.max_airspeed_mps", v, 0.0, 200.0),
        "max_abs_rate_radps": lambda v: _number(ctx, f"{p}.max_abs_rate_radps", v, 0.0, 100.0, lo_open=True),
    }
    return CriteriaSection(**_fields(ctx, p, t, spec))


# ---------------------------------------------------------------- overrides (--set KEY=VALUE)

def _parse_override_value(text: str) -> Any:
    """A TOML value (number, bool, array, quoted string); a bare word is taken as a string."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text


def apply_overrides(ctx: _Ctx, raw: dict[str, Any], overrides: tuple[str, ...]) -> None:
    """--set section.key=value, --set fault[1].time_s=20, --set params.FTC_K1=5 (in place)."""
    for item in overrides:
        key, sep, text = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise ctx.fail(f"--set {item}", "expected KEY=VALUE")
        parts = key.split(".")
        node: Any = raw
        for depth, part in enumerate(parts[:-1]):
            name, _, idx = part.partition("[")
            if idx:
                arr = node.get(name) if isinstance(node, dict) else None
                try:
                    node = arr[int(idx.rstrip("]"))]
                except (TypeError, ValueError, IndexError):
                    raise ctx.fail(f"--set {key}", f"no entry {part} in the scenario") from None
            else:
                node = node.setdefault(name, {}) if isinstance(node, dict) else None
            if not isinstance(node, dict):
                raise ctx.fail(f"--set {key}", f"{'.'.join(parts[:depth + 1])} is not a table")
        node[parts[-1]] = _parse_override_value(text.strip())


# ---------------------------------------------------------------- entry point

TOP_LEVEL = ("scenario", "initial", "environment", "sensors", "performance", "reference", "fault", "params",
             "criteria")


def load(path: Path | str, overrides: tuple[str, ...] = ()) -> Scenario:
    path = Path(path)
    ctx = _Ctx(str(path))
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ctx.fail("(file)", "no such file") from None
    except (OSError, UnicodeDecodeError) as err:
        raise ctx.fail("(file)", f"cannot read: {err}") from None
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise ctx.fail("(syntax)", f"TOML syntax error: {err}") from None
    apply_overrides(ctx, raw, overrides)
    for k in raw:
        if k not in TOP_LEVEL:
            raise ctx.fail(k, f"unknown key (known: {', '.join(TOP_LEVEL)})")
    if "scenario" not in raw:
        raise ctx.fail("scenario", "missing required table [scenario]")
    run = _run_section(ctx, _table(ctx, "scenario", raw["scenario"]))
    scenario = Scenario(
        path=path,
        run=run,
        initial=_initial_section(ctx, _table(ctx, "initial", raw.get("initial", {}))),
        environment=_environment_section(ctx, _table(ctx, "environment", raw.get("environment", {}))),
        performance=_performance_section(ctx, _table(ctx, "performance", raw.get("performance", {}))),
        reference=_reference_points(ctx, raw.get("reference", []), run.duration_s),
        faults=_faults(ctx, raw.get("fault", []), run.duration_s),
        params=_params(ctx, raw.get("params", {})),
        criteria=_criteria_section(ctx, _table(ctx, "criteria", raw.get("criteria", {}))),
        sensors=_sensors_section(ctx, _table(ctx, "sensors", raw.get("sensors", {}))),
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


def reference_commands(scenario: Scenario, trim_alpha_rad: float) -> list[tuple[float, float, float, float]]:
    """(mu_rad, alpha_rad, beta_rad, airspeed_mps) commanded at each controller step.

    Before the first point (or with none) the command is wings level, trim alpha, zero sideslip
    and the initial airspeed: the paper's "desired attitude" for straight flight.
    """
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
        out.append(tuple(ai + w * (bi - ai) for ai, bi in zip(a, b)))  # type: ignore[arg-type]
    return out
