"""The paper's experiment end to end: real ftppc_sitl over TCP, JSBSim, MAVSDK for params and faults.

What these assert is what our reproduction shows on this airframe (see the report in
README/compare output); the judge and the baselines are never adjusted to make a result come out.
"""
from __future__ import annotations

import csv
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from test_hil_support import build_dir, ftc_hil

from ftc_hil import paths

PAPER = str(paths.SCENARIO_DIR / "paper.toml")
# The paper run cut to 20 s, keeping its aileron fault at 15 s.
SHORT = ["--set", "scenario.duration_s=20",
         "--set", 'fault=[{time_s = 15.0, surface = "aileron", type = "wrong", effectiveness = 0.5, bias_deg = 2.0}]']
LOG_COLUMNS_REQUIRED = {
    "time_s", "mu_rad", "alpha_rad", "beta_rad", "mu_ref_rad", "alpha_ref_rad", "beta_ref_rad",
    "mu_err_rad", "alpha_err_rad", "beta_err_rad", "mu_lower_rad", "mu_upper_rad", "alpha_lower_rad",
    "alpha_upper_rad", "beta_lower_rad", "beta_upper_rad", "p_radps", "q_radps", "r_radps", "airspeed_mps",
    "da_cmd_rad", "de_cmd_rad", "dr_cmd_rad", "da_applied_rad", "de_applied_rad", "dr_applied_rad", "throttle",
    "s_mu", "e_mu", "d_hat_mu", "nn_mu", "w_norm", "bound_reached_bits", "saturated_bits"}


@pytest.fixture(scope="module")
def build(cpp_build_dir: Path) -> Path:
    return build_dir(cpp_build_dir)


@pytest.fixture(scope="module")
def paper_runs(build: Path, tmp_path_factory: pytest.TempPathFactory) -> dict:
    out = tmp_path_factory.mktemp("paper")
    return {c: ftc_hil(["run", PAPER, "--controller", c], out / c, build) for c in ("pidftppc", "bsc", "bsc_soft")}


def _first_exit(summary: dict) -> str | None:
    exits = [(summary[a]["first_exit_s"], a) for a in ("mu", "alpha", "beta") if summary[a]["first_exit_s"] is not None]
    return min(exits)[1] if exits else None


def test_paper_pidftppc_keeps_every_error_inside(paper_runs: dict) -> None:
    r = paper_runs["pidftppc"]
    s = r.summary()
    assert r.code == 0, (r.stdout, r.stderr, {a: s[a] for a in ("mu", "alpha", "beta")})
    assert s["passed"] and all(c["passed"] for c in s["criteria"])
    assert all(s[a]["max_bound_ratio"] < 1.0 for a in ("mu", "alpha", "beta"))


def test_paper_bsc_leaves_the_bank_bound_first(paper_runs: dict) -> None:
    r = paper_runs["bsc"]
    s = r.summary()
    assert r.code == 1, (r.stdout, r.stderr)
    assert _first_exit(s) == "mu"
    assert s["mu"]["max_bound_ratio"] > 1.0


def test_paper_bsc_soft_leaves_the_alpha_bound(paper_runs: dict) -> None:
    r = paper_runs["bsc_soft"]
    s = r.summary()
    assert r.code == 1, (r.stdout, r.stderr)
    assert s["alpha"]["max_bound_ratio"] > 1.0
    assert not next(c for c in s["criteria"] if c["name"] == "alpha_inside_bounds")["passed"]
    # it leaves alpha's bound after the elevator fault (30 s), the paper's Fig. 4(b) picture
    assert 30.0 <= s["alpha"]["first_exit_s"] < 31.0


