"""An output directory holds one run's outputs, complete, or the previous run's: never a mix.

Two runs on one --out: the second refuses (exit 2, one line). A killed or interrupted run leaves
the previous outputs as they were; a rerun replaces them whole (no old figure survives).
"""
from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from test_hil_support import FTC_HIL, LONG_RUN, build_dir, ftc_hil

from ftc_hil import paths
from ftc_hil.run.out_dir import OutDirError, StagedOutDir, check
from ftc_hil.scenario.spec import CONTROLLERS

PAPER = str(paths.SCENARIO_DIR / "paper.toml")
SHORT = ["--set", "scenario.duration_s=2", "--set", "fault=[]"]


def _start(build: Path, out: Path, *extra: str) -> subprocess.Popen[str]:
    return subprocess.Popen([str(FTC_HIL), "run", PAPER, *LONG_RUN, *extra, "--out", str(out), "--build", str(build),
                             "--no-progress"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=paths.REPO_ROOT, env={**os.environ, "MAVLINK20": "1"})


def _wait_for_staging(parent: Path, name: str, timeout_s: float = 60.0) -> None:
    """Until the run holds the lock and has made its staging directory."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if any(p.name.startswith(f".{name}.staging-") for p in parent.iterdir()):
            return
        time.sleep(0.05)
    raise AssertionError("the run made no staging directory")


def _stop(p: subprocess.Popen[str], sig: int) -> None:
    if p.poll() is None:
        p.send_signal(sig)
    p.communicate(timeout=30)


def _controller_in_log(out: Path) -> str:
    with open(out / "log.csv") as f:
        row = next(csv.DictReader(f))
    return CONTROLLERS[int(float(row["controller_id"]))]


# ---------------------------------------------------------------- the staging directory itself

def test_a_second_writer_is_refused_while_the_first_holds_the_lock(tmp_path: Path) -> None:
    out = tmp_path / "out"
    with (StagedOutDir(out), pytest.raises(OutDirError, match=r"in use by another ftc-hil run \(pid \d+"),
          StagedOutDir(out)):
        pass
    with StagedOutDir(out) as staged:     # released: usable again
        staged.commit()
    assert out.is_dir() and sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_commit_replaces_the_directory_whole(tmp_path: Path) -> None:
    out = tmp_path / "out"
    with StagedOutDir(out) as staged:
        (staged.path / "summary.json").write_text("{}")
        (staged.path / "angles.png").write_text("old")
        staged.commit()
    with StagedOutDir(out) as staged:
        (staged.path / "summary.json").write_text('{"new": 1}')
        assert (out / "angles.png").exists()          # the old outputs stay until the commit
        staged.commit()
    assert sorted(p.name for p in out.iterdir()) == ["summary.json"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_without_commit_nothing_changes(tmp_path: Path) -> None:
    out = tmp_path / "a" / "b" / "out"
    with pytest.raises(KeyboardInterrupt), StagedOutDir(out) as staged:
        (staged.path / "log.csv").write_text("partial")
        raise KeyboardInterrupt
    assert sorted(p.name for p in tmp_path.iterdir()) == []     # the parents it made are gone too


def test_a_killed_holder_releases_the_lock_and_its_staging_is_cleared(tmp_path: Path) -> None:
    out = tmp_path / "out"
    holder = subprocess.Popen([sys.executable, "-c", (
        "import sys, time\nfrom pathlib import Path\nfrom ftc_hil.run.out_dir import StagedOutDir\n"
        "s = StagedOutDir(Path(sys.argv[1])).__enter__()\n(s.path / 'log.csv').write_text('partial')\n"
        "print('held', flush=True)\ntime.sleep(600)\n"), str(out)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "held"
        with pytest.raises(OutDirError):
            StagedOutDir(out).__enter__()
        holder.kill()                                  # SIGKILL: no cleanup code runs
        holder.wait(timeout=10)
        with StagedOutDir(out) as staged:
            staged.commit()
        assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]      # the dead run's staging is gone
    finally:
        if holder.poll() is None:
            holder.kill()
            holder.wait()


@pytest.mark.parametrize("foreign", ["notes.txt", "pidftppc/notes.txt", "a/b/c/summary.json"])
def test_a_directory_that_is_not_an_output_is_never_replaced(tmp_path: Path, foreign: str) -> None:
    (tmp_path / foreign).parent.mkdir(parents=True, exist_ok=True)
    (tmp_path / foreign).write_text("mine")
    with pytest.raises(OutDirError, match="holds files ftc-hil did not write"):
        check(tmp_path)
    assert (tmp_path / foreign).read_text() == "mine"


def test_an_earlier_output_may_be_replaced(tmp_path: Path) -> None:
    """A run's own files, and directories of them (a compare's, or a run's default out/NAME/CONTROLLER)."""
    for name in ("pidftppc/summary.json", "pidftppc/log.csv", "pidftppc/angles.png", "comparison.md", ".x.lock"):
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text("")
    assert check(tmp_path) == tmp_path


# ---------------------------------------------------------------- through the command

def test_second_run_on_an_out_in_use_refuses(cpp_build_dir: Path, tmp_path: Path) -> None:
    build, out = build_dir(cpp_build_dir), tmp_path / "out"
    first = _start(build, out)
    try:
        _wait_for_staging(tmp_path, "out")
        r = ftc_hil(["run", PAPER, *SHORT, "--controller", "bsc"], out, build, timeout_s=60)
        lines = r.stderr.strip().splitlines()
        assert r.code == 2 and len(lines) == 1 and "in use by another ftc-hil run" in lines[0], r.stderr
        assert first.poll() is None                    # the first run goes on, untouched
    finally:
        _stop(first, signal.SIGTERM)
    assert first.returncode == 3
    assert sorted(p.name for p in tmp_path.iterdir()) == []        # interrupted: nothing half-written


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["interrupted", "killed"])
def test_an_unfinished_run_leaves_the_previous_outputs_whole(cpp_build_dir: Path, tmp_path: Path, sig: int) -> None:
    build, out = build_dir(cpp_build_dir), tmp_path / "out"
    r = ftc_hil(["run", PAPER, *SHORT], out, build, timeout_s=120)
    assert r.code == 0, r.stderr
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    second = _start(build, out, "--controller", "bsc")
    try:
        _wait_for_staging(tmp_path, "out")
        time.sleep(1.0)
    finally:
        _stop(second, sig)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    summary = json.loads((out / "summary.json").read_text())
    assert summary["controller"] == _controller_in_log(out) == "pidftppc"
    # The next run clears what a killed one left (its staging directory and lock file).
    r = ftc_hil(["run", PAPER, *SHORT, "--controller", "bsc", "--no-figures"], out, build, timeout_s=120)
    assert r.code in (0, 1), r.stderr
    assert json.loads((out / "summary.json").read_text())["controller"] == _controller_in_log(out) == "bsc"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]


