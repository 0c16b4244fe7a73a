"""The PX4 module's yaml files against PX4's limits and against the core's parameter table.

module.yaml and module_baselines.yaml (the research baselines and the fault injection,
MODULE_CONFIG only with the Kconfig option FTPPC_CONTROL_BASELINES) together define every
parameter; ftppc_sitl is built with both, so its table must match their union.

PX4's rules, from PX4-Autopilot main (2026-03):
- validation/module_schema.yaml: name regex [0-9A-Z_]+, description.short required, at most
  70 characters, one line; type int32|float|boolean|enum|bitmask; unit from a fixed list;
  default required;
- src/lib/parameters/px4params/srcparser.py: "Parameter Name ... is too long (Limit is 16)".
The core's table comes from the real binary: `ftppc_sitl --list-params=json`.
"""
from __future__ import annotations

import json
import math
import re
import subprocess
from pathlib import Path

import pytest
import yaml
from test_sitl_support import sitl_binary

MODULE_DIR = Path("px4_module/src/modules/ftppc_control")
YAML_FILES = ("module.yaml", "module_baselines.yaml")

NAME_RE = re.compile(r"^[0-9A-Z_]+$")
MAX_NAME_LEN = 16
MAX_SHORT_LEN = 70
PX4_TYPES = {"int32", "float", "boolean", "enum", "bitmask"}
# validation/module_schema.yaml, parameters.definitions.unit.allowed
PX4_UNITS = {
    "%", "Hz", "1/s", "mAh", "rad", "%/rad", "rad/s", "rad/s^2", "%/rad/s", "rad s^2/m", "rad s/m",
    "bit/s", "B/s", "deg", "deg*1e7", "deg/s", "deg/s^2", "celcius", "gauss", "gauss/s", "mgauss",
    "mgauss^2", "hPa", "kg", "kg/m^2", "kg m^2", "kg/m^3", "mm", "m", "m/s", "m^2", "m/s^2", "m/s^3",
    "m/s^2/sqrt(Hz)", "m/s/rad", "g0", "Ohm", "V", "A", "us", "ms", "s", "S", "A/%", "(m/s^2)^2",
    "m/m", "tan(rad)^2", "(m/s)^2", "m/rad", "m/s^3/sqrt(Hz)", "m/s/sqrt(Hz)", "s/(1000*PWM)", "%m/s",
    "min", "us/C", "N/(m/s)", "Nm/(rad/s)", "Nm", "N", "rpm", "normalized_thrust/s",
    "normalized_thrust", "norm", "SD", "dBHz",
}
# Parameters the PX4 shell alone reads (FtppcControl.hpp DEFINE_PARAMETERS).
SHELL_ONLY = {"FTC_ENG_VMIN", "FTC_ENG_VERR", "FTC_SP_MU_MAX", "FTC_SP_AL_MIN", "FTC_SP_AL_MAX"}
# In ftppc_sitl's table but defined by PX4 itself (src/lib/systemlib/system_params.c):
# module.yaml must not define them again.
PX4_OWNED = {"SYS_FAILURE_EN"}


class _UniqueKeyLoader(yaml.SafeLoader):
    """pyyaml keeps the last of two equal keys silently; PX4 would get a duplicate parameter."""


def _construct_unique_mapping(loader: _UniqueKeyLoader, node: yaml.MappingNode) -> dict:
    keys = [loader.construct_object(k) for k, _ in node.value]
    dupes = {k for k in keys if keys.count(k) > 1}
    if dupes:
        raise yaml.constructor.ConstructorError(None, None, f"duplicate keys {sorted(dupes)}", node.start_mark)
    return yaml.SafeLoader.construct_mapping(loader, node)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_unique_mapping)


def load_definitions(text: str) -> dict[str, dict]:
    doc = yaml.load(text, Loader=_UniqueKeyLoader)
    defs: dict[str, dict] = {}
    for group in doc["parameters"]:
        for name, d in group["definitions"].items():
            if name in defs:
                raise ValueError(f"{name} defined in two groups")
            defs[name] = d
    return defs


def px4_limit_problems(defs: dict[str, dict]) -> list[str]:
    """Every way an entry breaks PX4's rules, as 'NAME: what' lines."""
    problems = []
    for name, d in defs.items():
        if not NAME_RE.match(name) or len(name) > MAX_NAME_LEN:
            problems.append(f"{name}: name must match [0-9A-Z_]+ and be <= {MAX_NAME_LEN} chars")
        short = (d.get("description") or {}).get("short")
        if not isinstance(short, str) or not short or len(short) > MAX_SHORT_LEN or "\n" in short:
            problems.append(f"{name}: description.short must be one line of 1..{MAX_SHORT_LEN} chars")
        ptype = d.get("type")
        if ptype not in PX4_TYPES:
            problems.append(f"{name}: type {ptype!r} not one of {sorted(PX4_TYPES)}")
        if "unit" in d and d["unit"] not in PX4_UNITS:
            problems.append(f"{name}: unit {d['unit']!r} not in PX4's unit list")
        if "default" not in d:
            problems.append(f"{name}: no default")
            continue
        default = d["default"]
        if ptype in ("float", "int32"):
            for key in ("min", "max"):
                if not isinstance(d.get(key), (int, float)) or isinstance(d.get(key), bool):
                    problems.append(f"{name}: {key} missing or not a number")
            if (isinstance(d.get("min"), (int, float)) and isinstance(d.get("max"), (int, float))
                    and not d["min"] <= default <= d["max"]):
                problems.append(f"{name}: default {default} outside [{d['min']}, {d['max']}]")
        if ptype == "int32" and not isinstance(default, int):
            problems.append(f"{name}: int32 default {default!r} is not an integer")
        if ptype == "enum" and default not in (d.get("values") or {}):
            problems.append(f"{name}: enum default {default!r} is not one of its values")
        if ptype == "boolean" and default not in (0, 1, True, False):
            problems.append(f"{name}: boolean default {default!r}")
    return problems