def test_paper_outputs_follow_the_contract(paper_runs: dict) -> None:
    r = paper_runs["pidftppc"]
    s = r.summary()
    for key in ("scenario", "controller", "passed", "criteria", "saturation_time_s", "sim_time_s", "wall_time_s",
                "real_time_factor"):
        assert key in s
    assert s["scenario"] == "paper" and s["controller"] == "pidftppc" and s["sim_time_s"] == pytest.approx(60.0)
    assert s["real_time_factor"] > 1.0
    for a in ("mu", "alpha", "beta"):
        assert {"rms_error_deg", "max_abs_error_deg", "max_bound_ratio", "time_outside_bounds_s"} <= set(s[a])
    with (r.out_dir / "log.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 15000 and set(rows[0]) >= LOG_COLUMNS_REQUIRED
    # the paper's initial errors, as the judge measured them on the plant
    assert math.degrees(float(rows[0]["mu_err_rad"])) == pytest.approx(0.57, abs=0.01)
    assert math.degrees(float(rows[0]["alpha_err_rad"])) == pytest.approx(-1.43, abs=0.01)
    assert math.degrees(float(rows[0]["beta_err_rad"])) == pytest.approx(0.57, abs=0.01)
    # each WRONG fault shows in the output stage: applied = 0.5 commanded + 2 deg, from its time on
    for t_s, surface in ((15.0, "da"), (30.0, "de"), (45.0, "dr")):
        row = rows[int(t_s * 250) + 10]
        cmd, applied = float(row[f"{surface}_cmd_rad"]), float(row[f"{surface}_autopilot_rad"])
        assert applied == pytest.approx(0.5 * cmd + math.radians(2.0), abs=1e-5)
        early = rows[int(t_s * 250) - 10]
        assert float(early[f"{surface}_autopilot_rad"]) == pytest.approx(float(early[f"{surface}_cmd_rad"]), abs=1e-6)
    # what the autopilot sent is what the plant's surfaces did during that step (channel map, scaling)
    for surface in ("da", "de", "dr"):
        worst = max(abs(float(row[f"{surface}_applied_rad"]) - float(row[f"{surface}_autopilot_rad"])) for row in rows)
        assert worst < 1e-6, surface
    cases = ET.parse(r.out_dir / "junit.xml").getroot().findall(".//testcase")
    assert [c.get("name") for c in cases] == [c["name"] for c in s["criteria"]]
    for name in ("angles.png", "errors.png", "deflections.png"):
        assert (r.out_dir / name).stat().st_size > 10_000


@pytest.mark.parametrize("scenario, extra", [
    ("paper", SHORT),
    ("paper", [*SHORT, "--set", "sensors.noise=true"]),                          # seeded sensor noise
    ("turbulence", ["--set", "scenario.duration_s=10", "--set", "fault=[]"]),   # JSBSim's gusts repeat too
])
def test_same_scenario_twice_gives_byte_identical_logs(build: Path, tmp_path: Path, scenario: str,
                                                       extra: list[str]) -> None:
    args = ["run", str(paths.SCENARIO_DIR / f"{scenario}.toml"), *extra, "--no-figures"]
    a = ftc_hil(args, tmp_path / "a", build)
    b = ftc_hil(args, tmp_path / "b", build)
    assert a.code in (0, 1) and b.code == a.code, (a.stderr, b.stderr)
    assert (tmp_path / "a" / "log.csv").read_bytes() == (tmp_path / "b" / "log.csv").read_bytes()


def test_compare_overlays_and_tabulates(build: Path, tmp_path: Path) -> None:
    r = ftc_hil(["compare", PAPER, "--controllers", "pidftppc,bsc", *SHORT], tmp_path, build)
    assert r.code == 0, r.stderr
    table = (tmp_path / "comparison.md").read_text()
    assert "| pidftppc |" in table and "| bsc |" in table
    for name in ("angles.png", "errors.png", "deflections.png", "comparison.json",
                 "pidftppc/summary.json", "bsc/log.csv"):
        assert (tmp_path / name).is_file()


def _column(out_dir: Path, name: str) -> list[float]:
    with (out_dir / "log.csv").open() as f:
        return [float(row[name]) for row in csv.DictReader(f)]


def _at(values: list[float], t_s: float) -> float:
    return values[round(t_s * 250)]


# pidftppc's verdict on each scenario, as scenarios/README.md reports it (exit 0 = every bound held).
# A change that alters one must change the README's results table with it.
PIDFTPPC_EXIT = {"bank_manoeuvres_faults": 0, "stuck_rudder": 1, "turn_faults": 1, "turbulence": 1}


@pytest.mark.parametrize("scenario", sorted(PIDFTPPC_EXIT))
def test_every_other_scenario_flies_and_is_judged(build: Path, tmp_path: Path, scenario: str) -> None:
    """Each scenario does what it says on the plant, and pidftppc's verdict is the reported one."""
    r = ftc_hil(["run", str(paths.SCENARIO_DIR / f"{scenario}.toml"), "--no-figures"], tmp_path, build)
    assert r.code == PIDFTPPC_EXIT[scenario], (r.stdout, r.stderr)
    s = r.summary()
    assert s["scenario"] == scenario and s["sim_time_s"] > 10.0
    ref = [math.degrees(v) for v in _column(tmp_path, "mu_cmd_rad")]
    if scenario == "bank_manoeuvres_faults":
        assert _at(ref, 12.0) == pytest.approx(20.0) and _at(ref, 40.0) == pytest.approx(-20.0)
    elif scenario == "turn_faults":
        assert _at(ref, 10.0) == pytest.approx(30.0)
    elif scenario == "stuck_rudder":
        applied = _column(tmp_path, "dr_autopilot_rad")
        commanded = _column(tmp_path, "dr_cmd_rad")
        held = applied[int(10.0 * 250):]
        assert max(held) - min(held) < 1e-7                       # the rudder stays where it stuck
        assert max(abs(c - a) for c, a in zip(commanded[int(10.0 * 250):], held, strict=True)) > math.radians(0.5)
    elif scenario == "turbulence":
        wind_e = _column(tmp_path, "wind_e_mps")
        assert max(wind_e) - min(wind_e) > 0.5                     # gusts around the steady 3 m/s
        assert sum(wind_e) / len(wind_e) == pytest.approx(3.0, abs=1.0)
