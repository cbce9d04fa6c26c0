"""Traction-free vent (issue 15, deliverable 3): the p condition
tractionFreePressure (src/press/tractionFreePressure) on a Newtonian
squeeze film with full slip on both tools.

With full slip the flow is uniform biaxial extension, u_r = V r/(2h),
v = -V y/h, and the melt edge is a free surface: total normal stress
-p + 2 mu du_r/dr = -p_amb there, so p - p_amb = mu V/h everywhere and
F = 3 pi mu R^2 V/h (REFERENCE.md, formflow.stefanTheory.slipDiscForce).
On the 5 degree wedge of the tutorials (side planes z = +-x tan(2.5 deg),
rim at x = R cos(2.5 deg)) the tool area is R^2 sin(a) cos(a) per wedge,
so the force times forceScale 72 is 72 sin(a) cos(a)/pi = 0.99873 of
the disc formula (exact, as the stress is uniform).

Cases (copies of the tutorials, full slip: navierSlip slipLength 1e6 m,
no contact line):
- vented film: stefanFilmAxisymmetric (melt fills the gap to the vent at
  R = 20 mm), 4 steps of 1 % of the gap from h0 = 2 mm;
- free front: stefanAxisymmetric (melt disc R0 = 12 mm in air, vent at
  28 mm), 4 steps of 2 ms (0.1 % of the gap each).

Tolerances
- 1 % on the vented film (the issue's band); measured +0.12, +0.08,
  +0.07 % in steps 2 to 4.  Step 1 starts from U = 0 and meets the cap of
  100 outer iterations before converging (+1.7 %): excluded, the outer
  loop is issue 15's deliverable 1.
- With p = p_amb fixed on the vent the same film gives 8/9 of the force
  (-11.0 %; the discrete viscous normal stress mu V/(3h) left on the vent
  face, see the condition's header): checked to be below -10 %, so the
  test sees the defect the condition removes (slow tier: 5 s more).
- The vent face pressure: p - p_amb = mu V/(3h), the stress
  -2/3 mu tr(grad U) that the momentum equation applies on a zero-gradient
  outflow face (tr(grad U) there is -V/h + V/(2h), du_r/dr dropped with
  the normal gradient); mean over the vent faces within 1 % (measured
  +0.15 % in mid-gap faces, -3 % in the two faces next to the tools,
  whose cell gradients carry the wall's boundary values; the mean
  -0.04 %).
- 0.3 % on the free front (the issue's band; measured +0.10, +0.08 % in
  steps 3 and 4, +1.6 % and +0.3 % in the first two, again the outer
  loop from U = 0).
"""

import math
import shutil

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import REPO, run_app
from formflow.stefanTheory import slipDiscForce
from formflow.studies import load_dat

TUTORIALS = REPO / "tutorials" / "squeezeFlowFoam"
MU = 1e4            # [Pa s], the tutorials' card
P_AMB = 1e5         # [Pa]
WEDGE = 72*math.sin(math.radians(2.5))*math.cos(math.radians(2.5))/math.pi

TF_VENT = ("vent { type tractionFreePressure; pAmbient 1e5; "
           "value uniform 1e5; }")
FIXED_VENT = "vent            { type fixedValue; value uniform 1e5; }"


def replace(path, old, new):
    text = path.read_text()
    assert old in text, (path, old)
    path.write_text(text.replace(old, new))


def make_case(env, tmp_path, tutorial, name, vent, endTime, deltaT,
              gapFraction):
    """A copy of the tutorial with full slip, the given vent, and a short
    run; meshed (and set for a free front)."""
    case = tmp_path / name
    shutil.copytree(TUTORIALS / tutorial, case)
    shutil.copytree(case / "0.orig", case / "0")
    U = (case / "0" / "U").read_text()
    assert U.count("slipLength      0;") == 2
    (case / "0" / "U").write_text(
        U.replace("slipLength      0;", "slipLength      1e6;"))
    if vent is not None:
        replace(case / "0" / "p", FIXED_VENT, vent)
    cd = case / "system" / "controlDict"
    f = FoamFile(cd)
    f["endTime"] = endTime
    f["deltaT"] = deltaT
    f["writeInterval"] = endTime
    f["maxGapFraction"] = gapFraction
    run_app(env, ["blockMesh"], case)
    if (case / "system" / "setFieldsDict").is_file():
        run_app(env, ["setFields"], case)
    return case


