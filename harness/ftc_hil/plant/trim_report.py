"""`python -m ftc_hil.plant.trim_report [--airspeed-mps 25] [--altitude-m 300] [--gamma-deg 0]`:
both trims of the airframe, eq. 5 at the book's density and JSBSim at its atmosphere.

It lives apart from `trim` because it flies the JSBSim plant, which itself uses `trim`.
"""
from __future__ import annotations

import argparse
import math
import sys

from ftc_hil.plant.airframe import AEROSONDE, RHO_BOOK_KGPM3
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig
from ftc_hil.plant.trim import TrimError, trim_eq5


def main(argv: list[str] | None = None) -> int:
    """Print both trims as NAME VALUE UNIT; exit 3 if either has no trim."""
    parser = argparse.ArgumentParser(prog="ftc_hil.plant.trim_report", description="trim the airframe")
    parser.add_argument("--airspeed-mps", type=float, default=25.0)
    parser.add_argument("--altitude-m", type=float, default=300.0)
    parser.add_argument("--gamma-deg", type=float, default=0.0)
    args = parser.parse_args(argv)
    gamma = math.radians(args.gamma_deg)
    try:
        book = trim_eq5(AEROSONDE, args.airspeed_mps, gamma, RHO_BOOK_KGPM3)
        plant = JsbsimPlant(PlantConfig())
        jsb = plant.start(InitialCondition(airspeed_mps=args.airspeed_mps, altitude_m=args.altitude_m, gamma_rad=gamma))
    except TrimError as e:
        print(f"ftc_hil.plant.trim_report: {e}", file=sys.stderr)
        return 3
    for tag, r in (("eq5_book_rho", book), ("jsbsim", jsb)):
        print(f"trim_{tag}_density {r.density_kgpm3:.6g} kg/m^3")
        print(f"trim_{tag}_alpha {math.degrees(r.alpha_rad):.6g} deg")
        print(f"trim_{tag}_elevator {math.degrees(r.elevator_rad):.6g} deg")
        print(f"trim_{tag}_throttle {r.throttle:.6g} 1")
        print(f"trim_{tag}_aileron {math.degrees(r.aileron_rad):.3g} deg")
        print(f"trim_{tag}_rudder {math.degrees(r.rudder_rad):.3g} deg")
    if jsb.jsbsim_trimmer is not None:  # JSBSim's own trimmer, before the Newton polish
        alpha, elevator, throttle = jsb.jsbsim_trimmer
        print(f"trim_jsbsim_trimmer_alpha {math.degrees(alpha):.6g} deg")
        print(f"trim_jsbsim_trimmer_elevator {math.degrees(elevator):.6g} deg")
        print(f"trim_jsbsim_trimmer_throttle {throttle:.6g} 1")
    print(f"trim_jsbsim_method {jsb.method}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
