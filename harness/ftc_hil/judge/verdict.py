"""The judge: truth angles from the plant, prescribed bounds from the scenario, pass/fail.

It never asks the controller whether it did well: the angles are the plant's (mu from the
logged quaternion and velocity through wind_axes, alpha and beta from JSBSim), the bounds are
recomputed here from the scenario's prescribed-performance parameters, and the reference x1d
is the harness's own, shaped from the scenario's commands (ftc_hil.scenario.reference).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from ftc_hil.plant.wind_axes import wind_axes_angles
from ftc_hil.scenario.spec import AXES, PerformanceSection, Scenario


@dataclass(frozen=True)
class Criterion:
    name: str
    passed: bool
    value: float
    limit: float
    description: str


@dataclass(frozen=True)
class AxisMetrics:
    rms_error_deg: float
    max_abs_error_deg: float
    max_bound_ratio: float
    time_outside_bounds_s: float
    first_exit_s: float | None


@dataclass(frozen=True)
class Judgement:
    passed: bool
    criteria: tuple[Criterion, ...]
    axes: dict[str, AxisMetrics]
    saturation_time_s: float
    derived: dict[str, np.ndarray]   # columns the judge adds to the log (errors, bounds, truth mu)
    clamp_time_s: dict[str, float]   # time the controller reported its transform clamp active, per axis


def prescribed_bounds(time_s: np.ndarray, perf: PerformanceSection) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper), each (N, 3) rad: -kl eps(t) and ku eps(t), eps(t) = (eps0-epsinf) e^(-eta t) + epsinf."""
    eta = np.asarray(perf.eta_per_s)
    eps0 = np.radians(perf.eps0_deg)
    epsinf = np.radians(perf.epsinf_deg)
    eps = (eps0 - epsinf) * np.exp(-np.outer(time_s, eta)) + epsinf
    return -np.asarray(perf.kl) * eps, np.asarray(perf.ku) * eps


