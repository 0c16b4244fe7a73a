"""ftppc_sitl's command line: the parameter listing and bad arguments (exit 2, one line)."""
from __future__ import annotations

import json
import subprocess

import pytest
from test_sitl_support import sitl_binary


def run(binary, *args: str, timeout_s: float = 10.0) -> subprocess.CompletedProcess:
    return subprocess.run([str(binary), *args], capture_output=True, text=True, timeout=timeout_s, check=False)


@pytest.fixture()
def binary(cpp_build_dir):
    return sitl_binary(cpp_build_dir)


def test_list_params_tsv_and_json_agree(binary):
    tsv = run(binary, "--list-params")
    assert tsv.returncode == 0 and tsv.stderr == ""
    header, *lines = tsv.stdout.strip().splitlines()
    assert header.split("\t") == ["name", "type", "default", "min", "max", "unit", "description"]
    rows = [dict(zip(header.split("\t"), line.split("\t"), strict=True)) for line in lines]
    listing = run(binary, "--list-params=json")
    assert listing.returncode == 0
    as_json = json.loads(listing.stdout)
    assert [r["name"] for r in rows] == [r["name"] for r in as_json]
    for tsv_row, json_row in zip(rows, as_json, strict=True):
        assert json_row["type"] == tsv_row["type"] in ("float", "int32")
        assert json_row["default"] == pytest.approx(float(tsv_row["default"]))
        assert json_row["min"] <= json_row["default"] <= json_row["max"], json_row


def test_list_params_has_the_core_table_and_sys_failure_en(binary):
    rows = json.loads(run(binary, "--list-params=json").stdout)
    names = [r["name"] for r in rows]
    assert len(names) == len(set(names))
    assert all(len(n) <= 16 for n in names)  # MAVLink param_id, PX4's limit
    assert all(len(r["description"]) <= 70 for r in rows)
    assert names[-1] == "SYS_FAILURE_EN"
    failure_en = rows[-1]
    assert failure_en["type"] == "int32" and failure_en["default"] == 0
    for required in ("FTC_CTRL", "FTC_SURF_LIM", "FTC_K1", "FTC_FLT_A_EFF", "FTC_FLT_R_BIAS"):
        assert required in names


def test_help_exits_0(binary):
    result = run(binary, "--help")
    assert result.returncode == 0 and "usage: ftppc_sitl" in result.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--bogus"], "unknown argument '--bogus'"),
        (["--sim-port"], "--sim-port: missing value"),
        (["--sim-port", "70000"], "--sim-port: '70000' is not a port 1-65535"),
        (["--gcs-local-port", "abc"], "--gcs-local-port: 'abc' is not a port 1-65535"),
        (["--connect-timeout-s", "-1"], "--connect-timeout-s: '-1' is not seconds > 0"),
        (["--link-timeout-s", "nan"], "--link-timeout-s: 'nan' is not seconds > 0"),
        (["--controller", "pid"], "--controller: unknown controller 'pid'"),
        (["--param", "FTC_K1"], "--param: 'FTC_K1' is not NAME=VALUE"),
        (["--param", "NOPE=1"], "unknown parameter 'NOPE'"),
        (["--param", "FTC_K1=fast"], "'fast' is not a number"),
        (["--param", "FTC_K1=1000"], "outside 0.01..200"),
        (["--param", "FTC_CTRL=1.5"], "FTC_CTRL is an integer parameter"),
        (["--param", "SYS_FAILURE_EN=2"], "outside 0..1"),
        (["--gcs-local-port", "14600", "--gcs-remote-port", "14600"], "would talk to itself"),
        (["--sim-host", "no.such.host.invalid"], "--sim-host: cannot resolve 'no.such.host.invalid'"),
    ],
)
def test_bad_arguments_exit_2_with_one_line(binary, args, message):
    result = run(binary, *args)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("ftppc_sitl: ") and message in lines[0], result.stderr
    assert result.stdout == ""
