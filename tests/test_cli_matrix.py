"""`ftc-hil matrix`: every scenario validated before anything runs, one verdict table at the end."""
from __future__ import annotations

import json
from pathlib import Path

from test_hil_support import build_dir, ftc_hil

from ftc_hil import paths
from ftc_hil.report.doc_tables import scenario_matrix_table

PAPER = str(paths.SCENARIO_DIR / "paper.toml")
TURN = str(paths.SCENARIO_DIR / "turn_faults.toml")


def test_matrix_writes_one_row_per_scenario(cpp_build_dir: Path, tmp_path: Path) -> None:
    r = ftc_hil(["matrix", PAPER, TURN, "--controllers", "pidftppc", "--no-figures",
                 "--set", "scenario.duration_s=8", "--set", "fault=[]"], tmp_path, build_dir(cpp_build_dir))
    assert r.code == 0, r.stderr
    table = (tmp_path / "matrix.md").read_text().splitlines()
    assert table[0] == "| scenario | pidftppc |"
    assert table[2].startswith("| paper | pass (") and table[3].startswith("| turn_faults | ")
    assert (tmp_path / "turn_faults" / "pidftppc" / "log.csv").is_file()
    # matrix.json is what make docs renders scenarios/README.md's table from: the same table
    assert scenario_matrix_table(json.loads((tmp_path / "matrix.json").read_text())) == "\n".join(table) + "\n"


def test_matrix_checks_every_file_first(cpp_build_dir: Path, tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text((paths.SCENARIO_DIR / "paper.toml").read_text().replace("[initial]", "[initial]\nspeed = 3"))
    r = ftc_hil(["matrix", PAPER, str(bad), "--controllers", "pidftppc"], tmp_path / "out", build_dir(cpp_build_dir))
    assert r.code == 2 and f"{bad}: initial.speed: " in r.stderr
    assert not (tmp_path / "out").exists()         # not even the first, valid scenario was flown
