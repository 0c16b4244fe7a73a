"""What the harness sets on an autopilot for a scenario, and the check of those values against the
autopilot's own parameter ranges: light (no JSBSim, no MAVSDK), so that a campaign's planner
checks every run before any worker starts.
"""
from __future__ import annotations

import math

from ftc_hil.scenario import reference
from ftc_hil.scenario.spec import CONTROLLERS, Scenario, ScenarioError, performance_params


def autopilot_settings(scenario: Scenario) -> list[tuple[str, float, str]]:
    """(parameter, value, scenario key it comes from): controller, prescribed performance, params, faults."""
    settings = [("FTC_CTRL", float(CONTROLLERS.index(scenario.run.controller)), "scenario.controller")]
    settings += [(n, v, "performance") for n, v in performance_params(scenario.performance)]
    settings += [(n, v, f"params.{n}") for n, v in scenario.params]
    if all(n != reference.OMEGA_PARAM for n, _ in scenario.params):
        # The shaper the judge's reference uses (ftc_hil.scenario.reference), asked of the controller too.
        settings.append((reference.OMEGA_PARAM, reference.omega_radps(scenario), "reference"))
    if scenario.faults:
        settings.append(("SYS_FAILURE_EN", 1.0, "fault"))
    return settings


def check_ranges(scenario: Scenario, ranges: dict[str, tuple[float, float]]) -> None:
    """Bad input before anything starts: a value the autopilot's table would refuse (names it lacks
    are left to the GCS, which asks the autopilot itself)."""
    for name, value, key in autopilot_settings(scenario):
        lo, hi = ranges.get(name, (-math.inf, math.inf))
        if not lo <= value <= hi:
            raise ScenarioError(str(scenario.path), key,
                                f"{name} = {value:g} is outside the autopilot's range {lo:g}..{hi:g}")
