"""Figures like the paper's Figs. 3-5, for one run or several controllers overlaid.

angles.png: mu, alpha, beta with their references; errors.png: the three errors with the
prescribed bounds shaded; deflections.png: aileron, elevator, rudder commanded vs applied.
Fault times are marked on every panel.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from ftc_hil.scenario.spec import AXES, Scenario

AXIS_LABEL = {"mu": r"$\mu$ (deg)", "alpha": r"$\alpha$ (deg)", "beta": r"$\beta$ (deg)"}
SURFACE_LABEL = (("da", "aileron (deg)"), ("de", "elevator (deg)"), ("dr", "rudder (deg)"))
FIGURE_NAMES = ("angles.png", "errors.png", "deflections.png")


def _mark_faults(ax: Axes, scenario: Scenario) -> None:
    for f in scenario.faults:
        ax.axvline(f.time_s, color="0.4", lw=0.8, ls=":")
        ax.text(f.time_s, 1.0, f" {f.surface} {f.type}", transform=ax.get_xaxis_transform(),
                fontsize=6, va="top", ha="left", color="0.3")


def _save(fig: Figure, path: Path) -> None:
    fig.tight_layout()
    # Fixed metadata: the PNG does not carry the matplotlib version or a date.
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


def plot(out_dir: Path, scenario: Scenario, runs: list[tuple[str, dict[str, np.ndarray]]]) -> list[Path]:
    """runs: (label, columns of log.csv) per controller. Returns the files written."""
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    paths = [out_dir / n for n in FIGURE_NAMES]

    fig, axs = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    for ax, a in zip(axs, AXES, strict=True):
        for k, (label, c) in enumerate(runs):
            ax.plot(c["time_s"], np.degrees(c[f"{a}_rad"]), color=colours[k % 10], lw=1.0, label=label)
        t0 = runs[0][1]["time_s"]
        ax.plot(t0, np.degrees(runs[0][1][f"{a}_ref_rad"]), color="k", lw=0.8, ls="--", label="reference")
        ax.set_ylabel(AXIS_LABEL[a])
        _mark_faults(ax, scenario)
    axs[0].legend(fontsize=7, loc="best")
    axs[-1].set_xlabel("time (s)")
    fig.suptitle(f"{scenario.run.name}: attitude tracking", fontsize=9)
    _save(fig, paths[0])

    fig, axs = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    for ax, a in zip(axs, AXES, strict=True):
        c0 = runs[0][1]
        ax.fill_between(c0["time_s"], np.degrees(c0[f"{a}_lower_rad"]), np.degrees(c0[f"{a}_upper_rad"]),
                        color="tab:green", alpha=0.15, lw=0, label="prescribed bounds")
        for k, (label, c) in enumerate(runs):
            ax.plot(c["time_s"], np.degrees(c[f"{a}_err_rad"]), color=colours[k % 10], lw=0.9, label=label)
        lim = 2.5 * float(np.degrees(max(np.max(c0[f"{a}_upper_rad"]), -np.min(c0[f"{a}_lower_rad"]))))
        ax.set_ylim(-lim, lim)
        ax.set_ylabel(f"error {AXIS_LABEL[a]}")
        _mark_faults(ax, scenario)
    axs[0].legend(fontsize=7, loc="best")
    axs[-1].set_xlabel("time (s)")
    fig.suptitle(f"{scenario.run.name}: tracking errors and prescribed bounds", fontsize=9)
    _save(fig, paths[1])

    fig, axs = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    for ax, (key, ylabel) in zip(axs, SURFACE_LABEL, strict=True):
        for k, (label, c) in enumerate(runs):
            ax.plot(c["time_s"], np.degrees(c[f"{key}_cmd_rad"]), color=colours[k % 10], lw=0.9,
                    label=f"{label} commanded")
            ax.plot(c["time_s"], np.degrees(c[f"{key}_applied_rad"]), color=colours[k % 10], lw=0.9, ls="--",
                    label=f"{label} applied")
        ax.set_ylabel(ylabel)
        _mark_faults(ax, scenario)
    axs[0].legend(fontsize=6, loc="lower left", ncol=len(runs))
    axs[-1].set_xlabel("time (s)")
    fig.suptitle(f"{scenario.run.name}: surface deflections, commanded (solid) and applied (dashed)", fontsize=9)
    _save(fig, paths[2])
    return paths
