"""The judge: bounds from the scenario's PPF parameters, truth angles, criteria, summary, junit."""
from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from ftc_hil import paths
from ftc_hil.judge.verdict import bound_ratio, evaluate, prescribed_bounds, summary
from ftc_hil.report import junit
from ftc_hil.run.run_log import PLANT_COLUMNS
from ftc_hil.scenario.spec import load

PAPER = paths.SCENARIO_DIR / "paper.toml"


def test_bounds_are_the_papers_numbers() -> None:
    sc = load(PAPER)
    lo, hi = prescribed_bounds(np.array([0.0, 1000.0]), sc.performance)
    # docs/control-law.md section 5: +-1.03/2.75/1.03 deg at t = 0, +-0.34/1.37/0.17 deg late.
    np.testing.assert_allclose(np.degrees(hi[0]), [1.032, 2.748, 1.032], atol=1e-3)
    np.testing.assert_allclose(np.degrees(-lo[1]), [0.342, 1.374, 0.174], atol=1e-3)
    t = np.array([5.0])
    eps_mu = (math.radians(1.72) - math.radians(0.57)) * math.exp(-0.2 * 5.0) + math.radians(0.57)
    lo5, hi5 = prescribed_bounds(t, sc.performance)
    assert hi5[0, 0] == pytest.approx(0.6 * eps_mu) and lo5[0, 0] == pytest.approx(-0.6 * eps_mu)


def test_bound_ratio_sides_and_non_finite() -> None:
    lo, hi = np.array([-2.0, -2.0, -2.0]), np.array([1.0, 1.0, 1.0])
    r = bound_ratio(np.array([0.5, -1.0, np.nan]), lo, hi)
    assert r[0] == 0.5 and r[1] == 0.5 and r[2] == math.inf


def _level_log(n: int, dt: float) -> dict[str, np.ndarray]:
    """Wings level, zero sideslip, 25 m/s north: truth mu = 0, alpha/beta as logged."""
    cols = {name: np.zeros(n) for name in PLANT_COLUMNS}
    cols["time_s"] = np.arange(n) * dt
    cols["qw"][:] = 1.0
    cols["vn_mps"][:] = 25.0
    cols["airspeed_mps"][:] = 25.0
    cols["alt_m"][:] = 300.0
    cols["alpha_rad"][:] = 0.09
    for a, ref in (("mu", 0.0), ("alpha", 0.09), ("beta", 0.0)):
        cols[f"{a}_ref_rad"] = np.full(n, ref)
    cols["saturated_bits"] = np.zeros(n)
    cols["bound_reached_bits"] = np.zeros(n)
    return cols


def test_evaluate_pass_then_fail_at_the_right_time() -> None:
    sc = load(PAPER, ("scenario.duration_s=4", "fault=[]"))
    dt = 1.0 / sc.run.controller_rate_hz
    log = _level_log(sc.n_steps, dt)
    ok = evaluate(sc, log, sc.run.duration_s)
    assert ok.passed and ok.axes["mu"].max_bound_ratio == 0.0
    np.testing.assert_allclose(ok.derived["mu_rad"], 0.0, atol=1e-12)

    k = int(2.0 / dt)
    lo, _hi = prescribed_bounds(log["time_s"], sc.performance)
    log["alpha_rad"] = log["alpha_rad"].copy()
    log["alpha_rad"][k:k + 10] = 0.09 + lo[k:k + 10, 1] * 1.2     # 10 samples 20 % below alpha's lower bound
    log["saturated_bits"][:25] = 2
    bad = evaluate(sc, log, sc.run.duration_s)
    names = {c.name: c for c in bad.criteria}
    assert not bad.passed and not names["alpha_inside_bounds"].passed and names["mu_inside_bounds"].passed
    assert bad.axes["alpha"].max_bound_ratio == pytest.approx(1.2)
    assert bad.axes["alpha"].first_exit_s == pytest.approx(k * dt)
    assert bad.axes["alpha"].time_outside_bounds_s == pytest.approx(10 * dt)
    assert bad.saturation_time_s == pytest.approx(25 * dt)

    s = summary(sc, bad, 4.0, 0.1, "completed")
    text = json.dumps(s)                      # valid JSON (no bare inf/nan)
    for key in ("scenario", "controller", "passed", "criteria", "saturation_time_s", "sim_time_s",
                "wall_time_s", "real_time_factor"):
        assert key in s
    for a in ("mu", "alpha", "beta"):
        assert set(s[a]) >= {"rms_error_deg", "max_abs_error_deg", "max_bound_ratio", "time_outside_bounds_s"}
    assert s["real_time_factor"] == pytest.approx(40.0) and "alpha_inside_bounds" in text
    assert s["scenario"] == "paper" and s["controller"] == "pidftppc"

    root = ET.fromstring(junit.render("suite", bad, 4.0))
    cases = root.findall(".//testcase")
    assert len(cases) == len(bad.criteria)
    failed = [c.get("name") for c in cases if c.find("failure") is not None]
    assert failed == ["alpha_inside_bounds"]


def test_evaluate_crash_nan_and_short_run() -> None:
    sc = load(PAPER, ("scenario.duration_s=2", "fault=[]"))
    dt = 1.0 / sc.run.controller_rate_hz
    log = _level_log(sc.n_steps // 2, dt)
    log["alt_m"][-5:] = 10.0
    log["p_radps"][-1] = np.nan
    j = evaluate(sc, log, sc.n_steps // 2 * dt)
    failed = {c.name for c in j.criteria if not c.passed}
    # the NaN rate fails "finite"; max_body_rate judges the finite rates (all zero here)
    assert failed == {"run_completed", "min_altitude", "finite"}
    assert not j.passed
