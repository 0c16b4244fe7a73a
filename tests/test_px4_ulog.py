"""Reading PX4's ULog of a run (ftc_hil.autopilot.px4_ulog) on a ULog from a real PX4 SITL run.

tests/fixtures/px4_run/ holds what `ftc-hil run --autopilot px4` wrote for a short scenario
(3 s of paper.toml, the aileron fault at 1 s; the command is in its README): PX4's ULog
`px4.ulg`, the run's `summary.json`, and `log.csv` cut to the columns these tests read. CI has
no PX4, so this is how the reading is tested there.
"""
from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from ftc_hil.autopilot import px4_ulog
from ftc_hil.run.runner import angle_errors_deg

FIXTURE = Path(__file__).with_name("fixtures") / "px4_run"
DT_US = 4000


@pytest.fixture(scope="module")
def samples() -> dict[str, np.ndarray]:
    return px4_ulog.read_status(FIXTURE / "px4.ulg")


@pytest.fixture(scope="module")
def run_log() -> dict[str, np.ndarray]:
    with (FIXTURE / "log.csv").open() as f:
        rows = list(csv.reader(f))
    data = np.asarray(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(rows[0])}


@pytest.fixture(scope="module")
def summary() -> dict:
    return json.loads((FIXTURE / "summary.json").read_text())


def test_every_status_field_is_read(samples: dict[str, np.ndarray]) -> None:
    n = samples["timestamp_sample_us"].size
    assert n > 500 and np.all(np.diff(samples["timestamp_sample_us"]) > 0)
    for name, (_, width) in px4_ulog.FIELDS.items():
        assert samples[name].shape == (n, width), name
    assert samples["engaged"].any()
    assert set(np.unique(samples["controller"])) == {0.0}          # pidftppc
    eng = samples["engaged"]
    assert np.all(np.isfinite(samples["x1_rad"][eng])) and np.all(samples["bound_time_s"][eng] >= 0.0)


def test_the_aileron_fault_shows_in_the_status(samples: dict[str, np.ndarray], summary: dict) -> None:
    faulted = samples["faulted"][:, 0].astype(int)
    t_s = (samples["timestamp_sample_us"] - summary["px4_release_time_us"]) * 1e-6
    assert not np.any(faulted[t_s < 0.99] & 1)
    first = t_s[np.argmax(faulted & 1)]
    assert 1.0 <= first < 1.1     # injected at 1 s, acknowledged within a few steps
    assert summary["fault_acks"][0]["results"] == ["ACCEPTED"]


def test_steps_take_the_latest_engaged_sample_at_their_time(samples: dict[str, np.ndarray]) -> None:
    t = samples["timestamp_sample_us"]
    eng = np.flatnonzero(samples["engaged"])
    steps = np.array([t[eng[0]] - 1, t[eng[0]], t[eng[0]] + 1, t[eng[10]], t[eng[-1]] + 10 * DT_US])
    got = px4_ulog.at_steps(samples, steps)
    x1 = samples["x1_rad"]
    assert np.all(np.isnan(got["x1_rad"][0]))                       # before the module engaged
    np.testing.assert_array_equal(got["x1_rad"][1], x1[eng[0]])
    np.testing.assert_array_equal(got["x1_rad"][2], x1[eng[0]])      # between samples: the one before
    np.testing.assert_array_equal(got["x1_rad"][3], x1[eng[10]])
    np.testing.assert_array_equal(got["x1_rad"][4], x1[eng[-1]])     # after the last: the last


def test_the_run_log_carries_the_ulogs_internals(samples: dict[str, np.ndarray], run_log: dict[str, np.ndarray],
                                                 summary: dict) -> None:
    steps_us = summary["px4_release_time_us"] + np.arange(run_log["time_s"].size, dtype=np.int64) * DT_US
    got = px4_ulog.at_steps(samples, steps_us)
    for i, a in enumerate(("mu", "alpha", "beta")):
        np.testing.assert_allclose(run_log[f"ctrl_{a}_rad"], got["x1_rad"][:, i], rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(run_log[f"s_{a}"], got["s"][:, i], rtol=1e-9, atol=1e-12)
    assert summary["px4_engaged_at_s"] is not None and abs(summary["px4_engaged_at_s"]) < 0.1


def test_the_summary_reports_the_modules_angles_against_the_plants(run_log: dict[str, np.ndarray],
                                                                  summary: dict) -> None:
    """What the module flies on inside PX4 against JSBSim's truth, as the summary reports it for
    every run (runner.angle_errors_deg), from the ULog's status and the plant's log."""
    errors = angle_errors_deg(run_log)
    assert errors is not None
    for a in ("mu", "alpha", "beta"):
        assert errors[a]["median"] == pytest.approx(summary["controller_angle_error_deg"][a]["median"], abs=1e-6)
        assert errors[a]["p99_abs"] == pytest.approx(summary["controller_angle_error_deg"][a]["p99_abs"], abs=1e-6)


def test_the_summary_splits_the_sideslip_error_into_ekf2s_yaw_and_wind(run_log: dict[str, np.ndarray],
                                                                       summary: dict) -> None:
    """EKF2's yaw and wind estimate from the ULog against the plant's truth: the summary's
    px4_estimator_error, and the sideslip error they make, which is the module's own."""
    est = px4_ulog.read_estimator(FIXTURE / "px4.ulg")
    assert est["attitude_us"].size > 100 and est["wind_us"].size > 10
    steps_us = summary["px4_release_time_us"] + np.arange(run_log["time_s"].size, dtype=np.int64) * DT_US
    errors = px4_ulog.estimator_errors(est, steps_us, run_log)
    for name in ("yaw_deg", "wind_lateral_mps", "beta_deg", "gnss_pos_innov_along_m", "gnss_pos_innov_across_m"):
        for stat in ("median", "p99_abs"):
            assert errors[name][stat] == pytest.approx(summary["px4_estimator_error"][name][stat], abs=1e-9)
    module = angle_errors_deg(run_log)
    assert module is not None
    assert errors["beta_deg"]["median"] == pytest.approx(module["beta"]["median"], abs=0.05)


def test_a_ulog_without_ekf2s_topics_is_refused(tmp_path: Path) -> None:
    with pytest.raises(px4_ulog.UlogError, match="cannot read"):
        px4_ulog.read_estimator(tmp_path / "missing.ulg")
