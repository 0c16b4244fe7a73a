"""Every command-line option checked before anything starts: bad input is one line and exit 2.

The scenario files are checked by the loader (ftc_hil.scenario.spec); this module checks the
options around them (ports, timeouts, connection URLs, devices, the build) and, once the
scenarios are loaded, what needs both (the autopilot's parameter ranges, output names).
"""
from __future__ import annotations

import argparse
import ipaddress
import math
import os
import re
import stat
from collections.abc import Iterable
from pathlib import Path

from ftc_hil.autopilot.process import AutopilotError, find_binary, parameter_ranges
from ftc_hil.autopilot.px4 import BUILD_ENV, HITL_NEEDS_GCS, SITL_SPAWNS, Px4Error, px4_binary
from ftc_hil.autopilot.settings import check_ranges
from ftc_hil.link.gcs_transport import parse_url
from ftc_hil.link.sim_link import BAUD_RATES
from ftc_hil.scenario.spec import CONTROLLERS, Scenario, ScenarioError, clip

PORT_RANGE = (0, 65535)         # 0: a free port
TIMEOUT_MAX_S = 3600.0          # an hour: longer is a typo, and MAVSDK's waits take no more
# MAVSDK connection URLs (its CliArg): network ones need HOST:PORT, serial ones a device path.
_NET_URL = re.compile(r"(udp|udpin|udpout|tcp|tcpin|tcpout)://([^\s:/]*):([0-9]{1,5})")
_SERIAL_URL = re.compile(r"(serial|serial_flowcontrol)://(/[^\s:]+)(?::([0-9]{1,7}))?")
_HOST_OPTIONAL = ("udp", "tcp")
_LISTENING = ("udp", "udpin", "tcp", "tcpin")      # the host is a local address: an IP, not a name


class OptionError(Exception):
    """Bad input on the command line: str(err) is one line naming the option."""

    def __init__(self, option: str, value: object, message: str) -> None:
        super().__init__(f"{option} {clip(str(value))}: {message}")


def _port(option: str, value: int | None) -> None:
    if value is not None and not PORT_RANGE[0] <= value <= PORT_RANGE[1]:
        raise OptionError(option, value, f"not a port ({PORT_RANGE[0]}..{PORT_RANGE[1]})")


def _timeout(option: str, value: float) -> None:
    if not math.isfinite(value) or not 0.0 < value <= TIMEOUT_MAX_S:
        raise OptionError(option, value, f"expected seconds, > 0 and <= {TIMEOUT_MAX_S:g}")


def check_gcs_url(url: str) -> None:
    """A MAVSDK connection URL, e.g. udpin://127.0.0.1:14540 or serial:///dev/ttyUSB0:57600."""
    net = _NET_URL.fullmatch(url)
    if net is not None:
        scheme, host, port = net.groups()
        if not host and scheme not in _HOST_OPTIONAL:
            raise OptionError("--gcs-url", url, f"{scheme}:// needs HOST:PORT")
        if host and scheme in _LISTENING:
            try:
                ipaddress.IPv4Address(host)
            except ValueError:
                raise OptionError("--gcs-url", url, f"{scheme}:// listens on a local IPv4 address, "
                                                    f"{clip(host)!r} is none") from None
        _port("--gcs-url", int(port))
        return
    serial = _SERIAL_URL.fullmatch(url)
    if serial is not None:
        if serial.group(3) is not None and int(serial.group(3)) < 1:
            raise OptionError("--gcs-url", url, "the baud rate must be positive")
        _character_device("--gcs-url", url, serial.group(2))
        return
    raise OptionError("--gcs-url", url, "not a MAVSDK connection URL (udpin://HOST:PORT, udpout://HOST:PORT, "
                                        "tcpout://HOST:PORT, serial:///dev/DEVICE[:BAUD], ...)")


def _character_device(option: str, value: str, device: str) -> None:
    try:
        mode = os.stat(device).st_mode
    except (OSError, ValueError) as err:
        raise OptionError(option, value, f"cannot use {clip(device)}: "
                                         f"{getattr(err, 'strerror', None) or err}") from None
    if not stat.S_ISCHR(mode):
        raise OptionError(option, value, f"{clip(device)} is not a character device (a serial port)")


