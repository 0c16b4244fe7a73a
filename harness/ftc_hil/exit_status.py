"""The exit statuses of every ftc-hil command (docs/contracts.md), in one place."""
from __future__ import annotations

EXIT_PASSED = 0     # every criterion held
EXIT_FAILED = 1     # a criterion failed: a bound was left, a crash, divergence
EXIT_BAD_INPUT = 2  # bad input: one line naming the file and key; nothing run or written
EXIT_NOT_RUN = 3    # the run could not be carried out: no connection, the autopilot died, a silent link
