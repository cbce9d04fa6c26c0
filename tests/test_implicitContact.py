"""Contact in the Newton iteration of the implicit scheme (issue 14):
implicitCoeffs { contact activeSet; } (implicitContacts::activeSet), a
node penetrating a tool by more than penetrationTolerance (1e-6 m, the
default) is held on the offset surface, its normal direction eliminated
from the Newton system.

The explicit scheme's contact verifications, with their bands, under
implicit activeSet:
- the square patch inflated onto a flat plate (test_contact_plate):
  no node above the plate beyond the stated penetrationTolerance, part
  of the sheet in contact, frictionless and Coulomb;
- the strip dropped by gravity on a flat tool with the half-thickness
  offset (test_drop_on_tool_half_thickness): at rest h/2 above the tool
  on every node within 1 %, every face in contact from 0.05 s on (no
  flicker: the landing is plastic, no rebound of the held nodes);
- the strip squeezed between two tools closing to 0.9 h
  (test_squeeze_between_tools): every node midway within 1e-6 relative,
  Newton converging in every step.
"""

import numpy as np
import pytest

from test_implicitMembrane import newton_steps, plate_implicit
from test_membrane_hatFeatures import (H0, LOWER, N, SQUEEZE_GAP1,
                                       read_area_scalar, sheet_points,
                                       squeeze_strip, strip_case)
from test_membrane_inflation import mesh_and_run, read_monitor

IMPLICIT = ("integration implicit;\n"
            "implicitCoeffs { deltaT 1e-3; maxDeltaT 2e-3; "
            "contact activeSet; }\n")


def plate_activeSet(tmp_path, foam_env, law, coeffs=""):
    """test_implicitMembrane.plate_implicit with contact activeSet and its
    coefficients: the square patch inflated onto a flat plate 10 mm above
    it.  Returns the highest point above the plate [m], the monitor, the
    energy balance error with the contact work and the Newton steps."""
    from test_membrane_inflation import (energy_balance_error, last_time,
                                         plate_stl, square_case)
    from formflow.foamcase import read_list as read_points
    from formflow.membraneReference import H0 as H0disc
    zPlate = H0disc + 0.01
    mu = "mu 0.3;" if law == "Coulomb" else ""
    case = square_case(
        tmp_path, law,
        "clampedPatches (edges);\n"
        "pressure table ((0 0) (0.2 20000) (0.3 20000));\n"
        "damping 200;\n"
        "integration implicit;\n"
        "implicitCoeffs { deltaT 0.002; maxDeltaT 0.01; contact activeSet;"
        " activeSetCoeffs { %s } }\n"
        "tools { plate { file plate.stl; contactLaw %s; %s "
        "searchDistance 0.05; } }\n" % (coeffs, law, mu),
        tools={"plate.stl": plate_stl(zPlate, -1)})
    log = mesh_and_run(foam_env, case)
    assert "contact activeSet" in log
    steps = newton_steps(log)
    pts = np.asarray(read_points(case / last_time(case) / "polyMesh"
                                 / "points"), dtype=float)
    above = pts[:, 2].max() - zPlate
    mon = read_monitor(case)
    err = energy_balance_error(mon)
    print(law, len(steps), "steps", sum(1 for s in steps if not s[4]),
          "cut; highest point above the plate", above,
          "energy balance error", err)
    return above, mon, err, steps


# Coulomb on the plate: under the 20 kPa inflation pressure the normal
# reactions are large and Newton stalls on the regularised friction below
# frictionVelocity 1e-2 m/s (measured: 1e-4 and 1e-3 stop at minDeltaT);
# the hat forming (reactions of the sheet's weight) runs with 1e-5
PLATE_LAWS = [("frictionless", ""), ("Coulomb", "frictionVelocity 1e-2;")]


@pytest.mark.parametrize("law,coeffs", PLATE_LAWS)
def test_contact_plate_activeSet(tmp_path, foam_env, law, coeffs):
    """No node above the plate by more than penetrationTolerance 1e-6 m
    (the model's stated tolerance), part of the sheet in contact (0.2,
    the explicit test's)."""
    above, mon, err, steps = plate_activeSet(tmp_path, foam_env, law,
                                             coeffs)
    assert above <= 1e-6
    assert mon["contactFraction"][-1] > 0.2


def test_contact_plate_update_tolerance(tmp_path, foam_env):
    """activeSetCoeffs { updateTolerance 1e-4; } (the set updated once a
    solve before it converges too) on the Coulomb plate (frictionVelocity
    1e-2 m/s, test_contact_plate_activeSet's) against the update at
    convergence only: no more steps cut, no node above the plate by more
    than penetrationTolerance 1e-6 m, the highest point and the contact
    fraction at the end within 1e-6 m and 0.01 of the other run's (the
    model's tolerance; both converge to 1e-8 of the force scale), no more
    Newton iterations."""
    a = plate_activeSet(tmp_path / "atConvergence", foam_env, "Coulomb",
                        "frictionVelocity 1e-2;")
    b = plate_activeSet(tmp_path / "early", foam_env, "Coulomb",
                        "frictionVelocity 1e-2; updateTolerance 1e-4;")
    iters = [sum(s[3] for s in r[3]) for r in (a, b)]
    cuts = [sum(1 for s in r[3] if not s[4]) for r in (a, b)]
    print("Newton iterations", iters, "cuts", cuts, "highest point", a[0],
          b[0], "contact", a[1]["contactFraction"][-1],
          b[1]["contactFraction"][-1])
    assert cuts[1] <= cuts[0]
    assert a[0] <= 1e-6 and b[0] <= 1e-6
    assert abs(a[0] - b[0]) <= 1e-6
    assert abs(a[1]["contactFraction"][-1]
               - b[1]["contactFraction"][-1]) <= 0.01
    assert iters[1] <= iters[0]


