"""Long runs: a scenario's attitude reference holds alpha and airspeed, nothing holds the flight
path, so a flight-path disturbance grows; durations beyond what the reference can fly are bad input.
"""
from __future__ import annotations

import csv
import math
import time
from pathlib import Path

import pytest
from test_hil_support import build_dir, ftc_hil

from ftc_hil import paths
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig
from ftc_hil.scenario.spec import (
    FLIGHT_PATH_GROWTH_LIMIT,
    Scenario,
    ScenarioError,
    check_flyable,
    flight_path_growth_per_s,
    flyable_duration_s,
    load,
)

PAPER = paths.SCENARIO_DIR / "paper.toml"


def _trim_alpha_rad(sc: Scenario) -> float:
    ini = sc.initial
    plant = JsbsimPlant(PlantConfig(rate_hz=sc.run.plant_rate_hz))
    trim = plant.start(InitialCondition(airspeed_mps=ini.airspeed_mps, altitude_m=ini.altitude_m,
                                        gamma_rad=math.radians(ini.gamma_deg)))
    return float(trim.alpha_rad)


def test_growth_rate_is_the_formula() -> None:
    # level: g sin(alpha) / V; a climbing trim grows faster, a descending one can be stable.
    assert flight_path_growth_per_s(0.1, 0.0, 25.0) == pytest.approx(9.80665 * math.sin(0.1) / 25.0)
    assert flight_path_growth_per_s(0.1, 0.1, 25.0) > flight_path_growth_per_s(0.1, 0.0, 25.0)
    assert flight_path_growth_per_s(0.1, math.radians(-20.0), 25.0) < 0.0


def test_paper_trim_gives_the_documented_limit() -> None:
    sc = load(PAPER)
    limit_s, rate = flyable_duration_s(sc, _trim_alpha_rad(sc))
    assert rate == pytest.approx(0.041, abs=0.001)
    assert limit_s == pytest.approx(math.log(FLIGHT_PATH_GROWTH_LIMIT) / rate)
    assert 100.0 < limit_s < 125.0


def test_worst_reference_point_sets_the_limit() -> None:
    sc = load(PAPER)
    alpha = _trim_alpha_rad(sc)
    steeper = load(PAPER, ("reference=[{time_s = 10.0, alpha_from_trim_deg = 5.0, airspeed_mps = 20.0}]",))
    assert flyable_duration_s(steeper, alpha)[0] < flyable_duration_s(sc, alpha)[0] / 1.5


@pytest.mark.parametrize("path", sorted(paths.SCENARIO_DIR.glob("*.toml")), ids=lambda p: p.name)
def test_every_shipped_scenario_is_flyable(path: Path) -> None:
    sc = load(path)
    check_flyable(sc, _trim_alpha_rad(sc))


def test_too_long_is_bad_input_before_the_autopilot_starts(cpp_build_dir: Path, tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match=r"scenario\.duration_s: 600 s is longer .* at most 11\d s"):
        sc = load(PAPER, ("scenario.duration_s=600",))
        check_flyable(sc, _trim_alpha_rad(sc))
    t0 = time.monotonic()
    r = ftc_hil(["run", str(PAPER), "--set", "scenario.duration_s=600"], tmp_path / "out",
                build_dir(cpp_build_dir), timeout_s=120)
    lines = r.stderr.strip().splitlines()
    assert r.code == 2 and len(lines) == 1 and ": scenario.duration_s: 600 s is longer" in lines[0], r.stderr
    assert time.monotonic() - t0 < 60.0        # refused at the trim, not after 600 simulated seconds
    assert not (tmp_path / "out").exists()


def test_paper_flown_to_the_limit_keeps_its_flight_path(cpp_build_dir: Path, tmp_path: Path) -> None:
    """At the limit the reference still describes the flight: level within a degree, the verdict holds."""
    sc = load(PAPER)
    limit_s, _ = flyable_duration_s(sc, _trim_alpha_rad(sc))
    duration_s = math.floor(limit_s)
    out = tmp_path / "out"
    r = ftc_hil(["run", str(PAPER), "--set", f"scenario.duration_s={duration_s}", "--no-figures"], out,
                build_dir(cpp_build_dir), timeout_s=600)
    assert r.code == 0, (r.stdout, r.stderr)
    with open(out / "log.csv") as f:
        rows = list(csv.DictReader(f))
    assert float(rows[-1]["time_s"]) > duration_s - 0.1
    gammas_deg = [math.degrees(float(row["gamma_rad"])) for row in rows]
    altitudes_m = [float(row["alt_m"]) for row in rows]
    assert max(abs(g) for g in gammas_deg) < 1.0
    assert max(altitudes_m) - min(altitudes_m) < 30.0
