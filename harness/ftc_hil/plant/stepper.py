"""The compiled plant stepper (`libftc_plant_stepper.so`, px4_module/plant_stepper/plant_stepper.h).

One controller step's plant side: read the JSBSim state, check it (crash, divergence), the sensor
model and the step's MAVLink frames, the autopilot's controls applied and the plant stepped, the
log row kept. Every path takes its frames from here: an autopilot in this process (the embedded
ftppc_sitl) is exchanged with from the compiled loop itself (PlantStepper.fly); a spawned one or
PX4 gets the frames as bytes (PlantStepper.frames) and its answer back (PlantStepper.apply).

The stepper calls the jsbsim module's own JSBSim (its _jsbsim.so exports the C++ members) on
the C++ objects behind the Python wrappers. Where those sit is jsbsim's Cython layout, so it is
checked twice before the stepper is trusted: the wrappers' sizes must be the layout's, and every
node read through C++ must read what jsbsim's Python API reads.
"""
from __future__ import annotations

import ctypes
import functools
import math
import random
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import jsbsim
import numpy as np

from ftc_hil import native, paths
from ftc_hil.plant import units
from ftc_hil.plant.airframe import STANDARD_GRAVITY_MPS2
from ftc_hil.plant.jsbsim_plant import JsbsimPlant
from ftc_hil.plant.sensors import DEFAULT_CONFIG, DEFAULT_NOISE, NoiseConfig, SensorConfig
from ftc_hil.plant.state import PlantError, PlantState

LIBRARY_NAME = "libftc_plant_stepper.so"   # plant_stepper.cmake puts it at the top of the build dir
STATE_SIZE = 41        # FTC_STEPPER_STATE_SIZE: PlantState flattened
STATE_NODES = 38       # FTC_STEPPER_STATE_NODES
CONTROL_NODES = 4
LOG_COLUMNS = 23       # FTC_STEPPER_LOG_COLUMNS = len(run_log.PLANT_COLUMNS)
MT_WORDS = 624
FRAMES_CAPACITY = 5 * 280   # five frames of at most 280 bytes
_ERROR_BYTES = 256

# ftc_stepper_event
OK, CRASHED, NON_FINITE, PLANT_DIVERGED, LINK_ERROR, LINK_SILENT, JSBSIM_ERROR = range(7)

Vec3 = tuple[float, float, float]
Command = tuple[float, float, float, float]


class _Config(ctypes.Structure):
    """ftc_stepper_config, field for field."""
    _fields_ = [
        ("jsbsim_library", ctypes.c_char_p), ("fdm", ctypes.c_void_p),
        ("state_nodes", ctypes.c_void_p * STATE_NODES), ("control_nodes", ctypes.c_void_p * CONTROL_NODES),
        ("plant_steps_per_control", ctypes.c_uint32),
        ("ft_m", ctypes.c_double), ("psf_pa", ctypes.c_double), ("rankine_k", ctypes.c_double),
        ("slugft3_kgpm3", ctypes.c_double), ("g0_mps2", ctypes.c_double),
        ("system_id", ctypes.c_uint8), ("component_id", ctypes.c_uint8), ("dt_us", ctypes.c_uint64),
        ("gps_every", ctypes.c_uint32), ("wind_every_step", ctypes.c_int32),
        ("steady_wind_ned_mps", ctypes.c_double * 3),
        ("mag_field_ned_gauss", ctypes.c_double * 3), ("earth_rate_radps", ctypes.c_double),
        ("gyro_count_radps", ctypes.c_double),
        ("eph", ctypes.c_uint16), ("epv", ctypes.c_uint16), ("satellites", ctypes.c_uint8),
        ("sensor_id", ctypes.c_uint8),
        ("noise", ctypes.c_int32), ("noise_sd", ctypes.c_double * 6), ("mt_state", ctypes.c_uint32 * MT_WORDS),
        ("mt_index", ctypes.c_uint32), ("gauss_next_valid", ctypes.c_int32), ("gauss_next", ctypes.c_double),
        ("steps", ctypes.c_size_t), ("commands", ctypes.c_void_p), ("log_rows", ctypes.c_void_p),
        ("status_rows", ctypes.c_void_p), ("status_present", ctypes.c_void_p),
    ]


def find_library(build_dir: Path = paths.CPP_BUILD_DIR) -> Path:
    return native.find_library(build_dir, LIBRARY_NAME, PlantError)


