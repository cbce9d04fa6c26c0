"""Membrane features of the hat section (issue 5): plane strain, the contact
offset of the tools and unclamped sheets (membraneFormingFoam).

- Plane strain (planeStrainDirection (0 1 0)): a Mooney-Rivlin strip one
  face wide, clamped at its two ends x = +-b, inflated by a slow pressure
  ramp: the crown height at the final pressure against the closed form
  thermoformingTheory.stripPressure (circular arc, uniform stretch), and
  the stretch along the strip direction lambda2 = 1 to 1e-10.
- contactOffset halfThickness, unclamped: the strip dropped by gravity
  onto a flat tool rests with its mid-surface h/2 above the tool (1 %);
  with the default (none) it would rest on it (z = 0).
- contactOffset halfThickness: the strip pressed between two flat tools
  closing to a gap below its thickness is placed midway (z = gap/2 on
  every node), reported in the log.
- Bad input: planeStrainDirection (0 0 0), an unknown contactOffset and
  volume control on an unclamped sheet stop with a message naming the
  entry.
"""

import re
import sys

import numpy as np
import pytest
from scipy.optimize import brentq

from conftest import REPO, write_foam_dict
from test_membrane_inflation import (
    read_area_scalar, read_monitor, read_points, last_time, mesh_and_run)

from formflow import thermoformingTheory as tt  # noqa: E402

TUTORIAL = REPO / "tutorials" / "membraneFormingFoam" / "inflationVerification"

C10, C01, RHO = 1e5, 2e4, 1200.0
H0 = 0.002          # strip thickness [m]
B = 0.05            # half length of the strip (x) [m]
W = 0.005           # width of the strip (y), one face [m]
N = 40              # faces along x

STRIP_BLOCKMESH = """
convertToMeters 1;
vertices
(
    (%(x0)g %(y0)g %(zb)g) (%(x1)g %(y0)g %(zb)g)
    (%(x1)g %(y1)g %(zb)g) (%(x0)g %(y1)g %(zb)g)
    (%(x0)g %(y0)g %(zt)g) (%(x1)g %(y0)g %(zt)g)
    (%(x1)g %(y1)g %(zt)g) (%(x0)g %(y1)g %(zt)g)
);
blocks ( hex (0 1 2 3 4 5 6 7) (%(n)d 1 1) simpleGrading (1 1 1) );
boundary
(
    sheet { type patch; faces ((4 5 6 7)); }
    back  { type patch; faces ((0 3 2 1)); }
    ends  { type patch; faces ((0 4 7 3) (1 2 6 5)); }
    sides { type patch; faces ((0 1 5 4) (2 3 7 6)); }
);
"""

FA_DEFINITION = """
polyMeshPatches 1(sheet);
boundary
{
    ends  { type patch; ownerPolyPatch sheet; neighbourPolyPatch ends; }
    sides { type patch; ownerPolyPatch sheet; neighbourPolyPatch sides; }
}
"""

CONTROL = """
application membraneFormingFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime %s;
deltaT 1e-5; writeControl adjustableRunTime; writeInterval %s;
writeFormat ascii; writePrecision 14; timeFormat general; timePrecision 6;
runTimeModifiable false;
functions
{
    membrane
    {
        type membraneMonitor; libs ("libformFlowFunctionObjects.so");
        writeControl timeStep; writeInterval %d;
    }
}
"""


def box_stl(name, x0, x1, y0, y1, z0, z1):
    """A closed box, outward normals, as ascii STL text."""
    c = np.array([(x0 + x1) / 2, (y0 + y1) / 2, (z0 + z1) / 2])
    P = np.array([[x, y, z] for z in (z0, z1) for y in (y0, y1)
                  for x in (x0, x1)])
    quads = [(0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6),
             (0, 2, 6, 4), (1, 3, 7, 5)]
    out = ["solid %s" % name]
    for q in quads:
        for tri in ((q[0], q[1], q[2]), (q[0], q[2], q[3])):
            a, b, cc = P[list(tri)]
            nrm = np.cross(b - a, cc - a)
            if nrm @ ((a + b + cc) / 3 - c) < 0:
                b, cc = cc, b
                nrm = -nrm
            nrm /= np.linalg.norm(nrm)
            out.append("facet normal %.9e %.9e %.9e" % tuple(nrm))
            out.append("outer loop")
            for v in (a, b, cc):
                out.append("vertex %.9e %.9e %.9e" % tuple(v))
            out.append("endloop")
            out.append("endfacet")
    out.append("endsolid %s" % name)
    return "\n".join(out) + "\n"


