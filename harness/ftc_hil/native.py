"""The project's compiled libraries (the C++ build directory), found and loaded for ctypes.

Each caller passes the exception its own layer raises, so a missing or broken library reads as
that layer's error (an autopilot's, the plant's) with one line naming the file.
"""
from __future__ import annotations

import ctypes
from pathlib import Path


def find_library(build_dir: Path, name: str, error: type[Exception]) -> Path:
    """build_dir/name, or error naming what is missing and how it is built."""
    library = build_dir / name
    if not library.is_file():
        raise error(f"{name} not found in {build_dir} (run `make cpp`)")
    return library


def load_library(library: str, error: type[Exception]) -> ctypes.CDLL:
    """The library loaded (the dynamic loader keeps one copy per process), or error naming it."""
    try:
        return ctypes.CDLL(library)
    except OSError as err:
        raise error(f"cannot load {library}: {err}") from None
