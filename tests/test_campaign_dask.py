"""`ftc-hil campaign --scheduler`: a real `dask scheduler` and two `dask worker` processes on
localhost, each its own process, fly a small campaign into the same store and report."""
from __future__ import annotations

from pathlib import Path

from test_campaign_local import campaign_file, rows
from test_hil_support import build_dir, ftc_hil

from ftc_hil.campaign.cluster import dask_processes


def test_a_campaign_runs_through_a_dask_scheduler_and_two_workers(cpp_build_dir: Path, tmp_path: Path) -> None:
    build = build_dir(cpp_build_dir)
    path = campaign_file(tmp_path, "dask", ["pidftppc"], [0.5, 0.3])
    with (tmp_path / "dask.log").open("wb") as log, dask_processes(2, log) as address:
        r = ftc_hil(["campaign", str(path), "--scheduler", address], tmp_path / "dask", build, timeout_s=600)
    assert r.code == 0, (r.stdout, r.stderr, (tmp_path / "dask.log").read_text()[-3000:])
    assert f"dask at {address} (2 workers)" in r.stderr, r.stderr
    got = rows(tmp_path / "dask")
    assert len(got) == 2 and all(row["status"] in ("passed", "failed") for row in got)
    assert all(row["attempts"] == 1 and row["build_hash"] for row in got)
    assert (tmp_path / "dask" / "report.html").is_file()
    assert len(list((tmp_path / "dask" / "worst").iterdir())) == 1    # figures made on a worker, sent back