def test_no_figures_rerun_leaves_no_old_figures(cpp_build_dir: Path, tmp_path: Path) -> None:
    build, out = build_dir(cpp_build_dir), tmp_path / "out"
    assert ftc_hil(["run", PAPER, *SHORT], out, build, timeout_s=120).code == 0
    assert (out / "angles.png").is_file()
    assert ftc_hil(["run", PAPER, *SHORT, "--no-figures"], out, build, timeout_s=120).code == 0
    assert sorted(p.name for p in out.iterdir()) == ["junit.xml", "log.csv", "summary.json"]


def test_compare_rerun_replaces_its_directory_whole(cpp_build_dir: Path, tmp_path: Path) -> None:
    build, out = build_dir(cpp_build_dir), tmp_path / "cmp"
    r = ftc_hil(["compare", PAPER, *SHORT, "--controllers", "pidftppc,bsc"], out, build, timeout_s=180)
    assert r.code == 0 and (out / "bsc" / "log.csv").is_file() and (out / "angles.png").is_file(), r.stderr
    r = ftc_hil(["compare", PAPER, *SHORT, "--controllers", "pidftppc", "--no-figures"], out, build, timeout_s=180)
    assert r.code == 0, r.stderr
    assert sorted(p.name for p in out.iterdir()) == ["comparison.json", "comparison.md", "pidftppc"]
