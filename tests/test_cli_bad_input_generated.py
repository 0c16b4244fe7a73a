"""Generated bad input: every scenario key and every option, each with a wrong type, a non-finite,
an out-of-range and a huge value. Every case exits 2 with one line on stderr and writes nothing.

The cases come from the scenario schema (ftc_hil.scenario.SCHEMA) and from the CLI's own
argparse parser, so a new key or option is covered without editing this file (an option whose
values cannot be derived must be given cases in OPTION_CASES, which the last test enforces).
The checks run before any process starts, so each case is one in-process call of cli.main.
"""
from __future__ import annotations

import argparse
import os
import signal
import subprocess
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest
from test_hil_support import FTC_HIL, build_dir

from ftc_hil import cli, paths
from ftc_hil.autopilot.process import parameter_ranges
from ftc_hil.scenario.spec import (
    PARAMS,
    SCHEMA,
    Flag,
    Integer,
    Key,
    NameList,
    Number,
    RunTime,
    Section,
    Text,
    Triple,
    load,
)

PAPER = (paths.SCENARIO_DIR / "paper.toml").read_text()
# paper.toml plus one reference point, so that [[reference]] keys have an entry to set.
BASE = PAPER + '\n[[reference]]\ntime_s = 5.0\nmu_deg = 10.0\nramp_s = 1.0\n'
HUGE_INT = "1" + "0" * 400
HUGE_TEXT = '"' + "x" * 100_000 + '"'


@dataclass(frozen=True)
class Case:
    what: str           # wrong type, non-finite, out of range, huge
    value: str          # TOML text for --set, or the option's argument


def _number_cases(kind: Number) -> list[Case]:
    below = kind.lo if kind.lo_open else kind.lo - 1.0
    return [Case("wrong type", '"x"'), Case("wrong type", "true"), Case("non-finite", "nan"),
            Case("non-finite", "-inf"), Case("out of range", repr(below)), Case("out of range", repr(kind.hi + 1.0)),
            Case("huge", HUGE_INT), Case("huge", "1e308")]


def _value_cases(kind: object) -> list[Case]:
    """Bad TOML values for one key of the schema, by its kind."""
    if isinstance(kind, Number):
        return _number_cases(kind)
    if isinstance(kind, RunTime):
        return [Case("wrong type", '"x"'), Case("non-finite", "nan"), Case("out of range", "-1.0"),
                Case("out of range", "60.0"), Case("out of range", "59.999"), Case("huge", HUGE_INT)]
    if isinstance(kind, Integer):
        return [Case("wrong type", "1.5"), Case("wrong type", '"1"'), Case("non-finite", "nan"),
                Case("out of range", str(kind.lo - 1)), Case("out of range", str(kind.hi + 1)),
                Case("huge", HUGE_INT)]
    if isinstance(kind, Text):
        out_of_range = ['"not-a-choice"'] if kind.choices else ['""', '"a\\u0000b"', '"two\\nlines"']
        if kind.path_safe:
            out_of_range += ['"../x"', '"a/b"', '".."', '".hidden"']
        return [Case("wrong type", "1"), Case("wrong type", "[]"), Case("non-finite", "nan"),
                *(Case("out of range", v) for v in out_of_range), Case("huge", HUGE_TEXT)]
    if isinstance(kind, Flag):
        return [Case("wrong type", '"yes"'), Case("wrong type", "1"), Case("non-finite", "nan"),
                Case("out of range", "2"), Case("huge", HUGE_INT)]
    if isinstance(kind, Triple):
        ok = repr(kind.item.hi)
        return [Case("wrong type", '"x"'), Case("wrong type", f"[{ok}, {ok}]"),
                Case("non-finite", f"[nan, {ok}, {ok}]"), Case("out of range", f"[{ok}, {kind.item.hi + 1.0!r}, {ok}]"),
                Case("huge", f"[{ok}, {ok}, {HUGE_INT}]")]
    assert isinstance(kind, NameList), kind
    name = kind.choices[0]
    return [Case("wrong type", f'"{name}"'), Case("non-finite", "[nan]"), Case("out of range", '["nope"]'),
            Case("out of range", f'["{name}", "{name}"]'), Case("huge", "[" + ", ".join([f'"{name}"'] * 5000) + "]")]


def _key_path(section: Section, key: Key) -> str:
    return f"{section.name}[0].{key.name}" if section.array else f"{section.name}.{key.name}"


def _scenario_cases() -> Iterator[object]:
    for section in SCHEMA:
        for key in section.keys:
            for case in _value_cases(key.kind):
                yield pytest.param(_key_path(section, key), case, id=f"{_key_path(section, key)}-{case.what}-"
                                                                     f"{case.value[:12]}")


def _param_cases() -> Iterator[object]:
    for name, _ in load(paths.SCENARIO_DIR / "paper.toml").params:
        for case in (Case("wrong type", '"x"'), Case("non-finite", "nan"), Case("out of range", "OUT_OF_RANGE"),
                     Case("huge", HUGE_INT)):
            yield pytest.param(f"{PARAMS}.{name}", case, id=f"{PARAMS}.{name}-{case.what}")


