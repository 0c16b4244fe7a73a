"""Plant benchmark (part of `make bench`): speed of the bare JSBSim plant and of the lockstep
pattern, cost of a state read, trim time, and the conformance residuals of the airframe
against eq. 5 (the same sampling tests/test_plant_conformance.py asserts on).

Run alone: `.venv/bin/python -m ftc_hil.bench --only plant`.
"""
from __future__ import annotations

import math
import statistics
import time
from pathlib import Path

import jsbsim
import numpy as np

from ftc_hil.plant import plant_model
from ftc_hil.plant.airframe import AEROSONDE
from ftc_hil.plant.jsbsim_plant import _STATE_PROPS, InitialCondition, JsbsimPlant, PlantConfig
from ftc_hil.plant.units import FT_M, LBS_N, SLUGFT3_KGPM3
from ftc_hil.plant.wind_axes import rot_y, rot_z

SIM_MINUTE_S = 60.0
LOCKSTEP_HZ = 250
REPEATS = 3
CONFORMANCE_SAMPLES = 1200
CONFORMANCE_SEED = 20261212


def random_states(rng: np.random.Generator, n: int) -> dict[str, np.ndarray]:
    """States inside the flight envelope (tests/test_plant_conformance.py states the ranges)."""
    return {
        "V": rng.uniform(15.0, 35.0, n),
        "alpha": np.radians(rng.uniform(-6.0, 14.0, n)),
        "beta": np.radians(rng.uniform(-12.0, 12.0, n)),
        "alt": rng.uniform(0.0, 3000.0, n),
        "phi": rng.uniform(-math.pi, math.pi, n),
        "theta": np.radians(rng.uniform(-70.0, 70.0, n)),
        "psi": rng.uniform(0.0, 2 * math.pi, n),
        "rates": rng.uniform(-1.0, 1.0, (n, 3)) * np.array([2.0, 1.0, 1.0]),
        "cmd_norm": rng.uniform(-1.0, 1.0, (n, 3)),
        "throttle": rng.uniform(0.0, 1.0, n),
    }


def jsbsim_at(fdm: jsbsim.FGFDMExec, s: dict[str, np.ndarray], i: int) -> dict[str, object]:
    """Put JSBSim at sample i (run_ic, no time passes) and read what it computes, in SI."""
    v, a, b = s["V"][i], s["alpha"][i], s["beta"][i]
    fdm["ic/h-sl-ft"] = s["alt"][i] / FT_M
    fdm["ic/phi-rad"], fdm["ic/theta-rad"], fdm["ic/psi-true-rad"] = s["phi"][i], s["theta"][i], s["psi"][i]
    fdm["ic/u-fps"] = v * math.cos(a) * math.cos(b) / FT_M
    fdm["ic/v-fps"] = v * math.sin(b) / FT_M
    fdm["ic/w-fps"] = v * math.sin(a) * math.cos(b) / FT_M
    fdm["ic/p-rad_sec"], fdm["ic/q-rad_sec"], fdm["ic/r-rad_sec"] = s["rates"][i]
    for name, c in zip(("aileron", "elevator", "rudder"), s["cmd_norm"][i], strict=True):
        fdm[f"fcs/{name}-cmd-norm"] = c
    fdm["fcs/throttle-cmd-norm"] = s["throttle"][i]
    if not fdm.run_ic():
        raise RuntimeError(f"JSBSim run_ic failed at conformance sample {i}")

    def vec(*names: str) -> np.ndarray:
        return np.array([fdm[n] for n in names])

    return {
        "alpha": fdm["aero/alpha-rad"], "beta": fdm["aero/beta-rad"], "V": fdm["velocities/vt-fps"] * FT_M,
        "rho": fdm["atmosphere/rho-slugs_ft3"] * SLUGFT3_KGPM3,
        "rates_aero": vec("velocities/p-aero-rad_sec", "velocities/q-aero-rad_sec", "velocities/r-aero-rad_sec"),
        "surfaces": vec("fcs/aileron-pos-rad", "fcs/elevator-pos-rad", "fcs/rudder-pos-rad"),
        "f_aero_n": vec("forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs") * LBS_N,
        "f_ext_n": vec("forces/fbx-external-lbs", "forces/fby-external-lbs", "forces/fbz-external-lbs") * LBS_N,
        "f_prop_n": vec("forces/fbx-prop-lbs", "forces/fby-prop-lbs", "forces/fbz-prop-lbs") * LBS_N,
        "m_prop_nm": vec("moments/l-prop-lbsft", "moments/m-prop-lbsft", "moments/n-prop-lbsft") * FT_M * LBS_N,
        "m_aero_nm": vec("moments/l-aero-lbsft", "moments/m-aero-lbsft", "moments/n-aero-lbsft") * FT_M * LBS_N,
        "rate_dot": vec("accelerations/pdot-rad_sec2", "accelerations/qdot-rad_sec2", "accelerations/rdot-rad_sec2"),
    }


def conformance_samples(n: int = CONFORMANCE_SAMPLES, seed: int = CONFORMANCE_SEED
                        ) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    fdm = JsbsimPlant(PlantConfig()).fdm
    fdm["ic/lat-geod-deg"], fdm["ic/long-gc-deg"] = InitialCondition().lat_deg, InitialCondition().lon_deg
    s = random_states(np.random.default_rng(seed), n)
    rows = [jsbsim_at(fdm, s, i) for i in range(n)]
    return s, {k: np.array([r[k] for r in rows]) for k in rows[0]}