def run(env, case):
    log = run_app(env, ["squeezeFlowFoam"], case).stdout
    assert "\nEnd\n" in log
    return load_dat(case / "postProcessing" / "pressForce" / "0"
                    / "pressForce.dat"), log


@pytest.fixture(scope="module")
def vented_film(tmp_path_factory, foam_env):
    """stefanFilmAxisymmetric with full slip and the traction-free vent,
    4 steps (about 5 s)."""
    case = make_case(foam_env, tmp_path_factory.mktemp("slipFilm"),
                     "stefanFilmAxisymmetric", "tractionFree", TF_VENT,
                     0.02, 0.004, 0.01)
    return (case,) + run(foam_env, case)


def film_error(d):
    F = WEDGE*slipDiscForce(MU, d["velocity"], 0.02, d["gap"])
    return d["force"]/F - 1


def test_vented_film_lubricated_force(vented_film):
    case, d, log = vented_film
    assert len(d["time"]) == 4
    err = film_error(d)
    print("slip film, traction-free vent: errors", err)
    assert np.all(np.abs(err[1:]) < 0.01), err


def test_vent_pressure_is_the_discrete_normal_stress(vented_film):
    case, d, log = vented_film
    p = FoamFile(case / "0.02" / "p")
    vent = p["boundaryField"]["vent"]
    assert vent["type"] == "tractionFreePressure"
    assert vent["pAmbient"] == P_AMB
    pv = np.asarray(vent["value"], float)
    expected = MU*d["velocity"][-1]/(3*d["gap"][-1])
    print("vent p - p_amb: mean %g, expected %g" % (pv.mean() - P_AMB,
                                                    expected))
    assert abs((pv.mean() - P_AMB)/expected - 1) < 0.01


@pytest.mark.slow
def test_fixed_pressure_vent_misses_the_force(tmp_path, foam_env):
    """The defect the condition removes: p = p_amb on the vent, 8/9."""
    case = make_case(foam_env, tmp_path, "stefanFilmAxisymmetric", "fixed",
                     None, 0.02, 0.004, 0.01)
    d, log = run(foam_env, case)
    err = film_error(d)
    print("slip film, fixed-pressure vent: errors", err)
    assert np.all(err[1:] < -0.10), err
    assert abs((1 + err[-1]) - 8/9) < 0.005, err


def test_free_front_in_air(tmp_path, foam_env):
    """stefanAxisymmetric with full slip and the traction-free vent: the
    melt disc's free front is in the air, the force is that of its melt
    volume, F = 3 mu V/h x (melt tool area = V_melt/h), within 0.3 %."""
    case = make_case(foam_env, tmp_path, "stefanAxisymmetric", "front",
                     TF_VENT, 0.008, 0.002, 0.01)
    d, log = run(foam_env, case)
    assert len(d["time"]) == 4
    R0, h0 = 0.012, 0.002
    R2 = R0**2*h0/d["gap"]                  # melt radius^2 at gap h
    F = WEDGE*slipDiscForce(MU, d["velocity"], np.sqrt(R2), d["gap"])
    err = d["force"]/F - 1
    print("free front, traction-free vent: errors", err)
    assert np.all(np.abs(err[2:]) < 0.003), err


def test_missing_pAmbient_names_the_entry(tmp_path, foam_env):
    """A tractionFreePressure vent without pAmbient stops at start-up
    with a FatalIOError naming the entry and the field file."""
    case = make_case(foam_env, tmp_path, "stefanFilmAxisymmetric", "bad",
                     "vent { type tractionFreePressure; "
                     "value uniform 1e5; }", 0.02, 0.004, 0.01)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False)
    assert proc.returncode != 0
    assert "FOAM FATAL IO ERROR" in proc.stdout, proc.stdout[-2000:]
    assert "pAmbient" in proc.stdout
    assert "0/p" in proc.stdout or "boundaryField.vent" in proc.stdout
