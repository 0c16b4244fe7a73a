"""Scenario loader: every shipped scenario loads; each kind of bad input is one line naming file and key."""
from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest

from ftc_hil import paths
from ftc_hil.scenario import spec
from ftc_hil.scenario.spec import ScenarioError, load, performance_params, reference_commands

PAPER = paths.SCENARIO_DIR / "paper.toml"
MINIMAL = '[scenario]\nname = "t"\ndescription = "d"\nduration_s = 10.0\n'


def _write(tmp_path: Path, text: str) -> Path:
    p = tmp_path / "s.toml"
    p.write_text(text)
    return p


def _error(path: Path, overrides: tuple[str, ...] = ()) -> str:
    with pytest.raises(ScenarioError) as info:
        load(path, overrides)
    msg = str(info.value)
    assert "\n" not in msg
    assert msg.startswith(str(path)) or msg.startswith("--")
    return msg


@pytest.mark.parametrize("path", sorted(paths.SCENARIO_DIR.glob("*.toml")), ids=lambda p: p.name)
def test_every_shipped_scenario_loads(path: Path) -> None:
    sc = load(path)
    assert sc.n_steps == round(sc.run.duration_s * sc.run.controller_rate_hz)
    assert all(0 <= f.time_s < sc.run.duration_s for f in sc.faults)


def test_paper_scenario_is_the_papers_experiment() -> None:
    sc = load(PAPER)
    assert sc.run.duration_s == 60.0
    assert (sc.initial.mu_offset_deg, sc.initial.alpha_offset_deg, sc.initial.beta_offset_deg) == (0.57, -1.43, 0.57)
    assert [(f.time_s, f.surface, f.type, f.effectiveness, f.bias_deg) for f in sc.faults] == [
        (15.0, "aileron", "wrong", 0.5, 2.0), (30.0, "elevator", "wrong", 0.5, 2.0),
        (45.0, "rudder", "wrong", 0.5, 2.0)]
    assert sc.performance.eps0_deg == (1.72, 4.58, 1.72)
    assert sc.performance.epsinf_deg == (0.57, 2.29, 0.29)
    assert sc.performance.eta_per_s == (0.2, 0.2, 0.2)
    params = dict(sc.params)
    assert (params["FTC_K1"], params["FTC_K2"], params["FTC_K3"], params["FTC_K4"]) == (20.0, 11.6, 2.0, 1.5)
    assert (params["FTC_K5"], params["FTC_K6"], params["FTC_K7"]) == (3.2, 10.0, 0.4)
    assert params["FTC_K8_MU"] == params["FTC_K8_AL"] == params["FTC_K8_BE"] == 20.0
    perf = dict(performance_params(sc.performance))
    assert perf["FTC_EPS0_AL"] == 4.58 and perf["FTC_EPSI_BE"] == 0.29 and perf["FTC_KL_MU"] == 0.6


@pytest.mark.parametrize("text, key", [
    ("colour = 3\n" + MINIMAL, "colour"),
    (MINIMAL + "colour = 3\n", "scenario.colour"),
    (MINIMAL + "[initial]\naltitude = 3\n", "initial.altitude"),
    (MINIMAL + "[environment]\nturbulence_severity = 1.5\n", "environment.turbulence_severity"),
    (MINIMAL.replace("10.0", '"ten"'), "scenario.duration_s"),
    (MINIMAL + "[[fault]]\ntime_s = 5.0\nsurface = \"flap\"\ntype = \"stuck\"\n", "fault[0].surface"),
    (MINIMAL + "[[fault]]\ntime_s = 12.0\nsurface = \"rudder\"\ntype = \"stuck\"\n", "fault[0].time_s"),
    (MINIMAL + "[[fault]]\ntime_s = -1.0\nsurface = \"rudder\"\ntype = \"stuck\"\n", "fault[0].time_s"),
    (MINIMAL + "[[fault]]\ntime_s = 1.0\nsurface = \"rudder\"\ntype = \"stuck\"\nbias_deg = 2.0\n",
     "fault[0].bias_deg"),
    (MINIMAL + "[[fault]]\ntime_s = 1.0\nsurface = \"rudder\"\ntype = \"broken\"\n", "fault[0].type"),
    (MINIMAL + "[[reference]]\ntime_s = 11.0\n", "reference[0].time_s"),
    (MINIMAL + "[performance]\neps0_deg = [1.0, 2.0]\n", "performance.eps0_deg"),
    (MINIMAL + "[performance]\nkl = [0.6, 0.0, 0.6]\n", "performance.kl[1]"),
    (MINIMAL + "[params]\nFTC_ETA_MU = 0.3\n", "params.FTC_ETA_MU"),
    (MINIMAL + "[params]\nFTC_K1 = true\n", "params.FTC_K1"),
    (MINIMAL + "[params]\nftc_k1 = 3.0\n", "params.ftc_k1"),
    (MINIMAL + "[params]\nFTC_FLT_A_EFF = 0.3\n", "params.FTC_FLT_A_EFF"),
    (MINIMAL + "[scenario.extra]\n", "scenario.extra"),
    (MINIMAL + "[sensors]\nnoise = 1\n", "sensors.noise"),
    (MINIMAL.replace('"t"', '"t"\ncontroller = "pid"'), "scenario.controller"),
    ('[scenario]\nname = "t"\ndescription = "d"\n', "scenario.duration_s"),
    ("x = [1, 2\n", "(syntax)"),
])
def test_bad_input_is_one_line_naming_file_and_key(tmp_path: Path, text: str, key: str) -> None:
    path = _write(tmp_path, text)
    msg = _error(path)
    assert f": {key}: " in msg, msg


