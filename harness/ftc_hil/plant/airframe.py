"""The airframe's numbers: the paper's eq. 5 model form with the public Aerosonde numbers.

Source: docs/airframe.md (Beard & McLain, *Small Unmanned Aircraft*,
1st ed.). The JSBSim airframe `jsbsim_aircraft/aircraft/ftc_aerosonde/ftc_aerosonde.xml`
carries the same numbers; tests/test_plant_conformance.py checks one against the other.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

# The book's constant density; JSBSim's standard atmosphere gives its own at altitude.
RHO_BOOK_KGPM3 = 1.2682
SURFACE_LIMIT_RAD = math.radians(25.0)  # +-25 deg on aileron, elevator, rudder (norm 1 = 25 deg)
STANDARD_GRAVITY_MPS2 = 9.80665


@dataclass(frozen=True)
class InertiaTerms:
    """Stevens & Lewis c1..c9 (paper eq. 1), with G = Jx Jz - Jxz^2."""

    gamma: float
    c1: float
    c2: float
    c3: float
    c4: float
    c5: float
    c6: float
    c7: float
    c8: float
    c9: float


@dataclass(frozen=True)
class AirframeParams:
    """Mass, geometry, eq. 5 coefficients (angles in rad) and the propeller model."""

    mass_kg: float = 13.5
    jx_kgm2: float = 0.8244
    jy_kgm2: float = 1.135
    jz_kgm2: float = 1.759
    jxz_kgm2: float = 0.1204  # integral of x z dm (JSBSim: negated_crossproduct_inertia="false")
    wing_area_m2: float = 0.55
    span_m: float = 2.8956
    chord_m: float = 0.18994
    # eq. 5 coefficients
    CL0: float = 0.28
    CLa: float = 3.45
    CD0: float = 0.04552
    CDa: float = 0.04482
    CDa2: float = 0.27614
    CY0: float = 0.0
    CYb: float = -0.98
    Cl0: float = 0.0
    Clb: float = -0.12
    Clp: float = -0.26
    Clr: float = 0.14
    Clda: float = 0.08
    Cldr: float = 0.105
    Cm0: float = -0.02338
    Cma: float = -0.38
    Cmq: float = -3.6
    Cmde: float = -0.5
    Cn0: float = 0.0
    Cnb: float = 0.25
    Cnp: float = 0.022
    Cnr: float = -0.35
    Cnda: float = 0.06
    Cndr: float = -0.032
    # propeller: T = 0.5 rho S_prop C_prop ((k_motor dt)^2 - V^2), along body x through the CG
    prop_area_m2: float = 0.2027
    prop_coeff: float = 1.0
    motor_k_mps: float = 80.0
    surface_limit_rad: float = SURFACE_LIMIT_RAD

    def inertia_terms(self) -> InertiaTerms:
        jx, jy, jz, jxz = self.jx_kgm2, self.jy_kgm2, self.jz_kgm2, self.jxz_kgm2
        g = jx * jz - jxz**2
        return InertiaTerms(
            gamma=g,
            c1=((jy - jz) * jz - jxz**2) / g,
            c2=(jx - jy + jz) * jxz / g,
            c3=jz / g,
            c4=jxz / g,
            c5=(jz - jx) / jy,
            c6=jxz / jy,
            c7=1.0 / jy,
            c8=(jx * (jx - jy) + jxz**2) / g,
            c9=jx / g,
        )


AEROSONDE = AirframeParams()
