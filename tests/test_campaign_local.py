"""`ftc-hil campaign` with warm local workers: real runs (5 s each) through the real ftppc_sitl.

A campaign's run gives the same log.csv as that run alone; --resume skips what is stored; a
worker killed for real loses only its run (retried once, then recorded as not carried out);
a real SIGINT leaves a store that --resume completes.
"""
from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import time
from pathlib import Path

import pyarrow.dataset as ds
import pytest
from test_hil_support import FTC_HIL, CliResult, alive, build_dir, children, ftc_hil

from ftc_hil import paths
from ftc_hil.campaign.task import LOG_FILE, RunTask, build_hash, execute, run_key, scenario_ref
from ftc_hil.scenario.spec import load

CLOCK_KEYS = ("wall", "cpu", "real_time_factor")   # summary entries that depend on the machine, not the run
SHORT = ["scenario.duration_s=5", "fault[0].time_s=1", "fault[1].time_s=2", "fault[2].time_s=3"]


def campaign_file(tmp_path: Path, name: str, controllers: list[str], values: list[float], extra: str = "",
                  keep_logs: bool = False, settings: list[str] = SHORT) -> Path:
    path = tmp_path / f"{name}.toml"
    path.write_text(f"""
[campaign]
name = "{name}"
description = "test campaign"
scenario = "{paths.SCENARIO_DIR / 'paper.toml'}"
controllers = {json.dumps(controllers)}
set = {json.dumps(settings)}
worst_runs = 1
keep_logs = {'true' if keep_logs else 'false'}

[[axis]]
key = "fault[0].effectiveness"
values = {json.dumps(values)}
{extra}""")
    return path


def rows(out: Path) -> list[dict]:
    return ds.dataset(out / "results", format="parquet").to_table().to_pylist()


@pytest.fixture(scope="module")
def build(cpp_build_dir: Path) -> Path:
    return build_dir(cpp_build_dir)


