"""`python -m ftc_hil.bench`: all.json keeps every part's figures; `--only X` replaces X's alone.

The merge is shown on figures as all.json holds them, and end to end with the real `setup`
part (a few seconds) run with `--only` into a folder that already holds other parts' figures.
"""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

from ftc_hil.bench.__main__ import ALL_FILE, merge


def fig(value: float, part: str, unit: str = "s") -> dict[str, object]:
    return {"value": value, "unit": unit, "part": part}


def test_merge_replaces_the_measured_part_and_keeps_the_others_in_part_order() -> None:
    old = {"campaign_runs_per_min": fig(96.0, "campaign", "runs/min"), "plant_x": fig(1.0, "plant"),
           "setup_gone": fig(9.0, "setup"), "setup_x": fig(2.0, "setup")}
    new = {"setup_x": fig(3.0, "setup"), "setup_y": fig(4.0, "setup")}
    merged = merge(old, new)
    assert list(merged) == ["plant_x", "setup_x", "setup_y", "campaign_runs_per_min"]
    assert merged["setup_x"]["value"] == 3.0
    assert "setup_gone" not in merged                      # a figure the part no longer gives goes with it
    assert merged["campaign_runs_per_min"] == old["campaign_runs_per_min"]


def test_merge_keeps_a_part_it_does_not_know_at_the_end() -> None:
    merged = merge({"old_x": fig(1.0, "retired"), "plant_x": fig(1.0, "plant")}, {"core_x": fig(2.0, "core")})
    assert list(merged) == ["plant_x", "core_x", "old_x"]


def test_only_adds_its_part_to_all_json(tmp_path: Path, cpp_build_dir: Path) -> None:
    # all.json as `make bench` left it, plus one file without part tags (its parts' own JSON names them)
    (tmp_path / ALL_FILE).write_text(json.dumps({
        "load_average_1min_start": {"value": 0.1, "unit": "runnable"},
        "campaign_runs_per_min": {"value": 96.0, "unit": "runs/min"},
        "run_setup_warm_total_s": {"value": 99.0, "unit": "s"},
        "load_average_1min_end": {"value": 1.3, "unit": "runnable"}}))
    (tmp_path / "campaign.json").write_text(json.dumps({"campaign_runs_per_min": {"value": 96.0,
                                                                                  "unit": "runs/min"}}))
    (tmp_path / "setup.json").write_text(json.dumps({"run_setup_warm_total_s": {"value": 99.0, "unit": "s"}}))
    done = subprocess.run([sys.executable, "-m", "ftc_hil.bench", "--only", "setup", "--build", str(cpp_build_dir),
                           "--out", str(tmp_path)], capture_output=True, text=True, timeout=300, check=False)
    assert done.returncode == 0, done.stderr
    figures = json.loads((tmp_path / ALL_FILE).read_text())
    names = list(figures)
    assert figures["campaign_runs_per_min"] == {"value": 96.0, "unit": "runs/min", "part": "campaign"}
    assert figures["run_setup_warm_total_s"]["value"] != 99.0
    assert {f["part"] for f in figures.values()} == {"setup", "campaign"}
    assert "load_average_1min_start" not in figures and "load_average_1min_end" not in figures
    setup_names = [n for n in names if figures[n]["part"] == "setup"]
    assert setup_names[0] == "load_average_1min_start_setup" and setup_names[-1] == "load_average_1min_end_setup"
    assert names.index("load_average_1min_end_setup") < names.index("campaign_runs_per_min")
    # every figure the run printed is in all.json, and the part's own file holds them alone
    printed = {line.split()[0] for line in done.stdout.splitlines()}
    assert printed == set(json.loads((tmp_path / "setup.json").read_text()))
    assert printed <= set(figures)
