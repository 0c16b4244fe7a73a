"""Shared pytest fixtures: where the built parts are."""
import os
from pathlib import Path

import pytest

os.environ.setdefault("MAVLINK20", "1")

from ftc_hil import paths


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return paths.REPO_ROOT


@pytest.fixture(scope="session")
def cpp_build_dir() -> Path:
    d = paths.CPP_BUILD_DIR
    if not d.exists():
        pytest.fail(f"C++ build missing at {d}: run `make cpp` (make test does it)")
    return d
