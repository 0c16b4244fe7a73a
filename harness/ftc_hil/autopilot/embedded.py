"""ftppc_sitl inside the harness's process: `libftppc_sitl_embedded.so` (px4_module/sitl/sitl_embedded.h).

The same autopilot as the `ftppc_sitl` binary (core, simulator bridge, GCS server on its own UDP
port), with the simulator link a function call: send() hands the step's MAVLink frames over and
keeps the frames the autopilot answers, which recv() returns. Nothing else differs, so a run
gives the same log.csv either way; what goes is the two context switches of every step to
another process and back, which on a small VM cost more than the control step itself. The GCS
link stays a real UDP socket on a thread of the library's own: parameters and MAVSDK's fault
injection go over MAVLink as for any autopilot.
"""
from __future__ import annotations

import ctypes
import functools
from pathlib import Path

from ftc_hil import native, paths
from ftc_hil.autopilot.process import AutopilotError, free_udp_port
from ftc_hil.link.sim_link import LinkError, LinkSilent

LIBRARY_NAME = "libftppc_sitl_embedded.so"   # sitl.cmake puts it at the top of the build dir
ANSWER_CAPACITY = 64 * 1024                  # the binary's send buffer (TxBuffer)
_ERROR_BYTES = 256


def find_library(build_dir: Path = paths.CPP_BUILD_DIR) -> Path:
    return native.find_library(build_dir, LIBRARY_NAME, AutopilotError)


@functools.lru_cache(maxsize=4)
def _load(library: str) -> ctypes.CDLL:
    """The library with its C signatures, loaded once per path and process (a warm worker's runs share it)."""
    lib = native.load_library(library, AutopilotError)
    handle = ctypes.c_void_p
    lib.ftppc_sitl_embedded_open.argtypes = [ctypes.c_int, ctypes.POINTER(ctypes.c_char_p), ctypes.c_char_p,
                                             ctypes.c_size_t]
    lib.ftppc_sitl_embedded_open.restype = handle
    # out by address: a bytearray's, converted once (from_param on every call costs microseconds)
    lib.ftppc_sitl_embedded_exchange.argtypes = [handle, ctypes.c_char_p, ctypes.c_size_t, ctypes.c_void_p,
                                                 ctypes.c_size_t]
    lib.ftppc_sitl_embedded_exchange.restype = ctypes.c_long
    lib.ftppc_sitl_embedded_error.argtypes = [handle]
    lib.ftppc_sitl_embedded_error.restype = ctypes.c_char_p
    lib.ftppc_sitl_embedded_close.argtypes = [handle]
    lib.ftppc_sitl_embedded_close.restype = None
    return lib


class EmbeddedAutopilot:
    """One embedded ftppc_sitl, its GCS link sending to our UDP port gcs_remote_port; also the
    simulator link's Transport (send/recv/close)."""

    def __init__(self, library: Path, gcs_remote_port: int) -> None:
        self._lib = _load(str(library))
        self.gcs_local_port = free_udp_port()
        # No --controller: the harness sets FTC_CTRL over MAVLink as for any autopilot (runner).
        words = [b"--gcs-local-port", str(self.gcs_local_port).encode(),
                 b"--gcs-remote-port", str(gcs_remote_port).encode()]
        argv = (ctypes.c_char_p * len(words))(*words)
        error = ctypes.create_string_buffer(_ERROR_BYTES)
        handle = self._lib.ftppc_sitl_embedded_open(len(words), argv, error, _ERROR_BYTES)
        if not handle:
            raise AutopilotError(f"embedded ftppc_sitl: {error.value.decode(errors='replace')}")
        self._handle: int | None = handle
        self._out = bytearray(ANSWER_CAPACITY)
        self._out_address = ctypes.addressof((ctypes.c_char * ANSWER_CAPACITY).from_buffer(self._out))
        self._exchange = self._lib.ftppc_sitl_embedded_exchange
        self._answer = b""

    def in_process(self) -> tuple[int, int]:
        """ftppc_sitl_embedded_exchange's address and this instance's handle: a compiled caller
        (the plant stepper) exchanges with it directly."""
        if self._handle is None:
            raise LinkError("the embedded autopilot is closed")
        address = ctypes.cast(self._exchange, ctypes.c_void_p).value
        assert address is not None
        return address, self._handle

    def error(self) -> str:
        """Why the last exchange failed."""
        if self._handle is None:
            return "closed"
        why: bytes = self._lib.ftppc_sitl_embedded_error(self._handle)
        return why.decode(errors="replace")

    def send(self, data: bytes) -> None:
        if self._handle is None:
            raise LinkError("the embedded autopilot is closed")
        n = self._exchange(self._handle, data, len(data), self._out_address, ANSWER_CAPACITY)
        if n < 0:
            raise LinkError(f"embedded ftppc_sitl: {self._lib.ftppc_sitl_embedded_error(self._handle).decode()}")
        self._answer = bytes(self._out[:n])

    def recv(self, timeout_s: float) -> bytes:
        """The answer to the last send(); an autopilot that answered nothing there never will."""
        answer, self._answer = self._answer, b""
        if not answer:
            raise LinkSilent("no answer from the embedded autopilot (link silent)")
        return answer

    def close(self) -> None:
        if self._handle is not None:
            self._lib.ftppc_sitl_embedded_close(self._handle)
            self._handle = None
