"""The result tables of README.md, scenarios/README.md and the core's DESIGN.md, generated from JSON.

`make docs` runs the paper comparison and the scenario matrix, copies their JSON into docs/
(docs/paper/comparison.json, docs/results/matrix.json), then writes each table between its
markers here; `make bench-docs` does the same with `make bench`'s figures (docs/results/bench.json).
tests/test_doc_tables.py renders the tables again from the checked-in JSON and fails if a
Markdown file differs, so a table is never edited by hand.

    python -m ftc_hil.report.doc_tables [--check]
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ftc_hil import paths
from ftc_hil.exit_status import EXIT_FAILED, EXIT_PASSED
from ftc_hil.report.compare import fmt_value, matrix_table
from ftc_hil.scenario.spec import AXES

PAPER_JSON = paths.REPO_ROOT / "docs" / "paper" / "comparison.json"
MATRIX_JSON = paths.REPO_ROOT / "docs" / "results" / "matrix.json"
BENCH_JSON = paths.REPO_ROOT / "docs" / "results" / "bench.json"
CORE_DESIGN = paths.REPO_ROOT / "px4_module" / "src" / "modules" / "ftppc_control" / "core" / "DESIGN.md"


def paper_table(comparison: dict[str, Any]) -> str:
    """README's table: pass, worst ratio and rms error per axis, first exit, per controller."""
    lines = ["| controller | passed | mu ratio | alpha ratio | beta ratio | mu rms (deg) | alpha rms (deg) "
             "| beta rms (deg) | first exit (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for r in comparison["runs"]:
        exits = [f"{a} {r[f'{a}_first_exit_s']:.2f}" for a in AXES if r[f"{a}_first_exit_s"] is not None]
        lines.append("| " + " | ".join([
            r["controller"], "yes" if r["passed"] else "no",
            *(fmt_value(r[f"{a}_max_bound_ratio"]) for a in AXES),
            *(fmt_value(r[f"{a}_rms_error_deg"]) for a in AXES),
            ", ".join(exits) or "-"]) + " |")
    return "\n".join(lines) + "\n"


def scenario_matrix_table(matrix: dict[str, Any]) -> str:
    """scenarios/README.md's table: `ftc-hil matrix`'s verdict per scenario and controller."""
    results = [(s["scenario"], s["runs"]) for s in matrix["scenarios"]]
    return matrix_table(results, matrix["controllers"])


def _fmt_figure(value: float) -> str:
    if abs(value) >= 100:
        return f"{value:,.0f}"
    if abs(value) >= 10:
        return f"{value:.1f}"
    return f"{value:.3g}"


def _figure_table(bench: dict[str, Any], keep: Callable[[str], bool]) -> str:
    lines = ["| figure | value | unit |", "|---|---|---|"]
    lines += [f"| `{name}` | {_fmt_figure(f['value'])} | {f['unit']} |" for name, f in bench.items() if keep(name)]
    return "\n".join(lines) + "\n"


def speed_table(bench: dict[str, Any]) -> str:
    """README's Speed table: every figure of the last `make bench-docs`, in the order measured."""
    return _figure_table(bench, lambda name: True)


def core_cost_table(bench: dict[str, Any]) -> str:
    """DESIGN.md section 6: the core's cost per update, instructions (callgrind) and native ns."""
    return _figure_table(bench, lambda name: name.endswith(("_step_instructions", "_step_ns")))


@dataclass(frozen=True)
class Block:
    """A generated table in a Markdown file, between `<!-- make docs: NAME -->` and `<!-- end make docs -->`."""

    markdown: Path
    name: str
    source: Path
    render: Callable[[dict[str, Any]], str]

    def pattern(self) -> re.Pattern[str]:
        return re.compile(rf"(<!-- make docs: {re.escape(self.name)} -->\n)(.*?)(<!-- end make docs -->)", re.S)

    def expected(self, text: str) -> str:
        """text with this block rendered from its source; ValueError if the markers are missing."""
        table = self.render(json.loads(self.source.read_text()))
        new, count = self.pattern().subn(lambda m: m.group(1) + table + m.group(3), text)
        if count != 1:
            raise ValueError(f"{self.markdown}: expected one '<!-- make docs: {self.name} -->' block, found {count}")
        return new


BLOCKS = (
    Block(paths.REPO_ROOT / "README.md", "paper table", PAPER_JSON, paper_table),
    Block(paths.SCENARIO_DIR / "README.md", "matrix table", MATRIX_JSON, scenario_matrix_table),
    Block(paths.REPO_ROOT / "README.md", "speed table", BENCH_JSON, speed_table),
    Block(CORE_DESIGN, "core cost table", BENCH_JSON, core_cost_table),
)


def drifted(blocks: tuple[Block, ...] = BLOCKS) -> list[Path]:
    """The Markdown files whose generated tables differ from what their JSON renders to."""
    out = []
    for b in blocks:
        text = b.markdown.read_text()
        if b.expected(text) != text:
            out.append(b.markdown)
    return out


def write(blocks: tuple[Block, ...] = BLOCKS) -> None:
    for b in blocks:
        b.markdown.write_text(b.expected(b.markdown.read_text()))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="ftc_hil.report.doc_tables", description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="only report tables that differ (exit 1)")
    args = parser.parse_args(argv)
    if not args.check:
        write()
    stale = drifted()
    for path in stale:
        print(f"{path}: a generated table differs from its JSON (run make docs)", file=sys.stderr)
    return EXIT_FAILED if stale else EXIT_PASSED


if __name__ == "__main__":
    sys.exit(main())
