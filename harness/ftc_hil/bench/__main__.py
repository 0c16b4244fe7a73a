"""`make bench`: run every benchmark part, print `NAME VALUE UNIT` lines, save JSON under build/bench/.

Each part is a function `(build_dir: Path) -> list[tuple[str, float, str]]` of a module
`ftc_hil.bench.<module>`, listed in PARTS; `make bench` runs DEFAULT_PARTS, the long ones run
alone (`--only`). build/bench/<part>.json holds one part's figures; build/bench/all.json holds
every part's, each tagged with its part and framed by the 1-minute load average at the part's
start and end (`load_average_1min_start_<part>`, `..._end_<part>`). A run of some parts
replaces those parts' figures in all.json and keeps the others', so `--only X` (and
`make bench-campaign-long`) adds to what `make bench` measured instead of wiping it.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ftc_hil import paths
from ftc_hil.bench import campaign, core, hil, plant, setup

Part = Callable[[Path], list[tuple[str, float, str]]]
Figures = dict[str, dict[str, Any]]      # name -> {"value", "unit", "part"}
PARTS: dict[str, Part] = {"plant": plant.run, "core": core.run, "hil": hil.run, "setup": setup.run,
                          "campaign": campaign.run, "campaign_long": campaign.run_long}
DEFAULT_PARTS = ("plant", "core", "hil", "setup", "campaign")
ALL_FILE = "all.json"


def _run_part(part: str, build_dir: Path) -> list[tuple[str, float, str]]:
    return list(PARTS[part](build_dir))


def _load_figure(part: str, when: str) -> tuple[str, dict[str, Any]]:
    # The machine is shared: the load around a part says how far its wall-clock figures can be read.
    return f"load_average_1min_{when}_{part}", {"value": os.getloadavg()[0], "unit": "runnable", "part": part}


def _part_of(name: str, figure: dict[str, Any], bench_dir: Path) -> str | None:
    """The part a figure of all.json belongs to: its tag, else (a file without tags) the part
    whose own JSON names it; None for neither (dropped on merging)."""
    if isinstance(figure.get("part"), str):
        return str(figure["part"])
    for part in PARTS:
        try:
            if name in json.loads((bench_dir / f"{part}.json").read_text()):
                return part
        except (OSError, ValueError):
            continue
    return None


def read_all(bench_dir: Path) -> Figures:
    """all.json as it is, every figure tagged with its part; empty when missing or unreadable."""
    try:
        figures = json.loads((bench_dir / ALL_FILE).read_text())
    except (OSError, ValueError):
        return {}
    if not isinstance(figures, dict):
        return {}
    out: Figures = {}
    for name, figure in figures.items():
        if not isinstance(figure, dict):
            continue
        part = _part_of(name, figure, bench_dir)
        if part is not None:
            out[name] = {**figure, "part": part}
    return out


def merge(old: Figures, new: Figures) -> Figures:
    """old with every part that new measured replaced by new's figures of it, parts in PARTS order
    (a part PARTS no longer lists keeps its place at the end)."""
    measured = {f["part"] for f in new.values()}
    kept = {n: f for n, f in old.items() if f["part"] not in measured}
    order = list(PARTS) + sorted({f["part"] for f in kept.values()} - set(PARTS))
    merged: Figures = {}
    for part in order:
        source = new if part in measured else kept
        merged.update({n: f for n, f in source.items() if f["part"] == part})
    return merged


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="ftc_hil.bench", description=__doc__)
    parser.add_argument("--build", type=Path, default=paths.CPP_BUILD_DIR, help="C++ build directory")
    parser.add_argument("--only", choices=PARTS, action="append", help="run only these parts")
    parser.add_argument("--out", type=Path, default=paths.BENCH_DIR, help="where the JSON goes (build/bench)")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    measured: Figures = {}
    for part in dict.fromkeys(args.only or DEFAULT_PARTS):
        start_name, start = _load_figure(part, "start")
        rows = _run_part(part, args.build)
        measured[start_name] = start
        for name, value, unit in rows:
            print(f"{name} {value:.6g} {unit}", flush=True)
            measured[name] = {"value": value, "unit": unit, "part": part}
        end_name, end = _load_figure(part, "end")
        measured[end_name] = end
        (args.out / f"{part}.json").write_text(
            json.dumps({n: {"value": v, "unit": u} for n, v, u in rows}, indent=2) + "\n")
        # after every part: an interrupted `make bench` keeps what it measured
        everything = merge(read_all(args.out), measured)
        tmp = args.out / f".{ALL_FILE}.tmp"
        tmp.write_text(json.dumps(everything, indent=2) + "\n")
        os.replace(tmp, args.out / ALL_FILE)
    return 0


if __name__ == "__main__":
    sys.exit(main())