def test_drop_on_tool_half_thickness_activeSet(tmp_path, foam_env):
    """test_drop_on_tool_half_thickness under implicit activeSet, same
    bands: the mid-surface h/2 above the tool on every node (1 %), every
    face in contact, the contact fraction 1 from 0.05 s on."""
    case = strip_case(
        tmp_path, "drop",
        "planeStrainDirection (0 1 0);\n"
        "contactOffset halfThickness;\n"
        "gravity (0 0 -9.81);\ndamping 100;\n"
        "tools { lower { file lower.stl; contactLaw Coulomb; mu 0.3;"
        " searchDistance 0.01; } }\n" + IMPLICIT,
        z=0.5 * H0 + 0.001, end=0.1, write=0.1, monitor=1,
        tools={"lower.stl": LOWER})
    log = mesh_and_run(foam_env, case)
    assert "contact activeSet" in log
    steps = newton_steps(log)
    assert steps and all(s[4] for s in steps[-10:])
    pts, _ = sheet_points(case, "0.1")
    print("mid-surface z / (h/2):", pts[:, 2].min() / (0.5 * H0),
          pts[:, 2].max() / (0.5 * H0), len(steps), "steps")
    assert np.allclose(pts[:, 2], 0.5 * H0, rtol=0.01)
    contact = read_area_scalar(case / "0.1" / "contact", N)
    assert np.all(contact == 1)
    mon = read_monitor(case)
    assert np.all(mon["contactFraction"][mon["time"] > 0.05] == 1)


def test_squeeze_between_tools_activeSet(tmp_path, foam_env):
    """test_squeeze_between_tools under implicit activeSet, same band:
    the upper tool closes from a gap 2h to 0.9h (frictionless), every
    node ends midway (z = 0.45 h, 1e-6 relative); a node squeezed
    between the two tools does not make Newton fail (no step cut)."""
    gap1 = SQUEEZE_GAP1
    case = squeeze_strip(tmp_path, IMPLICIT)
    log = mesh_and_run(foam_env, case)
    assert "in contact with two tools" in log
    steps = newton_steps(log)
    print(len(steps), "steps,", sum(1 for s in steps if not s[4]), "cut")
    assert all(s[4] for s in steps)
    pts, _ = sheet_points(case, "0.1")
    print("mid-surface z / gap:", pts[:, 2].min() / gap1,
          pts[:, 2].max() / gap1)
    assert np.allclose(pts[:, 2], 0.5 * gap1, rtol=1e-6)


# ---------------------------------------------------------------------------
# The coarse hat forming: implicit activeSet against explicit (slow tier)
# ---------------------------------------------------------------------------

@pytest.mark.slow
def test_hat_forming_implicit_vs_explicit(tmp_path, foam_env):
    """The issue's Done-when on the coarse hat forming: the tutorial
    (integration implicit, contact activeSet) against the same case under
    integration explicit at 8.0 s: mid-surface within 0.2 mm, thickness
    within 1 %, T within 1 K (measured 0.118 mm, 0.153 %, 0.892 K).  About
    6 CPU minutes, nearly all the explicit run."""
    import re as _re
    import shutil
    import subprocess
    from formflow.compareSheets import compare
    from test_membrane_hatFeatures import HAT

    def results(folder, names):
        return [n for n in names
                if _re.fullmatch(r"[0-9.eE+-]+", n) or n.startswith("log.")
                or n in ("postProcessing", "triSurface", "pressDisplacement")]
    cases = {}
    for scheme in ("implicit", "explicit"):
        case = tmp_path / scheme
        shutil.copytree(HAT, case, ignore=results)
        if scheme == "explicit":
            props = case / "constant" / "membraneProperties"
            text = props.read_text()
            assert "integration     implicit;" in text
            props.write_text(text.replace("integration     implicit;",
                                          "integration     explicit;"))
        subprocess.run(["./Allrun"], cwd=case, env=foam_env, check=True,
                       capture_output=True, timeout=3000)
        cases[scheme] = case
    log = (cases["implicit"] / "log.membraneFormingFoam").read_text()
    assert "contact activeSet" in log
    assert "NOT CONVERGED" not in log
    d = compare(cases["implicit"], cases["explicit"], "8")
    print("implicit vs explicit at 8 s:", d)
    assert d["dx"] < 2e-4
    assert d["dh"] < 0.01
    assert d["dT"] < 1.0
