"""Bad input: each case exits 2 with one line naming the file and the key, and writes nothing."""
from __future__ import annotations

import os
import time
from pathlib import Path

import pytest
from test_hil_support import build_dir, ftc_hil

from ftc_hil import paths

PAPER_PATH = str(paths.SCENARIO_DIR / "paper.toml")
PAPER = Path(PAPER_PATH).read_text()


def _case(tmp_path: Path, text: str | None) -> Path:
    path = tmp_path / "scenario.toml"
    if text is not None:
        path.write_text(text)
    return path


@pytest.mark.parametrize("name, text, extra, key", [
    ("missing file", None, [], "(file)"),
    ("syntax error", PAPER.replace('name = "paper"', 'name = "paper'), [], "(syntax)"),
    ("unknown key", PAPER.replace("[initial]\n", "[initial]\nairspeed = 25.0\n"), [], "initial.airspeed"),
    ("wrong type", PAPER.replace("duration_s = 60.0", 'duration_s = "60"'), [], "scenario.duration_s"),
    ("no such surface", PAPER.replace('surface = "rudder"', 'surface = "canard"'), [], "fault[2].surface"),
    ("time outside the run", PAPER.replace("time_s = 45.0", "time_s = 75.0"), [], "fault[2].time_s"),
    ("override outside the run", PAPER, ["--set", "fault[0].time_s=-3"], "fault[0].time_s"),
    ("unknown override key", PAPER, ["--set", "environment.gusts=1"], "environment.gusts"),
    ("no such autopilot parameter", PAPER.replace("FTC_K1 = 20.0", "FTC_NOT_A_PARAM = 1.0"), [],
     "params.FTC_NOT_A_PARAM"),
    ("integer parameter given a fraction", PAPER.replace("FTC_K1 = 20.0", "FTC_FF_EN = 0.5"), [], "params.FTC_FF_EN"),
    # inside the loader's range, outside the autopilot's table (PARAM_SET would be refused)
    ("parameter outside the autopilot's range", PAPER.replace("FTC_K1 = 20.0", "FTC_K1 = 1000.0"), [],
     "params.FTC_K1"),
    ("performance outside the autopilot's range", PAPER, ["--set", "performance.eta_per_s=[50.0, 0.2, 0.2]"],
     "performance"),
    ("initial condition the airframe cannot be trimmed at", PAPER,
     ["--set", "initial.airspeed_mps=60", "--set", "initial.gamma_deg=30"], "initial"),
])
def test_bad_input_exits_2_with_one_line_and_writes_nothing(cpp_build_dir: Path, tmp_path: Path, name: str,
                                                            text: str | None, extra: list[str], key: str) -> None:
    path = _case(tmp_path, text)
    out = tmp_path / "out"
    r = ftc_hil(["run", str(path), *extra], out, build_dir(cpp_build_dir), timeout_s=60)
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert r.code == 2, (name, r.stdout, r.stderr)
    assert len(lines) == 1, lines
    assert str(path) in lines[0] and f": {key}: " in lines[0], lines[0]
    assert not out.exists()


@pytest.mark.parametrize("option, value", [("--controller", "nope"), ("--baud", "9600")])
def test_bad_command_line_is_one_line_exit_2(cpp_build_dir: Path, tmp_path: Path, option: str, value: str) -> None:
    r = ftc_hil(["run", str(paths.SCENARIO_DIR / "paper.toml"), option, value], tmp_path / "o",
                build_dir(cpp_build_dir), timeout_s=30)
    assert r.code == 2 and len(r.stderr.strip().splitlines()) == 1 and option in r.stderr, r.stderr
    assert not (tmp_path / "o").exists()


HUGE = "1" + "0" * 400          # parses as a TOML integer, too large for a float
DEEP = "[" * 3000 + "]" * 3000  # deeper than the TOML parser's recursion


def _paper_with(old: str, new: str) -> str:
    assert old in PAPER
    return PAPER.replace(old, new, 1)