def _serial(device: str, spawn: bool) -> None:
    if spawn:
        raise OptionError("--serial", device, "a serial (HITL) link needs --no-spawn: the autopilot is the board")
    _character_device("--serial", device, device)


def check_options(args: argparse.Namespace) -> None:
    """The options every command shares (argparse has checked types and choices)."""
    _port("--sim-port", args.sim_port)
    _port("--gcs-port", args.gcs_port)
    _timeout("--connect-timeout-s", args.connect_timeout_s)
    _timeout("--step-timeout-s", args.step_timeout_s)
    if args.gcs_url is not None:
        check_gcs_url(args.gcs_url)
    px4 = getattr(args, "autopilot", "ftppc_sitl") == "px4"
    if args.serial is not None:
        _serial(args.serial, not args.no_spawn and not px4)
    if args.embedded:
        _embedded(args)
    if px4 and args.serial is not None:
        _px4_hitl(args.gcs_url)
    elif px4:
        if args.no_spawn:
            raise OptionError("--no-spawn", "with --autopilot px4", SITL_SPAWNS)
        _px4_build(args.px4_build)


def _embedded(args: argparse.Namespace) -> None:
    """--embedded is ftppc_sitl inside the harness: no external autopilot, no simulator socket."""
    clashes = (("--autopilot px4", args.autopilot == "px4"), ("--no-spawn", args.no_spawn),
               ("--serial", args.serial is not None), ("--sim-port", args.sim_port is not None))
    for option, given in clashes:
        if given:
            raise OptionError("--embedded", f"with {option}",
                              "ftppc_sitl runs inside the harness, with no simulator socket to name")


def _px4_hitl(gcs_url: str | None) -> None:
    """--autopilot px4 --serial: the board's second link, one PX4's ground station can open."""
    if gcs_url is None:
        raise OptionError("--gcs-url", "(missing)", HITL_NEEDS_GCS)
    try:
        endpoint = parse_url(gcs_url)
    except ValueError as err:
        raise OptionError("--gcs-url", gcs_url, str(err)) from None
    if endpoint.scheme == "serial" and endpoint.baud not in BAUD_RATES:
        raise OptionError("--gcs-url", gcs_url, f"baud rate {endpoint.baud} is not one of "
                                                f"{', '.join(map(str, BAUD_RATES))}")


def _px4_build(build: Path | None) -> None:
    if build is None:
        raise OptionError("--px4-build", "(missing)", f"--autopilot px4 needs a PX4 SITL build dir "
                                                      f"(--px4-build DIR or {BUILD_ENV})")
    try:
        px4_binary(build)
    except Px4Error as err:
        raise OptionError("--px4-build", build, str(err)) from None


def controller_names(text: str) -> list[str]:
    """--controllers a,b,c: known and distinct (each gets its own output directory)."""
    names = [c.strip() for c in text.split(",") if c.strip()]
    if not names:
        raise OptionError("--controllers", text, "no controller given")
    for c in names:
        if c not in CONTROLLERS:
            raise OptionError("--controllers", c, f"unknown controller (one of {', '.join(CONTROLLERS)})")
    if len(set(names)) != len(names):
        raise OptionError("--controllers", text, "a controller is named twice")
    return names


def distinct_names(scenarios: Iterable[Scenario]) -> None:
    """matrix: each scenario's outputs go to OUT/<name>, so two files must not share a name."""
    seen: dict[str, Path] = {}
    for sc in scenarios:
        first = seen.setdefault(sc.run.name, sc.path)
        if first != sc.path:
            raise ScenarioError(str(sc.path), "scenario.name", f"{sc.run.name!r} is also the name of {first}; "
                                                               "each scenario needs its own output directory")


def check_parameter_ranges(scenarios: Iterable[Scenario], build: Path) -> None:
    """Every setting against ftppc_sitl's own table, before any run starts."""
    try:
        ranges = parameter_ranges(find_binary(build))
    except AutopilotError as err:
        raise OptionError("--build", build, str(err)) from None
    for sc in scenarios:
        check_ranges(sc, ranges)
