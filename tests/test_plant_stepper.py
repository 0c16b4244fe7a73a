"""The plant stepper's hold on JSBSim (ftc_hil.plant.stepper): the C++ pointers it takes from
jsbsim's Python objects are checked before it is trusted, and a wrong one is a clear error at
start, never a crash later."""
from __future__ import annotations

import pytest

from ftc_hil.link import mavlink_dialect
from ftc_hil.link.sim_link import Specs
from ftc_hil.plant import stepper as stepper_module
from ftc_hil.plant.jsbsim_plant import InitialCondition, JsbsimPlant, PlantConfig
from ftc_hil.plant.state import PlantError
from ftc_hil.plant.stepper import FrameSettings, PlantStepper

SETTINGS = FrameSettings(dt_us=4000, gps_every=25, wind_every_step=False, steady_wind_ned_mps=(0.0, 0.0, 0.0),
                         noise=False, seed=1)
STATUS_SIZE = Specs.from_dialect(mavlink_dialect.load()).status.payload.size


@pytest.fixture()
def plant() -> JsbsimPlant:
    p = JsbsimPlant(PlantConfig())
    p.start(InitialCondition())
    return p


def test_every_node_reads_through_cpp_what_python_reads(plant: JsbsimPlant) -> None:
    stepper = PlantStepper(plant, SETTINGS, [(0.0, 0.05, 0.0, 25.0)] * 3, 4, STATUS_SIZE)
    for k in range(3):
        assert stepper.read() == 0
        assert stepper.state() == plant.state()
        stepper.frames(k, (0.0, 0.05, 0.0, 25.0))
        assert stepper.apply(k, None, None) == 0     # no answer: the controls stay, the plant steps
    assert stepper.sim_time() == plant.state().time_s == pytest.approx(stepper.state().time_s + 0.004)
    assert stepper.logged_rows == 3 and stepper.sent_steps == 3
    assert stepper.rows[2][0] == pytest.approx(stepper.rows[0][0] + 0.008)


def test_a_node_pointer_that_reads_another_node_is_refused(plant: JsbsimPlant, monkeypatch) -> None:
    """A pointer taken from the wrong place (here another node's, so that reading it cannot
    crash) reads another value than jsbsim's Python API gives for the node: refused."""
    real = stepper_module._node_pointer
    phi, altitude = plant.state_nodes[1], plant.state_nodes[22]
    monkeypatch.setattr(stepper_module, "_node_pointer", lambda node: real(altitude if node is phi else node))
    with pytest.raises(PlantError, match=r"node 1 reads .* through C\+\+, .* through jsbsim's Python API"):
        PlantStepper(plant, SETTINGS, [], 4, STATUS_SIZE)


def test_an_object_not_laid_out_as_a_property_node_is_refused(plant: JsbsimPlant, monkeypatch) -> None:
    monkeypatch.setattr(plant, "_control_nodes", (plant.fdm, *plant.control_nodes[1:]))
    with pytest.raises(PlantError, match=r"FGPropertyNode is not laid out as jsbsim 1\.3's"):
        PlantStepper(plant, SETTINGS, [], 4, STATUS_SIZE)
