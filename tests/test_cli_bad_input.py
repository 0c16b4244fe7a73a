"""Bad input: each case exits 2 with one line naming the file and the key, and writes nothing."""
from __future__ import annotations

from pathlib import Path

import pytest

from ftc_hil import paths
from test_hil_support import build_dir, ftc_hil

PAPER = (paths.SCENARIO_DIR / "paper.toml").read_text()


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
