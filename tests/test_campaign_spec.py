"""Campaign files: bad input is one line naming file and key (exit 2, nothing written); axes,
samples and envelope rays expand as scenarios/campaigns/README.md says."""
from __future__ import annotations

import math
from pathlib import Path

import pytest
from test_hil_support import build_dir, ftc_hil

from ftc_hil import cli, paths
from ftc_hil.campaign import axes, envelope, spec
from ftc_hil.campaign.spec import Dim, Sample

GOOD = f"""
[campaign]
name = "t"
description = "test"
scenario = "{paths.SCENARIO_DIR / 'paper.toml'}"
controllers = ["pidftppc", "bsc"]
set = ["scenario.duration_s=5", "fault[0].time_s=1", "fault[1].time_s=2", "fault[2].time_s=3"]

[[axis]]
key = "fault[0].effectiveness"
values = [0.5, 0.3]
"""


def _write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "c.toml"
    p.write_text(text)
    return p


@pytest.mark.parametrize("name, text, key", [
    ("unknown top-level key", GOOD + "\n[extra]\n", "(top).extra"),
    ("unknown campaign key", GOOD.replace('name = "t"', 'name = "t"\nworkers = 2'), "campaign.workers"),
    ("missing controllers", GOOD.replace('controllers = ["pidftppc", "bsc"]\n', ""), "campaign.controllers"),
    ("unknown controller", GOOD.replace('"bsc"]', '"lqr"]'), "campaign.controllers[1]"),
    ("no such scenario", GOOD.replace("paper.toml", "nope.toml"), "campaign.scenario"),
    ("axis without values", GOOD.replace("values = [0.5, 0.3]", ""), "axis[0]"),
    ("range step zero", GOOD.replace("values = [0.5, 0.3]", "range = [0.1, 0.5, 0.0]"), "axis[0].range[2]"),
    ("axis value the scenario refuses", GOOD.replace("[0.5, 0.3]", "[0.5, 1.5]"), "fault[0].effectiveness"),
    ("axis key the scenario lacks", GOOD.replace('"fault[0].effectiveness"', '"fault[7].effectiveness"'),
     "fault[7].effectiveness"),
    ("parameter outside the autopilot's range", GOOD + '\n[[axis]]\nkey = "params.FTC_K1"\nvalues = [1000.0]\n',
     "params.FTC_K1"),
    ("sample without dims", GOOD + '\n[sample]\nmethod = "random"\nn = 3\ndim = []\n', "sample.dim"),
    ("sample method", GOOD + '\n[sample]\nmethod = "sobol"\nn = 3\n[[sample.dim]]\nkey = "a"\nuniform = [0, 1]\n',
     "sample.method"),
    ("factor of a key without a number",
     GOOD + '\n[sample]\nmethod = "random"\nn = 2\n[[sample.dim]]\nkey = "initial.nothing"\nfactor = [0.8, 1.2]\n',
     "sample.dim (initial.nothing)"),
    ("envelope time outside the run", GOOD + "\n[[envelope]]\ntime_s = 9.0\n", "fault[0].time_s"),
    ("envelope bias too large", GOOD + "\n[[envelope]]\ntime_s = 1.0\nmax_bias_deg = 40.0\n",
     "envelope[0].max_bias_deg"),
])
def test_bad_campaign_exits_2_with_one_line_and_writes_nothing(cpp_build_dir: Path, tmp_path: Path,
                                                               capsys: pytest.CaptureFixture[str], name: str,
                                                               text: str, key: str) -> None:
    # In-process (cli.main): the same code path as the command, without a Python start-up per case.
    path = _write(tmp_path, text)
    out = tmp_path / "out"
    code = cli.main(["campaign", str(path), "--out", str(out), "--build", str(build_dir(cpp_build_dir)),
                     "--no-progress"])
    lines = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert code == 2, (name, lines)
    assert len(lines) == 1, lines
    assert str(path) in lines[0] and key in lines[0], lines[0]
    assert not out.exists()


def test_bad_campaign_from_the_command(cpp_build_dir: Path, tmp_path: Path) -> None:
    path = _write(tmp_path, GOOD.replace("[0.5, 0.3]", "[0.5, 1.5]"))
    r = ftc_hil(["campaign", str(path)], tmp_path / "out", build_dir(cpp_build_dir), timeout_s=90)
    assert r.code == 2 and len(r.stderr.strip().splitlines()) == 1 and str(path) in r.stderr, r.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("extra", [["--workers", "0"], ["--scheduler", "127.0.0.1:8786"],
                                   ["--workers", "2", "--scheduler", "tcp://x:1"]])
