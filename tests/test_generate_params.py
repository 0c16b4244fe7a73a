"""generate_params.py: module.yaml is the one source of the C++ parameter tables.

The generated header is compiled by `make cpp` and served by ftppc_sitl, whose table
test_px4_params.py compares with module.yaml. Here: bad input is refused with one line naming
the parameter (exit 2, nothing written), and the unit PX4's list lacks comes through.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest
import yaml

GENERATOR = Path("px4_module/src/modules/ftppc_control/generate_params.py")
MODULE_YAML = Path("px4_module/src/modules/ftppc_control/module.yaml")
BASELINES_YAML = Path("px4_module/src/modules/ftppc_control/module_baselines.yaml")


def _generate(repo_root: Path, out: Path, *module_yaml: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(repo_root / GENERATOR), "--module-yaml", *map(str, module_yaml),
                           "--out", str(out)], capture_output=True, text=True, timeout=60, check=False)


def _doctored(repo_root: Path, tmp_path: Path, name: str, **changes: object) -> Path:
    doc = yaml.safe_load((repo_root / MODULE_YAML).read_text())
    for group in doc["parameters"]:
        if name in group["definitions"]:
            group["definitions"][name].update(changes)
    path = tmp_path / "module.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def test_real_yaml_gives_both_tables_and_extra_units(repo_root: Path, tmp_path: Path) -> None:
    out = tmp_path / "ftppc_params.hpp"
    done = _generate(repo_root, out, repo_root / MODULE_YAML, repo_root / BASELINES_YAML)
    assert done.returncode == 0, done.stderr
    text = out.read_text()
    assert "enum class StackParamId" in text and "enum class FaultParamId" in text
    cllb = '{"FTC_AF_CLLB", "Rolling moment derivative Cl_beta", ParamType::Float, -0.12f, -10.0f, 10.0f, "1/rad"},'
    assert cllb in text
    assert '"FTC_CTRL", "Controller: 0 pidftppc' in text and "0.0f, 0.0f, 4.0f" in text  # enum range
    assert "FTC_ENG_VMIN" not in text  # the PX4 shell's own


def test_flight_build_yaml_has_pidftppc_alone(repo_root: Path, tmp_path: Path) -> None:
    out = tmp_path / "ftppc_params.hpp"
    done = _generate(repo_root, out, repo_root / MODULE_YAML)
    assert done.returncode == 0, done.stderr
    text = out.read_text()
    assert "FTC_K1," in text and "FTC_CTRL" not in text and "FTC_BSC_" not in text and "FTC_CAS_" not in text
    assert "FaultParamId" not in text  # no fault injection in a flight build


def test_a_name_in_both_files_is_refused(repo_root: Path, tmp_path: Path) -> None:
    out = tmp_path / "ftppc_params.hpp"
    done = _generate(repo_root, out, repo_root / MODULE_YAML, repo_root / MODULE_YAML)
    assert done.returncode == 2
    assert "FTC_SURF_LIM: defined twice" in done.stderr and not out.exists()


@pytest.mark.parametrize(("changes", "message"), [
    ({"default": 500.0}, "FTC_K1: default 500 outside [0.01, 200]"),
    ({"type": "bitmask"}, "FTC_K1: type 'bitmask' has no table form"),
    ({"min": "low"}, "FTC_K1: min 'low' is not a finite number"),
    ({"description": {"short": 'say "hi"'}}, "FTC_K1: description.short must be 1..70 characters"),
])
def test_bad_entry_is_one_line_exit_2_nothing_written(repo_root: Path, tmp_path: Path, changes: dict[str, object],
                                                      message: str) -> None:
    out = tmp_path / "ftppc_params.hpp"
    done = _generate(repo_root, out, _doctored(repo_root, tmp_path, "FTC_K1", **changes))
    assert done.returncode == 2
    assert len(done.stderr.strip().splitlines()) == 1
    assert message in done.stderr
    assert not out.exists()