@pytest.fixture(scope="module")
def small(build: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """Two grid runs and a two-ray aileron envelope (one bisection step), pidftppc, 2 workers."""
    tmp = tmp_path_factory.mktemp("campaign")
    envelope = "\n[[envelope]]\nsurfaces = [\"aileron\"]\ntime_s = 1.0\nrays = 2\niterations = 1\nmax_bias_deg = 4.0\n"
    path = campaign_file(tmp, "small", ["pidftppc"], [0.5, 0.2], envelope, keep_logs=True)
    r = ftc_hil(["campaign", str(path), "--workers", "2"], tmp / "out", build, timeout_s=600)
    assert r.code == 0, (r.stdout, r.stderr)
    return path, tmp / "out"


def test_campaign_stores_one_row_per_run_and_writes_the_report(small: tuple[Path, Path]) -> None:
    _, out = small
    got = rows(out)
    grid = [r for r in got if r["group"] == "grid"]
    env = [r for r in got if r["group"] == "envelope"]
    assert len(grid) == 2 and 3 <= len(env) <= 5
    assert {json.loads(r["values_json"])["fault[0].effectiveness"] for r in grid} == {0.5, 0.2}
    for r in got:
        assert r["status"] in ("passed", "failed") and r["attempts"] == 1 and r["build_hash"]
        assert r["sim_time_s"] == pytest.approx(5.0) and r["wall_time_s"] > 0 and r["code_version"]
    assert len({r["worker"] for r in got}) == 2       # both warm workers flew runs
    assert (out / "report.html").is_file() and (out / "envelope.md").is_file() and (out / "envelope.png").is_file()
    assert not list((out / "results").glob(".*"))    # no temporary file left
    worst = list((out / "worst").iterdir())
    assert len(worst) == 1 and (worst[0] / "errors.png").is_file()


def _alone(row: dict, build: Path, out: Path) -> CliResult:
    args = ["run", str(paths.REPO_ROOT / row["scenario"]), "--controller", row["controller"], "--no-figures"]
    for o in row["overrides"]:
        args += ["--set", o]
    alone = ftc_hil(args, out, build, timeout_s=180)
    assert alone.code == (0 if row["passed"] else 1), alone.stderr
    return alone


@pytest.mark.parametrize("group", ["grid", "envelope"])
def test_a_campaign_run_gives_the_same_log_as_the_run_alone(small: tuple[Path, Path], build: Path, tmp_path: Path,
                                                            group: str) -> None:
    _, out = small
    row = next(r for r in rows(out) if r["group"] == group and r["ray_s"] in (None, 1.0))
    _alone(row, build, tmp_path / "alone")
    assert (tmp_path / "alone" / "log.csv").read_bytes() == (out / "runs" / row["key"] / "log.csv").read_bytes()


def test_every_run_of_a_warm_worker_gives_the_same_log_as_alone(small: tuple[Path, Path], build: Path,
                                                                 tmp_path: Path) -> None:
    """A worker keeps its process (imports, the dialect, the parameter table, the judge's shaped
    references) from run to run: every run of the worker that flew most, all but its first flown
    warm, gives the log of the same run in a fresh process."""
    _, out = small
    got = rows(out)
    busiest = max({r["worker"] for r in got}, key=lambda w: sum(r["worker"] == w for r in got))
    flown = [r for r in got if r["worker"] == busiest]
    assert len(flown) >= 2, flown
    for i, row in enumerate(flown):
        _alone(row, build, tmp_path / str(i))
        assert (tmp_path / str(i) / "log.csv").read_bytes() == (out / "runs" / row["key"] / "log.csv").read_bytes(), \
            row["overrides"]


def test_a_run_whose_log_is_not_kept_is_judged_the_same(build: Path, tmp_path: Path) -> None:
    """A campaign that keeps no logs writes none (log.csv, junit.xml): its run's summary is the
    one of the same run with its log, but for the wall times."""
    scenario = paths.SCENARIO_DIR / "paper.toml"
    overrides = (*SHORT, 'scenario.controller="bsc"')
    key = run_key(load(scenario, overrides), build_hash(build))
    summaries = []
    for files in ((), (LOG_FILE, "summary.json")):
        outcome = execute(RunTask(key, scenario_ref(scenario), overrides, str(build), files))
        assert outcome.summary is not None, outcome.reason
        assert set(outcome.files) == set(files)
        summaries.append({k: v for k, v in outcome.summary.items() if not any(w in k for w in CLOCK_KEYS)})
    assert summaries[0] == summaries[1]


def test_resume_skips_every_stored_run(small: tuple[Path, Path], build: Path) -> None:
    path, out = small
    before = {p.name: p.stat().st_mtime_ns for p in (out / "results").iterdir()}
    r = ftc_hil(["campaign", str(path), "--resume"], out, build, timeout_s=300)
    assert r.code == 0, r.stderr
    assert "0 flown now" in r.stdout, r.stdout
    assert {p.name: p.stat().st_mtime_ns for p in (out / "results").iterdir()} == before
    again = ftc_hil(["campaign", str(path)], out, build, timeout_s=120)
    assert again.code == 2 and "--resume" in again.stderr, again.stderr


def _thread_names(pid: int) -> dict[int, str]:
    names = {}
    with contextlib.suppress(OSError):
        for tid in os.listdir(f"/proc/{pid}/task"):
            with contextlib.suppress(OSError), open(f"/proc/{pid}/task/{tid}/comm") as f:
                names[int(tid)] = f.read().strip()
    return names


def _flying(pid: int) -> list[tuple[int, int]]:
    """(worker, autopilot) for each of the campaign's workers flying a run: the embedded
    ftppc_sitl's GCS thread, one per run (px4_module/sitl/sitl_embedded.cpp names it)."""
    return [(w, tid) for w in children(pid) for tid, name in _thread_names(w).items() if name == "ftppc_sitl_gcs"]


def _start(path: Path, out: Path, build: Path, *extra: str) -> subprocess.Popen[str]:
    return subprocess.Popen([str(FTC_HIL), "campaign", str(path), "--out", str(out), "--build", str(build),
                             "--no-progress", *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=paths.REPO_ROOT, start_new_session=True)


def test_a_killed_worker_loses_only_its_run(build: Path, tmp_path: Path) -> None:
    # One worker, two runs. Kill the worker during the first run; the run goes to the back of
    # the queue, the second run flies on a fresh worker, then the first again: kill it again,
    # and it is recorded as not carried out. The second run is unharmed.
    # 30 s runs: the embedded loop flies 5 s in a few tens of milliseconds, which a poll may miss.
    path = campaign_file(tmp_path, "kill", ["pidftppc", "bsc"], [0.5],
                         settings=["scenario.duration_s=30", *SHORT[1:]])
    p = _start(path, tmp_path / "out", build, "--workers", "1")
    killed: list[int] = []
    seen: set[int] = set()
    deadline = time.monotonic() + 300
    try:
        while p.poll() is None and time.monotonic() < deadline:
            for w, autopilot in _flying(p.pid):
                if autopilot in seen:
                    continue
                seen.add(autopilot)              # one autopilot per run: the 1st and 3rd runs die
                if len(seen) in (1, 3):
                    os.kill(w, signal.SIGKILL)
                    killed.append(w)
            time.sleep(0.01)
        out, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
    assert len(killed) == 2, (seen, err)
    assert p.returncode == 3, (out, err)
    got = {r["controller"]: r for r in rows(tmp_path / "out")}
    assert got["pidftppc"]["status"] == "not_run" and got["pidftppc"]["attempts"] == 2
    assert "died (signal 9)" in got["pidftppc"]["reason"], got["pidftppc"]["reason"]
    assert got["bsc"]["status"] == "failed" and got["bsc"]["attempts"] == 1
    assert "not carried out" in (tmp_path / "out" / "report.html").read_text()


def test_ctrl_c_leaves_a_store_that_resume_completes(build: Path, tmp_path: Path) -> None:
    # Paper-length runs: the embedded loop flies a 5 s run in tens of milliseconds, and all four
    # could be stored before the interrupt lands.
    path = campaign_file(tmp_path, "sigint", ["pidftppc"], [0.9, 0.7, 0.5, 0.3], settings=[])
    out = tmp_path / "out"
    p = _start(path, out, build, "--workers", "2")
    deadline = time.monotonic() + 300
    while p.poll() is None and time.monotonic() < deadline and not list((out / "results").glob("*.parquet")):
        time.sleep(0.01)
    workers = children(p.pid)
    os.killpg(p.pid, signal.SIGINT)          # what Ctrl-C sends: the whole foreground process group
    _, err = p.communicate(timeout=60)
    assert p.returncode == 3 and "--resume continues" in err, err
    stored = len(rows(out))
    assert 1 <= stored < 4
    time.sleep(1.0)
    assert not [w for w in workers if alive(w)]
    r = ftc_hil(["campaign", str(path), "--resume"], out, build, timeout_s=300)
    assert r.code == 0, r.stderr
    assert f"{4 - stored} flown now, {stored} from the store" in r.stdout, r.stdout
    assert len(rows(out)) == 4


CHROMIUM_ARGS = ["--no-sandbox", "--headless", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run"]


def test_report_renders_in_a_real_browser(small: tuple[Path, Path], tmp_path: Path) -> None:
    """Debian's chromium (make deps installs it) opens report.html: every figure decodes, every link resolves."""
    import shutil

    from playwright.sync_api import Error, sync_playwright

    chromium = shutil.which("chromium") or "/usr/bin/chromium"
    assert Path(chromium).is_file(), "chromium missing: `make deps` installs it"
    report = small[1] / "report.html"
    with sync_playwright() as pw:
        context = pw.chromium.launch_persistent_context(str(tmp_path / "profile"), executable_path=chromium,
                                                        headless=True, args=CHROMIUM_ARGS)
        try:
            page = context.new_page()
            page.goto(report.as_uri(), wait_until="load")
            images = page.eval_on_selector_all("img", "els => els.map(e => [e.alt, e.complete, e.naturalWidth])")
            assert len(images) >= 5, images   # verdicts, envelope, spread, the worst run's three figures
            assert all(complete and width > 0 for _, complete, width in images), images
            links = page.eval_on_selector_all("a", "els => els.map(e => [e.getAttribute('href'), e.href])")
            assert links
            for href, url in links:
                if href.startswith("#"):
                    assert page.locator(f"[id='{href[1:]}']").count() == 1, href
                    continue
                probe = context.new_page()
                try:
                    probe.goto(url)           # a missing file raises net::ERR_FILE_NOT_FOUND
                except Error as err:
                    pytest.fail(f"{href}: {err}")
                finally:
                    probe.close()
        finally:
            context.close()
