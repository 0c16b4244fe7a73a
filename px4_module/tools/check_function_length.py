#!/usr/bin/env python3
"""Fail when a C++ function in the given files or directories is longer than --max-lines.

A function is a brace block opened at namespace or class scope whose head (the text since
the previous ';', '{' or '}') has a parameter list and is not an initialiser ('='). Its
length counts the lines from the head's first line to the closing brace. Comments, string
literals and preprocessor lines are ignored. Prints the longest functions; exit 1 when one
is over the limit, 2 on bad arguments.
"""
from __future__ import annotations

import argparse
import re
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

_TOKEN = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', re.S)
_SCOPE_WORDS = re.compile(r"\b(namespace|class|struct|union|enum)\b")


@dataclass(frozen=True)
class Function:
    path: Path
    name: str
    first_line: int
    lines: int


def _blank(match: re.Match[str]) -> str:
    """Comments and literals become spaces, keeping the newlines so line numbers hold."""
    return re.sub(r"[^\n]", " ", match.group(0))


def _code(text: str) -> str:
    text = _TOKEN.sub(_blank, text)
    return "\n".join("" if line.lstrip().startswith("#") else line for line in text.split("\n"))


def _kind(head: str, parent: str) -> str:
    words = _SCOPE_WORDS.search(head)
    if words is not None and "(" not in head.split(words.group(1), 1)[0]:
        return "namespace" if words.group(1) == "namespace" else "class"
    if parent in ("namespace", "class") and ")" in head and "=" not in head.split("(", 1)[0]:
        return "function"
    return "block"


def _name(head: str) -> str:
    before = head.split("(", 1)[0].split()
    return before[-1] if before else "?"


def functions(path: Path) -> list[Function]:
    code = _code(path.read_text(encoding="utf-8"))
    found: list[Function] = []
    stack: list[tuple[str, int, str]] = []  # kind, first line, name
    head_start = 0
    for i, ch in enumerate(code):
        if ch not in "{};":
            continue
        if ch == "{":
            head = code[head_start:i]
            parent = stack[-1][0] if stack else "namespace"
            kind = _kind(" ".join(head.split()), parent)
            offset = len(head) - len(head.lstrip())
            line = code.count("\n", 0, head_start + offset) + 1
            stack.append((kind, line, _name(head)))
        elif ch == "}" and stack:
            kind, line, name = stack.pop()
            if kind == "function":
                found.append(Function(path, name, line, code.count("\n", 0, i) + 2 - line))
        head_start = i + 1
    return found


def _sources(paths: list[Path]) -> list[Path]:
    files: list[Path] = []
    for p in paths:
        if p.is_dir():
            files.extend(sorted(q for q in p.iterdir() if q.suffix in (".cpp", ".hpp")))
        elif p.is_file():
            files.append(p)
        else:
            raise FileNotFoundError(p)
    return files


def _self_test() -> None:
    """The check finds a long function and measures a short one exactly."""
    body = "\n".join(f"\tx += {k};" for k in range(70))
    text = (f"namespace a {{\nint f(int x)\n{{\n{body}\n\treturn x;\n}}\n"
            "struct S { int g() const { return 1; } };\n}\n")
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "t.cpp"
        src.write_text(text, encoding="utf-8")
        got = {f.name: f.lines for f in functions(src)}
    if got != {"f": 74, "g": 1}:
        raise AssertionError(f"self-test measured {got}")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="+", type=Path)
    parser.add_argument("--max-lines", type=int, required=True)
    parser.add_argument("--exclude", default="", help="regex of file names to skip")
    parser.add_argument("--show", type=int, default=5, help="how many of the longest to print")
    args = parser.parse_args(argv)
    _self_test()
    try:
        files = _sources(args.paths)
    except FileNotFoundError as exc:
        print(f"check_function_length: no such file or directory: {exc}", file=sys.stderr)
        return 2
    if args.exclude:
        files = [f for f in files if not re.search(args.exclude, f.name)]
    found = sorted((f for p in files for f in functions(p)), key=lambda f: -f.lines)
    for f in found[: args.show]:
        print(f"{f.lines:4d} lines  {f.path.name}:{f.first_line}  {f.name}")
    over = [f for f in found if f.lines > args.max_lines]
    for f in over:
        print(f"{f.path}:{f.first_line}: {f.name} is {f.lines} lines (limit {args.max_lines})", file=sys.stderr)
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
