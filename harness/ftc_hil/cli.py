"""`ftc-hil`: run a scenario in lockstep against the autopilot, or compare controllers.

Exit status (docs/architecture.md): 0 every criterion held; 1 a criterion failed; 2 bad input
(one line naming the file and the key, nothing run or written); 3 the run could not be
carried out (the autopilot did not connect, died, or the link was lost).
`compare` exits 0 when every run was carried out and judged: which controller passed is its
result (the table), not an error.
"""
from __future__ import annotations

import argparse
import os
import signal
import sys
from pathlib import Path
from types import FrameType
from typing import Any, NoReturn

os.environ.setdefault("MAVLINK20", "1")

from ftc_hil import cli_checks, paths
from ftc_hil.cli_checks import OptionError, controller_names
from ftc_hil.exit_status import EXIT_BAD_INPUT, EXIT_FAILED, EXIT_NOT_RUN, EXIT_PASSED  # noqa: F401
from ftc_hil.link.sim_link import BAUD_RATES
from ftc_hil.run.lockstep import RunNotPossible
from ftc_hil.run.out_dir import OutDirError, StagedOutDir
from ftc_hil.run.out_dir import check as check_out_dir
from ftc_hil.scenario.spec import AXES, CONTROLLERS, Scenario, ScenarioError, clip, load

# Each command loads its own machinery inside it (the runner with JSBSim and MAVSDK, the reports
# with matplotlib, the campaign): `--help` and bad options answer without loading them.

AUTOPILOTS = ("ftppc_sitl", "px4")


def _px4_build_default() -> Path | None:
    value = os.environ.get("FTPPC_PX4_BUILD")
    return Path(value) if value else None


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line and exit 2 (bad input)."""

    def error(self, message: str) -> NoReturn:
        print(f"ftc-hil: error: {_one_line(message)}", file=sys.stderr)
        raise SystemExit(EXIT_BAD_INPUT)


def _one_line(text: str) -> str:
    """An error for stderr: one line, of a length a person reads (a huge value is cut)."""
    return clip(" ".join(text.splitlines()), 400)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("scenario", type=Path, help="scenario file (TOML), see scenarios/README.md")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="override a scenario key, e.g. scenario.duration_s=10, params.FTC_K1=15, fault[0].time_s=20")
    p.add_argument("--build", type=Path, default=paths.CPP_BUILD_DIR, help="C++ build dir holding ftppc_sitl")
    p.add_argument("--autopilot", choices=AUTOPILOTS, default=AUTOPILOTS[0],
                   help="ftppc_sitl (the host build, default) or px4: PX4 SITL from --px4-build, or with "
                        "--serial a Pixhawk in HITL (SYS_HITL 1) with --gcs-url; the harness sets parameters, "
                        "holds the plant, selects OFFBOARD, arms, releases, injects faults (px4_module/README.md)")
    p.add_argument("--px4-build", type=Path, default=_px4_build_default(), metavar="DIR",
                   help="PX4 SITL build dir holding bin/px4 with ftppc_control (default: $FTPPC_PX4_BUILD)")
    p.add_argument("--embedded", action="store_true",
                   help="ftppc_sitl inside the harness's process (its library from --build): the same "
                        "MAVLink frames and GCS link, no context switch per step")
    p.add_argument("--no-spawn", action="store_true",
                   help="do not start ftppc_sitl: wait for an autopilot (e.g. PX4 SITL) to connect")
    p.add_argument("--sim-port", type=int, default=None,
                   help="TCP port of the simulator link (default: a Unix socket to the spawned autopilot; "
                        "4560 with --no-spawn)")
    p.add_argument("--gcs-port", type=int, default=None,
                   help="UDP port the harness listens on as GCS (default: free port; 14540 with --no-spawn)")
    p.add_argument("--serial", default=None, metavar="DEVICE",
                   help="HITL: simulator link on this serial port (the board's USB); with --autopilot px4 the "
                        "board is flown as PX4 SITL is (tested against a scripted fake PX4 over a pty only), "
                        "else with --no-spawn")
    p.add_argument("--baud", type=int, default=921600, choices=BAUD_RATES, help="serial baud rate")
    p.add_argument("--gcs-url", default=None, metavar="URL",
                   help="ground-station connection for params and faults instead of udpin on --gcs-port "
                        "(HITL: e.g. serial:///dev/ttyUSB1:57600 for a telemetry radio, udpin://0.0.0.0:14550 "
                        "behind a MAVLink router; --autopilot px4 --serial needs it)")
    p.add_argument("--connect-timeout-s", type=float, default=10.0)
    p.add_argument("--step-timeout-s", type=float, default=2.0)
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--no-figures", action="store_true")


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="ftc-hil", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    run = sub.add_parser("run", help="run one scenario")
    _common(run)
    run.add_argument("--controller", choices=CONTROLLERS, default=None)
    run.add_argument("--out", type=Path, default=None, help="output dir (default out/<scenario>/<controller>)")
    cmp_ = sub.add_parser("compare", help="run one scenario with several controllers and compare")
    _common(cmp_)
    cmp_.add_argument("--controllers", required=True, help="comma-separated, e.g. pidftppc,bsc,bsc_soft,cascade")
    cmp_.add_argument("--out", type=Path, default=None, help="output dir (default out/<scenario>/compare)")
    mat = sub.add_parser("matrix", help="compare on several scenarios; one verdict table (matrix.md)")
    _common(mat)
    mat.add_argument("more_scenarios", type=Path, nargs="*", help="further scenario files")
    mat.add_argument("--controllers", required=True, help="comma-separated, e.g. pidftppc,bsc,bsc_soft,cascade")
    mat.add_argument("--out", type=Path, default=Path("out") / "matrix", help="output dir (default out/matrix)")
    camp = sub.add_parser("campaign", help="many runs from a campaign file into one store and report.html "
                                           "(see scenarios/campaigns/README.md)")
    camp.add_argument("campaign", type=Path, help="campaign file (TOML)")
    where = camp.add_mutually_exclusive_group()
    where.add_argument("--workers", type=_positive_int, default=None,
                       help="local worker processes (default: one per core)")
    where.add_argument("--scheduler", default=None, metavar="tcp://HOST:8786",
                       help="run on a Dask cluster through this scheduler")
    camp.add_argument("--out", type=Path, default=None, help="output dir (default out/campaigns/<name>)")
    camp.add_argument("--resume", action="store_true", help="continue the store in --out, skipping finished runs")
    camp.add_argument("--build", type=Path, default=None,
                      help="C++ build dir holding ftppc_sitl (default build/cpp; with --scheduler each worker's own)")
    camp.add_argument("--no-progress", action="store_true")
    return parser


def _positive_int(text: str) -> int:
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"expected at least 1, got {n}")
    return n


def _load(args: argparse.Namespace, controller: str | None, path: Path | None = None) -> Scenario:
    """path (default: the scenario argument) with the --set overrides, then the controller's."""
    overrides = list(args.overrides)
    if controller is not None:
        overrides.append(f'scenario.controller="{controller}"')
    return load(path or args.scenario, tuple(overrides))


