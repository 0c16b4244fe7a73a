"""From a campaign file to resolved runs: every run's --set lines, checked scenario and resume key.

Everything a run needs is validated here, before anything runs: each grid run's scenario and
each envelope ray's end points load (one-line ScenarioError naming the campaign, the run and
the scenario key), and their autopilot settings are inside the autopilot's own table.
"""
from __future__ import annotations

import shlex
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ftc_hil.autopilot.settings import autopilot_settings
from ftc_hil.campaign import axes
from ftc_hil.campaign.envelope import RaySearch
from ftc_hil.campaign.spec import Campaign
from ftc_hil.campaign.store import RunLabel
from ftc_hil.campaign.task import LOG_FILE, RunTask, run_key, scenario_ref
from ftc_hil.scenario.spec import Scenario, ScenarioError, _Source, apply_overrides, load

ParamTable = dict[str, dict[str, Any]]


@dataclass(frozen=True)
class PlannedRun:
    label: RunLabel
    task: RunTask
    scenario: Scenario


def controller_line(controller: str) -> str:
    return f'scenario.controller="{controller}"'


def reproduce_command(scenario_file: Path, controller: str, overrides: tuple[str, ...]) -> str:
    """The one `ftc-hil run` line that flies the same run alone."""
    parts = ["ftc-hil", "run", str(scenario_file), "--controller", controller]
    for o in overrides:
        parts += ["--set", o]
    return " ".join(shlex.quote(p) for p in parts)


class Planner:
    def __init__(self, campaign: Campaign, build_hash: str, params: ParamTable | None,
                 build_dir: Path | None) -> None:
        self.campaign = campaign
        self.build_hash = build_hash
        self.params = params
        self.build_dir = build_dir
        self.scenario_ref = scenario_ref(campaign.scenario)
        self._raw = self._raw_base()
        self.files: tuple[str, ...] = (LOG_FILE, "summary.json", "junit.xml") if campaign.keep_logs else ()

    def _raw_base(self) -> dict[str, Any]:
        raw = tomllib.loads(self.campaign.scenario.read_text(encoding="utf-8"))
        apply_overrides(_Source(str(self.campaign.scenario)), raw, self.campaign.overrides)
        return raw

    def base_value(self, key: str) -> float:
        """key's number in the base scenario (with `set`), else a parameter's autopilot default."""
        node: Any = self._raw
        for part in key.split("."):
            name, _, idx = part.partition("[")
            node = node.get(name) if isinstance(node, dict) else None
            if idx and isinstance(node, list):
                i = int(idx.rstrip("]"))
                node = node[i] if i < len(node) else None
        if isinstance(node, (int, float)) and not isinstance(node, bool):
            return float(node)
        name = key.removeprefix("params.")
        if key.startswith("params.") and self.params is not None and name in self.params:
            return float(self.params[name]["default"])
        raise ScenarioError(str(self.campaign.path), f"sample.dim ({key})",
                            "factor needs a number in the base scenario (or an autopilot parameter's default)")

    def _resolve(self, overrides: tuple[str, ...], where: str) -> Scenario:
        try:
            scenario = load(self.campaign.scenario, overrides)
        except ScenarioError as err:
            raise ScenarioError(str(self.campaign.path), where, str(err)) from None
        self._check_autopilot(scenario, where)
        return scenario

    def _check_autopilot(self, scenario: Scenario, where: str) -> None:
        if self.params is None:
            return      # no local build (Dask): the workers' autopilots check their own tables
        for name, value, key in autopilot_settings(scenario):
            row = self.params.get(name)
            if row is None:
                raise ScenarioError(str(self.campaign.path), where, f"{key}: the autopilot has no parameter {name}")
            if not float(row["min"]) <= value <= float(row["max"]):
                raise ScenarioError(str(self.campaign.path), where,
                                    f"{key}: {name} = {value:g} is outside the autopilot's range "
                                    f"{float(row['min']):g}..{float(row['max']):g}")

    def _planned(self, point: axes.Point, controller: str, where: str, **label: Any) -> PlannedRun:
        sets = self.campaign.overrides + axes.set_lines(point)
        scenario = self._resolve((*sets, controller_line(controller)), where)
        key = run_key(scenario, self.build_hash)
        task = RunTask(key=key, scenario=self.scenario_ref,
                       overrides=(*sets, controller_line(controller)),
                       build_dir=str(self.build_dir) if self.build_dir else None, files=self.files)
        values = {k: v for k, v in point}
        run_label = RunLabel(key=key, campaign=self.campaign.name, controller=controller,
                             scenario=self.scenario_ref, overrides=sets, values=values, **label)
        return PlannedRun(run_label, task, scenario)

    def grid(self) -> list[PlannedRun]:
        out = []
        for point in axes.points(self.campaign, self.base_value):
            where = "run " + (", ".join(axes.set_lines(point)) or "(base scenario)")
            out += [self._planned(point, c, where, group="grid") for c in self.campaign.controllers]
        return out

    def envelope_run(self, search: RaySearch, s: float) -> PlannedRun:
        fault, eff, bias = search.fault(s)
        sid = search.sid
        where = f"envelope[{sid.envelope}] {sid.surface} {sid.fault_type} ray {sid.ray} s={s:g}"
        return self._planned((("fault", [fault]),), sid.controller, where, group="envelope",
                             envelope=sid.label, ray=sid.ray, ray_s=s, effectiveness=eff, bias_deg=bias)

    def check_envelopes(self, searches: list[RaySearch]) -> None:
        """Both ends of every ray load: every point between them does too (the ranges are intervals)."""
        for search in searches:
            for s in (0.0, 1.0):
                self.envelope_run(search, s)
