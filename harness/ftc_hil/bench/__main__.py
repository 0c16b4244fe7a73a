"""`make bench`: run every benchmark part, print `NAME VALUE UNIT` lines, save JSON under build/bench/.

Each part is a function `(build_dir: Path) -> list[tuple[str, float, str]]` of a module
`ftc_hil.bench.<module>`, listed in PARTS; `make bench` runs DEFAULT_PARTS, the long ones run
alone (`--only`).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Callable
from pathlib import Path

from ftc_hil import paths
from ftc_hil.bench import campaign, core, hil, plant, setup

Part = Callable[[Path], list[tuple[str, float, str]]]
PARTS: dict[str, Part] = {"plant": plant.run, "core": core.run, "hil": hil.run, "setup": setup.run,
                          "campaign": campaign.run, "campaign_long": campaign.run_long}
DEFAULT_PARTS = ("plant", "core", "hil", "setup", "campaign")


def _run_part(part: str, build_dir: Path) -> list[tuple[str, float, str]]:
    return list(PARTS[part](build_dir))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="ftc_hil.bench", description=__doc__)
    parser.add_argument("--build", type=Path, default=paths.CPP_BUILD_DIR, help="C++ build directory")
    parser.add_argument("--only", choices=PARTS, action="append", help="run only these parts")
    args = parser.parse_args(argv)
    paths.BENCH_DIR.mkdir(parents=True, exist_ok=True)
    everything: dict[str, dict[str, float | str]] = {}
    # The machine is shared: the load around the run says how far its wall-clock figures can be read.
    everything["load_average_1min_start"] = {"value": os.getloadavg()[0], "unit": "runnable"}
    for part in args.only or DEFAULT_PARTS:
        rows = _run_part(part, args.build)
        for name, value, unit in rows:
            print(f"{name} {value:.6g} {unit}", flush=True)
            everything[name] = {"value": value, "unit": unit}
        (paths.BENCH_DIR / f"{part}.json").write_text(
            json.dumps({n: {"value": v, "unit": u} for n, v, u in rows}, indent=2) + "\n")
    everything["load_average_1min_end"] = {"value": os.getloadavg()[0], "unit": "runnable"}
    (paths.BENCH_DIR / "all.json").write_text(json.dumps(everything, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