def _options(args: argparse.Namespace, out_dir: Path, progress: bool) -> object:
    from ftc_hil.run.runner import RunOptions

    spawn = not args.no_spawn
    return RunOptions(out_dir=out_dir, build_dir=args.build, spawn=spawn,
                      sim_port=args.sim_port if args.sim_port is not None else (0 if spawn else 4560),
                      gcs_port=args.gcs_port if args.gcs_port is not None else (0 if spawn else 14540),
                      serial_device=args.serial, serial_baud=args.baud, gcs_url=args.gcs_url,
                      connect_timeout_s=args.connect_timeout_s, step_timeout_s=args.step_timeout_s,
                      progress=progress and not args.no_progress, write_figures=not args.no_figures,
                      autopilot=args.autopilot, px4_build=args.px4_build, embedded=args.embedded)


def _preflight(args: argparse.Namespace, scenarios: list[Scenario]) -> None:
    """What needs the scenarios and the options together, before anything starts."""
    if not args.no_spawn:
        cli_checks.check_parameter_ranges(scenarios, args.build)


def _print_result(summary: dict[str, Any]) -> None:
    """One line on stdout: verdict, worst bound ratio per axis, failed criteria, speed."""
    from ftc_hil.report.compare import fmt_value as _fmt

    ratios = ", ".join(f"{a} {_fmt(summary[a]['max_bound_ratio'])}" for a in AXES)
    failed = [c["name"] for c in summary["criteria"] if not c["passed"]]
    verdict = "PASSED" if summary["passed"] else "FAILED"
    held = "failed: " + ", ".join(failed) if failed else "all criteria held"
    print(f"{summary['scenario']} {summary['controller']}: {verdict} (max bound ratio {ratios}; {held}; "
          f"{_fmt(summary['real_time_factor'])}x real time)", flush=True)


def _cmd_run(args: argparse.Namespace) -> int:
    from ftc_hil.run.runner import run

    scenario = _load(args, args.controller)
    out_dir = check_out_dir(args.out or (Path("out") / scenario.run.name / scenario.run.controller))
    _preflight(args, [scenario])
    with StagedOutDir(out_dir) as staged:
        result = run(scenario, _options(args, staged.path, True))  # type: ignore[arg-type]
        staged.commit()
    _print_result(result.summary)
    return result.exit_code


