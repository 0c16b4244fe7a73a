"""Where the harness and the autopilot it spawned run: one shared CPU, or spread over all.

Lockstep is a strict ping-pong (harness and autopilot never compute at the same time), so one
shared CPU costs nothing and saves the cross-CPU wake-up of every exchange: on this 2-core VM
the paper run goes 62-76x real time on one CPU, 35-60x spread. But when another job holds that
CPU, the shared one drops to ~1.2 ms per step (3x real time), where spread keeps going; and on a
machine loaded on every CPU, spread is the faster (paired paper runs at load 6-8: 4.0-4.7 s
spread, 5.2-6.4 s shared). So the harness starts on the idlest CPU and, when a window of steps
is slow, tries the other placement, keeping whichever was faster: a placement measured slower
is tried again only after PROBE_WINDOWS windows, since the load may have moved.
Several lockstep pairs at once (a campaign's workers) each start on a CPU of their own
instead: started together, they would all find the same CPU idlest, and two pairs sharing
one run at half speed each, too little to count as a slow window.
Scheduling only: the simulated results do not depend on it.
"""
from __future__ import annotations

import os
import time

SLOW_STEP_US = 250.0   # a window slower than this per step changes the placement
IDLE_WINDOW_S = 0.02   # the shortest span idle ticks are compared over (/proc/stat counts in 10 ms)
PROBE_WINDOWS = 8      # windows in one placement after which the other's speed counts as unknown


def _idle_ticks() -> dict[int, int]:
    ticks = {}
    with open("/proc/stat") as f:
        for line in f:
            if line.startswith("cpu") and line[3].isdigit():
                name, *values = line.split()
                ticks[int(name[3:])] = int(values[3]) + int(values[4])  # idle + iowait
    return ticks


def _sample() -> dict[int, int] | None:
    try:
        return _idle_ticks()
    except (OSError, ValueError, IndexError):
        return None


def _idlest(allowed: set[int], before: dict[int, int] | None, after: dict[int, int] | None) -> int:
    if before is None or after is None:
        return max(allowed)
    return max(sorted(allowed), key=lambda c: after.get(c, 0) - before.get(c, 0))


def idlest_cpu(allowed: set[int], window_s: float = IDLE_WINDOW_S) -> int:
    """The allowed CPU that was idle longest over a short window."""
    before = _sample()
    time.sleep(window_s)
    return _idlest(allowed, before, _sample())


class CpuPlacement:
    """Affinity of this process and of one child; every change is undone by restore().

    preferred: the CPU the first pin() takes (when allowed) without comparing idle times; later
    pins, after a slow window, take the idlest as usual."""

    def __init__(self, preferred: int | None = None) -> None:
        try:
            self._allowed: set[int] | None = os.sched_getaffinity(0)
        except (AttributeError, OSError):
            self._allowed = None
        self._preferred = preferred if self._allowed is not None and preferred in self._allowed else None
        self._child: int | None = None
        self.pinned = False
        self.changes = 0
        # The last window's wall time per step in each placement (key: pinned), None = unknown.
        self._us_per_step: dict[bool, float | None] = {True: None, False: None}
        self._windows_here = 0
        # Idle ticks are compared from here to the next pin(): the work in between (set-up, a
        # window of steps) is the waiting time, so a pin waits only if that was under IDLE_WINDOW_S.
        self._ticks, self._ticks_at_s = _sample(), time.monotonic()

    def pin(self) -> None:
        """This process (and the child, if set) on the preferred CPU the first time, else on the
        allowed CPU idlest since the last sample."""
        if self._allowed is None or len(self._allowed) < 2:
            return
        if self._preferred is not None:
            self._set({self._preferred})
            self._preferred = None
            self._ticks, self._ticks_at_s = _sample(), time.monotonic()
            self.pinned = True
            return
        short_s = IDLE_WINDOW_S - (time.monotonic() - self._ticks_at_s)
        if short_s > 0:
            time.sleep(short_s)
        before, self._ticks, self._ticks_at_s = self._ticks, _sample(), time.monotonic()
        self._set({_idlest(self._allowed, before, self._ticks)})
        self.pinned = True

    def attach(self, child_pid: int) -> None:
        self._child = child_pid

    def adapt(self, us_per_step: float) -> None:
        """Called after each window of steps: a slow window tries the other placement, unless
        that one was measured slower within the last PROBE_WINDOWS windows."""
        if self._allowed is None or len(self._allowed) < 2:
            return
        self._us_per_step[self.pinned] = us_per_step
        self._windows_here += 1
        other_us = self._us_per_step[not self.pinned] if self._windows_here < PROBE_WINDOWS else None
        if us_per_step <= SLOW_STEP_US or (other_us is not None and other_us >= us_per_step):
            return
        if self.pinned:
            self._set(self._allowed)
            self.pinned = False
        else:
            self.pin()
        self._windows_here = 0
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
