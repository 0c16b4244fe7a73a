"""CPU placement of the lockstep pair: shared CPU first, switched when a window is slow to the faster
placement, always restored."""
from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest
from test_hil_support import cpu_ticks as _cpu_ticks

from ftc_hil.autopilot.cpu_placement import PROBE_WINDOWS, SLOW_STEP_US, CpuPlacement, idlest_cpu

ALLOWED = os.sched_getaffinity(0)
pytestmark = pytest.mark.skipif(len(ALLOWED) < 2, reason="needs at least two CPUs")


def test_pin_adapt_restore() -> None:
    placement = CpuPlacement()
    try:
        placement.pin()
        assert placement.pinned and len(os.sched_getaffinity(0)) == 1
        placement.adapt(SLOW_STEP_US / 2)                  # fast enough: nothing changes
        assert placement.pinned and placement.changes == 0
        placement.adapt(SLOW_STEP_US * 4)                  # slow on the shared CPU: spread
        assert not placement.pinned and os.sched_getaffinity(0) == ALLOWED
        placement.adapt(SLOW_STEP_US * 8)                  # slower spread: back to one CPU
        assert placement.pinned and placement.changes == 2
    finally:
        placement.restore()
    assert os.sched_getaffinity(0) == ALLOWED


@pytest.mark.parametrize("cpu", sorted(ALLOWED))
def test_a_preferred_cpu_is_the_first_pin(cpu: int) -> None:
    """A campaign worker's pair starts on the worker's own CPU, whatever is idlest; after a slow
    window it is placed as any other pair."""
    placement = CpuPlacement(preferred=cpu)
    try:
        placement.pin()
        assert placement.pinned and os.sched_getaffinity(0) == {cpu}
        placement.adapt(SLOW_STEP_US * 4)
        assert not placement.pinned and os.sched_getaffinity(0) == ALLOWED
    finally:
        placement.restore()
    assert os.sched_getaffinity(0) == ALLOWED


def test_a_slower_placement_waits_before_it_is_tried_again() -> None:
    placement = CpuPlacement()
    try:
        placement.pin()
        placement.adapt(SLOW_STEP_US * 4)                  # slow shared: spread
        assert not placement.pinned
        for _ in range(PROBE_WINDOWS - 1):                 # slow spread, but faster than shared was
            placement.adapt(SLOW_STEP_US * 2)
            assert not placement.pinned and placement.changes == 1
        placement.adapt(SLOW_STEP_US * 2)                  # shared's figure is stale now: tried again
        assert placement.pinned and placement.changes == 2
        placement.adapt(SLOW_STEP_US * 3)                  # slower than spread was: spread again
        assert not placement.pinned and placement.changes == 3
    finally:
        placement.restore()
    assert os.sched_getaffinity(0) == ALLOWED


def test_a_preferred_cpu_outside_the_allowed_is_ignored() -> None:
    placement = CpuPlacement(preferred=max(ALLOWED) + 1)
    try:
        placement.pin()
        assert placement.pinned and len(os.sched_getaffinity(0)) == 1
    finally:
        placement.restore()


def test_idlest_cpu_avoids_a_busy_cpu() -> None:
    """A CPU kept busy by a spinning process shows no idle ticks, so it is never the idlest:
    the highest allowed CPU is made busy, and on a tie (the other CPUs busy too) idlest_cpu
    returns the lowest, so the busy one is never the answer."""
    busy_cpu = max(ALLOWED)
    spinner = subprocess.Popen([sys.executable, "-c", "while True: pass"],
                               preexec_fn=lambda: os.sched_setaffinity(0, {busy_cpu}))
    try:
        deadline = time.monotonic() + 5.0
        while _cpu_ticks(spinner.pid) < 5 and time.monotonic() < deadline:   # spinning for 50 ms
            time.sleep(0.01)
        assert _cpu_ticks(spinner.pid) >= 5, "the spinner did not run"
        chosen = idlest_cpu(ALLOWED, window_s=0.1)
    finally:
        spinner.kill()
        spinner.wait(5)
    assert chosen in ALLOWED and chosen != busy_cpu
