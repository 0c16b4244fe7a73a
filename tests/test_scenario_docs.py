"""scenarios/README.md documents every key of the schema, with the range the loader checks and
the default the dataclasses hold (the schema is the one source; this test keeps the text in step)."""
from __future__ import annotations

import dataclasses
import re

import pytest

from ftc_hil import paths
from ftc_hil.scenario import spec
from ftc_hil.scenario.spec import SCHEMA, Integer, NameList, Number, RunTime, Section, Text, Triple

README = (paths.SCENARIO_DIR / "README.md").read_text()
DATACLASS = {"scenario": spec.RunSection, "initial": spec.InitialSection, "environment": spec.EnvironmentSection,
             "sensors": spec.SensorsSection, "performance": spec.PerformanceSection,
             "reference": spec.ReferencePoint, "fault": spec.Fault, "criteria": spec.CriteriaSection}


def _rows(section: Section) -> dict[str, list[str]]:
    """key -> [type, default, meaning] from the section's table ("`a`, `b`" rows give both keys)."""
    brackets = f"[[{section.name}]]" if section.array else f"[{section.name}]"
    body = README.split(f"## `{brackets}`", 1)[1].split("\n## ", 1)[0]
    rows: dict[str, list[str]] = {}
    for line in body.splitlines():
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]]
        if len(cells) == 4 and cells[0].startswith("`"):
            for key in re.findall(r"`([a-z_0-9]+)`", cells[0]):
                rows[key] = cells[1:]
    return rows


def _bounds(kind: object) -> list[str]:
    """The range's ends as the README writes them."""
    if isinstance(kind, Triple):
        kind = kind.item
    if isinstance(kind, Integer):
        return [str(kind.lo), str(kind.hi)]
    if isinstance(kind, Number):
        return [f"{kind.lo:g}", f"{kind.hi:g}"]
    return []


@pytest.mark.parametrize("section", SCHEMA, ids=lambda s: s.name)
def test_every_key_is_documented_with_its_range_and_default(section: Section) -> None:
    rows = _rows(section)
    assert sorted(rows) == sorted(k.name for k in section.keys), section.name
    defaults = {f.name: f.default for f in dataclasses.fields(DATACLASS[section.name])}
    for key in section.keys:
        kind_cell, default_cell, meaning = rows[key.name]
        for bound in _bounds(key.kind):
            assert re.search(rf"(?<!\d){re.escape(bound)}(?!\d|\.\d)", kind_cell), (key.name, bound, kind_cell)
        if isinstance(key.kind, (Text, NameList)):
            for choice in key.kind.choices:
                cells = kind_cell + meaning
                assert f"`{choice}`" in cells or f'`"{choice}"`' in cells, (key.name, choice)
        if isinstance(key.kind, Text) and key.kind.path_safe:
            assert str(key.kind.max_len) in kind_cell
        if isinstance(key.kind, RunTime):
            assert "last controller step" in kind_cell, key.name
        default = defaults.get(key.name, dataclasses.MISSING)
        if key.required:
            assert default_cell == "required", key.name
        elif isinstance(default, (int, float)) and not isinstance(default, bool):
            assert f"{default:g}" in default_cell, (key.name, default, default_cell)
