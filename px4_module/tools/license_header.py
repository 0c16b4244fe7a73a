#!/usr/bin/env python3
"""Every C++ source of the module carries PX4's BSD-3 file header (the LICENSE's terms).

    license_header.py --check   exit 1 and name each file without the header
    license_header.py --fix     put the header on top of each file without it

The files are the ones git tracks under px4_module/ with a C/C++ suffix, so generated files in
build directories are never touched.
"""
from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

SUFFIXES = (".cpp", ".hpp", ".h", ".c", ".cc")
YEAR = "2026"
HOLDER = "The PIDFTPPC project authors"

HEADER = f"""/****************************************************************************
 *
 *   Copyright (c) {YEAR} {HOLDER}. All rights reserved.
 *
 * Redistribution and use in source and binary forms, with or without
 * modification, are permitted provided that the following conditions
 * are met:
 *
 * 1. Redistributions of source code must retain the above copyright
 *    notice, this list of conditions and the following disclaimer.
 * 2. Redistributions in binary form must reproduce the above copyright
 *    notice, this list of conditions and the following disclaimer in
 *    the documentation and/or other materials provided with the
 *    distribution.
 * 3. Neither the name of the copyright holder nor the names of its
 *    contributors may be used to endorse or promote products derived
 *    from this software without specific prior written permission.
 *
 * THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 * "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
 * LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS
 * FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE
 * COPYRIGHT OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT,
 * INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING,
 * BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES; LOSS
 * OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER CAUSED
 * AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
 * LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN
 * ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
 * POSSIBILITY OF SUCH DAMAGE.
 *
 ****************************************************************************/
"""


def sources(root: Path) -> list[Path]:
    out = subprocess.run(["git", "ls-files", "px4_module"], cwd=root, check=True,
                         capture_output=True, text=True).stdout.split()
    return [root / f for f in out if f.endswith(SUFFIXES)]


def has_header(path: Path) -> bool:
    return path.read_text(encoding="utf-8").startswith(HEADER)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true")
    mode.add_argument("--fix", action="store_true")
    args = parser.parse_args(argv)
    root = Path(__file__).resolve().parents[2]
    missing = [p for p in sources(root) if p.exists() and not has_header(p)]
    if args.fix:
        for p in missing:
            p.write_text(HEADER + "\n" + p.read_text(encoding="utf-8"), encoding="utf-8")
        return 0
    for p in missing:
        print(f"{p.relative_to(root)}: no BSD-3 file header (fix: {Path(__file__).name} --fix)",
              file=sys.stderr)
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
