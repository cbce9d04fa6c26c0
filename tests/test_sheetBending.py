"""Bending stiffness of the sheet (issue 18): entry bending of
membraneProperties, sheetBending family (src/membrane/sheetBending).

The rotation-free basic shell triangle (bending basicShellTriangle) against
closed forms of Kirchhoff plate theory, static answers from the explicit
solver with mass-proportional damping (c = 2 omega_1, run to a kinetic
energy below 1e-6 of the strain energy):

- cantilever strip under its own weight (plane strain, one face wide):
  tip deflection q L^4/(8 D) with D = E t^3/(12 (1 - nu^2)) the
  cylindrical-bending rigidity of the strip (the beam's E I per width for
  plane strain; neo-Hookean, incompressible: D = 4 G t^3/12);
- simply supported square plate under uniform pressure: centre deflection
  against Navier's double series (Timoshenko and Woinowsky-Krieger,
  Theory of plates and shells, section 30), summed here;
- clamped square plate (slow tier): Timoshenko's table 35,
  w = 0.00126 p a^4/D;
- observed order on three meshes (slow tier);
- bending none is the membrane, bit for bit;
- the inflation of the tutorial inflationVerification with bending on
  (a/t = 50): pole heights within the band of the membrane test (slow).

Small deflections (w/t < 0.01 for the plates, w/L = 0.0045 for the strip)
keep the membrane action and the geometric nonlinearity below 1e-4 of
the answer.
"""

import pathlib
import shutil

import numpy as np
import pytest

from conftest import REPO, run_app
from formflow.studies import load_dat

SRC = REPO / "tutorials" / "membraneFormingFoam" / "inflationVerification"

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {obj};
}}
"""

MU = 1e8          # shear modulus G of the neo-Hookean sheet [Pa]
RHO = 1200.0      # [kg/m3]


def write(path, cls, obj, body):
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER.format(cls=cls, obj=obj) + body)


def rect_case(case, nx, ny, Lx, Ly, t, membrane, endTime, monitor=100):
    """A flat Lx x Ly sheet of thickness t, nx x ny quads, one cell thick;
    patches left (x = 0), right, front (y = 0), rear; faMesh on the top."""
    case = pathlib.Path(case)
    (case / "system").mkdir(parents=True, exist_ok=True)
    for f in ["faSchemes", "faSolution", "fvSchemes", "fvSolution"]:
        shutil.copy(SRC / "system" / f, case / "system" / f)
    write(case / "system" / "blockMeshDict", "dictionary", "blockMeshDict",
          f"""
convertToMeters 1;
vertices
(
    (0 0 0) ({Lx} 0 0) ({Lx} {Ly} 0) (0 {Ly} 0)
    (0 0 {t}) ({Lx} 0 {t}) ({Lx} {Ly} {t}) (0 {Ly} {t})
);
blocks ( hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1) );
boundary
(
    sheet {{ type patch; faces ((4 5 6 7)); }}
    back  {{ type patch; faces ((0 3 2 1)); }}
    left  {{ type patch; faces ((0 4 7 3)); }}
    right {{ type patch; faces ((1 2 6 5)); }}
    front {{ type patch; faces ((0 1 5 4)); }}
    rear  {{ type patch; faces ((3 7 6 2)); }}
);
""")
    sides = ["left", "right", "front", "rear"]
    write(case / "constant" / "faMesh" / "faMeshDefinition", "dictionary",
          "faMeshDefinition", "\npolyMeshPatches  1(sheet);\nboundary\n{\n"
          + "".join(f"    {p} {{ type patch; ownerPolyPatch sheet; "
                    f"neighbourPolyPatch {p}; }}\n" for p in sides) + "}\n")
    write(case / "0" / "h", "areaScalarField", "h",
          f"\ndimensions [0 1 0 0 0 0 0];\ninternalField uniform {t};\n"
          "boundaryField\n{\n"
          + "".join(f"    {p} {{ type zeroGradient; }}\n" for p in sides)
          + "}\n")
    write(case / "constant" / "materialProperties", "dictionary",
          "materialProperties", f"""