def strip_case(tmp_path, name, membrane, z=0.0, end=0.3, write=0.1,
               tools=None, monitor=1):
    """Strip of N x 1 faces, x in [-B, B], y in [-W/2, W/2], mid-surface
    (the faMesh patch) at height z, thickness H0 below it; a line of
    membrane.dat every monitor steps."""
    case = tmp_path / name
    (case / "system").mkdir(parents=True)
    for f in ["faSchemes", "faSolution", "fvSchemes", "fvSolution"]:
        (case / "system" / f).write_text(
            (TUTORIAL / "system" / f).read_text())
    write_foam_dict(case / "system" / "controlDict",
                    CONTROL % (end, write, monitor))
    write_foam_dict(case / "system" / "blockMeshDict", STRIP_BLOCKMESH % dict(
        x0=-B, x1=B, y0=-W / 2, y1=W / 2, zb=z - H0, zt=z, n=N))
    write_foam_dict(case / "constant" / "faMesh" / "faMeshDefinition",
                    FA_DEFINITION)
    write_foam_dict(
        case / "0" / "h",
        "dimensions [0 1 0 0 0 0 0];\ninternalField uniform %g;\n"
        "boundaryField { ends { type zeroGradient; } "
        "sides { type zeroGradient; } }\n" % H0, name="h",
        cls="areaScalarField")
    write_foam_dict(
        case / "constant" / "materialProperties",
        "equationOfState { model rhoConst; rhoConstCoeffs { rho %g; } }\n"
        "hyperelastic { model MooneyRivlin; MooneyRivlinCoeffs "
        "{ C10 %g; C01 %g; } }\n" % (RHO, C10, C01))
    write_foam_dict(case / "constant" / "membraneProperties",
                    "T 433.15;\n" + membrane)
    for fname, text in (tools or {}).items():
        p = case / "constant" / "triSurface" / fname
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return case


def sheet_points(case, time):
    """Current points of the faMesh patch (the mid-surface): the mesh
    points at the sheet's height (the top of the one-cell mesh)."""
    pts = read_points(case / time / "polyMesh" / "points")
    ref = read_points(case / "constant" / "polyMesh" / "points")
    top = ref[:, 2] > ref[:, 2].min() + 0.5 * H0
    return pts[top], ref[top]


# ---------------------------------------------------------------------------
# Plane strain
# ---------------------------------------------------------------------------

def test_plane_strain_strip_inflation(tmp_path, foam_env):
    """Strip inflated to H/b about 0.5 under a slow ramp with damping
    (quasi-static).  Discrete equilibrium of the polygon under nodal
    pressure loads is an inscribed regular polygon (T = p R exactly), its
    length shorter than the arc by (dtheta)^2/24 ~ 1e-4 (measured 1.2e-4
    on the crown height): 0.1 % covers it and the residual dynamics."""
    P = tt.stripPressure(0.025, B, H0, C10, C01)
    case = strip_case(
        tmp_path, "planeStrain",
        "clampedPatches (ends);\n"
        "planeStrainDirection (0 1 0);\n"
        "pressure table ((0 0) (0.4 %.9g) (0.6 %.9g));\n"
        "damping 150;\n" % (P, P),
        end=0.6, write=0.6, monitor=50)
    log = mesh_and_run(foam_env, case)
    assert "planeStrainDirection (0 1 0)" in log
    assert "contactOffset none (default)" in log
    mon = read_monitor(case)
    H = mon["maxDisplacement"][-1]
    Href = brentq(lambda h: tt.stripPressure(h, B, H0, C10, C01) - P,
                  1e-4, 1.9 * B, xtol=1e-14)
    print("crown height", H, "closed form", Href, "rel", H / Href - 1)
    assert H == pytest.approx(Href, rel=1e-3)
    assert mon["kineticEnergy"][-1] < 1e-3 * mon["internalEnergy"][-1]
    # lambda2: the stretch along y, exactly 1 (the nodes keep their y)
    l1 = read_area_scalar(case / "0.6" / "lambda1", N)
    l2 = read_area_scalar(case / "0.6" / "lambda2", N)
    assert np.max(np.abs(l2 - 1)) < 1e-10
    assert l1.min() > 1.05
    pts, ref = sheet_points(case, "0.6")
    assert np.max(np.abs(pts[:, 1] - ref[:, 1])) < 1e-14


# ---------------------------------------------------------------------------
# Contact offset
# ---------------------------------------------------------------------------

LOWER = box_stl("lower", -2 * B, 2 * B, -0.02, 0.02, -0.01, 0.0)


