"""Facts the harness shares with the autopilot, each checked against its one home.

- Controller names and their FTC_CTRL order: the module YAML's FTC_CTRL enum (PX4's convention,
  the parameter source), served by ftppc_sitl.
- Parameter names the harness sets (FTC_CTRL, the prescribed-performance rows, the fault sizes,
  SYS_FAILURE_EN): the autopilot's own table, `ftppc_sitl --list-params=json`.
- Prescribed-performance defaults: a scenario without [performance] flies what the autopilot
  flies by default.
- Fault types: MAVLink's FAILURE_TYPE enum, by name, as pymavlink and MAVSDK both carry it.
"""
from __future__ import annotations

import json
import subprocess

import pytest
import yaml
from mavsdk.plugins.failure import FailureType
from test_sitl_support import sitl_binary

from ftc_hil import paths
from ftc_hil.link import mavlink_dialect
from ftc_hil.scenario.spec import (
    CONTROLLERS,
    FAULT_PARAM_PREFIX,
    FAULT_TYPES,
    PerformanceSection,
    performance_params,
)

MODULE_DIR = paths.REPO_ROOT / "px4_module" / "src" / "modules" / "ftppc_control"


@pytest.fixture(scope="module")
def table(cpp_build_dir) -> dict[str, dict]:
    listing = subprocess.run([str(sitl_binary(cpp_build_dir)), "--list-params=json"], capture_output=True,
                             text=True, timeout=30, check=True)
    return {row["name"]: row for row in json.loads(listing.stdout)}


def _yaml_parameters() -> dict[str, dict]:
    """Every parameter the module's YAML files define (module.yaml and the baselines' own)."""
    out: dict[str, dict] = {}
    for path in sorted(MODULE_DIR.glob("module*.yaml")):
        doc = yaml.safe_load(path.read_text())
        out.update({name: p for group in doc["parameters"] for name, p in group["definitions"].items()})
    return out


def test_controller_names_are_module_yaml_ftc_ctrl_values(table) -> None:
    values = _yaml_parameters()["FTC_CTRL"]["values"]
    assert tuple(values[i] for i in range(len(values))) == CONTROLLERS
    assert (table["FTC_CTRL"]["min"], table["FTC_CTRL"]["max"]) == (0, len(CONTROLLERS) - 1)


def test_every_parameter_the_harness_sets_is_in_the_autopilot_table(table) -> None:
    names = ["FTC_CTRL", "SYS_FAILURE_EN", *(n for n, _ in performance_params(PerformanceSection()))]
    names += [f"{prefix}_{size}" for prefix in FAULT_PARAM_PREFIX.values() for size in ("EFF", "BIAS")]
    assert [n for n in names if n not in table] == []


def test_default_prescribed_performance_is_the_autopilot_default(table) -> None:
    for name, value in performance_params(PerformanceSection()):
        assert table[name]["default"] == pytest.approx(value, rel=1e-6), name


def test_fault_types_are_mavlink_failure_types() -> None:
    dialect = mavlink_dialect.load()
    for name in FAULT_TYPES:
        code = getattr(dialect, f"FAILURE_TYPE_{name.upper()}")
        assert FailureType[name.upper()].value == code, name
