"""Plant-side fault points (paper eq. 13, u = rho u0 + b), the +-25 deg limit, and JSBSim's
own stuck / zero malfunctions, seen on the applied surface positions and on the dynamics."""
from __future__ import annotations

import math

import pytest

from ftc_hil.plant import plant_model
from ftc_hil.plant.airframe import AEROSONDE
from ftc_hil.plant.jsbsim_plant import SURFACES, InitialCondition, JsbsimPlant, PlantConfig

LIM = math.radians(25.0)


@pytest.fixture()
def plant() -> JsbsimPlant:
    p = JsbsimPlant(PlantConfig())
    p.start(InitialCondition())
    return p


def _applied(plant: JsbsimPlant, cmd: tuple[float, float, float]) -> tuple[float, float, float]:
    plant.set_controls(*cmd, 0.3)
    plant.step(1)
    return plant.state().surfaces_rad


def test_norm_to_rad_scale_is_25_deg(plant) -> None:
    got = _applied(plant, (0.4, -0.2, 0.6))
    assert got == pytest.approx((0.4 * LIM, -0.2 * LIM, 0.6 * LIM), abs=1e-12)


@pytest.mark.parametrize("index,surface", list(enumerate(SURFACES)))
def test_effectiveness_and_bias(plant, index, surface) -> None:
    plant.set_surface_fault(surface, 0.5, math.radians(2.0))
    cmd = [0.4, -0.2, 0.6]
    got = _applied(plant, tuple(cmd))
    for i in range(3):
        want = 0.5 * cmd[i] * LIM + math.radians(2.0) if i == index else cmd[i] * LIM
        assert got[i] == pytest.approx(want, abs=1e-12)
    plant.set_surface_fault(surface, 1.0, 0.0)  # cleared
    assert _applied(plant, tuple(cmd))[index] == pytest.approx(cmd[index] * LIM, abs=1e-12)


def test_applied_deflection_clips_at_25_deg(plant) -> None:
    plant.set_surface_fault("aileron", 1.0, math.radians(10.0))
    assert _applied(plant, (0.9, 0.0, 0.0))[0] == pytest.approx(LIM, abs=1e-12)
    # the command itself is clipped at +-1 before the fault: u0 never exceeds 25 deg
    plant.set_surface_fault("elevator", 0.5, 0.0)
    assert _applied(plant, (0.0, -3.0, 0.0))[1] == pytest.approx(-0.5 * LIM, abs=1e-12)
    plant.set_surface_fault("rudder", 1.0, math.radians(-40.0))
    assert _applied(plant, (0.0, 0.0, 0.0))[2] == pytest.approx(-LIM, abs=1e-12)


def test_stuck_holds_and_releases(plant) -> None:
    held = _applied(plant, (0.3, -0.3, 0.2))
    plant.set_surface_stuck("elevator", True)
    got = _applied(plant, (-0.5, 0.8, -0.4))
    assert got[1] == pytest.approx(held[1], abs=1e-12)
    assert got[0] == pytest.approx(-0.5 * LIM) and got[2] == pytest.approx(-0.4 * LIM)
    plant.set_surface_stuck("elevator", False)
    assert _applied(plant, (-0.5, 0.8, -0.4))[1] == pytest.approx(0.8 * LIM, abs=1e-12)


def test_off_goes_to_neutral_even_with_bias(plant) -> None:
    plant.set_surface_fault("rudder", 0.7, math.radians(3.0))
    plant.set_surface_off("rudder", True)
    assert _applied(plant, (0.2, 0.2, 0.9))[2] == 0.0
    plant.set_surface_off("rudder", False)
    assert _applied(plant, (0.2, 0.2, 0.9))[2] == pytest.approx(0.7 * 0.9 * LIM + math.radians(3.0), abs=1e-12)


def test_elevator_bias_moves_the_dynamics_by_g2_b() -> None:
    """A 1 deg elevator bias changes q' by g2[1,1] * 1 deg (eq. 11) at the next step."""
    p = JsbsimPlant(PlantConfig())
    trim = p.start(InitialCondition())
    ail, elev, rud, thr = trim.norm_controls(LIM)
    p.set_controls(ail, elev, rud, thr)
    p.step(1)
    q_dot_0 = p.fdm["accelerations/qdot-rad_sec2"]
    p.set_surface_fault("elevator", 1.0, math.radians(1.0))
    p.step(1)
    q_dot_1 = p.fdm["accelerations/qdot-rad_sec2"]
    st = p.state()
    g2 = plant_model.g2(AEROSONDE, st.density_kgpm3, st.airspeed_mps)
    assert q_dot_1 - q_dot_0 == pytest.approx(g2[1, 1] * math.radians(1.0), rel=1e-3)


def test_bad_fault_arguments_are_rejected(plant) -> None:
    with pytest.raises(ValueError, match="flap"):
        plant.set_surface_fault("flap", 0.5, 0.0)
    with pytest.raises(ValueError, match="effectiveness"):
        plant.set_surface_fault("aileron", 1.5, 0.0)
    with pytest.raises(ValueError, match="bias"):
        plant.set_surface_fault("aileron", 0.5, float("nan"))
    with pytest.raises(ValueError, match="spoiler"):
        plant.set_surface_stuck("spoiler", True)
