"""Captures the seed corpus of the fuzz targets from a real harness run (`make fuzz-seeds`).

mavlink: the harness flies a scenario (--no-spawn) against a real ftppc_sitl; a proxy in
between records, in arrival order, every byte the harness sends to the autopilot on both
links (simulator TCP, GCS UDP). Seeds are cut from that record in the fuzz target's chunk
format (tag: 0 simulator, 1 GCS; length; bytes): the start of the run (the GCS's parameter
writes, the first lockstep steps), the steps around each later GCS command (the fault
injections), and the GCS traffic alone.

core: short programs in core_fuzz.cpp's record format: trimmed flight, set-point steps on
each axis, each controller, a parameter change in flight, a re-engage.

Of each set, libFuzzer's merge (-merge=1) keeps the seeds that add coverage. The output
directories are replaced: px4_module/fuzz/corpus/{mavlink,core}; the regression inputs of
fixed crashes (corpus/*/regress_*) are kept.
"""

from __future__ import annotations

import argparse
import selectors
import socket
import struct
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
SIM, GCS = 0, 1
SIGNED_LINK = 0x80  # bit 7 of the first tag: the target runs its GCS link signed
MAX_SEED_BYTES = 4096  # run.py's -max_len
MSG_HIL_SENSOR = 107
GCS_COMMANDS = {23: "param_set", 76: "command_long"}
STEPS_AROUND_COMMAND = 3
START_STEPS = 6


@dataclass(frozen=True)
class Frame:
    link: int
    msgid: int
    data: bytes


def _free_port(kind: int) -> int:
    with socket.socket(socket.AF_INET, kind) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _frames(link: int, stream: bytes) -> list[Frame]:
    """Splits a MAVLink 1/2 byte stream into whole frames (bytes between frames are dropped)."""
    out: list[Frame] = []
    i = 0
    while i + 8 <= len(stream):
        stx, n = stream[i], stream[i + 1]
        if stx == 0xFD:
            size = 12 + n + (13 if stream[i + 2] & 1 else 0)
            msgid = stream[i + 7] | stream[i + 8] << 8 | stream[i + 9] << 16
        elif stx == 0xFE:
            size, msgid = 8 + n, stream[i + 5]
        else:
            i += 1
            continue
        if i + size > len(stream):
            break
        out.append(Frame(link, msgid, stream[i:i + size]))
        i += size
    return out


class Proxy:
    """Forwards both links between ftppc_sitl and the harness and records harness -> autopilot."""

    def __init__(self, harness_sim_port: int, harness_gcs_port: int) -> None:
        self.tcp_port = _free_port(socket.SOCK_STREAM)
        self.udp_port = _free_port(socket.SOCK_DGRAM)
        self._harness_sim = ("127.0.0.1", harness_sim_port)
        self._harness_gcs = ("127.0.0.1", harness_gcs_port)
        self._listen = socket.create_server(("127.0.0.1", self.tcp_port))
        self._udp_ap = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self._udp_ap.bind(("127.0.0.1", self.udp_port))
        self._udp_gcs = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self._udp_gcs.bind(("127.0.0.1", 0))
        self._ap_addr: tuple[str, int] | None = None
        self._ap_tcp: socket.socket | None = None
        self._harness_tcp: socket.socket | None = None
        self.record: list[tuple[int, bytes]] = []

    def _connect_harness(self) -> socket.socket:
        deadline = time.monotonic() + 30.0
        while True:
            try:
                return socket.create_connection(self._harness_sim, timeout=1.0)
            except OSError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.1)

    def run(self, harness: subprocess.Popen[bytes]) -> None:
        sel = selectors.DefaultSelector()
        sel.register(self._listen, selectors.EVENT_READ, "accept")
        sel.register(self._udp_ap, selectors.EVENT_READ, "udp_ap")
        sel.register(self._udp_gcs, selectors.EVENT_READ, "udp_gcs")
        while harness.poll() is None:
            for key, _ in sel.select(timeout=0.5):
                self._service(sel, str(key.data))

    def _service(self, sel: selectors.BaseSelector, what: str) -> None:
        if what == "accept":
            self._ap_tcp, _ = self._listen.accept()
            self._harness_tcp = self._connect_harness()
            for s in (self._ap_tcp, self._harness_tcp):
                s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
            sel.register(self._ap_tcp, selectors.EVENT_READ, "ap_tcp")
            sel.register(self._harness_tcp, selectors.EVENT_READ, "harness_tcp")
        elif what == "udp_ap":
            data, self._ap_addr = self._udp_ap.recvfrom(65536)
            self._udp_gcs.sendto(data, self._harness_gcs)
        elif what == "udp_gcs":
            data, _ = self._udp_gcs.recvfrom(65536)
            self.record.append((GCS, data))
            if self._ap_addr is not None:
                self._udp_ap.sendto(data, self._ap_addr)
        else:
            self._tcp(sel, what)

    def _tcp(self, sel: selectors.BaseSelector, what: str) -> None:
        assert self._ap_tcp is not None and self._harness_tcp is not None
        src, dst = (self._ap_tcp, self._harness_tcp) if what == "ap_tcp" else (self._harness_tcp, self._ap_tcp)
        data = src.recv(65536)
        if not data:
            sel.unregister(src)
            dst.shutdown(socket.SHUT_WR)
            return
        if what == "harness_tcp":
            self.record.append((SIM, data))
        dst.sendall(data)


