"""`ftc-hil compare`: the same scenario with several controllers, figures overlaid, a metrics table."""
from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from ftc_hil.scenario.spec import AXES, Scenario

TABLE_NAME = "comparison.md"
JSON_NAME = "comparison.json"
MATRIX_TABLE_NAME = "matrix.md"
MATRIX_JSON_NAME = "matrix.json"


def fmt_value(x: Any, digits: int = 3) -> str:
    """A metric for a table or a line: 3 significant digits; strings ('inf') as they are, None as '-'."""
    if isinstance(x, str):
        return x
    if x is None:
        return "-"
    return f"{x:.{digits}g}" if math.isfinite(x) else str(x)


def metrics_rows(summaries: list[dict[str, Any]]) -> list[dict[str, Any]]:
    rows = []
    for s in summaries:
        row: dict[str, Any] = {"controller": s["controller"], "passed": s["passed"], "end_reason": s["end_reason"]}
        for a in AXES:
            for k in ("max_bound_ratio", "rms_error_deg", "max_abs_error_deg", "time_outside_bounds_s", "first_exit_s"):
                row[f"{a}_{k}"] = s[a][k]
        row["failed_criteria"] = [c["name"] for c in s["criteria"] if not c["passed"]]
        row["saturation_time_s"] = s["saturation_time_s"]
        row["real_time_factor"] = s["real_time_factor"]
        rows.append(row)
    return rows


def markdown_table(scenario: Scenario, rows: list[dict[str, Any]]) -> str:
    lines = [f"Scenario `{scenario.run.name}` ({scenario.path.name}): {scenario.run.description}", "",
             "max_bound_ratio = largest |error| / prescribed bound on its side (below 1 = inside).", "",
             "| controller | passed | mu ratio | alpha ratio | beta ratio | mu rms (deg) | alpha rms (deg) "
             "| beta rms (deg) | first exit (s) | failed criteria | saturated (s) | real-time factor |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        exits = [f"{a} {r[f'{a}_first_exit_s']:.2f}" for a in AXES if r[f"{a}_first_exit_s"] is not None]
        lines.append("| " + " | ".join([
            r["controller"], "yes" if r["passed"] else "no",
            *(fmt_value(r[f"{a}_max_bound_ratio"]) for a in AXES),
            *(fmt_value(r[f"{a}_rms_error_deg"]) for a in AXES),
            ", ".join(exits) or "-", ", ".join(r["failed_criteria"]) or "-",
            fmt_value(r["saturation_time_s"]), fmt_value(r["real_time_factor"])]) + " |")
    return "\n".join(lines) + "\n"


def write(out_dir: Path, scenario: Scenario, summaries: list[dict[str, Any]],
          runs: list[tuple[str, dict[str, np.ndarray]]], figures: bool) -> None:
    # matplotlib loads only when figures are drawn (about a second of CPU)
    from ftc_hil.report import figures as fig

    rows = metrics_rows(summaries)
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / TABLE_NAME).write_text(markdown_table(scenario, rows))
    tmp = out_dir / (JSON_NAME + ".tmp")
    tmp.write_text(json.dumps({"scenario": scenario.run.name, "runs": rows}, indent=2) + "\n")
    os.replace(tmp, out_dir / JSON_NAME)
    if figures:
        fig.plot(out_dir, scenario, runs)


def verdict_cell(row: dict[str, Any]) -> str:
    """One controller on one scenario: pass and its worst ratio, or the first bound left."""
    if row["passed"]:
        return f"pass ({fmt_value(max(row[f'{a}_max_bound_ratio'] for a in AXES))})"
    exits = sorted((row[f"{a}_first_exit_s"], a) for a in AXES if row[f"{a}_first_exit_s"] is not None)
    crash = " crash" if "run_completed" in row["failed_criteria"] else ""
    if not exits:
        return "fail: " + ", ".join(row["failed_criteria"]) + crash
    t_s, axis = exits[0]
    return f"fail: {axis} {t_s:.1f} s ({fmt_value(row[f'{axis}_max_bound_ratio'])}){crash}"


def matrix_table(results: list[tuple[str, list[dict[str, Any]]]], controllers: list[str]) -> str:
    """results: (scenario name, metrics_rows) per scenario -> one markdown row per scenario."""
    lines = ["| scenario | " + " | ".join(controllers) + " |", "|---|" + "---|" * len(controllers)]
    for name, rows in results:
        by = {r["controller"]: r for r in rows}
        lines.append(f"| {name} | " + " | ".join(verdict_cell(by[c]) for c in controllers) + " |")
    return "\n".join(lines) + "\n"


def write_matrix(out_dir: Path, results: list[tuple[str, list[dict[str, Any]]]], controllers: list[str]) -> None:
    """matrix.md (the verdict table) and matrix.json (what it is made from: `make docs` keeps it)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / MATRIX_TABLE_NAME).write_text(matrix_table(results, controllers))
    doc = {"controllers": controllers, "scenarios": [{"scenario": name, "runs": rows} for name, rows in results]}
    tmp = out_dir / (MATRIX_JSON_NAME + ".tmp")
    tmp.write_text(json.dumps(doc, indent=2) + "\n")
    os.replace(tmp, out_dir / MATRIX_JSON_NAME)
