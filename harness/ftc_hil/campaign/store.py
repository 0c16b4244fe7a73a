"""The results store: one Parquet row per run, one file per run, read back as one dataset.

A run's row is written to a hidden temporary file and renamed into place (os.replace), so the
store only ever holds whole rows: an interrupted campaign leaves every finished run readable
and `--resume` skips them by key. A run that was not carried out has a row too (status
"not_run" and the reason); --resume tries it again.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.dataset as ds
import pyarrow.parquet as pq

from ftc_hil.campaign.task import RunOutcome
from ftc_hil.scenario.spec import AXES

RESULTS_DIR = "results"
STATUSES = ("passed", "failed", "not_run")
# A run survives when only prescribed bounds were lost: no crash, stall, dive, divergence, NaN.
SURVIVAL_CRITERIA = ("run_completed", "finite", "min_altitude", "min_airspeed", "max_airspeed", "max_body_rate")

SCHEMA = pa.schema([
    ("key", pa.string()),
    ("campaign", pa.string()),
    ("group", pa.string()),                  # "grid", "envelope", "worst" (a figure re-run)
    ("controller", pa.string()),
    ("scenario", pa.string()),               # base scenario file, as the task names it
    ("overrides", pa.list_(pa.string())),    # the run's --set lines (controller excluded)
    ("values_json", pa.string()),            # {key: value} the campaign chose for this run
    ("status", pa.string()),
    ("passed", pa.bool_()),
    ("survived", pa.bool_()),
    ("failed_criteria", pa.list_(pa.string())),
    *[(f"{a}_max_bound_ratio", pa.float64()) for a in AXES],
    ("worst_bound_ratio", pa.float64()),
    ("first_exit_axis", pa.string()),
    ("first_exit_s", pa.float64()),
    ("end_reason", pa.string()),
    ("reason", pa.string()),                 # why not carried out
    ("sim_time_s", pa.float64()),
    ("wall_time_s", pa.float64()),           # the whole run on its worker (set-up, flight, judge)
    ("attempts", pa.int32()),
    ("worker", pa.string()),
    ("code_version", pa.string()),
    ("build_hash", pa.string()),
    ("envelope", pa.string()),               # "<index>/<surface>/<type>" for envelope runs
    ("ray", pa.int32()),
    ("ray_s", pa.float64()),                 # position along the ray, 0 (no fault size) .. 1 (its far end)
    ("effectiveness", pa.float64()),
    ("bias_deg", pa.float64()),
])


@dataclass(frozen=True)
class RunLabel:
    """What the plan knows of a run before it flies."""
    key: str
    campaign: str
    group: str
    controller: str
    scenario: str
    overrides: tuple[str, ...]
    values: dict[str, Any]
    envelope: str | None = None
    ray: int | None = None
    ray_s: float | None = None
    effectiveness: float | None = None
    bias_deg: float | None = None


def _ratio(x: Any) -> float:
    return float(x)   # summary.json writes infinity as the string "inf", which float() reads


def _first_exit(summary: dict[str, Any]) -> tuple[str | None, float | None]:
    exits = [(summary[a]["first_exit_s"], a) for a in AXES if summary[a]["first_exit_s"] is not None]
    if not exits:
        return None, None
    t, a = min(exits)
    return a, float(t)


def make_row(label: RunLabel, outcome: RunOutcome, code_version: str) -> dict[str, Any]:
    s = outcome.summary
    row: dict[str, Any] = {
        "key": label.key, "campaign": label.campaign, "group": label.group, "controller": label.controller,
        "scenario": label.scenario, "overrides": list(label.overrides),
        "values_json": json.dumps(label.values, sort_keys=True), "attempts": outcome.attempt,
        "worker": outcome.worker, "code_version": code_version, "build_hash": outcome.build_hash,
        "wall_time_s": outcome.wall_time_s, "envelope": label.envelope, "ray": label.ray, "ray_s": label.ray_s,
        "effectiveness": label.effectiveness, "bias_deg": label.bias_deg, "reason": outcome.reason or None,
    }
    if s is None:
        row["status"] = "not_run"
        return row
    failed = [c["name"] for c in s["criteria"] if not c["passed"]]
    ratios = {a: _ratio(s[a]["max_bound_ratio"]) for a in AXES}
    axis, t = _first_exit(s)
    row.update({
        "status": "passed" if s["passed"] else "failed", "passed": bool(s["passed"]),
        "survived": not any(c in SURVIVAL_CRITERIA for c in failed), "failed_criteria": failed,
        **{f"{a}_max_bound_ratio": ratios[a] for a in AXES},
        "worst_bound_ratio": max(ratios.values()),
        "first_exit_axis": axis, "first_exit_s": t, "end_reason": s["end_reason"], "sim_time_s": s["sim_time_s"],
    })
    return row


class Store:
    def __init__(self, out_dir: Path) -> None:
        self.dir = out_dir / RESULTS_DIR

    def exists(self) -> bool:
        return self.dir.is_dir() and any(self.dir.glob("*.parquet"))

    def write(self, row: dict[str, Any]) -> None:
        self.dir.mkdir(parents=True, exist_ok=True)
        table = pa.Table.from_pylist([row], schema=SCHEMA)
        tmp = self.dir / f".{row['key']}.parquet.tmp"   # a leading dot: the dataset reader skips it
        pq.write_table(table, tmp)
        os.replace(tmp, self.dir / f"{row['key']}.parquet")

    def read(self) -> pa.Table:
        if not self.exists():
            return SCHEMA.empty_table()
        return ds.dataset(self.dir, format="parquet", schema=SCHEMA).to_table()

    def rows(self) -> dict[str, dict[str, Any]]:
        """key -> row, every run in the store."""
        return {r["key"]: r for r in self.read().to_pylist()}
