"""log.csv writer: header, fixed formats, and nothing written when the columns do not fit together."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ftc_hil.run import log_csv


def test_header_then_one_row_per_step_in_fixed_formats(tmp_path: Path) -> None:
    path = tmp_path / "log.csv"
    log_csv.write(path, {"time_s": np.array([0.0, 0.004]), "step": np.array([0.0, 1.0]),
                         "mu_rad": np.array([1.0 / 3.0, -2e-12])}, ["time_s", "mu_rad", "step"])
    assert path.read_text() == "time_s,mu_rad,step\n0,0.3333333333,0\n0.004,-2e-12,1\n"
    assert [p.name for p in tmp_path.iterdir()] == ["log.csv"]


def test_columns_of_different_length_write_nothing(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="differ in length"):
        log_csv.write(tmp_path / "log.csv", {"time_s": np.zeros(3), "mu_rad": np.zeros(2)}, ["time_s", "mu_rad"])
    assert list(tmp_path.iterdir()) == []
