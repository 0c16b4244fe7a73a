"""The judge's own reference (ftc_hil.scenario.reference) against the core's shaper, and a controller that lies.

The judge shapes the scenario's commands itself. Against a real ftppc_sitl it equals what the
core reports tracking (FTPPC_STATUS x1d) to float precision; and with a real ftppc_sitl whose
status stream is rewritten on the way (tests/lying_status_proxy.py: x1d := x1, a controller
claiming perfect tracking) the verdict does not move.
"""
from __future__ import annotations

import csv
import json
import math
import stat
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from test_hil_support import CliResult, build_dir, ftc_hil
from test_sitl_support import sitl_binary

from ftc_hil import paths
from ftc_hil.plant import stepper
from ftc_hil.scenario import reference
from ftc_hil.scenario import spec as scenario

BANKS = str(paths.SCENARIO_DIR / "bank_manoeuvres_faults.toml")
# The first bank (3 s ramp from 5 s), a step to the other side at 13 s, the aileron fault at 12 s.
# A generous step timeout: the proxy is a Python process between the two on a loaded machine.
SHORT = ["--step-timeout-s", "10", "--set", "scenario.duration_s=16",
         "--set", ("reference=[{time_s = 5.0, mu_deg = 20.0, alpha_from_trim_deg = 0.7, ramp_s = 3.0}, "
                   "{time_s = 13.0, mu_deg = -10.0}]"),
         "--set", 'fault=[{time_s = 12.0, surface = "aileron", type = "wrong", effectiveness = 0.5, bias_deg = 2.0}]']


def _columns(out_dir: Path) -> dict[str, np.ndarray]:
    with (out_dir / "log.csv").open() as f:
        rows = list(csv.reader(f))
    data = np.asarray(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(rows[0])}


def test_constant_command_stays_and_a_step_follows_the_critically_damped_response() -> None:
    n, dt_us, w = 2000, 4000, 4.0
    cmd = np.zeros((n, 3))
    cmd[:, 1] = 0.09
    cmd[250:, 0] = math.radians(20.0)
    x1d = reference.shape(cmd, w, dt_us)
    assert np.all(x1d[:, 1] == np.float32(0.09)) and np.all(x1d[:251, 0] == 0.0)
    t = (np.arange(n) - 250) * dt_us * 1e-6
    exact = math.radians(20.0) * (1.0 - (1.0 + w * t) * np.exp(-w * t))
    # Semi-implicit Euler at w dt = 0.016: within a percent of the step of the continuous response.
    assert np.max(np.abs(x1d[251:, 0] - exact[251:])) < 0.01 * math.radians(20.0)
    assert np.all(np.diff(x1d[:, 0]) >= 0.0) and x1d[-1, 0] == pytest.approx(math.radians(20.0), abs=1e-5)


def _stepped(cmd: np.ndarray, omega: float, dt_us: int) -> np.ndarray:
    """The shaper law stepped at every step on 3-vectors, the core's order: what shape() must equal."""
    out = np.empty(cmd.shape, dtype=np.float64)
    w = np.float32(omega)
    w_sq, two_w, dt = w * w, np.float32(2.0) * w, reference.step_dt_s(dt_us)
    x, v = cmd[0].copy(), np.zeros(3, dtype=np.float32)
    for k in range(cmd.shape[0]):
        acc = (cmd[k] - x) * w_sq - v * two_w
        out[k] = x
        v = v + acc * dt
        x = x + v * dt
    return out


def test_shape_is_the_law_stepped_at_every_step_bit_for_bit() -> None:
    # The shipped scenarios' commands, and held commands at random with signed zeros and steps
    # too small to settle: held spans filled in without stepping give the stepped law's bits.
    schedules = []
    for path in sorted(paths.SCENARIO_DIR.glob("*.toml")):
        sc = scenario.load(path)
        schedules.append((np.asarray(scenario.reference_commands(sc, 0.0523), dtype=np.float32)[:, :3],
                          reference.omega_radps(sc), 4000))
    rnd = np.random.default_rng(7)
    for omega, dt_us in ((2.0, 4000), (7.5, 1000), (4.0, 100)):
        cmd = np.repeat(rnd.normal(0.0, 0.3, (10, 3)).astype(np.float32), 300, axis=0)
        cmd[:, 2] = np.float32(-0.0)
        cmd[::7, 1] += np.float32(1e-3)
        schedules.append((cmd, omega, dt_us))
    for cmd, omega, dt_us in schedules:
        assert reference.shape(cmd, omega, dt_us).tobytes() == _stepped(cmd, omega, dt_us).tobytes()


