"""scripts/newPart and the boxTray process chain (issue 19).

Default tier (about 10 s): newPart on tutorials/processChains/boxTray
(its STL files, its system/newPartDict): the flow mesh passes checkMesh,
its volume (writeCellVolumes) equals the cavity of the tray's design at
the end of forming within 2e-4 (reference: the midpoint rule on a 0.1 mm
grid of the design's height fields, whose own error is below 1e-4: the
walls' kinks fall on its cell edges or cut few cells), the press table
starts at rest and ends squeezeStroke above closure, and bad input stops
with the file and the entry named, nothing of the user's overwritten.

Slow tier (--full, about 3 min): the tutorial's Allrun (newPart, forming,
mapping, flow, partExport, plotPart): mapped melt volume within 1 % of
the sheet volume (the issue's band), fill fraction between the start's
and 1, T within the tool and blank temperatures, X in [0, 1], the
exported part's volume against the melt volume.
"""

import json
import shutil
import sys

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import REPO, run_app

from formflow import foamcase  # noqa: E402

TUTORIAL = REPO / "tutorials" / "processChains" / "boxTray"
NEW_PART = REPO / "scripts" / "newPart"

# The tray's design (the STL files were made from it once): plateau
# half-sizes a, b, height H, 45 deg walls, upper tool its offset by t
H, A, B, T = 10e-3, 30e-3, 15e-3, 3.75e-3
LX, LY = 60e-3, 40e-3


def z_lower(x, y):
    return np.maximum(0, H - np.maximum(np.maximum(abs(x) - A, abs(y) - B),
                                        0))


def z_upper(x, y):
    return np.maximum(T, np.minimum(H + T, H + T*np.sqrt(2)
                                    - np.maximum(abs(x) - A, abs(y) - B)))


