"""`python -m ftc_hil.campaign.readme NAME TABLE.md [README.md]`: put a generated table into the README.

The README holds the table between `<!-- NAME:begin -->` and `<!-- NAME:end -->`; `make envelope`
and `make campaigns` regenerate it from the campaign's own output, so it is never copied by
hand. block() is what the test compares against.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ftc_hil import paths


def markers(name: str) -> tuple[str, str]:
    return f"<!-- {name}:begin -->", f"<!-- {name}:end -->"


def block(text: str, name: str) -> str | None:
    """The text between the markers (None when the README has no such block)."""
    begin, end = markers(name)
    if begin not in text or end not in text:
        return None
    return text.split(begin, 1)[1].split(end, 1)[0].strip("\n") + "\n"


def replace(text: str, name: str, table: str) -> str:
    begin, end = markers(name)
    if block(text, name) is None:
        raise ValueError(f"the README has no {begin} ... {end} block")
    head, rest = text.split(begin, 1)
    return f"{head}{begin}\n{table.strip(chr(10))}\n{end}{rest.split(end, 1)[1]}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="ftc_hil.campaign.readme", description=__doc__.splitlines()[0])
    parser.add_argument("name")
    parser.add_argument("table", type=Path)
    parser.add_argument("readme", type=Path, nargs="?", default=paths.REPO_ROOT / "README.md")
    args = parser.parse_args(argv)
    try:
        args.readme.write_text(replace(args.readme.read_text(), args.name, args.table.read_text()))
    except (OSError, ValueError) as err:
        print(f"ftc_hil.campaign.readme: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