def _capture(ftc_hil: Path, sitl: Path, scenario: Path) -> list[Frame]:
    sim_port, gcs_port = _free_port(socket.SOCK_STREAM), _free_port(socket.SOCK_DGRAM)
    proxy = Proxy(sim_port, gcs_port)
    with tempfile.TemporaryDirectory() as out:
        harness = subprocess.Popen([str(ftc_hil), "run", str(scenario), "--no-spawn", "--controller", "pidftppc",
                                    "--sim-port", str(sim_port), "--gcs-port", str(gcs_port),
                                    "--out", str(Path(out) / "run"), "--no-figures", "--no-progress"],
                                   stdout=subprocess.DEVNULL)
        autopilot = subprocess.Popen([str(sitl), "--sim-port", str(proxy.tcp_port), "--gcs-local-port",
                                      str(_free_port(socket.SOCK_DGRAM)), "--gcs-remote-port", str(proxy.udp_port)],
                                     stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            proxy.run(harness)
        finally:
            autopilot.terminate()
            autopilot.wait(timeout=10)
        if harness.returncode != 0:
            sys.exit(f"capture_seeds.py: the harness run failed (exit {harness.returncode})")
    sim = b"".join(data for link, data in proxy.record if link == SIM)
    sim_frames = iter(_frames(SIM, sim))
    # Arrival order: each TCP read is replaced by the frames it completed.
    frames: list[Frame] = []
    pending = 0
    for link, data in proxy.record:
        if link == GCS:
            frames.extend(_frames(GCS, data))
            continue
        pending += len(data)
        while True:
            f = next(sim_frames, None)
            if f is None:
                break
            frames.append(f)
            pending -= len(f.data)
            if pending <= 0:
                break
    return frames


def _encode(frames: list[Frame]) -> bytes:
    """Chunk format of mavlink_fuzz.cpp: consecutive frames of one link share a chunk (<= 255 bytes)."""
    out = bytearray()
    chunk = bytearray()
    link = SIM
    for f in frames:
        for k in range(0, len(f.data), 255):
            part = f.data[k:k + 255]
            if chunk and (f.link != link or len(chunk) + len(part) > 255):
                out += bytes([link, len(chunk)]) + chunk
                chunk = bytearray()
            link = f.link
            chunk += part
    if chunk:
        out += bytes([link, len(chunk)]) + chunk
    return bytes(out)


def _fit(frames: list[Frame]) -> bytes:
    while frames and len(_encode(frames)) > MAX_SEED_BYTES:
        frames = frames[:-1]
    return _encode(frames)


def _step_ends(frames: list[Frame]) -> list[int]:
    return [i + 1 for i, f in enumerate(frames) if f.link == SIM and f.msgid == MSG_HIL_SENSOR]


def mavlink_seeds(frames: list[Frame]) -> dict[str, bytes]:
    ends = _step_ends(frames)
    seeds = {"start": _fit(frames[:ends[START_STEPS - 1]])}
    seeds["gcs_only"] = _fit([f for f in frames if f.link == GCS])
    gcs_only = bytearray(seeds["gcs_only"])
    gcs_only[0] |= SIGNED_LINK  # the same traffic to a signed GCS link: its writes are refused
    seeds["gcs_only_signed_link"] = bytes(gcs_only)
    start_count = ends[START_STEPS - 1]
    commands = [i for i, f in enumerate(frames) if f.link == GCS and f.msgid in GCS_COMMANDS and i >= start_count]
    for n, i in enumerate(commands):
        before = [e for e in ends if e <= i][-STEPS_AROUND_COMMAND:]
        after = [e for e in ends if e > i][:STEPS_AROUND_COMMAND]
        if before and after:
            seeds[f"{GCS_COMMANDS[frames[i].msgid]}_{n}"] = _fit(frames[before[0]:after[-1]])
    return seeds


def _f32(v: float) -> bytes:
    return struct.pack("<f", v)


def core_seeds() -> dict[str, bytes]:
    """Programs in core_fuzz.cpp's format (field/param indices as that file and stack_params.cpp order them)."""
    def steps(n: int) -> bytes:
        out = b""
        while n > 0:
            k = min(n, 64)
            out += bytes([2 + 4 * (k - 1)])
            n -= k
        return out

    def field(index: int, v: float) -> bytes:
        return bytes([0, index]) + _f32(v)

    def param(index: int, v: float) -> bytes:
        return bytes([1, index]) + _f32(v)

    sp_mu, sp_alpha, sp_beta, dt = 18, 19, 20, 22
    ftc_ctrl, ftc_ref_omega = 0, 2
    seeds = {"trim": steps(250)}
    seeds["bank_step"] = steps(25) + field(sp_mu, 0.35) + steps(250)
    seeds["alpha_step"] = steps(25) + field(sp_alpha, 0.12) + steps(250)
    seeds["beta_step"] = steps(25) + field(sp_beta, 0.05) + steps(250)
    for c in range(5):
        seeds[f"controller_{c}"] = param(ftc_ctrl, float(c)) + steps(25) + field(sp_mu, 0.2) + steps(100)
    seeds["param_in_flight"] = steps(50) + param(ftc_ref_omega, 8.0) + field(dt, 0.02) + steps(100)
    seeds["reengage"] = steps(50) + bytes([3]) + field(sp_mu, -0.3) + steps(100)
    return seeds


def _write(out: Path, seeds: dict[str, bytes], fuzzer: Path) -> None:
    """Keeps, of the candidate seeds, those libFuzzer's merge finds new coverage in."""
    out.mkdir(parents=True, exist_ok=True)
    for old in out.iterdir():
        if not old.name.startswith("regress_"):
            old.unlink()
    with tempfile.TemporaryDirectory() as tmp:
        for name, data in seeds.items():
            (Path(tmp) / name).write_bytes(data)
        subprocess.run([str(fuzzer), "-merge=1", f"-max_len={MAX_SEED_BYTES}", str(out), tmp],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    kept = sorted(out.iterdir())
    print(f"{out.relative_to(REPO)}: {len(kept)} of {len(seeds)} candidate seeds, "
          f"{sum(f.stat().st_size for f in kept)} bytes")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--ftc-hil", type=Path, required=True, help="the harness's ftc-hil program")
    p.add_argument("--sitl", type=Path, required=True, help="the ftppc_sitl binary")
    p.add_argument("--fuzz-build", type=Path, required=True, help="build dir holding ftppc_fuzz_* (merge)")
    p.add_argument("--scenario", type=Path, default=REPO / "scenarios" / "paper.toml")
    args = p.parse_args(argv)
    frames = _capture(args.ftc_hil, args.sitl, args.scenario)
    _write(HERE / "corpus" / "mavlink", mavlink_seeds(frames), args.fuzz_build / "ftppc_fuzz_mavlink")
    _write(HERE / "corpus" / "core", core_seeds(), args.fuzz_build / "ftppc_fuzz_core")
    return 0


if __name__ == "__main__":
    sys.exit(main())
