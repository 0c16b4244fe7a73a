"""The judge's own reference: the scenario's commands through the reference-shaper law.

The judge never takes the tracked reference x1d from the controller under test. It shapes the
scenario's commanded (mu, alpha, beta) itself, by the same law the core's ReferenceShaper
applies (px4_module/src/modules/ftppc_control/core/reference_shaper.cpp): per axis a critically
damped second-order filter x'' = w^2 (r - x) - 2 w x', started at the first command with zero
rate and integrated by semi-implicit Euler, x1d at a step being the state before that step's
update. The arithmetic is single precision in the core's order, so for an autopilot that runs
the core on the same commands (ftppc_sitl) the two agree to float precision
(tests/test_reference.py checks it against a real ftppc_sitl).

Shaping is a sequential float32 recursion (a tenth of a second for 60 s of changing commands);
once the filter's state is one its step maps to itself, bit for bit, the rest of the held
command is filled in without stepping. The runs of a campaign mostly share their commands: a
process keeps the last few results, keyed by the exact commands, w and step, and hands out
copies. x1d at a step depends only on the commands
up to it, so the judge shapes a run's whole command schedule and cuts it to the steps flown:
a run that ends early reuses the schedule's result.

The natural frequency w is the scenario's `params.FTC_REF_OMEGA` when it sets one, else the
default of the module's parameter file, which the PX4 module is built from and which
tests/test_px4_params.py keeps equal to the core's table. The runner sends w to every
autopilot, so the controller under test is asked to shape the same way.
"""
from __future__ import annotations

from collections import OrderedDict
from functools import cache
from pathlib import Path

import numpy as np
import yaml

from ftc_hil import paths
from ftc_hil.scenario.spec import Scenario

OMEGA_PARAM = "FTC_REF_OMEGA"
MODULE_YAML = paths.REPO_ROOT / "px4_module" / "src" / "modules" / "ftppc_control" / "module.yaml"
# The core limits its step to this range (ControlStack::update) before the shaper sees it.
DT_MIN_S, DT_MAX_S = 1e-4, 0.1
SHAPED_KEPT = 4                        # shaped schedules a process keeps (about 0.5 MB each for 60 s)
_shaped: OrderedDict[tuple[bytes, float, int], np.ndarray] = OrderedDict()


@cache
def module_default(name: str, module_yaml: Path = MODULE_YAML) -> float:
    """A parameter's default as the module's parameter file gives it."""
    # libyaml's parser where PyYAML has it (the same document, a tenth of the time: a campaign
    # worker's first run reads this file), else PyYAML's own
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    doc = yaml.load(module_yaml.read_text(encoding="utf-8"), Loader=loader)
    for group in doc.get("parameters", []):
        definitions = group.get("definitions", {})
        if name in definitions:
            return float(definitions[name]["default"])
    raise KeyError(f"{module_yaml}: no parameter {name}")


def omega_radps(scenario: Scenario) -> float:
    """The shaper's natural frequency for this scenario."""
    for name, value in scenario.params:
        if name == OMEGA_PARAM:
            return value
    return module_default(OMEGA_PARAM)


def step_dt_s(dt_us: int) -> np.float32:
    """The controller step as the core computes it from two sensor timestamps (float, clamped)."""
    dt = np.float32(dt_us) * np.float32(1e-6)
    return np.float32(min(max(dt, np.float32(DT_MIN_S)), np.float32(DT_MAX_S)))


def shape(commands_rad: np.ndarray, omega: float, dt_us: int) -> np.ndarray:
    """x1d (N, 3) rad for commands (N, 3) rad given at every step, in the core's float arithmetic."""
    cmd = np.asarray(commands_rad, dtype=np.float32).reshape(-1, 3)
    key = (cmd.tobytes(), float(omega), int(dt_us))
    kept = _shaped.get(key)
    if kept is None:
        kept = _shaped[key] = _shape(cmd, omega, dt_us)
        while len(_shaped) > SHAPED_KEPT:
            _shaped.popitem(last=False)
    else:
        _shaped.move_to_end(key)
    return kept.copy()


def _shape(cmd: np.ndarray, omega: float, dt_us: int) -> np.ndarray:
    out = np.empty(cmd.shape, dtype=np.float64)
    if cmd.shape[0] == 0:
        return out
    w = np.float32(omega)
    w_sq, two_w = w * w, np.float32(2.0) * w
    dt = step_dt_s(dt_us)
    for i in range(cmd.shape[1]):
        out[:, i] = _shape_axis(np.ascontiguousarray(cmd[:, i]), w_sq, two_w, dt)
    return out


def _shape_axis(cmd: np.ndarray, w_sq: np.float32, two_w: np.float32, dt: np.float32) -> np.ndarray:
    """One axis in float32 scalars (the axes never mix: each element of the core's vector
    arithmetic is this scalar arithmetic, and scalars cost a fraction of 3-vectors a step)."""
    n = cmd.shape[0]
    out = np.empty(n, dtype=np.float64)
    # The steps at which the command changes, then n: a held command lasts to the next of them.
    held_until = [*(np.flatnonzero(cmd[1:] != cmd[:-1]) + 1).tolist(), n]
    hold = 0
    x, v = cmd[0], np.float32(0.0)
    k = 0
    while k < n:
        acc = (cmd[k] - x) * w_sq - v * two_w
        out[k] = x
        v_next = v + acc * dt
        x_next = x + v_next * dt
        if x_next == x and v_next == v and x_next.tobytes() == x.tobytes() and v_next.tobytes() == v.tobytes():
            # A state the step maps to itself, bit for bit, stays while the command holds: every
            # step up to the next change gives the same x (most of a run between manoeuvres).
            while held_until[hold] <= k:
                hold += 1
            out[k + 1:held_until[hold]] = x
            k = held_until[hold]
            continue
        v, x = v_next, x_next
        k += 1
    return out


def scenario_reference(scenario: Scenario, commands: list[tuple[float, float, float, float]],
                       dt_us: int, steps: int | None = None) -> np.ndarray:
    """The reference the judge holds the run to: (steps, 3) rad (every command's step when steps
    is None), from the scenario alone."""
    cmd = np.asarray(commands, dtype=float).reshape(-1, 4)[:, :3]
    return shape(cmd, omega_radps(scenario), dt_us)[:steps]