@pytest.fixture
def sigterm_restored() -> Iterator[None]:
    """cli.main installs its SIGTERM handler; give pytest its own back."""
    before = signal.getsignal(signal.SIGTERM)
    yield
    signal.signal(signal.SIGTERM, before)


def _run_main(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, list[str]]:
    try:
        code = cli.main(argv)
    except SystemExit as stop:      # argparse's usage errors
        code = int(stop.code or 0)
    captured = capsys.readouterr()
    return code, [line for line in captured.err.splitlines() if line.strip()]


def _assert_refused(tmp_path: Path, argv: list[str], needle: str, capsys: pytest.CaptureFixture[str]) -> None:
    before = sorted(p.name for p in tmp_path.iterdir())
    code, lines = _run_main(argv, capsys)
    assert code == 2, (argv[:6], lines[:3])
    assert len(lines) == 1 and needle in lines[0] and len(lines[0]) < 600, lines[:3]
    assert sorted(p.name for p in tmp_path.iterdir()) == before      # nothing written, not even a lock


def _base(tmp_path: Path) -> Path:
    path = tmp_path / "base.toml"
    path.write_text(BASE)
    return path


@pytest.mark.parametrize("key, case", list(_scenario_cases()))
def test_every_scenario_key_refuses_bad_values(cpp_build_dir: Path, tmp_path: Path, key: str, case: Case,
                                               capsys: pytest.CaptureFixture[str], sigterm_restored: None) -> None:
    base = _base(tmp_path)
    argv = ["run", str(base), "--set", f"{key}={case.value}", "--out", str(tmp_path / "out"),
            "--build", str(build_dir(cpp_build_dir)), "--no-progress"]
    _assert_refused(tmp_path, argv, key, capsys)


@pytest.mark.parametrize("key, case", list(_param_cases()))
def test_every_parameter_refuses_bad_values(cpp_build_dir: Path, tmp_path: Path, key: str, case: Case,
                                            capsys: pytest.CaptureFixture[str], sigterm_restored: None) -> None:
    build = build_dir(cpp_build_dir)
    value = case.value
    if value == "OUT_OF_RANGE":      # outside the autopilot's own table (the loader has no range for it)
        value = repr(parameter_ranges(build / "ftppc_sitl")[key.split(".")[1]][1] + 1.0)
    argv = ["run", str(_base(tmp_path)), "--set", f"{key}={value}", "--out", str(tmp_path / "out"),
            "--build", str(build), "--no-progress"]
    _assert_refused(tmp_path, argv, key, capsys)


# ---------------------------------------------------------------- options, from the parser itself

def _read_only_dir() -> str:
    return "/sys/kernel" if os.geteuid() == 0 else "/proc/1"


# Options whose bad values are not derived from a type: (value, text the error line names).
OPTION_CASES: dict[str, list[tuple[str, str]]] = {
    "--out": [("{file}/out", "--out"), ("{tmp}/" + "o" * 300, "--out"), ("{read_only}/out", "--out"),
              ("/", "--out"), ("{tmp}/busy", "--out")],
    "--build": [("{tmp}/no-build", "--build"), ("{file}", "--build")],
    "--workers": [("0", "--workers"), ("x", "--workers"), ("-1", "--workers"), (HUGE_INT + "x", "--workers")],
    "--scheduler": [("127.0.0.1:8786", "--scheduler"), ("nan", "--scheduler")],
    "--px4-build": [("{tmp}/no-build", "--px4-build"), ("{file}", "--px4-build")],
    "--serial": [("{tmp}/no-device", "--serial"), ("{file}", "--serial"), ("nan", "--serial")],
    "--gcs-url": [("bogus://x", "--gcs-url"), ("udpin://127.0.0.1:70000", "--gcs-url"), ("nan", "--gcs-url"),
                  ("udpin://:14540", "--gcs-url"), ("udpin://h:" + "9" * 400, "--gcs-url"),
                  ("serial://", "--gcs-url"), ("x" * 100_000, "--gcs-url"), ("udpin://256.1.1.1:14540", "--gcs-url"),
                  ("udpin://localhost:14540", "--gcs-url"), ("serial:///dev/no-such-tty:57600", "--gcs-url"),
                  ("serial://{file}:57600", "--gcs-url")],
    "--set": [("novalue", "--set"), ("fault[x].time_s=1", "--set"), ("fault[99999].time_s=1", "--set"),
              ("scenario.duration_s=" + HUGE_INT, "scenario.duration_s"), ("x" * 100_000 + "=1", "unknown key")],
    "--controllers": [("nope", "--controllers"), ("", "--controllers"), ("nan", "--controllers"),
                      ("pidftppc,pidftppc", "--controllers"), (",".join(["bsc"] * 10_000), "--controllers")],
}
_FLAG_ACTIONS = (argparse._StoreTrueAction, argparse._StoreFalseAction, argparse._HelpAction)


def _subcommands() -> dict[str, argparse.ArgumentParser]:
    parser = cli._parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(sub.choices)