def cavity_volume(stroke, n=1200):
    x = (np.arange(n) + 0.5)/n*2*LX - LX
    y = (np.arange(n*LY//LX) + 0.5)/(n*LY//LX)*2*LY - LY
    X, Y = np.meshgrid(x, y)
    dA = (2*LX/n)*(2*LY/len(y))
    return float(np.sum(z_upper(X, Y) + stroke - z_lower(X, Y))*dA)


def new_part(env, top, check=True):
    return run_app(env, [sys.executable, str(NEW_PART), "-case", str(top)],
                   top, log="log.newPart", check=check)


@pytest.fixture(scope="module")
def tray(tmp_path_factory, foam_env):
    top = tmp_path_factory.mktemp("newPart") / "boxTray"
    shutil.copytree(TUTORIAL, top)
    new_part(foam_env, top)
    return top


def test_flow_mesh_is_the_cavity(tray, foam_env):
    flow = tray / "flow"
    assert "Mesh OK." in (flow / "log.checkMesh").read_text()
    stroke = 5e-4
    t0 = "0.8"
    shutil.copytree(flow / "0.orig", flow / t0)
    run_app(foam_env, ["postProcess", "-func", "writeCellVolumes", "-time",
                       t0], flow, log="log.writeCellVolumes")
    V = foamcase.read_internal(flow / t0 / "V")
    assert len(V) == 1120*4
    ref = cavity_volume(stroke)
    assert np.sum(V) == pytest.approx(ref, rel=2e-4)
    b = foamcase.read_list(flow / "constant" / "polyMesh" / "boundary")
    assert set(b) == {"lowerWall", "upperWall", "ventXmin", "ventXmax",
                      "rim"}
    # the vents are the x ends of the rim: 20 faces along y x 4 layers
    assert int(b["ventXmin"]["nFaces"]) == int(b["ventXmax"]["nFaces"]) \
        == 20*4
    pp = flow / "constant" / "pressProperties"
    assert float(foamcase.get_entry(pp, "finalGap")) == pytest.approx(T)


def test_press_table_and_tools(tray):
    f = tray / "forming"
    text = (f / "constant" / "pressDisplacement").read_text()
    rows = [r.strip() for r in text[text.index("(\n") + 2:].splitlines()
            if r.strip().startswith("(")]
    t = [float(r.strip("()").split()[0]) for r in rows]
    z = [float(r.replace("(", " ").replace(")", " ").split()[-1])
         for r in rows]
    assert z[0] == 0 and z[1] == 0 and t[1] == pytest.approx(0.2)
    k = t.index(min(t, key=lambda v: abs(v - 0.8)))
    # at the end of forming the upper tool is the stroke above closure:
    # its lowest point (T above the flange when closed) at T + stroke
    lowest = None
    for line in (f / "constant" / "triSurface" / "upper.stl").read_text() \
            .splitlines():
        if line.strip().startswith("vertex"):
            zz = float(line.split()[3])
            lowest = zz if lowest is None else min(lowest, zz)
    assert lowest + z[k] == pytest.approx(T + 5e-4, abs=1e-9)
    # the 3D part: the template's plane-strain entry removed, the tool
    # temperatures set
    mp = FoamFile(f / "constant" / "membraneProperties")
    assert "planeStrainDirection" not in mp
    assert float(mp["tools"]["upper"]["T"]) == pytest.approx(423.15)
    assert float(mp["T"]) == pytest.approx(560.45)


def test_bad_input(tmp_path, foam_env):
    top = tmp_path / "part"
    shutil.copytree(TUTORIAL, top)
    d = top / "system" / "newPartDict"
    text = d.read_text()
    # a missing entry
    d.write_text(text.replace("thickness   0.004;", ""))
    p = new_part(foam_env, top, check=False)
    assert p.returncode != 0
    assert "newPartDict: entry blank/thickness missing" in p.stdout
    # a missing STL file
    d.write_text(text.replace("cad/upperTool.stl", "cad/nothere.stl"))
    p = new_part(foam_env, top, check=False)
    assert p.returncode != 0 and "entry tools/upper: no file" in p.stdout \
        and "nothere.stl" in p.stdout
    # a missing material card, an outline that is not a quadrilateral
    d.write_text(text.replace("etc/materials/PA6GF47", "etc/materials/none"))
    p = new_part(foam_env, top, check=False)
    assert p.returncode != 0 and "entry material: no file" in p.stdout
    d.write_text(text.replace("(-0.05 0.035));", "(-0.05 0.035) (-0.06 0));"))
    p = new_part(foam_env, top, check=False)
    assert p.returncode != 0 and "entry blank/outline: 5 points" in p.stdout
    # the user's own forming/ is not overwritten
    d.write_text(text)
    (top / "forming").mkdir()
    (top / "forming" / "mine").write_text("keep")
    p = new_part(foam_env, top, check=False)
    assert p.returncode != 0 and "not overwritten" in p.stdout
    assert (top / "forming" / "mine").read_text() == "keep"
    assert not (top / "flow").exists()


@pytest.mark.slow
def test_boxTray_chain(tmp_path, foam_env):
    top = tmp_path / "boxTray"
    shutil.copytree(TUTORIAL, top)
    run_app(foam_env, ["./Allrun"], top, timeout=3600)
    s = json.loads((top / "results" / "summary.json").read_text())
    assert abs(s["mappedVolumeRelDiff"]) < 0.01
    # fill: the sheet's share of the cavity at 0.8 s, then more as the
    # cavity closes, at most full
    assert 0.5 < s["fillFractionStart"] < s["fillFractionEnd"] <= 1.0
    assert 423.15 - 1 < s["Tmin"] < s["Tmax"] < 560.45 + 1
    assert 0 <= s["Xmax"] <= 1
    assert abs(s["meltMassRelChange"]) < 0.01
    assert 1/3 - 1e-6 <= s["lambda1Max"] <= 1 + 1e-6
    # the squeezed part's shell holds the melt of its columns (fill above
    # 0.5): at most the mapped melt, and the columns at the melt front
    # that are dropped hold a few per cent of it
    from formflow import shellExport
    r = shellExport.read_inp(top / "results" / "part_squeezed.inp")
    Vshell = np.sum(shellExport.face_areas(r["points"], r["faces"])
                    * r["thickness"])
    flow = top / "flow"
    Vmelt = np.sum(foamcase.read_internal(flow / "1.7" / "V")
                   * foamcase.read_internal(flow / "1.7" / "alpha.melt"))
    assert 0.9*Vmelt < Vshell <= Vmelt*(1 + 1e-6)
    for f in ("part_formed.inp", "part_squeezed.inp", "part_squeezed.vtu",
              "pressForce.png", "fillFraction.png", "part_top.png"):
        assert (top / "results" / f).is_file(), f

    # The block-coupled solve on this prism cavity (non-orthogonality
    # 65.8 deg, explicit corrections in the block matrix) diverges in its
    # first step even with the air floor at 1e-6 and no suction at the
    # vent (measured, issue 15): the stop must not blame the air floor
    coupled = top / "flowCoupled"
    coupled.mkdir()
    for d in ("constant", "system", "0.8"):
        shutil.copytree(flow / d, coupled / d)
    FoamFile(coupled / "system" / "fvSolution")[("PIMPLE", "coupling")] = \
        "coupled"
    FoamFile(coupled / "system" / "controlDict")["endTime"] = 0.81
    props = coupled / "constant" / "squeezeFlowProperties"
    props.write_text(props.read_text().replace(
        "viscosityRatioMin 1e-4;", "viscosityRatioMin 1e-6;"))
    proc = run_app(foam_env, ["squeezeFlowFoam"], coupled, check=False)
    if proc.returncode != 0:
        msg = proc.stdout[proc.stdout.index("FOAM FATAL ERROR"):]
        assert "not sucked below the vent pressure" in msg, msg
        assert "non-orthogonality 65.8" in msg, msg
        assert "coupling segregated" in msg, msg
        assert (coupled / "0.8.failedStart").is_dir()


def test_partExport_of_a_flow_case(tray, foam_env, tmp_path):
    """partExport --flow on the tray's cavity with a known melt: the lower
    half of every column (the cells below the middle surface) full, T, X
    and A uniform.  Each element's thickness is then the lower half's
    volume over the tool face's area, 0.5 mean(vertical gap at its three
    points) |n_z| (a prism with vertical edges over a plane triangle, the
    gap linear on it), from the design's height fields; the nodes lie
    half-way between the tools; axis 1 is x projected onto the element.
    Tolerances: the mesh and the STL hold the points to 9-12 digits."""
    flow = tmp_path / "flow"
    shutil.copytree(tray / "flow", flow)
    t = "1.7"
    shutil.copytree(flow / "0.orig", flow / t)
    for func in ("writeCellCentres", "writeCellVolumes"):
        run_app(foam_env, ["postProcess", "-func", func, "-time", t], flow,
                log="log." + func)
    C = foamcase.read_internal(flow / t / "C")
    stroke = 5e-4
    zmid = 0.5*(z_lower(C[:, 0], C[:, 1]) + z_upper(C[:, 0], C[:, 1])
                + stroke)
    alpha = (C[:, 2] < zmid).astype(float)
    assert alpha.sum() == len(C)//2
    a = flow / t / "alpha.melt"
    text = a.read_text().replace(
        "internalField   uniform 0;",
        "internalField   nonuniform List<scalar> %d\n(\n%s\n);"
        % (len(alpha), "\n".join("%g" % v for v in alpha)))
    a.write_text(text)
    for name, cls, value in (("X", "volScalarField", "0.25"),
                             ("A", "volSymmTensorField",
                              "(0.7 0 0 0.2 0 0.1)")):
        (flow / t / name).write_text(
            "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
            "dimensions [0 0 0 0 0 0 0];\ninternalField uniform %s;\n"
            "boundaryField { \".*\" { type zeroGradient; } }\n"
            % (cls, name, value))
    proc = run_app(foam_env, [sys.executable, str(REPO / "scripts" /
                                                  "partExport"),
                              "--flow", str(flow), "--time", t, "--minFill",
                              "0.4", "-o", str(tmp_path / "sq.inp")],
                   tmp_path, log="log.partExport")
    assert "1120 elements" in proc.stdout
    from formflow import shellExport
    r = shellExport.read_inp(tmp_path / "sq.inp")
    p = r["points"]
    np.testing.assert_allclose(
        p[:, 2], 0.5*(z_lower(p[:, 0], p[:, 1]) + z_upper(p[:, 0], p[:, 1])
                      + stroke), atol=1e-9)
    # the tool face under each element: the nodes less half the gap
    gv = z_upper(p[:, 0], p[:, 1]) + stroke - z_lower(p[:, 0], p[:, 1])
    base = p.copy()
    base[:, 2] = z_lower(p[:, 0], p[:, 1])
    n = shellExport.face_normals(base, r["faces"])
    href = np.array([0.5*gv[f].mean() for f in r["faces"]])*np.abs(n[:, 2])
    np.testing.assert_allclose(r["thickness"], href, rtol=1e-6)
    np.testing.assert_allclose(r["data"]["X"], 0.25, rtol=1e-9)
    np.testing.assert_allclose(r["data"]["T"], 423.15, rtol=1e-9)
    nm = shellExport.face_normals(p, r["faces"])
    x = np.array([1.0, 0, 0]) - np.outer(nm[:, 0], [1.0, 1, 1])*nm
    x /= np.linalg.norm(x, axis=1)[:, None]
    assert np.abs(np.sum(r["axis1"]*x, axis=1)).min() > 1 - 1e-8


def test_blank_from_an_stl(tmp_path, foam_env):
    """blank/surface: a flat 16-sided blank (an STL in mm, 112 triangles)
    instead of the quadrilateral outline: the one-cell mesh passes
    checkMesh, its sheet patch is the STL's triangles, and the sheet's
    volume (sum of the prism volumes) is the polygon's area times h0."""
    top = tmp_path / "part"
    shutil.copytree(TUTORIAL, top)
    n, R = 16, [0.0, 12.0, 24.0, 36.0, 45.0]

    def pt(r, k):
        a = 2*np.pi*k/n
        return (1.2*r*np.cos(a), 0.8*r*np.sin(a), 7.0)
    rows = ["solid blank"]
    for i in range(len(R) - 1):
        for k in range(n):
            a, b = pt(R[i], k), pt(R[i], k + 1)
            c, d = pt(R[i + 1], k), pt(R[i + 1], k + 1)
            for tri in ([(a, c, d)] if i == 0 else [(a, c, d), (a, d, b)]):
                rows += [" facet normal 0 0 1", "  outer loop"]
                rows += ["   vertex %.9g %.9g %.9g" % v for v in tri]
                rows += ["  endloop", " endfacet"]
    rows.append("endsolid blank")
    (top / "cad" / "blank.stl").write_text("\n".join(rows) + "\n")
    d = top / "system" / "newPartDict"
    text = d.read_text()
    start = text.index("    outline")
    d.write_text(text[:start] + '    surface     "cad/blank.stl";\n'
                 + text[text.index("\n", start) + 1:])
    new_part(foam_env, top)
    f = top / "forming"
    b = foamcase.read_list(f / "constant" / "polyMesh" / "boundary")
    assert int(b["sheet"]["nFaces"]) == 112
    run_app(foam_env, ["checkMesh"], f)
    assert "Mesh OK." in (f / "log.checkMesh").read_text()
    run_app(foam_env, ["postProcess", "-func", "writeCellVolumes", "-time",
                       "0"], f, log="log.writeCellVolumes")
    V = foamcase.read_internal(f / "0" / "V")
    area = 0.5*n*np.sin(2*np.pi/n)*(1.2*45e-3)*(0.8*45e-3)
    assert np.sum(V) == pytest.approx(area*4e-3, rel=1e-6)