@functools.lru_cache(maxsize=4)
def _load(library: str) -> ctypes.CDLL:
    """The library with its C signatures, loaded once per path and process."""
    lib = native.load_library(library, PlantError)
    h, size, dbl_p, u8_p = ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p, ctypes.c_void_p
    lib.ftc_stepper_open.argtypes = [ctypes.POINTER(_Config), ctypes.c_char_p, size]
    lib.ftc_stepper_open.restype = h
    lib.ftc_stepper_close.argtypes = [h]
    lib.ftc_stepper_close.restype = None
    lib.ftc_stepper_node_value.argtypes = [h, size]
    lib.ftc_stepper_node_value.restype = ctypes.c_double
    lib.ftc_stepper_sim_time.argtypes = [h]
    lib.ftc_stepper_sim_time.restype = ctypes.c_double
    lib.ftc_stepper_read.argtypes = [h, dbl_p]
    lib.ftc_stepper_read.restype = ctypes.c_int
    lib.ftc_stepper_last_state.argtypes = [h, dbl_p]
    lib.ftc_stepper_last_state.restype = None
    lib.ftc_stepper_frames.argtypes = [h, dbl_p, ctypes.c_uint64, dbl_p, u8_p, size]
    lib.ftc_stepper_frames.restype = ctypes.c_long
    lib.ftc_stepper_apply.argtypes = [h, size, ctypes.c_char_p, size, ctypes.c_char_p, size]
    lib.ftc_stepper_apply.restype = ctypes.c_int
    lib.ftc_stepper_fly.argtypes = [h, size, size, ctypes.c_void_p, ctypes.c_void_p, ctypes.POINTER(ctypes.c_int)]
    lib.ftc_stepper_fly.restype = size
    lib.ftc_stepper_sent_steps.argtypes = [h]
    lib.ftc_stepper_sent_steps.restype = ctypes.c_uint64
    lib.ftc_stepper_rows.argtypes = [h]
    lib.ftc_stepper_rows.restype = size
    return lib


# jsbsim 1.3's Cython layout: FGFDMExec(FGJSBBase) adds `c_FGFDMExec *thisptr` then a dict to
# FGJSBBase's fields; FGPropertyNode, which has cdef methods, is its vtable pointer then
# `SGSharedPtr[c_SGPropertyNode] thisptr` (one pointer) after the object header.
_POINTER = ctypes.sizeof(ctypes.c_void_p)


def _layout_error(what: str) -> PlantError:
    return PlantError(f"jsbsim {jsbsim.__version__}: {what} is not laid out as jsbsim 1.3's "
                      f"(the plant stepper reads its C++ pointers from there)")


def _fdm_pointer(fdm: jsbsim.FGFDMExec) -> int:
    base = jsbsim.FGJSBBase.__basicsize__
    if type(fdm).__basicsize__ != base + 2 * _POINTER:
        raise _layout_error("FGFDMExec")
    return _pointer_at(id(fdm) + base)


def _node_pointer(node: jsbsim.FGPropertyNode) -> int:
    size = type(node).__basicsize__
    if size != object.__basicsize__ + 2 * _POINTER:
        raise _layout_error("FGPropertyNode")
    return _pointer_at(id(node) + size - _POINTER)


def _pointer_at(address: int) -> int:
    value = ctypes.c_void_p.from_address(address).value
    if not value:
        raise _layout_error("a wrapper holding a null pointer")
    return value


def _jsbsim_library() -> str:
    """The jsbsim module's compiled library, which `import jsbsim` has loaded."""
    module = sys.modules.get("jsbsim._jsbsim")
    path = getattr(module, "__file__", None)
    if not isinstance(path, str):
        raise PlantError("the jsbsim module's compiled library (jsbsim._jsbsim) is not loaded")
    return path


def _same(a: float, b: float) -> bool:
    return a == b or (math.isnan(a) and math.isnan(b))


@dataclass(frozen=True)
class FrameSettings:
    """What a step's frames need beyond the plant state (from the scenario's [run], [environment], [sensors])."""
    dt_us: int
    gps_every: int
    wind_every_step: bool      # the total wind in every step's WIND_COV, else the steady one with the GPS
    steady_wind_ned_mps: Vec3
    noise: bool
    seed: int
    sensors: SensorConfig = DEFAULT_CONFIG
    noise_sd: NoiseConfig = DEFAULT_NOISE
    system_id: int = 1
    component_id: int = 51