def test_missing_file(tmp_path: Path) -> None:
    msg = _error(tmp_path / "nope.toml")
    assert "no such file" in msg


def test_overrides_apply_and_are_validated(tmp_path: Path) -> None:
    sc = load(PAPER, ("scenario.duration_s=50", "params.FTC_K1=15", "fault[0].time_s=5", 'scenario.controller="bsc"'))
    assert sc.run.duration_s == 50.0 and dict(sc.params)["FTC_K1"] == 15.0
    assert sc.faults[0].time_s == 5.0 and sc.run.controller == "bsc"
    assert ": fault[2].time_s: " in _error(PAPER, ("scenario.duration_s=40",))  # rudder fault at 45 s now outside
    assert ": initial.bogus: " in _error(PAPER, ("initial.bogus=1",))
    assert ": scenario.controller: " in _error(PAPER, ("scenario.controller=nonsense",))
    assert "--set fault[7].time_s" in _error(PAPER, ("fault[7].time_s=1",))
    assert "--set x" in _error(PAPER, ("x",))


def test_reference_commands_step_and_ramp(tmp_path: Path) -> None:
    path = _write(tmp_path, MINIMAL + "[[reference]]\ntime_s = 2.0\nmu_deg = 20.0\nramp_s = 2.0\n"
                  "[[reference]]\ntime_s = 6.0\nmu_deg = -10.0\nalpha_from_trim_deg = 1.0\n")
    sc = load(path)
    cmd = reference_commands(sc, trim_alpha_rad=0.1)
    dt = 1.0 / sc.run.controller_rate_hz
    at = lambda t: cmd[round(t / dt)]  # noqa: E731
    assert at(1.0) == (0.0, 0.1, 0.0, 25.0)
    assert at(3.0)[0] == pytest.approx(math.radians(10.0))      # half-way through the smooth ramp
    assert at(5.0)[0] == pytest.approx(math.radians(20.0))
    assert at(7.0)[0] == pytest.approx(math.radians(-10.0))      # a step
    assert at(7.0)[1] == pytest.approx(0.1 + math.radians(1.0))
    assert len(cmd) == sc.n_steps


# The field type each schema kind checks a value into (spec.FieldValue), as the dataclasses spell it.
_KIND_TYPE = {"Number": ("float", "float | None"), "RunTime": ("float",), "Integer": ("int",), "Text": ("str",),
              "Flag": ("bool",), "Triple": ("tuple[float, float, float]",), "NameList": ("tuple[str, ...]",)}
_SECTION_CLASS = {"scenario": spec.RunSection, "initial": spec.InitialSection, "environment": spec.EnvironmentSection,
                  "sensors": spec.SensorsSection, "performance": spec.PerformanceSection,
                  "reference": spec.ReferencePoint, "fault": spec.Fault, "criteria": spec.CriteriaSection}


def test_every_schema_key_is_a_field_of_its_kind() -> None:
    """The loader builds each section's dataclass from its checked keys by name: every key is a
    field whose type is what its kind checks to, and every field has a key."""
    assert sorted(_SECTION_CLASS) == sorted(s.name for s in spec.SCHEMA)
    for section in spec.SCHEMA:
        types = {f.name: f.type for f in dataclasses.fields(_SECTION_CLASS[section.name])}
        assert sorted(types) == sorted(k.name for k in section.keys), section.name
        for key in section.keys:
            assert types[key.name] in _KIND_TYPE[type(key.kind).__name__], (section.name, key.name)