def test_drop_on_tool_half_thickness(tmp_path, foam_env):
    """Unclamped strip 1 mm above its resting height dropped by gravity
    onto a flat tool (Coulomb 0.3): at rest its mid-surface is h/2 above
    the tool on every node (1 %), the whole sheet in contact."""
    case = strip_case(
        tmp_path, "drop",
        "planeStrainDirection (0 1 0);\n"
        "contactOffset halfThickness;\n"
        "gravity (0 0 -9.81);\ndamping 100;\n"
        "tools { lower { file lower.stl; contactLaw Coulomb; mu 0.3;"
        " searchDistance 0.01; } }\n",
        z=0.5 * H0 + 0.001, end=0.1, write=0.1, monitor=50,
        tools={"lower.stl": LOWER})
    log = mesh_and_run(foam_env, case)
    assert "Clamped nodes: 0 of" in log
    assert "Unclamped sheet: it rests on or hangs from its 1 tool(s)" in log
    assert "contactOffset halfThickness\n" in log
    pts, _ = sheet_points(case, "0.1")
    print("mid-surface z / (h/2):", pts[:, 2].min() / (0.5 * H0),
          pts[:, 2].max() / (0.5 * H0))
    assert np.allclose(pts[:, 2], 0.5 * H0, rtol=0.01)
    contact = read_area_scalar(case / "0.1" / "contact", N)
    assert np.all(contact == 1)
    mon = read_monitor(case)
    # unclamped: no enclosed volume (written 0)
    assert np.all(mon["enclosedVolume"] == 0)
    # the resting nodes stay in contact (no flicker at the tolerance)
    assert np.all(mon["contactFraction"][mon["time"] > 0.05] == 1)


SQUEEZE_GAP0, SQUEEZE_GAP1 = 2 * H0, 0.9 * H0


def squeeze_strip(tmp_path, extra=""):
    """Strip resting h/2 above the lower tool; the upper tool closes from
    a gap 2h to 0.9h (frictionless) between 0.02 and 0.08 s; extra:
    more entries of membraneProperties (e.g. the integration)."""
    gap0, gap1 = SQUEEZE_GAP0, SQUEEZE_GAP1
    upper = box_stl("upper", -2 * B, 2 * B, -0.02, 0.02, gap0, gap0 + 0.01)
    return strip_case(
        tmp_path, "squeeze",
        "planeStrainDirection (0 1 0);\n"
        "contactOffset halfThickness;\n"
        "gravity (0 0 -9.81);\ndamping 100;\n"
        "tools\n{\n"
        "    lower { file lower.stl; contactLaw frictionless;"
        " searchDistance 0.01; }\n"
        "    upper { file upper.stl; contactLaw frictionless;"
        " searchDistance 0.01;\n"
        "        displacement table ((0 (0 0 0)) (0.02 (0 0 0))"
        " (0.08 (0 0 %g)) (0.1 (0 0 %g))); }\n"
        "}\n" % (gap1 - gap0, gap1 - gap0) + extra,
        z=0.5 * H0, end=0.1, write=0.1, monitor=50,
        tools={"lower.stl": LOWER, "upper.stl": upper})


def test_squeeze_between_tools(tmp_path, foam_env):
    """Strip resting h/2 above the lower tool; the upper tool closes from
    a gap 2h to 0.9h (frictionless): every node ends midway, z = 0.45 h,
    and the squeeze is reported."""
    gap1 = SQUEEZE_GAP1
    case = squeeze_strip(tmp_path)
    log = mesh_and_run(foam_env, case)
    assert "squeezed between two tools closer than their thickness" in log
    pts, _ = sheet_points(case, "0.1")
    print("mid-surface z / gap:", pts[:, 2].min() / gap1,
          pts[:, 2].max() / gap1)
    assert np.allclose(pts[:, 2], 0.5 * gap1, rtol=1e-6)


# ---------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("entry, message", [
    ("clampedPatches (ends);\nplaneStrainDirection (0 0 0);\n",
     "Entry planeStrainDirection (0 0 0)"),
    ("clampedPatches (ends);\ncontactOffset quarter;\n",
     "quarter"),
    ("volume table ((0 0) (1 1e-5));\n"
     "tools { lower { file lower.stl; contactLaw Coulomb; mu 0.3; } }\n",
     "Entry volume"),
])
def test_bad_input(tmp_path, foam_env, entry, message):
    case = strip_case(tmp_path, "bad", entry, z=0.01, end=0.01, write=0.01,
                      tools={"lower.stl": LOWER})
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert message in log
    assert "FOAM FATAL" in log


def test_unclamped_without_tool_warns(tmp_path, foam_env):
    """No clamp and no tool: allowed with a warning (a free sheet)."""
    case = strip_case(tmp_path, "free", "gravity (0 0 -9.81);\n",
                      end=0.001, write=0.001)
    log = mesh_and_run(foam_env, case)
    assert "No node of the sheet is clamped and there is no tool" in log
    assert last_time(case) == "0.001"


# ---------------------------------------------------------------------------
# The hat-section forming tutorial (slow tier: about 4 min CPU, one core)
# ---------------------------------------------------------------------------

