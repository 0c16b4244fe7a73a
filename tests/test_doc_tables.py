"""The result tables in README.md and scenarios/README.md are what `make docs` renders from the
checked-in JSON (docs/paper/comparison.json, docs/results/matrix.json), never hand edits."""
from __future__ import annotations

from pathlib import Path

import pytest

from ftc_hil.report import doc_tables
from ftc_hil.report.doc_tables import BLOCKS, Block


def test_checked_in_tables_are_the_generated_ones() -> None:
    assert doc_tables.drifted() == []


def test_a_hand_edit_is_found_and_write_restores_it(tmp_path: Path) -> None:
    copies = []
    for i, b in enumerate(BLOCKS):
        md = tmp_path / f"{i}.md"
        md.write_text(b.markdown.read_text())
        copies.append(Block(md, b.name, b.source, b.render))
    blocks = tuple(copies)
    md = blocks[1].markdown
    text = md.read_text()
    md.write_text(text.replace("| paper | pass (", "| paper | pass (9", 1))
    assert doc_tables.drifted(blocks) == [md]
    doc_tables.write(blocks)
    assert md.read_text() == text and doc_tables.drifted(blocks) == []


def test_a_missing_block_is_an_error(tmp_path: Path) -> None:
    b = BLOCKS[0]
    md = tmp_path / "README.md"
    md.write_text("no markers here\n")
    with pytest.raises(ValueError, match="make docs: paper table"):
        doc_tables.drifted((Block(md, b.name, b.source, b.render),))