def test_omega_comes_from_the_scenario_or_the_module_default(cpp_build_dir: Path) -> None:
    table = json.loads(subprocess.run([str(sitl_binary(cpp_build_dir)), "--list-params=json"], capture_output=True,
                                      text=True, check=True, timeout=10).stdout)
    core_default = next(r["default"] for r in table if r["name"] == reference.OMEGA_PARAM)
    assert reference.module_default(reference.OMEGA_PARAM) == pytest.approx(core_default)
    sc = scenario.load(BANKS)
    assert reference.omega_radps(sc) == reference.module_default(reference.OMEGA_PARAM)
    sc = scenario.load(BANKS, ("params.FTC_REF_OMEGA=6.5",))
    assert reference.omega_radps(sc) == 6.5


@pytest.fixture(scope="module")
def honest(cpp_build_dir: Path, tmp_path_factory: pytest.TempPathFactory) -> CliResult:
    return ftc_hil(["run", BANKS, *SHORT], tmp_path_factory.mktemp("honest"), build_dir(cpp_build_dir), timeout_s=600.0)


def test_judge_reference_equals_what_ftppc_sitl_reports(honest: CliResult) -> None:
    assert honest.code in (0, 1), honest.stderr
    log = _columns(honest.out_dir)
    for a in scenario.AXES:
        assert np.all(np.isfinite(log[f"ctrl_{a}_ref_rad"]))
        # Single precision on both sides, same order of operations: equal to the printed digits.
        np.testing.assert_allclose(log[f"{a}_ref_rad"], log[f"ctrl_{a}_ref_rad"], rtol=0, atol=1e-7)
    assert np.ptp(log["mu_ref_rad"]) > math.radians(19.0)   # the reference really moved
    s = honest.summary()
    assert s["autopilot_reference_max_diff_rad"] <= 1e-7
    assert s["reference_source"].startswith("scenario")


def _lying_build(tmp: Path, real: Path) -> Path:
    tmp.mkdir(parents=True)
    wrapper = tmp / "ftppc_sitl"
    proxy = Path(__file__).with_name("lying_status_proxy.py")
    wrapper.write_text(f'#!/bin/sh\nexec "{sys.executable}" "{proxy}" "{real}" "$@"\n')
    wrapper.chmod(wrapper.stat().st_mode | stat.S_IXUSR)
    # The harness's own compiled plant side comes from the same build dir.
    (tmp / stepper.LIBRARY_NAME).symlink_to(real.parent / stepper.LIBRARY_NAME)
    return tmp


def test_a_status_that_lies_about_x1d_leaves_the_verdict_unchanged(honest: CliResult, cpp_build_dir: Path,
                                                                     tmp_path: Path) -> None:
    real = sitl_binary(cpp_build_dir)
    lying = ftc_hil(["run", BANKS, *SHORT], tmp_path / "out", _lying_build(tmp_path / "build", real), timeout_s=600.0)
    assert lying.code == honest.code, lying.stderr
    log_l, log_h = _columns(lying.out_dir), _columns(honest.out_dir)
    # The lie arrived: the reported reference is the measured angle...
    np.testing.assert_array_equal(log_l["ctrl_mu_ref_rad"], log_l["ctrl_mu_rad"])
    assert np.max(np.abs(log_l["ctrl_mu_ref_rad"] - log_h["ctrl_mu_ref_rad"])) > math.radians(0.5)
    # ...and nothing the judge holds the run to moved.
    for name in ("mu_ref_rad", "alpha_ref_rad", "beta_ref_rad", "mu_err_rad", "alpha_err_rad", "beta_err_rad"):
        np.testing.assert_array_equal(log_l[name], log_h[name])
    s_l, s_h = lying.summary(), honest.summary()
    assert s_l["passed"] == s_h["passed"] and s_l["criteria"] == s_h["criteria"]
    for a in scenario.AXES:
        assert s_l[a] == s_h[a]
    assert s_h["mu"]["max_bound_ratio"] > 0.05   # a judge trusting x1d would have seen 0
    assert s_l["autopilot_reference_max_diff_rad"] > math.radians(0.5)