def _flat(st: PlantState) -> list[float]:
    (t, q, w, v, f, lat, lon, alt, vt, a, b, g, e, s, thr, p, tk, rho, qbar, wind, vb, vbd) = st
    return [t, *q, *w, *v, *f, lat, lon, alt, vt, a, b, g, *e, *s, thr, p, tk, rho, qbar, *wind, *vb, *vbd]


def _state(a: Sequence[float]) -> PlantState:
    return PlantState(a[0], (a[1], a[2], a[3], a[4]), (a[5], a[6], a[7]), (a[8], a[9], a[10]),
                      (a[11], a[12], a[13]), a[14], a[15], a[16], a[17], a[18], a[19], a[20],
                      (a[21], a[22], a[23]), (a[24], a[25], a[26]), a[27], a[28], a[29], a[30], a[31],
                      (a[32], a[33], a[34]), (a[35], a[36], a[37]), (a[38], a[39], a[40]))


class PlantStepper:
    """One flight's compiled plant side: commands in, log rows and FTPPC_STATUS payloads out.

    rows (n x LOG_COLUMNS), status_rows (n x FTPPC_STATUS length) and status_present (n) are the
    log, filled step by step; row k is the state step k was framed from and the autopilot's
    answer to it."""

    def __init__(self, plant: JsbsimPlant, settings: FrameSettings, commands: Sequence[Command],
                 plant_steps_per_control: int, status_size: int, library: Path | None = None) -> None:
        self._lib = lib = _load(str(library or find_library()))
        self._plant = plant   # its JSBSim objects must outlive the pointers held to them
        n = len(commands)
        self.commands = np.ascontiguousarray(np.asarray(commands, dtype=np.float64).reshape(n, 4))
        self.rows = np.zeros((n, LOG_COLUMNS))
        self.status_rows = np.zeros((n, status_size), dtype=np.uint8)
        self.status_present = np.zeros(n, dtype=np.uint8)
        c = _Config()
        c.jsbsim_library = _jsbsim_library().encode()
        c.fdm = _fdm_pointer(plant.fdm)
        state_nodes, control_nodes = plant.state_nodes, plant.control_nodes
        if len(state_nodes) != STATE_NODES or len(control_nodes) != CONTROL_NODES:
            raise PlantError(f"the plant reads {len(state_nodes)} state and sets {len(control_nodes)} control "
                             f"nodes; the stepper {STATE_NODES} and {CONTROL_NODES}")
        c.state_nodes[:] = [_node_pointer(nd) for nd in state_nodes]
        c.control_nodes[:] = [_node_pointer(nd) for nd in control_nodes]
        c.plant_steps_per_control = plant_steps_per_control
        c.ft_m, c.psf_pa, c.rankine_k, c.slugft3_kgpm3 = units.FT_M, units.PSF_PA, units.RANKINE_K, units.SLUGFT3_KGPM3
        c.g0_mps2 = STANDARD_GRAVITY_MPS2
        c.system_id, c.component_id = settings.system_id, settings.component_id
        c.dt_us, c.gps_every, c.wind_every_step = settings.dt_us, settings.gps_every, int(settings.wind_every_step)
        c.steady_wind_ned_mps[:] = list(settings.steady_wind_ned_mps)
        sc = settings.sensors
        c.mag_field_ned_gauss[:] = list(sc.mag_field_ned_gauss)
        c.earth_rate_radps, c.gyro_count_radps = sc.earth_rate_radps, sc.gyro_count_radps
        c.eph, c.epv, c.satellites, c.sensor_id = sc.eph, sc.epv, sc.satellites, sc.sensor_id
        ns = settings.noise_sd
        c.noise = int(settings.noise)
        c.noise_sd[:] = [ns.accel_mps2, ns.gyro_radps, ns.mag_gauss, ns.abs_pressure_pa, ns.diff_pressure_pa,
                         ns.temperature_k]
        # CPython's own seeding of its Mersenne Twister (init_by_array), handed over as its state.
        _version, mt, gauss_next = random.Random(settings.seed).getstate()
        c.mt_state[:] = list(mt[:MT_WORDS])
        c.mt_index = mt[MT_WORDS]
        c.gauss_next_valid, c.gauss_next = (0, 0.0) if gauss_next is None else (1, gauss_next)
        c.steps = n
        c.commands, c.log_rows = self.commands.ctypes.data, self.rows.ctypes.data
        c.status_rows, c.status_present = self.status_rows.ctypes.data, self.status_present.ctypes.data
        error = ctypes.create_string_buffer(_ERROR_BYTES)
        handle = lib.ftc_stepper_open(ctypes.byref(c), error, _ERROR_BYTES)
        if not handle:
            raise PlantError(f"plant stepper: {error.value.decode(errors='replace')}")
        self._handle: int | None = handle
        self._check(plant)
        self._state = (ctypes.c_double * STATE_SIZE)()
        self._state_address = ctypes.addressof(self._state)
        self._frames = bytearray(FRAMES_CAPACITY)
        self._frames_address = ctypes.addressof((ctypes.c_char * FRAMES_CAPACITY).from_buffer(self._frames))
        self._command = (ctypes.c_double * 4)()
        self._given = (ctypes.c_double * STATE_SIZE)()
        self._read, self._frames_of, self._apply = lib.ftc_stepper_read, lib.ftc_stepper_frames, lib.ftc_stepper_apply
        self._event = ctypes.c_int(0)

    def _check(self, plant: JsbsimPlant) -> None:
        """Every node and the executive's clock read through C++ as through jsbsim's Python API."""
        lib, h = self._lib, self._handle
        nodes = plant.state_nodes + plant.control_nodes
        for i, node in enumerate(nodes):
            got, want = lib.ftc_stepper_node_value(h, i), node.get_double_value()
            if not _same(got, want):
                self.close()
                raise PlantError(f"plant stepper: JSBSim node {i} reads {got!r} through C++, {want!r} through "
                                 f"jsbsim's Python API (its C++ pointers are not where jsbsim "
                                 f"{jsbsim.__version__}'s layout puts them)")
        got, want = lib.ftc_stepper_sim_time(h), plant.fdm.get_sim_time()
        if not _same(got, want):
            self.close()
            raise PlantError(f"plant stepper: JSBSim's sim time reads {got!r} through C++, {want!r} through Python")

    def read(self) -> int:
        """Reads the plant's state now (kept for frames(), apply() and state()); OK, CRASHED or NON_FINITE."""
        event: int = self._read(self._handle, self._state_address)
        return event

    def state(self) -> PlantState:
        """The state read last."""
        return _state(list(self._state))

    def last_state(self) -> PlantState:
        """The state the compiled loop (fly) or read() read last."""
        self._lib.ftc_stepper_last_state(self._handle, self._state_address)
        return _state(list(self._state))

    def frames(self, k: int, command: Command, st: PlantState | None = None) -> bytes:
        """Step k's frames from st, or from the state read last (None); counts the step as sent."""
        c = self._command
        c[0], c[1], c[2], c[3] = command
        if st is None:
            address = self._state_address
        else:
            self._given[:] = _flat(st)  # type: ignore[assignment]  # ctypes takes floats
            address = ctypes.addressof(self._given)
        n = self._frames_of(self._handle, address, k, c, self._frames_address, FRAMES_CAPACITY)
        if n < 0:
            raise PlantError("plant stepper: a step's frames exceed their buffer")
        return bytes(self._frames[:n])

    def apply(self, k: int, status: bytes | None, actuators: bytes | None) -> int:
        """Step k's answer: row k logged, the controls applied (None: they stay), the plant stepped;
        OK, PLANT_DIVERGED or JSBSIM_ERROR."""
        event: int = self._apply(self._handle, k, status, len(status) if status is not None else 0,
                                 actuators, len(actuators) if actuators is not None else 0)
        return event

    def fly(self, k_from: int, k_to: int, exchange: int, autopilot: int) -> tuple[int, int]:
        """Steps k_from .. k_to - 1 exchanged with exchange(autopilot, ...) (ftppc_sitl_embedded_exchange's
        address and handle); returns (the step it stopped at, the event there)."""
        k: int = self._lib.ftc_stepper_fly(self._handle, k_from, k_to, exchange, autopilot, ctypes.byref(self._event))
        return k, self._event.value

    def sim_time(self) -> float:
        """JSBSim's own clock now [s]."""
        t: float = self._lib.ftc_stepper_sim_time(self._handle)
        return t

    @property
    def sent_steps(self) -> int:
        steps: int = self._lib.ftc_stepper_sent_steps(self._handle)
        return steps

    @property
    def logged_rows(self) -> int:
        rows: int = self._lib.ftc_stepper_rows(self._handle)
        return rows

    def __del__(self) -> None:
        self.close()

    def close(self) -> None:
        if getattr(self, "_handle", None) is not None:
            self._lib.ftc_stepper_close(self._handle)
            self._handle = None
