"""The airframe's numbers: c1..c9 from J against docs/airframe.md, the JSBSim file's mass,
inertia, geometry and coefficients against AirframeParams, the sign conventions, and that the
file loads silently and writes nothing into the working directory; the controller's FTC_AF_*
defaults (ftppc_sitl --list-params=json) against the JSBSim file."""
from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from dataclasses import fields

import pytest
from test_sitl_support import sitl_binary

from ftc_hil.plant.airframe import AEROSONDE
from ftc_hil.plant.jsbsim_plant import JsbsimPlant, PlantConfig
from ftc_hil.plant.state import PlantError
from ftc_hil.plant.units import FT_M, SLUG_KG

# printed in docs/airframe.md (6 decimals)
DOC_INERTIA_TERMS = {"gamma": 1.435623, "c1": -0.774655, "c2": 0.121472, "c3": 1.225252, "c4": 0.083866,
                     "c5": 0.823436, "c6": 0.106079, "c7": 0.881057, "c8": -0.168263, "c9": 0.574245}
COEFFICIENTS = ("CL0", "CLa", "CD0", "CDa", "CDa2", "CY0", "CYb", "Cl0", "Clb", "Clp", "Clr", "Clda", "Cldr",
                "Cm0", "Cma", "Cmq", "Cmde", "Cn0", "Cnb", "Cnp", "Cnr", "Cnda", "Cndr")


def test_inertia_terms_match_the_design_doc() -> None:
    c = AEROSONDE.inertia_terms()
    for name, printed in DOC_INERTIA_TERMS.items():
        assert getattr(c, name) == pytest.approx(printed, abs=6e-7), name


@pytest.fixture(scope="module")
def fdm():
    f = JsbsimPlant(PlantConfig()).fdm
    f["ic/h-sl-ft"], f["ic/vt-fps"] = 1000.0, 80.0
    assert f.run_ic()
    return f


def test_jsbsim_mass_inertia_geometry(fdm) -> None:
    slugft2 = SLUG_KG * FT_M**2
    assert fdm["inertia/mass-slugs"] * SLUG_KG == pytest.approx(AEROSONDE.mass_kg, rel=1e-7)
    assert fdm["inertia/ixx-slugs_ft2"] * slugft2 == pytest.approx(AEROSONDE.jx_kgm2, rel=1e-8)
    assert fdm["inertia/iyy-slugs_ft2"] * slugft2 == pytest.approx(AEROSONDE.jy_kgm2, rel=1e-8)
    assert fdm["inertia/izz-slugs_ft2"] * slugft2 == pytest.approx(AEROSONDE.jz_kgm2, rel=1e-8)
    # JSBSim reports the tensor element J13 = -integral(xz dm): the sign check of Jxz
    assert fdm["inertia/ixz-slugs_ft2"] * slugft2 == pytest.approx(-AEROSONDE.jxz_kgm2, rel=1e-8)
    assert fdm["metrics/Sw-sqft"] * FT_M**2 == pytest.approx(AEROSONDE.wing_area_m2, rel=1e-8)
    assert fdm["metrics/bw-ft"] * FT_M == pytest.approx(AEROSONDE.span_m, rel=1e-8)
    assert fdm["metrics/cbarw-ft"] * FT_M == pytest.approx(AEROSONDE.chord_m, rel=1e-8)


def test_jsbsim_coefficients_are_exactly_eq5s(fdm) -> None:
    for name in COEFFICIENTS:
        assert fdm[f"aero/coeff/{name}"] == getattr(AEROSONDE, name), name
    assert {f.name for f in fields(AEROSONDE)} >= set(COEFFICIENTS)


# The controller's airframe parameters (ftppc_sitl's table, the C++ core's defaults) and the
# JSBSim property each one must equal, in SI: (property, factor from JSBSim's unit to SI).
_SLUGFT2_KGM2 = SLUG_KG * FT_M**2
CONTROLLER_AIRFRAME = {
    "FTC_AF_JX": ("inertia/ixx-slugs_ft2", _SLUGFT2_KGM2),
    "FTC_AF_JY": ("inertia/iyy-slugs_ft2", _SLUGFT2_KGM2),
    "FTC_AF_JZ": ("inertia/izz-slugs_ft2", _SLUGFT2_KGM2),
    "FTC_AF_JXZ": ("inertia/ixz-slugs_ft2", -_SLUGFT2_KGM2),  # JSBSim's J13 = -integral(xz dm)
    "FTC_AF_S": ("metrics/Sw-sqft", FT_M**2),
    "FTC_AF_B": ("metrics/bw-ft", FT_M),
    "FTC_AF_C": ("metrics/cbarw-ft", FT_M),
    **{f"FTC_AF_{name}": (f"aero/coeff/{coeff}", 1.0) for name, coeff in (
        ("CLL0", "Cl0"), ("CLLB", "Clb"), ("CLLP", "Clp"), ("CLLR", "Clr"), ("CLLDA", "Clda"), ("CLLDR", "Cldr"),
        ("CM0", "Cm0"), ("CMA", "Cma"), ("CMQ", "Cmq"), ("CMDE", "Cmde"),
        ("CN0", "Cn0"), ("CNB", "Cnb"), ("CNP", "Cnp"), ("CNR", "Cnr"), ("CNDA", "Cnda"), ("CNDR", "Cndr"))},
}