def _typed_cases(action: argparse.Action) -> list[tuple[str, str]]:
    """Bad values derived from an option's type or choices."""
    name = action.option_strings[0]
    if action.choices is not None:
        return [("not-a-choice", name), ("nan", name), ("-1", name), ("9" * 400, name)]
    if action.type is int:
        return [("x", name), ("1.5", name), ("nan", name), ("-1", name), ("70000", name),
                (HUGE_INT, name)]
    if action.type is float:
        return [("x", name), ("nan", name), ("inf", name), ("-1", name), ("0", name), ("1e300", name),
                (HUGE_INT, name)]
    return []


def _option_cases() -> Iterator[object]:
    for command, parser in _subcommands().items():
        for action in parser._actions:
            if not action.option_strings or isinstance(action, _FLAG_ACTIONS):
                continue
            name = action.option_strings[0]
            for value, needle in _typed_cases(action) or OPTION_CASES.get(name, []):
                yield pytest.param(command, name, value, needle, id=f"{command}-{name}-{value[:16]}")


def _campaign_file(scenario: Path) -> Path:
    path = scenario.with_name("campaign.toml")
    path.write_text(f'[campaign]\nname = "c"\ndescription = "d"\nscenario = "{scenario.name}"\n'
                    'controllers = ["pidftppc"]\n')
    return path


def _argv(command: str, scenario: Path, tmp_path: Path, build: Path, option: str, value: str) -> list[str]:
    argv = [command, str(scenario if command != "campaign" else _campaign_file(scenario))]
    if command not in ("run", "campaign"):
        argv += ["--controllers", "pidftppc,bsc"] if option != "--controllers" else []
    argv += [option, value]
    if option != "--out":
        argv += ["--out", str(tmp_path / "out")]
    if option != "--build":
        argv += ["--build", str(build)]
    if option == "--serial":
        argv += ["--no-spawn"]
    if option == "--px4-build":
        argv += ["--autopilot", "px4"]
    return [*argv, "--no-progress"]


@pytest.mark.parametrize("command, option, value, needle", list(_option_cases()))
def test_every_option_refuses_bad_values(cpp_build_dir: Path, tmp_path: Path, command: str, option: str, value: str,
                                         needle: str, capsys: pytest.CaptureFixture[str],
                                         sigterm_restored: None) -> None:
    scenario = _base(tmp_path)
    (tmp_path / "file").write_text("not a directory")
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "notes.txt").write_text("not an ftc-hil output")
    value = value.format(tmp=tmp_path, file=tmp_path / "file", read_only=_read_only_dir())
    argv = _argv(command, scenario, tmp_path, build_dir(cpp_build_dir), option, value)
    _assert_refused(tmp_path, argv, needle, capsys)


def test_every_option_with_a_value_has_cases() -> None:
    """A new option gets bad-input cases: from its type or choices, or listed in OPTION_CASES."""
    missing = []
    for command, parser in _subcommands().items():
        for action in parser._actions:
            if (action.option_strings and not isinstance(action, _FLAG_ACTIONS)
                    and not _typed_cases(action) and action.option_strings[0] not in OPTION_CASES):
                missing.append(f"{command} {action.option_strings[0]}")
    assert not missing, missing


def test_every_schema_kind_has_cases() -> None:
    kinds = {type(k.kind) for s in SCHEMA for k in s.keys}
    assert kinds == {Number, RunTime, Integer, Text, Flag, Triple, NameList}
    for s in SCHEMA:
        for k in s.keys:
            whats = {c.what for c in _value_cases(k.kind)}
            assert whats == {"wrong type", "non-finite", "out of range", "huge"}, (s.name, k.name)


@pytest.mark.parametrize("argv, needle", [
    (["--set", "scenario.duration_s=" + HUGE_INT], ": scenario.duration_s: "),
    (["--set", 'scenario.name="../x"'], ": scenario.name: "),
    (["--sim-port", "70000"], "--sim-port 70000: "),
    (["--connect-timeout-s", "nan"], "--connect-timeout-s nan: "),
    (["--gcs-url", "bogus://x"], "--gcs-url bogus://x: "),
])
def test_a_few_cases_as_real_processes(cpp_build_dir: Path, tmp_path: Path, argv: list[str], needle: str) -> None:
    """The same through the installed command: exit status, stderr and a clean directory."""
    scenario = _base(tmp_path)
    out = tmp_path / "out"
    p = subprocess.run([str(FTC_HIL), "run", str(scenario), *argv, "--out", str(out),
                        "--build", str(build_dir(cpp_build_dir)), "--no-progress"],
                       capture_output=True, text=True, timeout=60, cwd=paths.REPO_ROOT,
                       env={**os.environ, "MAVLINK20": "1", "PYTHONWARNINGS": "ignore"})
    lines = p.stderr.strip().splitlines()
    assert p.returncode == 2 and len(lines) == 1 and needle in lines[0], (p.returncode, lines[:3])
    assert p.stdout == "" and sorted(x.name for x in tmp_path.iterdir()) == ["base.toml"]