HAT = REPO / "tutorials" / "processChains" / "hatSection" / "forming"


def hat_report(case, env):
    """report.py of the tutorial, as a dict of floats or tuples."""
    import subprocess
    out = subprocess.run([sys.executable, str(case / "report.py")],
                         cwd=case, env=env, check=True, capture_output=True,
                         text=True).stdout
    res = {}
    for line in out.splitlines():
        key, _, val = line.rpartition("  ")
        vals = [float(v) for v in val.split(",")]
        res[key.strip()] = vals[0] if len(vals) == 1 else tuple(vals)
    return res


@pytest.mark.slow
def test_hat_forming_tutorial(tmp_path, foam_env):
    """The coarse forming of tutorials/processChains/hatSection/forming, end to end:
    the blank lies on the lower tool, the upper tool at d = 0.25 mm, the
    blank ends about 10 mm short of the cavity ends (the flow length of
    hatGeometry), sheet material conserved (EOS thickness), the bottom
    cooled more than the top, the core still hot, quasi-static press;
    with bending and no damping (issue 18), no folded face."""
    import shutil
    import subprocess
    case = tmp_path / "forming"
    def results(folder, names):
        """Results of a run in the source tree: not copied."""
        return [n for n in names
                if re.fullmatch(r"[0-9.eE+-]+", n)
                or n.startswith("log.")
                or n in ("postProcessing", "triSurface", "pressDisplacement")]
    shutil.copytree(HAT, case, ignore=results)
    subprocess.run(["./Allrun"], cwd=case, env=foam_env, check=True,
                   capture_output=True, timeout=3000)
    r = hat_report(case, foam_env)
    print(r)
    # written times 0 (the initial fields) to 8; the sheet file at each
    # written time of the run (postProcessing/sheet/8/sheet.vtk feeds
    # ../flow)
    for t in ["6", "7", "8"]:
        assert (case / "postProcessing" / "sheet" / t / "sheet.vtk").exists()
    assert (case / "0" / "h").exists()
    # measured (README, bending, no damping): 88 % of the nodes on the
    # lower tool (the damped membrane: all), 64 % on the upper tool at
    # d = 0.25 mm (membrane 13 %, the walls): the 4 mm sheet bridges the
    # lower tool's concave corners in the drop and the press pushes it in
    assert r["nodes on the lower tool"] > 0.8
    assert r["nodes on the upper tool"] > 0.1
    assert r["folded faces (n_z < 0)"] == 0
    # no node deeper than 1 % of h into the offset surfaces
    clear = r["min clearance to the lower / upper offset surface [mm]"]
    assert min(clear) > -0.04
    # blank ends: 7.9 mm short of the cavity ends (the design's 10 mm
    # less the stretch of the drape; the damped membrane 6.7 mm)
    xe = r["cavity end x [mm]"]
    ends = r["blank ends x [mm]"]
    assert xe - ends[1] == pytest.approx(6.9, abs=1.5)
    assert -ends[0] == pytest.approx(ends[1], abs=0.5)
    # thickness 3.77 to 4.04 mm: moderate forming (the paper); the
    # bending sheet thickens by up to 1 % at the wall feet and crown
    # edges (x = +-99 and +-54 mm), pressed in from its bridge (the
    # damped membrane 3.81 to 3.97 mm)
    hmin, hmax = r["h min, max [mm]"]
    assert 3.6 < hmin < hmax < 4.1
    # heat: the bottom of the faces long on the lower tool cooled
    # towards it (measured min 449.8 K), colder than the top and the
    # core; the faces that bridged the corners until the press keep a
    # hot bottom (max 542.5 K; the damped membrane, all on the tool from
    # 6 s: 446.7 to 457.6 K); the top touched by the upper tool from
    # about 7.5 s (min 495.5 K)
    Tb, Tt, Tc = (r["T bottom (-n, lower tool) min, max [K]"],
                  r["T top (+n, upper tool) min, max [K]"],
                  r["T core min, max [K]"])
    assert 423.15 < Tb[0] < 470
    assert Tb[0] < Tt[0] and Tb[0] < Tc[0]
    assert max(Tb[1], Tt[1], Tc[1]) <= 560.45 + 1e-6
    assert Tc[0] > 520 and Tt[0] > 480
    # the paper: X <= 0.15 through forming
    assert 0 <= r["X mean max [-]"] < 0.15
    # the undamped drop is dynamic (measured max K/W_ext 0.61 of the
    # mass-scaled sheet; the damped membrane's quasi-static drape 0.033),
    # the press quasi-static (measured 0.0038)
    assert 0.3 < r["max kinetic energy / max external work"] < 0.9
    assert r["press 6-8 s: max K / dissipated"] < 0.05
