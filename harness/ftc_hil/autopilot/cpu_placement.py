"""Where the harness and the autopilot it spawned run: one shared CPU, or spread over all.

Lockstep is a strict ping-pong (harness and autopilot never compute at the same time), so one
shared CPU costs nothing and saves the cross-CPU wake-up of every exchange: on this 2-core VM
the paper run goes 62-76x real time on one CPU, 35-60x spread. But when another job holds that
CPU, the shared one drops to ~1.2 ms per step (3x real time), where spread keeps going. So the
harness starts on the idlest CPU and changes placement whenever a window of steps is slow.
Scheduling only: the simulated results do not depend on it.
"""
from __future__ import annotations

import os
import time

SLOW_STEP_US = 250.0   # a window slower than this per step changes the placement


def _idle_ticks() -> dict[int, int]:
    ticks = {}
    with open("/proc/stat") as f:
        for line in f:
            if line.startswith("cpu") and line[3].isdigit():
                name, *values = line.split()
                ticks[int(name[3:])] = int(values[3]) + int(values[4])  # idle + iowait
    return ticks


def idlest_cpu(allowed: set[int], window_s: float = 0.02) -> int:
    """The allowed CPU that was idle longest over a short window."""
    try:
        before = _idle_ticks()
        time.sleep(window_s)
        after = _idle_ticks()
    except (OSError, ValueError, IndexError):
        return max(allowed)
    return max(sorted(allowed), key=lambda c: after.get(c, 0) - before.get(c, 0))


class CpuPlacement:
    """Affinity of this process and of one child; every change is undone by restore()."""

    def __init__(self) -> None:
        try:
            self._allowed: set[int] | None = os.sched_getaffinity(0)
        except (AttributeError, OSError):
            self._allowed = None
        self._child: int | None = None
        self.pinned = False
        self.changes = 0

    def pin(self) -> None:
        """This process (and the child, if set) on the idlest allowed CPU."""
        if self._allowed is None or len(self._allowed) < 2:
            return
        self._set({idlest_cpu(self._allowed)})
        self.pinned = True

    def attach(self, child_pid: int) -> None:
        self._child = child_pid

    def adapt(self, us_per_step: float) -> None:
        """Called after each window of steps: a slow window switches between shared and spread."""
        if self._allowed is None or len(self._allowed) < 2 or us_per_step <= SLOW_STEP_US:
            return
        if self.pinned:
            self._set(self._allowed)
            self.pinned = False
        else:
            self.pin()
        self.changes += 1

    def restore(self) -> None:
        if self._allowed is not None and self.pinned:
            self._set(self._allowed)
            self.pinned = False

    def _set(self, cpus: set[int]) -> None:
        for pid in (0, self._child):
            if pid is None:
                continue
            try:
                os.sched_setaffinity(pid, cpus)
            except OSError:
                pass  # the child may have exited: the run loop reports that
