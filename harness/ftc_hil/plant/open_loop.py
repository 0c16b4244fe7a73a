"""`make open-loop`: fly the trimmed airframe open loop and record it (the plant on its own).

    python -m ftc_hil.plant.open_loop --out DIR [--duration-s 60]

Writes DIR/log.csv (one row per 4 ms lockstep step, SI units, header row) and
DIR/open_loop.png. Exit status: 0 done, 2 bad input, 3 the plant could not be run.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ftc_hil.plant.airframe import AEROSONDE
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig
from ftc_hil.plant.state import PlantError, PlantState
from ftc_hil.plant.trim import TrimError, TrimResult
from ftc_hil.plant.wind_axes import wind_axes_angles
from ftc_hil.run import log_csv

LOCKSTEP_HZ = 250
PLANT_HZ = 1000.0
EXIT_BAD_INPUT = 2
EXIT_RUN_FAILED = 3
COLUMNS = ("time_s", "mu_rad", "alpha_rad", "beta_rad", "chi_rad", "gamma_rad", "airspeed_mps",
           "p_radps", "q_radps", "r_radps", "phi_rad", "theta_rad", "psi_rad",
           "lat_deg", "lon_deg", "alt_msl_m", "vel_n_mps", "vel_e_mps", "vel_d_mps",
           "aileron_cmd_rad", "elevator_cmd_rad", "rudder_cmd_rad",
           "aileron_rad", "elevator_rad", "rudder_rad", "throttle", "density_kgpm3")


@dataclass(frozen=True)
class JobConfig:
    out_dir: Path
    duration_s: float = 60.0
    initial: InitialCondition = InitialCondition()


def _fly(cfg: JobConfig) -> tuple[TrimResult, dict[str, np.ndarray]]:
    """Trim, then hold the trim controls for the duration; one row per lockstep tick, from t = 0."""
    plant = JsbsimPlant(PlantConfig(rate_hz=PLANT_HZ))
    trim = plant.start(cfg.initial)
    controls = trim.norm_controls(AEROSONDE.surface_limit_rad)
    steps_per_tick = round(PLANT_HZ / LOCKSTEP_HZ)
    states = [plant.state()]
    for _ in range(round(cfg.duration_s * LOCKSTEP_HZ)):
        plant.set_controls(*controls)
        plant.step(steps_per_tick)
        states.append(plant.state())
    lim = AEROSONDE.surface_limit_rad
    return trim, _columns(states, (controls[0] * lim, controls[1] * lim, controls[2] * lim))


def _columns(states: list[PlantState], cmd_rad: tuple[float, float, float]) -> dict[str, np.ndarray]:
    """The log's columns (COLUMNS), SI; the wind-axes angles by the judge's reconstruction."""
    def arr(field: str) -> np.ndarray:
        return np.array([getattr(s, field) for s in states], dtype=float)

    q, v, wind = arr("q_body_to_ned"), arr("vel_ned_mps"), arr("wind_ned_mps")
    w = wind_axes_angles(q, v, wind)
    rates, euler, surfaces = arr("rates_body_radps"), arr("euler_rad"), arr("surfaces_rad")
    n = len(states)
    cols = {
        "time_s": arr("time_s"), "mu_rad": w.mu_rad, "alpha_rad": w.alpha_rad, "beta_rad": w.beta_rad,
        "chi_rad": w.chi_rad, "gamma_rad": w.gamma_rad, "airspeed_mps": w.airspeed_mps,
        "p_radps": rates[:, 0], "q_radps": rates[:, 1], "r_radps": rates[:, 2],
        "phi_rad": euler[:, 0], "theta_rad": euler[:, 1], "psi_rad": euler[:, 2],
        "lat_deg": arr("lat_deg"), "lon_deg": arr("lon_deg"), "alt_msl_m": arr("alt_msl_m"),
        "vel_n_mps": v[:, 0], "vel_e_mps": v[:, 1], "vel_d_mps": v[:, 2],
        "aileron_cmd_rad": np.full(n, cmd_rad[0]), "elevator_cmd_rad": np.full(n, cmd_rad[1]),
        "rudder_cmd_rad": np.full(n, cmd_rad[2]),
        "aileron_rad": surfaces[:, 0], "elevator_rad": surfaces[:, 1], "rudder_rad": surfaces[:, 2],
        "throttle": arr("throttle"), "density_kgpm3": arr("density_kgpm3"),
    }
    assert tuple(cols) == COLUMNS
    return cols


def _plot(path: Path, col: dict[str, np.ndarray], trim: TrimResult) -> None:
    # matplotlib loads only when the figure is drawn (about a second of CPU)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = col["time_s"]
    fig, ax = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    ax[0].plot(t, col["airspeed_mps"])
    ax[0].set_ylabel("airspeed [m/s]")
    ax[1].plot(t, np.degrees(col["alpha_rad"]), label="alpha")
    ax[1].axhline(math.degrees(trim.alpha_rad), color="k", lw=0.5, ls="--", label="trim")
    ax[1].set_ylabel("alpha [deg]")
    ax[1].legend(loc="best")
    ax[2].plot(t, col["alt_msl_m"])
    ax[2].set_ylabel("altitude MSL [m]")
    ax[3].plot(t, np.degrees(col["mu_rad"]), label="mu")
    ax[3].plot(t, np.degrees(col["beta_rad"]), label="beta")
    ax[3].set_ylabel("[deg]")
    ax[3].set_xlabel("time [s]")
    ax[3].legend(loc="best")
    for a in ax:
        a.grid(True, lw=0.3)
        a.ticklabel_format(axis="y", useOffset=False)
    fig.suptitle(f"Open loop at trim: {trim.airspeed_mps:g} m/s, {trim.altitude_m:g} m, alpha "
                 f"{math.degrees(trim.alpha_rad):.3f} deg, elevator {math.degrees(trim.elevator_rad):.3f} deg, "
                 f"throttle {trim.throttle:.4f}", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _parse(argv: list[str] | None) -> JobConfig:
    parser = argparse.ArgumentParser(prog="ftc_hil.plant.open_loop", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="output directory (created)")
    parser.add_argument("--duration-s", type=float, default=60.0, help="simulated seconds (default 60)")
    args = parser.parse_args(argv)
    if not (math.isfinite(args.duration_s) and 0 < args.duration_s <= 3600):
        raise ValueError(f"--duration-s = {args.duration_s!r}: must be in (0, 3600]")
    if args.out.exists() and not args.out.is_dir():
        raise ValueError(f"--out = {str(args.out)!r}: exists and is not a directory")
    return JobConfig(out_dir=args.out, duration_s=args.duration_s)


def main(argv: list[str] | None = None) -> int:
    try:
        cfg = _parse(argv)
    except ValueError as e:
        print(f"ftc_hil.plant.open_loop: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        trim, cols = _fly(cfg)
    except (PlantError, TrimError) as e:
        print(f"ftc_hil.plant.open_loop: {e}", file=sys.stderr)
        return EXIT_RUN_FAILED
    cfg.out_dir.mkdir(parents=True, exist_ok=True)
    # write beside the targets, then rename: a crash never leaves half a log
    with tempfile.TemporaryDirectory(dir=cfg.out_dir, prefix=".open_loop-") as tmp:
        log_csv.write(Path(tmp) / "log.csv", cols, list(COLUMNS))
        _plot(Path(tmp) / "open_loop.png", cols, trim)
        for name in ("log.csv", "open_loop.png"):
            os.replace(Path(tmp) / name, cfg.out_dir / name)
    dv = np.abs(cols["airspeed_mps"] - trim.airspeed_mps).max()
    da = np.degrees(np.abs(cols["alpha_rad"] - trim.alpha_rad).max())
    dh = np.abs(cols["alt_msl_m"] - trim.altitude_m).max()
    print(f"open_loop_duration {cols['time_s'][-1]:.6g} s")
    print(f"open_loop_max_airspeed_dev {dv:.6g} m/s")
    print(f"open_loop_max_alpha_dev {da:.6g} deg")
    print(f"open_loop_max_altitude_dev {dh:.6g} m")
    print(f"wrote {cfg.out_dir / 'log.csv'} and {cfg.out_dir / 'open_loop.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
