#!/usr/bin/env python3
"""Generate the project's MAVLink bindings from ftppc.xml with pymavlink's mavgen.

ftppc.xml includes common.xml, which mavgen resolves next to the including file, so
the XMLs are staged in one directory: ftppc.xml from this folder, common.xml and its own
includes from the installed pymavlink (no MAVLink tree is vendored).

    generate.py --lang C --out DIR        -> DIR/ftppc/mavlink.h (+ common/, standard/, ...)
    generate.py --lang Python --out FILE  -> FILE (one module with every message)

Output appears atomically (written aside, then renamed): a failed run leaves nothing
half-written. Exit status 2 on bad input, 1 if mavgen fails.
"""
from __future__ import annotations

import argparse
import contextlib
import os
import re
import shutil
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
DIALECT_XML = HERE / "ftppc.xml"
INCLUDE_RE = re.compile(r"<include>\s*([^<\s]+)\s*</include>")


def pymavlink_dialect_dir() -> Path:
    import pymavlink  # the generator is the only user

    return Path(pymavlink.__file__).resolve().parent / "dialects" / "v20"


def stage_xmls(dialect_xml: Path, stage_dir: Path) -> Path:
    """Copy the dialect and, transitively, every XML it includes into stage_dir."""
    source_dir = pymavlink_dialect_dir()
    shutil.copy2(dialect_xml, stage_dir / dialect_xml.name)
    pending = INCLUDE_RE.findall(dialect_xml.read_text(encoding="utf-8"))
    while pending:
        name = pending.pop()
        target = stage_dir / name
        if target.exists():
            continue
        source = source_dir / name
        if not source.is_file():
            raise FileNotFoundError(f"{dialect_xml}: <include> {name}: not found in {source_dir}")
        shutil.copy2(source, target)
        pending.extend(INCLUDE_RE.findall(source.read_text(encoding="utf-8")))
    return stage_dir / dialect_xml.name


def run_mavgen(xml: Path, language: str, output: Path) -> bool:
    from pymavlink.generator import mavgen

    opts = mavgen.Opts(str(output), wire_protocol="2.0", language=language, validate=False)
    # mavgen narrates every file it writes; keep build logs to errors (stderr).
    with open(os.devnull, "w", encoding="utf-8") as sink, contextlib.redirect_stdout(sink):
        return bool(mavgen.mavgen(opts, [str(xml)]))


def generate(language: str, out: Path, dialect_xml: Path = DIALECT_XML) -> None:
    out = out.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix=".mavgen-", dir=out.parent) as tmp:
        tmp_dir = Path(tmp)
        stage = tmp_dir / "xml"
        stage.mkdir()
        xml = stage_xmls(dialect_xml, stage)
        if language == "C":
            result = tmp_dir / "c"
            ok = run_mavgen(xml, "C", result)
        else:
            # mavgen's Python generator writes <output>.py
            result = tmp_dir / "py" / out.stem
            result.parent.mkdir()
            ok = run_mavgen(xml, "Python", result)
            result = result.with_suffix(".py")
        if not ok or not result.exists():
            raise RuntimeError(f"{dialect_xml}: mavgen ({language}) failed")
        if out.is_dir():
            shutil.rmtree(out)
        elif out.exists():
            out.unlink()
        os.replace(result, out)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lang", choices=("C", "Python"), required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--xml", type=Path, default=DIALECT_XML)
    parser.add_argument("--stamp", type=Path, help="file to touch after success (for make tools)")
    args = parser.parse_args(argv)
    if not args.xml.is_file():
        print(f"generate.py: --xml: {args.xml}: no such file", file=sys.stderr)
        return 2
    try:
        generate(args.lang, args.out, args.xml)
    except (FileNotFoundError, RuntimeError) as err:
        print(f"generate.py: {err}", file=sys.stderr)
        return 1
    if args.stamp:
        args.stamp.touch()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
