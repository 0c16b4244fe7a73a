"""The project's MAVLink dialect (px4_module/mavlink/ftppc.xml) as a pymavlink module.

`load()` returns the module mavgen generates from ftppc.xml (every common.xml message
plus FTPPC_REFERENCE and FTPPC_STATUS). It is generated into build/mavlink/python/ when
missing or older than the XML (by px4_module/mavlink/generate.py, the same script the
C build uses), imported by path and cached per process. Its bytecode is written beside it
even where Python writes none (PYTHONDONTWRITEBYTECODE): compiling its 1.8 MB of source
would cost each new process about half a second.
"""
from __future__ import annotations

import functools
import importlib.util
import os
import py_compile
import subprocess
import sys
from pathlib import Path
from types import ModuleType

from ftc_hil import paths

DIALECT_XML = paths.REPO_ROOT / "px4_module" / "mavlink" / "ftppc.xml"
GENERATOR = paths.REPO_ROOT / "px4_module" / "mavlink" / "generate.py"
MODULE_NAME = "ftppc_mavlink_dialect"


def generated_path() -> Path:
    return paths.BUILD_DIR / "mavlink" / "python" / f"{MODULE_NAME}.py"


def _is_stale(module_file: Path) -> bool:
    if not module_file.exists():
        return True
    newest_input_s = max(DIALECT_XML.stat().st_mtime, GENERATOR.stat().st_mtime)
    return module_file.stat().st_mtime < newest_input_s


def _generate(module_file: Path) -> None:
    result = subprocess.run(
        [sys.executable, str(GENERATOR), "--lang", "Python", "--out", str(module_file)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    if result.returncode != 0:
        raise RuntimeError(f"{DIALECT_XML}: mavgen failed: {result.stderr.strip()}")


@functools.lru_cache(maxsize=1)
def load() -> ModuleType:
    """The generated dialect module (MAVLink 2), generating it first if needed."""
    os.environ.setdefault("MAVLINK20", "1")
    module_file = generated_path()
    if _is_stale(module_file):
        _generate(module_file)
    cached = Path(importlib.util.cache_from_source(str(module_file)))
    if not cached.exists() or cached.stat().st_mtime < module_file.stat().st_mtime:
        # The import below checks the recorded source time and size, and recompiles if they differ.
        py_compile.compile(str(module_file), cfile=str(cached), doraise=True)
    spec = importlib.util.spec_from_file_location(MODULE_NAME, module_file)
    if spec is None or spec.loader is None:
        raise ImportError(f"cannot import {module_file}")
    module = importlib.util.module_from_spec(spec)
    sys.modules[MODULE_NAME] = module
    spec.loader.exec_module(module)
    return module
