"""junit.xml: one testcase per judge criterion, so CI shows which criterion failed."""
from __future__ import annotations

import math
from pathlib import Path
from xml.sax.saxutils import quoteattr

from ftc_hil.judge.verdict import Judgement


def render(suite: str, judgement: Judgement, sim_time_s: float) -> str:
    failures = sum(1 for c in judgement.criteria if not c.passed)
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<testsuites tests="{len(judgement.criteria)}" failures="{failures}">',
             f'  <testsuite name={quoteattr(suite)} tests="{len(judgement.criteria)}" '
             f'failures="{failures}" errors="0" time="{sim_time_s:.3f}">']
    for c in judgement.criteria:
        head = f'    <testcase classname={quoteattr(suite)} name={quoteattr(c.name)} time="0"'
        if c.passed:
            lines.append(head + "/>")
            continue
        value = f"{c.value:.6g}" if math.isfinite(c.value) else str(c.value)
        msg = f"{c.description}: value {value}, limit {c.limit:.6g}"
        lines.append(head + ">")
        lines.append(f"      <failure message={quoteattr(msg)} type=\"criterion\"/>")
        lines.append("    </testcase>")
    lines += ["  </testsuite>", "</testsuites>", ""]
    return "\n".join(lines)


def write(path: Path, suite: str, judgement: Judgement, sim_time_s: float) -> None:
    path.write_text(render(suite, judgement, sim_time_s), encoding="utf-8")