def test_controller_airframe_defaults_are_the_jsbsim_airframe(fdm, cpp_build_dir) -> None:
    """Every FTC_AF_* default ftppc_sitl lists equals the JSBSim airframe's number (float32)."""
    listing = subprocess.run([str(sitl_binary(cpp_build_dir)), "--list-params=json"], capture_output=True,
                             text=True, timeout=30, check=True)
    defaults = {r["name"]: r["default"] for r in json.loads(listing.stdout) if r["name"].startswith("FTC_AF_")}
    assert sorted(defaults) == sorted(CONTROLLER_AIRFRAME)
    for name, (prop, to_si) in CONTROLLER_AIRFRAME.items():
        assert defaults[name] == pytest.approx(fdm[prop] * to_si, rel=1e-6, abs=1e-9), (name, prop)


def test_sign_conventions(fdm) -> None:
    """Positive aileron rolls right, positive elevator pitches nose down, positive rudder yaws
    left (and rolls right through Cldr), as the paper's model takes them."""
    def moments(a: float, e: float, r: float) -> tuple[float, float, float]:
        fdm["fcs/aileron-cmd-norm"], fdm["fcs/elevator-cmd-norm"], fdm["fcs/rudder-cmd-norm"] = a, e, r
        assert fdm.run_ic()
        return fdm["moments/l-aero-lbsft"], fdm["moments/m-aero-lbsft"], fdm["moments/n-aero-lbsft"]
    l0, m0, n0 = moments(0, 0, 0)
    la, _, na = moments(0.2, 0, 0)
    _, me, _ = moments(0, 0.2, 0)
    lr, _, nr = moments(0, 0, 0.2)
    assert la > l0 and na > n0  # Clda, Cnda > 0
    assert me < m0  # Cmde < 0
    assert nr < n0 and lr > l0  # Cndr < 0, Cldr > 0


def test_loads_silently_and_writes_nothing_into_the_cwd(tmp_path) -> None:
    code = ("from ftc_hil.plant.jsbsim_plant import *\n"
            "p = JsbsimPlant(PlantConfig()); p.start(InitialCondition()); p.step(1000)\n")
    proc = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=60,
                          env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"})
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == "" and proc.stderr == ""
    assert list(tmp_path.iterdir()) == []


def test_bad_plant_config_is_rejected(tmp_path) -> None:
    with pytest.raises(ValueError, match="rate_hz"):
        JsbsimPlant(PlantConfig(rate_hz=0.0))
    with pytest.raises(ValueError, match="turbulence_severity"):
        JsbsimPlant(PlantConfig(turbulence_severity=9))
    with pytest.raises(PlantError, match="nosuch"):
        JsbsimPlant(PlantConfig(aircraft="nosuch"))
    with pytest.raises(PlantError, match="not found"):
        JsbsimPlant(PlantConfig(jsbsim_root=tmp_path))
    assert math.isfinite(AEROSONDE.surface_limit_rad)


def test_why_the_inertia_is_given_in_slug_ft2(tmp_path) -> None:
    """The same file with the inertias in KG*M2 (JSBSim converts them itself) comes out 9e-5
    low: JSBSim's factor is 1/1.35594 where the exact one is 0.737562149."""
    import re
    import shutil

    from ftc_hil import paths

    src = (paths.JSBSIM_ROOT / "aircraft" / "ftc_aerosonde" / "ftc_aerosonde.xml").read_text()
    kgm2 = re.sub(r'<ixx unit="SLUG\*FT2"> [0-9.]+ </ixx>', '<ixx unit="KG*M2"> 0.8244 </ixx>', src)
    assert kgm2 != src
    (tmp_path / "aircraft" / "kgm2").mkdir(parents=True)
    (tmp_path / "aircraft" / "kgm2" / "kgm2.xml").write_text(kgm2)
    shutil.copytree(paths.JSBSIM_ROOT / "engine", tmp_path / "engine")
    f = JsbsimPlant(PlantConfig(jsbsim_root=tmp_path, aircraft="kgm2")).fdm
    assert f.run_ic()
    ratio = f["inertia/ixx-slugs_ft2"] * SLUG_KG * FT_M**2 / AEROSONDE.jx_kgm2
    assert ratio == pytest.approx(1 - 9.0e-5, abs=1e-5)
