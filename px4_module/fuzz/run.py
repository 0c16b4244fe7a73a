"""Runs the libFuzzer targets of px4_module/fuzz and saves their figures.

Each target starts from its repo corpus (px4_module/fuzz/corpus/<target>, read only) and
writes what it finds to <build>/corpus/<target>, crashes to <build>/artifacts/. The figures
(executions, executions per second, coverage as libFuzzer counts it, corpus size, crashes)
go to build/bench/fuzz.json under the budget's name ("ci" or "long"), beside the other
budget's last figures.

  ci:   a fixed number of runs per target with a fixed seed (deterministic coverage);
  long: --seconds per target; --merge adds the inputs with new coverage to the repo corpus.

Exit status: 0, or 1 when a target crashed (the artifact is named on stderr).
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import time
from collections import deque
from dataclasses import asdict, dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CORPUS = Path(__file__).resolve().parent / "corpus"
BENCH_JSON = REPO / "build" / "bench" / "fuzz.json"
TARGETS = ("core", "mavlink")
# ci: runs per target, chosen so both together take about 20 s of CPU (make test budget).
CI_RUNS = {"core": 6000, "mavlink": 15000}
CI_SEED = 1
# A cap on a ci run's wall time, far above its normal length: a stalled machine ends it.
CI_CAP_S = 300
MAX_LEN = 4096
TAIL_LINES = 80

_STATUS = re.compile(r"^#(\d+)\s+(INITED|DONE|NEW|REDUCE|pulse)\s+cov: (\d+) ft: (\d+) corp: (\d+)/(\S+)")
_STAT = re.compile(r"^stat::(\w+):\s+(\d+)")


@dataclass(frozen=True)
class TargetFigures:
    command: str
    wall_s: float
    executions: int
    exec_per_s: int
    seed_cov: int
    seed_ft: int
    cov: int
    ft: int
    corpus_units: int
    corpus_size: str
    new_units: int
    peak_rss_mb: int
    crashed: bool
    artifact: str | None


def _command(binary: Path, work: Path, repo_corpus: Path, artifacts: Path, budget: str,
             seconds: int, target: str) -> list[str]:
    cmd = [str(binary), str(work), str(repo_corpus), f"-max_len={MAX_LEN}", "-print_final_stats=1",
           f"-artifact_prefix={artifacts}/{target}-"]
    if budget == "ci":
        cmd += [f"-runs={CI_RUNS[target]}", f"-seed={CI_SEED}", f"-max_total_time={CI_CAP_S}"]
    else:
        cmd += [f"-max_total_time={seconds}"]
    return cmd


def _figures(cmd: list[str], lines: list[str], wall_s: float, returncode: int) -> TargetFigures:
    status = [m for m in (_STATUS.match(line) for line in lines) if m]
    stats = {m.group(1): int(m.group(2)) for m in (_STAT.match(line) for line in lines) if m}
    inited = next((m for m in status if m.group(2) == "INITED"), None)
    last = status[-1] if status else None
    artifact = next((line.split("Test unit written to ", 1)[1].strip() for line in lines
                     if "Test unit written to " in line), None)
    return TargetFigures(
        command=" ".join(cmd), wall_s=round(wall_s, 1),
        executions=stats.get("number_of_executed_units", int(last.group(1)) if last else 0),
        exec_per_s=stats.get("average_exec_per_sec", 0),
        seed_cov=int(inited.group(3)) if inited else 0, seed_ft=int(inited.group(4)) if inited else 0,
        cov=int(last.group(3)) if last else 0, ft=int(last.group(4)) if last else 0,
        corpus_units=int(last.group(5)) if last else 0, corpus_size=last.group(6) if last else "0b",
        new_units=stats.get("new_units_added", 0), peak_rss_mb=stats.get("peak_rss_mb", 0),
        crashed=returncode != 0, artifact=artifact)


def _run_target(build: Path, target: str, budget: str, seconds: int) -> TargetFigures:
    work = build / "corpus" / target
    artifacts = build / "artifacts"
    if budget == "ci" and work.exists():
        shutil.rmtree(work)  # the same start every time
    work.mkdir(parents=True, exist_ok=True)
    artifacts.mkdir(parents=True, exist_ok=True)
    cmd = _command(build / f"ftppc_fuzz_{target}", work, CORPUS / target, artifacts, budget, seconds, target)
    start = time.monotonic()
    # The handlers' own stderr (rejected PARAM_SETs ...) can run to gigabytes in a long run:
    # only libFuzzer's status lines and the last lines (a crash report) are kept.
    kept: list[str] = []
    tail: deque[str] = deque(maxlen=TAIL_LINES)
    with subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                          errors="replace") as proc:
        assert proc.stderr is not None
        for line in proc.stderr:
            if _STATUS.match(line) or _STAT.match(line) or "Test unit written to " in line:
                kept.append(line)
            tail.append(line)
    figures = _figures(cmd, kept, time.monotonic() - start, proc.returncode)
    if figures.crashed:
        sys.stderr.write("".join(tail))
    return figures


def _merge(build: Path, target: str) -> int:
    """Adds the inputs of the work corpus with new coverage to the repo corpus; returns how many."""
    repo_corpus = CORPUS / target
    before = len(list(repo_corpus.iterdir()))
    subprocess.run([str(build / f"ftppc_fuzz_{target}"), "-merge=1", f"-max_len={MAX_LEN}", str(repo_corpus),
                    str(build / "corpus" / target)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return len(list(repo_corpus.iterdir())) - before


def _save(budget: str, record: dict[str, object]) -> None:
    BENCH_JSON.parent.mkdir(parents=True, exist_ok=True)
    saved: dict[str, object] = json.loads(BENCH_JSON.read_text()) if BENCH_JSON.exists() else {}
    saved[budget] = record
    BENCH_JSON.write_text(json.dumps(saved, indent=2) + "\n")


def _print(target: str, f: TargetFigures) -> None:
    verdict = f"CRASH {f.artifact}" if f.crashed else "ok"
    print(f"fuzz {target:8s} {f.executions:9d} runs {f.wall_s:7.1f} s {f.exec_per_s:6d}/s  "
          f"cov {f.seed_cov}->{f.cov} ft {f.seed_ft}->{f.ft}  corpus {f.corpus_units} ({f.corpus_size})  {verdict}")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--build", type=Path, required=True, help="build dir holding ftppc_fuzz_*")
    p.add_argument("--budget", choices=("ci", "long"), required=True)
    p.add_argument("--seconds", type=int, default=600, help="long: seconds per target")
    p.add_argument("--merge", action="store_true", help="long: merge new coverage into the repo corpus")
    p.add_argument("--targets", default=",".join(TARGETS), help="comma-separated subset of " + ",".join(TARGETS))
    args = p.parse_args(argv)
    targets = [t for t in args.targets.split(",") if t]
    unknown = [t for t in targets if t not in TARGETS]
    if unknown or args.seconds <= 0:
        print(f"run.py: --targets {','.join(unknown)} unknown" if unknown else "run.py: --seconds must be > 0",
              file=sys.stderr)
        return 2
    results: dict[str, object] = {}
    crashed = False
    for target in targets:
        figures = _run_target(args.build, target, args.budget, args.seconds)
        _print(target, figures)
        entry = asdict(figures)
        if args.merge and args.budget == "long" and not figures.crashed:
            entry["merged_into_repo_corpus"] = _merge(args.build, target)
        results[target] = entry
        crashed = crashed or figures.crashed
    _save(args.budget, {"targets": results, "repo_corpus_files": {t: len(list((CORPUS / t).iterdir()))
                                                                  for t in targets}})
    print(f"figures: {BENCH_JSON.relative_to(REPO)} [{args.budget}]")
    return 1 if crashed else 0


if __name__ == "__main__":
    sys.exit(main())