@pytest.mark.parametrize("name, text, extra, needle", [
    ("huge duration in the file", _paper_with("duration_s = 60.0", f"duration_s = {HUGE}"), [],
     ": scenario.duration_s: "),
    ("huge parameter in the file", _paper_with("FTC_K1 = 20.0", f"FTC_K1 = {HUGE}"), [], ": params.FTC_K1: "),
    ("huge duration by --set", PAPER, ["--set", f"scenario.duration_s={HUGE}"], ": scenario.duration_s: "),
    ("huge parameter by --set", PAPER, ["--set", f"params.FTC_K1={HUGE}"], ": params.FTC_K1: "),
    ("zero steps", PAPER, ["--set", "scenario.duration_s=0.001", "--set", "fault=[]"], ": scenario.duration_s: "),
    ("deeply nested lists in the file", _paper_with("wind_ned_mps = [0.0, 0.0, 0.0]", f"wind_ned_mps = {DEEP}"),
     [], ": (syntax): "),
    ("deeply nested lists by --set", PAPER, ["--set", f"environment.wind_ned_mps={DEEP}"],
     ": --set environment.wind_ned_mps: "),
    ("index into a table", PAPER, ["--set", "scenario[0].name=x"], ": --set scenario[0].name: "),
    ("negative index", PAPER, ["--set", "fault[-1].time_s=50"], ": --set fault[-1].time_s: "),
    ("NUL in the name", _paper_with('name = "paper"', 'name = "pa\\u0000per"'), [], ": scenario.name: "),
    ("slash in the name", PAPER, ["--set", 'scenario.name="../../escaped"'], ": scenario.name: "),
    ("dot-dot as the name", PAPER, ["--set", 'scenario.name=".."'], ": scenario.name: "),
    ("empty name", PAPER, ["--set", 'scenario.name=""'], ": scenario.name: "),
    ("min airspeed above max", PAPER, ["--set", "criteria.min_airspeed_mps=50", "--set",
                                       "criteria.max_airspeed_mps=40"], ": criteria.min_airspeed_mps: "),
    ("fault after the last step", PAPER, ["--set", "fault[2].time_s=59.999"], ": fault[2].time_s: "),
    ("reference after the last step", PAPER + "\n[[reference]]\ntime_s = 59.999\nmu_deg = 10.0\n", [],
     ": reference[0].time_s: "),
    ("sim port out of range", PAPER, ["--sim-port", "70000"], "--sim-port 70000: "),
    ("gcs port out of range", PAPER, ["--gcs-port", "70000"], "--gcs-port 70000: "),
    ("step timeout nan", PAPER, ["--step-timeout-s", "nan"], "--step-timeout-s nan: "),
    ("step timeout negative", PAPER, ["--step-timeout-s", "-1"], "--step-timeout-s -1.0: "),
    ("connect timeout nan", PAPER, ["--connect-timeout-s", "nan"], "--connect-timeout-s nan: "),
    ("connect timeout zero", PAPER, ["--connect-timeout-s", "0"], "--connect-timeout-s 0.0: "),
    ("unknown gcs url", PAPER, ["--gcs-url", "bogus://nowhere"], "--gcs-url bogus://nowhere: "),
])
def test_each_probed_case_exits_2_with_one_line(cpp_build_dir: Path, tmp_path: Path, name: str, text: str,
                                                extra: list[str], needle: str) -> None:
    """Each case a probe found giving a traceback, a hang, a run, or exit 1/3: now one line, exit 2,
    in seconds (the subprocess timeout catches a hang), nothing written."""
    path = _case(tmp_path, text)
    out = tmp_path / "out"
    r = ftc_hil(["run", str(path), *extra], out, build_dir(cpp_build_dir), timeout_s=60)
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert r.code == 2, (name, r.stdout, r.stderr[-2000:])
    assert len(lines) == 1 and needle in lines[0], lines[:3]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["scenario.toml"]


def test_fifo_as_scenario_is_refused_not_read(cpp_build_dir: Path, tmp_path: Path) -> None:
    fifo = tmp_path / "scenario.toml"
    os.mkfifo(fifo)
    r = ftc_hil(["run", str(fifo)], tmp_path / "out", build_dir(cpp_build_dir), timeout_s=60)
    assert r.code == 2 and r.stderr.strip() == f"ftc-hil: error: {fifo}: (file): not a regular file", r.stderr
    assert not (tmp_path / "out").exists()


def _read_only_dir(tmp_path: Path) -> Path:
    """A directory this process cannot create entries in (root ignores mode bits: sysfs then)."""
    if os.geteuid() == 0:
        return Path("/sys/kernel")
    d = tmp_path / "ro"
    d.mkdir(mode=0o555)
    return d


@pytest.mark.parametrize("where", ["under a file", "read-only", "over-long name", "not an output directory"])
def test_unusable_out_dir_is_bad_input_before_the_run(cpp_build_dir: Path, tmp_path: Path, where: str) -> None:
    if where == "under a file":
        (tmp_path / "file").write_text("x")
        out = tmp_path / "file" / "out"
    elif where == "read-only":
        out = _read_only_dir(tmp_path) / "out"
    elif where == "over-long name":
        out = tmp_path / ("o" * 300)
    else:
        out = tmp_path / "mine"
        out.mkdir()
        (out / "notes.txt").write_text("keep me")
    before = sorted(str(p) for p in tmp_path.rglob("*"))
    t0 = time.monotonic()
    r = ftc_hil(["run", PAPER_PATH], out, build_dir(cpp_build_dir), timeout_s=60)
    lines = r.stderr.strip().splitlines()
    assert r.code == 2 and len(lines) == 1 and "--out " in lines[0], r.stderr
    assert time.monotonic() - t0 < 30.0          # refused up front, not after flying 60 s
    assert sorted(str(p) for p in tmp_path.rglob("*")) == before
