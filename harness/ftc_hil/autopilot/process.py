"""Start and stop the host autopilot `ftppc_sitl`, or describe one that is already running.

No stray processes: the child gets PR_SET_PDEATHSIG (it dies with the harness even on SIGKILL),
runs in its own process group, and stop() (called on every exit path) terminates, waits with
a timeout, then kills.
"""
from __future__ import annotations

import ctypes
import functools
import json
import signal
import socket
import subprocess
import tempfile
from pathlib import Path
from typing import IO

from ftc_hil import paths

PR_SET_PDEATHSIG = 1


class AutopilotError(Exception):
    """The autopilot cannot be started or found."""


def find_binary(build_dir: Path = paths.CPP_BUILD_DIR) -> Path:
    binary = build_dir / "ftppc_sitl"   # sitl.cmake puts it at the top of the build dir
    if not binary.is_file():
        raise AutopilotError(f"ftppc_sitl not found in {build_dir} (run `make cpp`)")
    return binary


def parameter_ranges(binary: Path, timeout_s: float = 10.0) -> dict[str, tuple[float, float]]:
    """name -> (min, max) from the autopilot's own table (`--list-params=json`): a value outside
    is refused by PARAM_SET, so the harness checks it first and reports it as bad input.
    Asked once per binary (path, modification time, size) and process: runs in a row reuse it."""
    try:
        st = binary.stat()
    except OSError as err:
        raise AutopilotError(f"cannot read the parameter table of {binary}: {err}") from None
    return dict(_parameter_ranges(str(binary), st.st_mtime_ns, st.st_size, timeout_s))


@functools.lru_cache(maxsize=8)
def _parameter_ranges(binary: str, _mtime_ns: int, _size: int, timeout_s: float) -> dict[str, tuple[float, float]]:
    try:
        done = subprocess.run([binary, "--list-params=json"], capture_output=True, text=True,
                              timeout=timeout_s, check=True)
        return {row["name"]: (float(row["min"]), float(row["max"])) for row in json.loads(done.stdout)}
    except (OSError, subprocess.SubprocessError, ValueError, KeyError, TypeError) as err:
        raise AutopilotError(f"cannot read the parameter table of {binary}: {err}") from None


def free_udp_port(host: str = "127.0.0.1") -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


def _die_with_parent() -> None:
    libc = ctypes.CDLL("libc.so.6", use_errno=True)
    libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)


class AutopilotProcess:
    """One ftppc_sitl child connected to our sim-link port (or Unix socket sim_unix), sending its GCS
    link to our UDP port."""

    def __init__(self, binary: Path, sim_port: int, gcs_remote_port: int,
                 connect_timeout_s: float, link_timeout_s: float, sim_unix: str | None = None) -> None:
        # No --controller: the harness sets FTC_CTRL over MAVLink as for any autopilot (runner).
        self.gcs_local_port = free_udp_port()
        sim = (["--sim-unix", sim_unix] if sim_unix is not None
               else ["--sim-host", "127.0.0.1", "--sim-port", str(sim_port)])
        self._cmd = [str(binary), *sim,
                     "--gcs-local-port", str(self.gcs_local_port), "--gcs-remote-port", str(gcs_remote_port),
                     "--connect-timeout-s", f"{connect_timeout_s:g}", "--link-timeout-s", f"{link_timeout_s:g}"]
        self._proc: subprocess.Popen[bytes] | None = None
        self._stderr: IO[bytes] | None = None

    def start(self) -> None:
        # stderr goes to a file, not a pipe: a pipe nobody drains could fill and stall the autopilot.
        self._stderr = tempfile.TemporaryFile()  # noqa: SIM115 - read after the process exits
        try:
            self._proc = subprocess.Popen(self._cmd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                          stderr=self._stderr, preexec_fn=_die_with_parent,
                                          start_new_session=True)
        except OSError as err:
            raise AutopilotError(f"cannot start {self._cmd[0]}: {err.strerror}") from None

    def alive(self) -> bool:
        return self._proc is not None and self._proc.poll() is None

    def stderr_text(self) -> str:
        if self._stderr is None:
            return ""
        self._stderr.seek(0)
        return self._stderr.read().decode(errors="replace")

    def exit_description(self) -> str:
        """Why it ended, with the last line it wrote on stderr, for the one-line error."""
        if self._proc is None:
            return "ftppc_sitl never started"
        code = self._proc.poll()
        if code is None:
            return "ftppc_sitl still running"
        text = self.stderr_text().strip()
        last = text.splitlines()[-1] if text else ""
        how = f"signal {-code}" if code < 0 else f"status {code}"
        return f"ftppc_sitl exited with {how}" + (f" ({last})" if last else "")

    @property
    def pid(self) -> int | None:
        return None if self._proc is None else self._proc.pid

    def stop(self, timeout_s: float = 2.0) -> None:
        proc = self._proc
        if proc is None or proc.returncode is not None:
            return
        if proc.poll() is None:
            proc.terminate()
            try:
                proc.wait(timeout_s)
            except subprocess.TimeoutExpired:
                proc.kill()
                try:
                    proc.wait(timeout_s)
                except subprocess.TimeoutExpired:
                    pass  # unkillable for now (uninterruptible sleep); PDEATHSIG still ends it with us