def core_match_problems(defs: dict[str, dict], table: list[dict]) -> list[str]:
    """Differences between module.yaml and the core's table (name, type, default, range, unit, text)."""
    problems = []
    core = {row["name"]: row for row in table if row["name"] not in PX4_OWNED}
    for name in sorted(set(core) - set(defs)):
        problems.append(f"{name}: in the core's table, missing from module.yaml")
    for name in sorted(set(defs) - set(core) - SHELL_ONLY):
        problems.append(f"{name}: in module.yaml, not in the core's table nor a shell parameter")
    for name in sorted(set(defs) & PX4_OWNED):
        problems.append(f"{name}: PX4 defines it already")
    for name in sorted(set(core) & set(defs)):
        row, d = core[name], defs[name]
        ytype = d.get("type")
        expected = {"float"} if row["type"] == "float" else {"int32", "enum", "boolean"}
        if ytype not in expected:
            problems.append(f"{name}: yaml type {ytype} for core type {row['type']}")
        if not math.isclose(float(d.get("default", math.nan)), row["default"], rel_tol=1e-6, abs_tol=1e-9):
            problems.append(f"{name}: default {d.get('default')} != core {row['default']}")
        if ytype in ("float", "int32"):
            for key in ("min", "max"):
                if not math.isclose(float(d.get(key, math.nan)), row[key], rel_tol=1e-6, abs_tol=1e-9):
                    problems.append(f"{name}: {key} {d.get(key)} != core {row[key]}")
        if ytype == "enum":
            wanted = set(range(int(row["min"]), int(row["max"]) + 1))
            if set(d.get("values") or {}) != wanted:
                problems.append(f"{name}: enum values {sorted(d.get('values') or {})} != core range {sorted(wanted)}")
        if ytype == "boolean" and (row["min"], row["max"]) != (0, 1):
            problems.append(f"{name}: boolean for a core range {row['min']}..{row['max']}")
        unit = row["unit"]
        if unit in PX4_UNITS and d.get("unit") != unit:
            problems.append(f"{name}: unit {d.get('unit')!r} != core {unit!r}")
        if unit and unit not in PX4_UNITS and "unit" in d:
            problems.append(f"{name}: core unit {unit!r} is not a PX4 unit; leave 'unit' out")
        if d.get("description", {}).get("short") != row["description"]:
            problems.append(f"{name}: short description differs from the core's")
    return problems


@pytest.fixture(scope="module")
def yaml_texts(repo_root: Path) -> list[str]:
    return [(repo_root / MODULE_DIR / name).read_text() for name in YAML_FILES]


@pytest.fixture(scope="module")
def definitions(yaml_texts: list[str]) -> dict[str, dict]:
    defs: dict[str, dict] = {}
    for text in yaml_texts:
        more = load_definitions(text)
        assert not set(defs) & set(more), f"defined in both files: {sorted(set(defs) & set(more))}"
        defs.update(more)
    return defs


@pytest.fixture(scope="module")
def core_table(cpp_build_dir: Path) -> list[dict]:
    exe = sitl_binary(cpp_build_dir)
    out = subprocess.run([str(exe), "--list-params=json"], capture_output=True, text=True, timeout=30, check=True)
    return json.loads(out.stdout)


def test_module_yaml_names_module(yaml_texts: list[str]) -> None:
    for text in yaml_texts:
        assert yaml.safe_load(text)["module_name"] == "ftppc_control"


def test_module_yaml_within_px4_limits(definitions: dict[str, dict]) -> None:
    assert px4_limit_problems(definitions) == []


def test_module_yaml_matches_core_table(definitions: dict[str, dict], core_table: list[dict]) -> None:
    assert len(core_table) > 50  # the table really came through
    assert core_match_problems(definitions, core_table) == []


def test_shell_reads_exactly_its_yaml_parameters(repo_root: Path, definitions: dict[str, dict]) -> None:
    header = (repo_root / MODULE_DIR / "FtppcControl.hpp").read_text()
    used = set(re.findall(r"px4::params::(\w+)", header))
    assert used == SHELL_ONLY
    assert used <= set(definitions)


def test_checks_catch_bad_entries(definitions: dict[str, dict], core_table: list[dict]) -> None:
    """The checks above can fail: doctored copies must be rejected, each for its reason."""
    bad = {k: dict(v) for k, v in definitions.items()}
    name = next(iter(bad))
    bad["FTC_A_NAME_TOO_LONG"] = dict(bad[name])
    bad[name] = dict(bad[name], description={"short": "x" * 71}, unit="furlong")
    problems = "\n".join(px4_limit_problems(bad))
    assert "FTC_A_NAME_TOO_LONG: name" in problems
    assert f"{name}: description.short" in problems
    assert f"{name}: unit 'furlong'" in problems
    problems = "\n".join(core_match_problems(bad, core_table))
    assert "FTC_A_NAME_TOO_LONG: in module.yaml, not in the core's table" in problems

    shifted = {k: dict(v) for k, v in definitions.items()}
    shifted["FTC_K1"] = dict(shifted["FTC_K1"], default=shifted["FTC_K1"]["default"] + 1)
    del shifted["FTC_K2"]
    mismatch = "\n".join(core_match_problems(shifted, core_table))
    assert "FTC_K1: default" in mismatch
    assert "FTC_K2: in the core's table, missing" in mismatch

    with pytest.raises(yaml.constructor.ConstructorError):
        load_definitions("parameters:\n  - group: g\n    definitions:\n      A: {}\n      A: {}\n")