def test_workers_and_scheduler_are_checked_on_the_command_line(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                               extra: list[str]) -> None:
    path = _write(tmp_path, GOOD)
    with pytest.raises(SystemExit) as stop:
        code = cli.main(["campaign", str(path), "--out", str(tmp_path / "o"), *extra])
        raise SystemExit(code)
    assert stop.value.code == 2 and len(capsys.readouterr().err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_axes_multiply_and_keys_move_together(tmp_path: Path) -> None:
    c = spec.load(_write(tmp_path, GOOD + '\n[[axis]]\nkeys = ["fault[1].time_s", "fault[2].time_s"]\n'
                                          'range = [2.0, 3.0, 0.5]\n'))
    pts = axes.grid_points(c)
    assert len(pts) == 2 * 3
    assert pts[1] == (("fault[0].effectiveness", 0.5), ("fault[1].time_s", 2.5), ("fault[2].time_s", 2.5))
    assert axes.set_lines(pts[1]) == ("fault[0].effectiveness=0.5", "fault[1].time_s=2.5", "fault[2].time_s=2.5")


def test_toml_values_read_back_as_written() -> None:
    import tomllib
    v = [{"time_s": 1.0, "surface": "aileron", "type": "wrong", "effectiveness": 0.25, "bias_deg": -2.0}]
    assert tomllib.loads(f"v = {axes.toml_value(v)}")["v"] == v
    quoted = 'a "b"'
    assert tomllib.loads("v = " + axes.toml_value(quoted))["v"] == quoted


def test_latin_hypercube_puts_one_run_in_each_stratum_and_repeats() -> None:
    dims = (Dim(("a",), "uniform", (0.0, 10.0)), Dim(("b",), "signed_uniform", (1.0, 3.0)),
            Dim(("c",), "integer", (0, 4)), Dim(("d",), "factor", (0.8, 1.2)))
    s = Sample("latin_hypercube", 10, 7, dims)
    u = axes.unit_draws(s)
    for j in range(len(dims)):
        assert sorted((u[:, j] * 10).astype(int).tolist()) == list(range(10))
    pts = axes.sample_points(s, lambda key: 2.0)
    assert pts == axes.sample_points(s, lambda key: 2.0)
    for p in pts:
        v = dict(p)
        assert 0.0 <= v["a"] <= 10.0 and 1.0 <= abs(v["b"]) <= 3.0 and v["c"] in range(5)
        assert 1.6 <= v["d"] <= 2.4
    assert {math.copysign(1, dict(p)["b"]) for p in pts} == {-1.0, 1.0}
    assert axes.sample_points(Sample("random", 10, 8, dims), lambda key: 2.0) != pts


def _search(rays: int = 5, iterations: int = 4) -> list[envelope.RaySearch]:
    e = spec.Envelope(("elevator",), ("wrong",), 1.0, rays, 1.0, 10.0, -1, iterations)
    return [envelope.RaySearch(envelope.SearchId(0, "elevator", "wrong", "pidftppc", r), e) for r in range(rays)]


def test_rays_cover_the_rectangle_and_end_on_its_edge() -> None:
    rs = _search()
    assert rs[0].fault(1.0)[1:] == (0.0, 0.0)            # loss alone: effectiveness 0, no bias
    assert rs[-1].fault(1.0)[1:] == (1.0, -10.0)         # bias alone, its sign from bias_sign
    assert rs[2].fault(1.0)[1:] == (0.0, -10.0)          # the diagonal ends in the corner
    assert rs[2].fault(0.5)[1:] == (0.5, -5.0)
    assert all(r.fault(0.0)[1:] == (1.0, 0.0) for r in rs)


def test_bisection_finds_both_boundaries_of_a_known_region() -> None:
    # A made-up region of the unit square, to check the search itself: holds below 0.6 along
    # every ray, survives below 0.8.
    rs = _search(iterations=5)
    runs = 0
    while any(r.wanted() for r in rs):
        for r in rs:
            for s in r.wanted():
                r.record(s, s < 0.6, s < 0.8)
                runs += 1
    for r in rs:
        assert r.hold.value < 0.6 <= r.hold.value + 2 ** -5 + 1e-12
        assert r.survive.value < 0.8 <= r.survive.value + 2 ** -5 + 1e-12
        assert r.non_monotone(False) == 0 and r.non_monotone(True) == 0
    assert runs <= len(rs) * (2 + 2 * 5)
    assert 0.33 < envelope.area_share(rs, False) < 0.6 ** 2    # the fan of 5 rays inside the 0.6 square



@pytest.mark.parametrize(("block", "table", "figure"), [
    ("envelope", "envelope_paper.md", "envelope_paper.png"),
    ("monte_carlo", "monte_carlo_paper_verdicts.md", "monte_carlo_paper_spread.png"),
])
def test_readme_campaign_tables_are_the_ones_make_campaigns_made(block: str, table: str, figure: str) -> None:
    from ftc_hil.campaign import readme

    made = paths.REPO_ROOT / "docs" / "campaigns" / table
    assert (paths.REPO_ROOT / "docs" / "campaigns" / figure).is_file()
    assert readme.block((paths.REPO_ROOT / "README.md").read_text(), block) == made.read_text()


@pytest.mark.parametrize("name", ["envelope_paper", "monte_carlo_paper"])
def test_shipped_campaigns_plan_every_run(cpp_build_dir: Path, name: str) -> None:
    """Every run of a shipped campaign resolves to a valid scenario inside the autopilot's table."""
    from ftc_hil.campaign import envelope as env
    from ftc_hil.campaign.driver import _param_table
    from ftc_hil.campaign.plan import Planner

    c = spec.load(paths.SCENARIO_DIR / "campaigns" / f"{name}.toml")
    params = _param_table(build_dir(cpp_build_dir))
    assert params is not None
    planner = Planner(c, "test-build", params, None)
    grid = planner.grid()
    searches = env.searches(c)
    planner.check_envelopes(searches)
    assert len(grid) + len(searches) > 0
    assert len({r.label.key for r in grid}) == len(grid)      # every grid run is its own
    if name == "monte_carlo_paper":
        assert len(grid) == 100 * 3
        mismatch = [k for k in grid[0].label.values if k.startswith("params.FTC_AF_")]
        assert mismatch and all(0.8 <= r.label.values[k] / params[k.split(".")[1]]["default"] <= 1.2
                                for r in grid for k in mismatch if params[k.split(".")[1]]["default"])