def _compare_runs(args: argparse.Namespace, scenarios: list[Scenario], out_dir: Path) -> list[dict[str, Any]]:
    """Each controller's run into out_dir/<controller>/, then the overlaid figures and tables."""
    from ftc_hil.report import compare
    from ftc_hil.run.runner import run

    summaries, runs = [], []
    for sc in scenarios:
        result = run(sc, _options(args, out_dir / sc.run.controller, True))  # type: ignore[arg-type]
        _print_result(result.summary)
        summaries.append(result.summary)
        runs.append((sc.run.controller, result.columns))
    compare.write(out_dir, scenarios[0], summaries, runs, not args.no_figures)
    return summaries


def _cmd_compare(args: argparse.Namespace) -> int:
    from ftc_hil.report import compare

    names = controller_names(args.controllers)
    scenarios = [_load(args, c) for c in names]   # every one validated before anything runs
    out_dir = check_out_dir(args.out or (Path("out") / scenarios[0].run.name / "compare"))
    _preflight(args, scenarios)
    with StagedOutDir(out_dir) as staged:
        _compare_runs(args, scenarios, staged.path)
        staged.commit()
    print(f"comparison: {out_dir / compare.TABLE_NAME}", flush=True)
    return EXIT_PASSED


# logging's fork hooks (os.register_at_fork), across Python versions: Python drops any exception
# raised while one runs, which happens when a signal arrives as a subprocess starts.
_LOGGING_FORK_HOOKS = frozenset({"_acquireLock", "_releaseLock", "_prepareFork", "_afterFork"})
_RETRY_S = 0.05


def _terminate(signum: int, frame: FrameType | None) -> None:
    """Turn SIGTERM into an exception so every `finally` runs and the autopilot is stopped; inside
    a fork hook, where the exception would be lost, ask again a moment later (SIGALRM)."""
    in_fork_hook = (frame is not None and frame.f_globals.get("__name__") == "logging"
                    and frame.f_code.co_name in _LOGGING_FORK_HOOKS)
    if in_fork_hook:
        signal.setitimer(signal.ITIMER_REAL, _RETRY_S)
        return
    raise KeyboardInterrupt


def _cmd_matrix(args: argparse.Namespace) -> int:
    from ftc_hil.report import compare

    names = controller_names(args.controllers)
    files = [args.scenario, *args.more_scenarios]
    plans = [[_load(args, c, f) for c in names] for f in files]
    cli_checks.distinct_names(p[0] for p in plans)
    out_dir = check_out_dir(args.out)
    _preflight(args, [sc for p in plans for sc in p])
    results = []
    with StagedOutDir(out_dir) as staged:
        for scenarios in plans:                 # every file validated above, before anything runs
            summaries = _compare_runs(args, scenarios, staged.path / scenarios[0].run.name)
            results.append((scenarios[0].run.name, compare.metrics_rows(summaries)))
        compare.write_matrix(staged.path, results, names)
        staged.commit()
    print(f"matrix: {args.out / 'matrix.md'}", flush=True)
    return EXIT_PASSED


def _cmd_campaign(args: argparse.Namespace) -> int:
    from ftc_hil.campaign.driver import CampaignOptions, run_campaign

    if args.scheduler is not None and not args.scheduler.startswith(("tcp://", "tls://", "inproc://", "ucx://")):
        raise ScenarioError("--scheduler", args.scheduler, "expected an address like tcp://HOST:8786")
    return run_campaign(CampaignOptions(campaign=args.campaign, out_dir=args.out, workers=args.workers,
                                        scheduler=args.scheduler, resume=args.resume, build_dir=args.build,
                                        progress=not args.no_progress))


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    signal.signal(signal.SIGTERM, _terminate)
    signal.signal(signal.SIGALRM, _terminate)
    try:
        try:
            if args.command != "campaign":      # the run options; a campaign has its own (driver)
                cli_checks.check_options(args)
            commands = {"run": _cmd_run, "compare": _cmd_compare, "matrix": _cmd_matrix, "campaign": _cmd_campaign}
            return commands[args.command](args)
        except RunNotPossible as err:
            print(f"ftc-hil: run not possible: {err}", file=sys.stderr)
            return EXIT_NOT_RUN
    except (ScenarioError, OptionError, OutDirError) as err:
        print(f"ftc-hil: error: {_one_line(str(err))}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("ftc-hil: interrupted", file=sys.stderr)
        return EXIT_NOT_RUN
    except OSError as err:  # e.g. the output directory cannot be written
        print(f"ftc-hil: run not possible: {err.filename or ''}: {err.strerror or err}", file=sys.stderr)
        return EXIT_NOT_RUN


if __name__ == "__main__":
    sys.exit(main())