def conformance_errors(s: dict[str, np.ndarray], j: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Per-sample differences JSBSim - eq. 5: forces / (qbar S), moments / (qbar S b), x2' in rad/s^2."""
    ap = AEROSONDE
    u = s["cmd_norm"] * ap.surface_limit_rad
    f = plant_model.aero_forces(ap, j["rho"], s["V"], s["alpha"], s["beta"])
    r_bw = np.einsum("nij,njk->nik", rot_y(s["alpha"]), rot_z(-s["beta"]))  # body-from-wind
    f_body = np.einsum("nij,nj->ni", r_bw, np.stack([-f.drag_n, f.side_n, -f.lift_n], -1))
    m = plant_model.aero_moments(ap, j["rho"], s["V"], s["alpha"], s["beta"], s["rates"], u)
    qs = 0.5 * j["rho"] * s["V"] ** 2 * ap.wing_area_m2
    x2_dot = plant_model.rate_derivative(ap, j["rho"], s["V"], s["alpha"], s["beta"], s["rates"], u)
    return {
        "force_rel": (j["f_aero_n"] - f_body) / qs[:, None],
        "moment_rel": (j["m_aero_nm"] - np.stack([m.roll_nm, m.pitch_nm, m.yaw_nm], -1)) / (qs * ap.span_m)[:, None],
        "rate_dot_radps2": j["rate_dot"] - x2_dot,
        "rate_dot_expected_radps2": x2_dot,
    }


def _started_plant(rate_hz: float) -> tuple[JsbsimPlant, tuple[float, float, float, float]]:
    plant = JsbsimPlant(PlantConfig(rate_hz=rate_hz))
    trim = plant.start(InitialCondition())
    controls = trim.norm_controls(AEROSONDE.surface_limit_rad)
    plant.set_controls(*controls)
    return plant, controls


def bare_plant_s(rate_hz: float = 1000.0, sim_s: float = SIM_MINUTE_S) -> tuple[float, float]:
    """(wall, process CPU) seconds for sim_s simulated seconds of the bare plant at rate_hz."""
    plant, _ = _started_plant(rate_hz)
    t0, c0 = time.perf_counter(), time.process_time()
    plant.step(round(sim_s * rate_hz))
    return time.perf_counter() - t0, time.process_time() - c0


def _lockstep_minute_s() -> tuple[float, float]:
    """(wall, process CPU) seconds for one simulated minute of set_controls + step(4) + state()."""
    plant, controls = _started_plant(1000.0)
    set_controls, step, state = plant.set_controls, plant.step, plant.state
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(int(SIM_MINUTE_S * LOCKSTEP_HZ)):
        set_controls(*controls)
        step(4)
        state()
    return time.perf_counter() - t0, time.process_time() - c0


def _state_read_us(n: int = 20000) -> float:
    plant, _ = _started_plant(1000.0)
    t0 = time.perf_counter()
    for _ in range(n):
        plant.state()
    return (time.perf_counter() - t0) / n * 1e6


def _trim_ms() -> float:
    plant = JsbsimPlant(PlantConfig())
    t0 = time.perf_counter()
    plant.start(InitialCondition())
    return (time.perf_counter() - t0) * 1e3


def run(build_dir: Path) -> list[tuple[str, float, str]]:
    del build_dir  # the plant is pure Python + JSBSim: nothing from the C++ build

    # medians of REPEATS runs; CPU time is reported too because the machine is shared (wall
    # time grows with other jobs' load, process CPU time much less)
    bare = [bare_plant_s() for _ in range(REPEATS)]
    lock = [_lockstep_minute_s() for _ in range(REPEATS)]
    bare_s, bare_cpu_s = statistics.median(b[0] for b in bare), statistics.median(b[1] for b in bare)
    lock_s, lock_cpu_s = statistics.median(b[0] for b in lock), statistics.median(b[1] for b in lock)
    state_us = statistics.median(_state_read_us() for _ in range(REPEATS))
    trim_ms = statistics.median(_trim_ms() for _ in range(REPEATS))
    err = conformance_errors(*conformance_samples())
    return [
        ("plant_bare_1khz_wall_per_sim_minute", bare_s, "s"),
        ("plant_bare_1khz_real_time_factor", SIM_MINUTE_S / bare_s, "x"),
        ("plant_bare_1khz_cpu_per_sim_minute", bare_cpu_s, "s"),
        ("plant_lockstep_250hz_wall_per_sim_minute", lock_s, "s"),
        ("plant_lockstep_250hz_real_time_factor", SIM_MINUTE_S / lock_s, "x"),
        ("plant_lockstep_250hz_cpu_per_sim_minute", lock_cpu_s, "s"),
        ("plant_state_read", state_us, "us"),
        ("plant_state_read_per_property", state_us / len(_STATE_PROPS), "us"),
        ("plant_trim", trim_ms, "ms"),
        ("plant_conformance_samples", float(CONFORMANCE_SAMPLES), "count"),
        ("plant_conformance_force_max_rel_err", float(np.abs(err["force_rel"]).max()), "1"),
        ("plant_conformance_moment_max_rel_err", float(np.abs(err["moment_rel"]).max()), "1"),
        ("plant_conformance_rate_dot_max_abs_err", float(np.abs(err["rate_dot_radps2"]).max()), "rad/s^2"),
        ("plant_conformance_rate_dot_max_abs", float(np.abs(err["rate_dot_expected_radps2"]).max()), "rad/s^2"),
    ]
