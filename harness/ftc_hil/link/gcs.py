"""The ground-station side: MAVSDK 4.x (native binding) for parameters and failure injection.

The harness is a GCS on UDP (`udpin://HOST:PORT`, PX4 SITL's autopilot sends to 14540): it
waits for the autopilot's heartbeat (with a timeout), sets parameters by their real type and
injects servo failures with MAV_CMD_INJECT_FAILURE, each call blocking until the COMMAND_ACK
(MAVSDK's own timeouts bound every wait).
"""
from __future__ import annotations

import struct
import sys
from dataclasses import dataclass

from mavsdk import ComponentType, Configuration, LogLevel, Mavsdk, System, log_subscribe
from mavsdk.plugins.failure import Failure, FailureError, FailureType, FailureUnit
from mavsdk.plugins.param import Param, ParamError

from ftc_hil.scenario.spec import FAULT_PARAM_PREFIX, FAULT_TYPES, SURFACES, Fault

_FLOAT32 = struct.Struct("<f")
SERVO_INSTANCE = {s: i + 1 for i, s in enumerate(SURFACES)}  # MAVLink servo instance 1/2/3
_FAILURE_TYPE = {name: FailureType[name.upper()] for name in FAULT_TYPES}  # MAVLink FAILURE_TYPE by name


class GcsError(Exception):
    """The GCS link could not do its job (no autopilot, a refused or unanswered request)."""


class UnknownParamError(GcsError):
    """The autopilot has no parameter of that name (bad input, not a link failure)."""

    def __init__(self, name: str) -> None:
        super().__init__(f"the autopilot has no parameter {name}")
        self.name = name


class ParamValueError(GcsError):
    """The value does not fit the parameter's type (bad input, not a link failure)."""


@dataclass(frozen=True)
class GcsConfig:
    listen_url: str             # e.g. udpin://127.0.0.1:14540
    connect_timeout_s: float = 10.0


class _MavsdkLog:
    """MAVSDK's own log: warnings and errors to stderr, the chatter (debug, info) dropped.

    Until the autopilot is found they are held instead: a connection that fails is then one line
    (the GcsError, naming MAVSDK's last word), and one that succeeds needs no retries reported.
    """

    def __init__(self) -> None:
        self.held: list[str] | None = None

    def __call__(self, level: LogLevel, message: str, _file: str | None, _line: int) -> bool:
        if level >= LogLevel.WARN:
            if self.held is not None:
                self.held.append(message)
            else:
                print(f"mavsdk: {message}", file=sys.stderr, flush=True)
        return True  # handled: MAVSDK does not print it itself

    def last(self) -> str:
        return f" (MAVSDK: {self.held[-1]})" if self.held else ""


_MAVSDK_LOG = _MavsdkLog()


class Gcs:
    def __init__(self, config: GcsConfig) -> None:
        _MAVSDK_LOG.held = []
        log_subscribe(_MAVSDK_LOG)
        self._mavsdk = Mavsdk(Configuration.create_with_component_type(ComponentType.GROUND_STATION))
        self._param: Param | None = None
        self._failure: Failure | None = None
        self._system: System | None = None
        self._int_params: set[str] = set()
        self._float_params: set[str] = set()
        self._values: dict[str, float] = {}   # what the autopilot holds, as it reported or acknowledged
        result = self._mavsdk.add_any_connection(config.listen_url)
        if getattr(result, "name", str(result)) != "SUCCESS":
            self.close()
            raise GcsError(f"MAVSDK cannot listen on {config.listen_url}: {result}{_MAVSDK_LOG.last()}")
        self._config = config

    def wait_autopilot(self) -> None:
        system = self._mavsdk.first_autopilot(self._config.connect_timeout_s)
        if system is None:
            raise GcsError(f"no autopilot heartbeat on {self._config.listen_url} within "
                           f"{self._config.connect_timeout_s:g} s{_MAVSDK_LOG.last()}")
        _MAVSDK_LOG.held = None
        self._system = system
        self._param = Param(system)
        self._failure = Failure(system)
        try:
            every = self._param.get_all_params()
        except ParamError as err:
            raise GcsError(f"reading the autopilot's parameter list failed: {err}") from None
        self._int_params = {p.name for p in every.int_params}
        self._float_params = {p.name for p in every.float_params}
        self._values = {p.name: float(p.value) for p in (*every.int_params, *every.float_params)}
        if not self._int_params and not self._float_params:
            raise GcsError("the autopilot reported no parameters")

    def set_param(self, name: str, value: float) -> None:
        """Set name to value; a value the autopilot already holds (as it goes over the wire:
        int32 or float32) is not sent again, since setting it changes nothing there."""
        assert self._param is not None
        try:
            if name in self._int_params:
                if value != int(value):
                    raise ParamValueError(f"{name} is an integer parameter, {value:g} is not an integer")
                wire = float(int(value))
                if self._values.get(name) != wire:
                    self._param.set_param_int(name, int(value))
                    if name == "SYS_FAILURE_EN":
                        self._renew_failure_plugin()
            elif name in self._float_params:
                wire = _FLOAT32.unpack(_FLOAT32.pack(value))[0]
                if self._values.get(name) != wire:
                    self._param.set_param_float(name, float(value))
            else:
                raise UnknownParamError(name)
        except ParamError as err:
            raise GcsError(f"setting {name} = {value:g} failed: {err}") from None
        self._values[name] = wire

    def _renew_failure_plugin(self) -> None:
        # MAVSDK's failure plugin reads SYS_FAILURE_EN of a PX4 autopilot once, when it is made,
        # and refuses (DISABLED) on that value: a new one reads the value now in force.
        assert self._system is not None
        if self._failure is not None:
            self._failure.destroy()
        self._failure = Failure(self._system)

    def get_param(self, name: str) -> float:
        assert self._param is not None
        try:
            if name in self._int_params:
                return float(self._param.get_param_int(name))
            return float(self._param.get_param_float(name))
        except ParamError as err:
            raise GcsError(f"reading {name} failed: {err}") from None

    def inject(self, fault: Fault) -> None:
        """Set the fault's size parameters (for WRONG), then MAV_CMD_INJECT_FAILURE; returns after the ACK."""
        assert self._failure is not None
        if fault.type == "wrong":
            prefix = FAULT_PARAM_PREFIX[fault.surface]
            self.set_param(f"{prefix}_EFF", fault.effectiveness)
            self.set_param(f"{prefix}_BIAS", fault.bias_deg)
        try:
            self._failure.inject(FailureUnit.SYSTEM_SERVO, _FAILURE_TYPE[fault.type],
                                 SERVO_INSTANCE[fault.surface])
        except FailureError as err:
            raise GcsError(f"injecting {fault.type} on the {fault.surface} at t = {fault.time_s:g} s "
                           f"was refused or unanswered: {err}") from None

    def close(self) -> None:
        for plugin in (self._failure, self._param):
            if plugin is not None:
                plugin.destroy()
        self._failure = self._param = None
        self._mavsdk.destroy()
