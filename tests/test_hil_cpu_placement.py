"""CPU placement of the lockstep pair: shared CPU first, switched when a window is slow, always restored."""
from __future__ import annotations

import os

import pytest

from ftc_hil.cpu_placement import SLOW_STEP_US, CpuPlacement, idlest_cpu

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
        placement.adapt(SLOW_STEP_US * 4)                  # slow spread too: back to one CPU
        assert placement.pinned and placement.changes == 2
    finally:
        placement.restore()
    assert os.sched_getaffinity(0) == ALLOWED


def test_idlest_cpu_is_allowed() -> None:
    assert idlest_cpu(ALLOWED) in ALLOWED