equationOfState {{ model rhoConst; rhoConstCoeffs {{ rho {RHO}; }} }}
hyperelastic {{ model neoHookean; neoHookeanCoeffs {{ C10 {MU / 2}; }} }}
""")
    write(case / "constant" / "membraneProperties", "dictionary",
          "membraneProperties", "\nT 293.15;\nreportInterval 1000000;\n"
          + membrane)
    write(case / "system" / "controlDict", "dictionary", "controlDict", f"""
application     membraneFormingFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {endTime};
deltaT          1e-6;
writeControl    adjustableRunTime;
writeInterval   {endTime};
purgeWrite      0;
writeFormat     ascii;
writePrecision  12;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
functions
{{
    membrane
    {{
        type            membraneMonitor;
        libs            ("libformFlowFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   {monitor};
    }}
}}
""")
    return case


def run(env, case):
    for app in ["blockMesh", "makeFaMesh"]:
        run_app(env, [app], case)
    log = run_app(env, ["membraneFormingFoam"], case, timeout=1200).stdout
    mon = load_dat(case / "postProcessing" / "membrane" / "0"
                   / "membrane.dat")
    return log, mon


def rigidity(t):
    """D of the incompressible neo-Hookean sheet: E/(1 - nu^2) = 4 G."""
    return 4 * MU * t**3 / 12


# ---------------------------------------------------------------------------
# Cantilever strip under its own weight
# ---------------------------------------------------------------------------

CL, CB, CT, CG = 0.1, 0.01, 1e-3, 1.0     # length, width, thickness, g


def cantilever_reference():
    return RHO * CG * CT * CL**4 / (8 * rigidity(CT))


def cantilever(env, tmp_path, nx):
    D = rigidity(CT)
    omega1 = 1.875**2 * np.sqrt(D / (RHO * CT)) / CL**2
    case = rect_case(tmp_path / ("cantilever%d" % nx), nx, 1, CL, CB, CT, f"""
clampedPatches (left);
gravity (0 0 -{CG});
pressure constant 0;
planeStrainDirection (0 1 0);
damping {2 * omega1};
bending basicShellTriangle;
""", endTime=0.35)
    log, mon = run(env, case)
    # at rest: a residual oscillation of relative amplitude < 1e-3
    assert mon["kineticEnergy"][-1] < 1e-6 * mon["internalEnergy"][-1]
    # the tip, the largest displacement (its axial part is O(w^2/L))
    return log, mon["maxDisplacement"][-1] / cantilever_reference() - 1, mon


def test_cantilever_own_weight(tmp_path, foam_env):
    """Tip deflection within 2% at the default mesh, 20 faces (issue 18;
    measured +0.49%: second order, see the mesh study).  The bending
    energy is that of its forces: W_ext = U + K + D within 1e-5 of W_ext
    (measured 3.5e-8), and at rest under the dead load U = W_ext/2
    (Clapeyron, linear elastic) within 1e-4 (measured 0.4999963)."""
    log, err, mon = cantilever(foam_env, tmp_path, 20)
    W = mon["externalWork"]
    balance = (mon["internalEnergy"] + mon["kineticEnergy"]
               + mon["dissipatedEnergy"])
    assert np.max(np.abs(W - balance)) < 1e-5 * np.max(np.abs(W))
    assert mon["internalEnergy"][-1] / W[-1] == pytest.approx(0.5, abs=1e-4)
    assert "bending basicShellTriangle" in log
    assert "clampedEdges clamped (default)" in log
    print("cantilever error", err)
    assert abs(err) < 0.02


@pytest.mark.slow
def test_cantilever_order(tmp_path, foam_env):
    """Error and observed order on 10, 20, 40 faces: second order
    (measured +1.9%, +0.49%, +0.12%: orders 1.96, 1.99); band 1.8 to 2.2."""
    errs = [cantilever(foam_env, tmp_path, n)[1] for n in (10, 20, 40)]
    print("cantilever errors", errs)
    orders = [np.log2(errs[i] / errs[i + 1]) for i in range(2)]
    print("orders", orders)
    assert abs(errs[-1]) < 0.005
    for p in orders:
        assert 1.8 < p < 2.2


# ---------------------------------------------------------------------------
# Square plate under uniform pressure
# ---------------------------------------------------------------------------

PA = 0.1          # side [m]
PT = 3e-3         # thickness [m] (a/t = 33)


def navier_centre(p, a, D, terms=199):
    """Centre deflection of the simply supported square plate, Navier's
    series w = 16 p/(pi^6 D) sum_(m,n odd) sin(m pi/2) sin(n pi/2)
    / (m n (m^2/a^2 + n^2/a^2)^2)."""
    m = np.arange(1, terms + 1, 2)
    M, N = np.meshgrid(m, m)
    s = np.sin(M * np.pi / 2) * np.sin(N * np.pi / 2) \
        / (M * N * (M**2 + N**2)**2)
    return 16 * p * a**4 / (np.pi**6 * D) * s.sum()


def plate(env, tmp_path, n, edges, endTime=0.02, bending=True):
    D = rigidity(PT)
    p = 1e-3 * PT * D / PA**4        # w/t ~ 4e-3 (simply supported)
    omega = 2 * np.pi**2 / PA**2 * np.sqrt(D / (RHO * PT))
    extra = ("bending basicShellTriangle;\n"
             f"basicShellTriangleCoeffs {{ clampedEdges {edges}; }}\n"
             if bending else "")
    case = rect_case(tmp_path / ("plate%d%s" % (n, edges)), n, n, PA, PA, PT,
                     f"""
clampedPatches (left right front rear);
gravity (0 0 0);
pressure constant {p};
damping {2 * omega};
""" + extra, endTime=endTime)
    log, mon = run(env, case)
    return p, D, log, mon


def test_simply_supported_plate(tmp_path, foam_env):
    """Centre deflection against Navier's series within 2% at the
    default mesh, 16 x 16 faces (issue 18; measured +1.2%; 10 x 10: +3.3%,
    20 x 20: +0.77%, second order)."""
    p, D, log, mon = plate(foam_env, tmp_path, 16, "simplySupported")
    assert "clampedEdges simplySupported" in log
    assert mon["kineticEnergy"][-1] < 1e-12 * mon["internalEnergy"][-1]
    ref = navier_centre(p, PA, D)
    # the series itself: Timoshenko's table 8, alpha = 0.00406
    assert ref * D / (p * PA**4) == pytest.approx(0.00406, abs=5e-6)
    err = mon["maxDisplacement"][-1] / ref - 1
    print("simply supported plate error", err)
    assert abs(err) < 0.02


@pytest.mark.slow
def test_plate_order(tmp_path, foam_env):
    """Simply supported: 8, 16, 32 faces a side, second order (band 1.7
    to 2.3; measured +4.7%, +1.2%, +0.31%: 1.92, 1.98) and the finest
    within 0.5%."""
    errs = []
    for n in (8, 16, 32):
        p, D, log, mon = plate(foam_env, tmp_path, n, "simplySupported")
        errs.append(mon["maxDisplacement"][-1] / navier_centre(p, PA, D) - 1)
    print("plate errors", errs)
    orders = [np.log2(errs[i] / errs[i + 1]) for i in range(2)]
    print("orders", orders)
    assert abs(errs[-1]) < 0.005
    for o in orders:
        assert 1.7 < o < 2.3


@pytest.mark.slow
def test_clamped_plate(tmp_path, foam_env):
    """Clamped edges (ghost triangles): centre deflection against
    Timoshenko's table 35, w = 0.00126 p a^4/D, on 8, 16, 32 faces a side.
    Too soft on coarse meshes (measured +31%, +9.0%, +2.7%:
    the clamped edge is the weak point of the face-mean curvature, see
    src/membrane/README.md), converging with order above 1.6 (measured
    1.78, 1.74); the finest within 4%."""
    errs = []
    for n in (8, 16, 32):
        p, D, log, mon = plate(foam_env, tmp_path, n, "clamped", 0.03)
        errs.append(mon["maxDisplacement"][-1] / (0.00126 * p * PA**4 / D)
                    - 1)
    print("clamped plate errors", errs)
    orders = [np.log2(errs[i] / errs[i + 1]) for i in range(2)]
    print("orders", orders)
    assert abs(errs[-1]) < 0.04
    for o in orders:
        assert o > 1.6


def test_bending_none_is_membrane(tmp_path, foam_env):
    """bending none (the default) gives the membrane of before, bit for
    bit: the monitor of a short plate run without the entry and with
    bending none written."""
    _, _, log_a, mon_a = plate(foam_env, tmp_path, 6, "none", 0.02,
                               bending=False)
    assert "bending none (default)" in log_a
    b = tmp_path / "withEntry"
    b.mkdir()
    for d in ["system", "constant", "0"]:
        shutil.copytree(tmp_path / "plate6none" / d, b / d,
                        ignore=shutil.ignore_patterns("polyMesh", "faMesh"))
    shutil.copytree(tmp_path / "plate6none" / "constant" / "faMesh",
                    b / "constant" / "faMesh",
                    ignore=shutil.ignore_patterns("faceLabels", "faBoundary"))
    props = b / "constant" / "membraneProperties"
    props.write_text(props.read_text() + "bending none;\n")
    log_b, mon_b = run(foam_env, b)
    assert "bending none\n" in log_b
    assert len(mon_a["maxDisplacement"]) > 10
    for k in mon_a:
        assert np.array_equal(mon_a[k], mon_b[k]), k


# ---------------------------------------------------------------------------
# The inflation with bending on
# ---------------------------------------------------------------------------

@pytest.mark.slow
def test_inflation_with_bending(tmp_path, foam_env):
    """The tutorial inflationVerification (a/t = 50) with bending on: the
    pole heights within the 2% of test_inflation_pole_height."""
    from formflow.foamcase import set_entry
    from test_membrane_inflation import (copy_tutorial, mesh_and_run,
                                         pole_height_errors, read_monitor)
    case = copy_tutorial(tmp_path)
    set_entry(case / "constant" / "membraneProperties", "bending",
              "basicShellTriangle", add=True)
    log = mesh_and_run(foam_env, case)
    assert "bending basicShellTriangle" in log
    errors = pole_height_errors(read_monitor(case), [1000, 3000, 5000])
    print("pole height errors with bending:", errors)
    for pk, e in errors.items():
        assert abs(e) < 0.02, (pk, e)


def test_bending_with_implicit(tmp_path, foam_env):
    """The implicit schemes have the bending tangent (issue 18,
    tests/test_sheetBendingImplicit.py): bending with integration
    implicit, which stopped with "needs integration explicit" before,
    runs and its step converges."""
    case = rect_case(tmp_path / "implicit", 4, 1, CL, CB, CT, """
clampedPatches (left);
gravity (0 0 -1);
planeStrainDirection (0 1 0);
wrinkling false;
bending basicShellTriangle;
integration implicit;
""", endTime=1e-3)
    for app in ["blockMesh", "makeFaMesh"]:
        run_app(foam_env, [app], case)
    proc = run_app(foam_env, ["membraneFormingFoam"], case, check=False)
    assert proc.returncode == 0
    assert "needs integration explicit" not in proc.stdout
    assert "NOT CONVERGED" not in proc.stdout