def bound_ratio(error: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """|error| / bound on the error's side; below 1 is inside, non-finite errors count as infinite."""
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(error >= 0.0, error / upper, error / lower)
    return np.where(np.isfinite(ratio), ratio, np.inf)


def _axis_metrics(time_s: np.ndarray, dt_s: float, err: np.ndarray, ratio: np.ndarray) -> AxisMetrics:
    outside = ratio >= 1.0
    finite = np.isfinite(err)
    err_deg = np.degrees(np.where(finite, err, np.nan))
    rms = float(np.sqrt(np.nanmean(err_deg ** 2))) if finite.any() else math.inf
    mx = float(np.nanmax(np.abs(err_deg))) if finite.any() else math.inf
    if not finite.all():
        mx = math.inf
    first = float(time_s[np.argmax(outside)]) if outside.any() else None
    return AxisMetrics(rms_error_deg=rms, max_abs_error_deg=mx,
                       max_bound_ratio=float(ratio.max()) if ratio.size else 0.0,
                       time_outside_bounds_s=float(outside.sum()) * dt_s, first_exit_s=first)


def evaluate(scenario: Scenario, log: dict[str, np.ndarray], completed_s: float) -> Judgement:
    """log: the runner's columns (SI). completed_s: simulated time actually flown."""

    time_s = log["time_s"]
    dt_s = 1.0 / scenario.run.controller_rate_hz
    q = np.column_stack([log[f"q{c}"] for c in "wxyz"])
    v = np.column_stack([log[f"v{c}_mps"] for c in "ned"])
    wind = np.column_stack([log[f"wind_{c}_mps"] for c in "ned"])
    truth = wind_axes_angles(q, v, wind)
    mu_truth = np.asarray(truth.mu_rad, dtype=float)
    x1 = np.column_stack([mu_truth, log["alpha_rad"], log["beta_rad"]])
    x1d = np.column_stack([log[f"{a}_ref_rad"] for a in AXES])
    # Bank is an angle: wrap its error into (-pi, pi] so a reference near 180 deg is judged fairly.
    err = x1 - x1d
    err[:, 0] = (err[:, 0] + math.pi) % (2.0 * math.pi) - math.pi
    lower, upper = prescribed_bounds(time_s, scenario.performance)
    ratio = bound_ratio(err, lower, upper)

    derived: dict[str, np.ndarray] = {"mu_rad": mu_truth}
    axes: dict[str, AxisMetrics] = {}
    for i, a in enumerate(AXES):
        derived[f"{a}_err_rad"] = err[:, i]
        derived[f"{a}_lower_rad"] = lower[:, i]
        derived[f"{a}_upper_rad"] = upper[:, i]
        axes[a] = _axis_metrics(time_s, dt_s, err[:, i], ratio[:, i])

    crit = scenario.criteria
    criteria: list[Criterion] = []
    for a in crit.bounds_axes:
        m = axes[a]
        criteria.append(Criterion(f"{a}_inside_bounds", m.max_bound_ratio < 1.0, m.max_bound_ratio, 1.0,
                                  f"{a} error strictly inside -kl eps(t) .. ku eps(t) for the whole run"))
    criteria.append(Criterion("run_completed", completed_s >= scenario.run.duration_s - 0.5 * dt_s,
                              completed_s, scenario.run.duration_s, "the run reached its duration"))
    numeric = np.column_stack([x1, x1d, log["p_radps"], log["q_radps"], log["r_radps"],
                               log["airspeed_mps"], log["alt_m"]])
    n_bad = float(np.count_nonzero(~np.isfinite(numeric)))
    criteria.append(Criterion("finite", n_bad == 0.0, n_bad, 0.0, "no NaN or infinity in angles, rates, speed"))
    alt_min = float(np.nanmin(log["alt_m"])) if time_s.size else math.nan
    criteria.append(Criterion("min_altitude", alt_min >= crit.min_altitude_m, alt_min, crit.min_altitude_m,
                              "altitude above its floor (no crash)"))
    v_min = float(np.nanmin(log["airspeed_mps"])) if time_s.size else math.nan
    v_max = float(np.nanmax(log["airspeed_mps"])) if time_s.size else math.nan
    criteria.append(Criterion("min_airspeed", v_min >= crit.min_airspeed_mps, v_min, crit.min_airspeed_mps,
                              "airspeed above its floor (no stall)"))
    criteria.append(Criterion("max_airspeed", v_max <= crit.max_airspeed_mps, v_max, crit.max_airspeed_mps,
                              "airspeed below its ceiling (no dive)"))
    rates = np.abs(np.column_stack([log["p_radps"], log["q_radps"], log["r_radps"]]))
    r_max = float(np.nanmax(rates)) if time_s.size else math.nan
    criteria.append(Criterion("max_body_rate", r_max <= crit.max_abs_rate_radps, r_max, crit.max_abs_rate_radps,
                              "body rates bounded (no divergence)"))
    sat = log["saturated_bits"].astype(np.int64) != 0
    clamp = log["bound_reached_bits"].astype(np.int64)
    return Judgement(passed=all(c.passed for c in criteria), criteria=tuple(criteria), axes=axes,
                     saturation_time_s=float(sat.sum()) * dt_s, derived=derived,
                     clamp_time_s={a: float(np.count_nonzero(clamp & (1 << i))) * dt_s for i, a in enumerate(AXES)})


def _json_number(x: float) -> float | str:
    """JSON has no infinity or NaN: write them as strings so the file stays valid."""
    return x if math.isfinite(x) else ("inf" if x > 0 else "-inf" if x < 0 else "nan")


def summary(scenario: Scenario, judgement: Judgement, sim_time_s: float, wall_time_s: float,
            end_reason: str) -> dict[str, Any]:
    """The summary.json contract of docs/architecture.md (plus a few extras)."""
    out: dict[str, Any] = {
        "scenario": scenario.run.name,
        "scenario_file": str(scenario.path),
        "controller": scenario.run.controller,
        "passed": judgement.passed,
        "end_reason": end_reason,
        "criteria": [{"name": c.name, "passed": c.passed, "value": _json_number(c.value),
                      "limit": _json_number(c.limit), "description": c.description} for c in judgement.criteria],
    }
    for a, m in judgement.axes.items():
        out[a] = {"rms_error_deg": _json_number(m.rms_error_deg),
                  "max_abs_error_deg": _json_number(m.max_abs_error_deg),
                  "max_bound_ratio": _json_number(m.max_bound_ratio),
                  "time_outside_bounds_s": m.time_outside_bounds_s,
                  "first_exit_s": m.first_exit_s,
                  "controller_clamp_time_s": judgement.clamp_time_s[a]}
    out["saturation_time_s"] = judgement.saturation_time_s
    out["sim_time_s"] = sim_time_s
    out["wall_time_s"] = wall_time_s
    out["real_time_factor"] = _json_number(sim_time_s / wall_time_s if wall_time_s > 0 else math.inf)
    out["faults"] = [{"time_s": f.time_s, "surface": f.surface, "type": f.type,
                      "effectiveness": f.effectiveness if f.type == "wrong" else None,
                      "bias_deg": f.bias_deg if f.type == "wrong" else None} for f in scenario.faults]
    return out
