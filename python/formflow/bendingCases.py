"""Flat rectangular sheet cases of the bending verification (issue 18):
a neo-Hookean sheet of nx x ny quads, written from scratch with the
inflation tutorial's numerics; the simply supported / clamped square
plate under pressure and Navier's series for its centre deflection.
Used by tests/test_sheetBending*.py and scripts/benchmarkBending."""

import pathlib
import shutil
import subprocess

import numpy as np

from formflow.foamcase import REPO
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


def run_app(env, args, case, timeout=1200):
    """Run an application in the case, its output in log.<app>; raise
    with the output's tail if it fails."""
    proc = subprocess.run(args, cwd=case, env=env, text=True,
                          timeout=timeout, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT)
    (pathlib.Path(case) / ("log." + args[0])).write_text(proc.stdout)
    if proc.returncode != 0:
        raise RuntimeError("%s failed (exit %d) in %s:\n%s"
                           % (" ".join(args), proc.returncode, case,
                              proc.stdout[-4000:]))
    return proc


def run(env, case):
    for app in ["blockMesh", "makeFaMesh"]:
        run_app(env, [app], case)
    log = run_app(env, ["membraneFormingFoam"], case).stdout
    mon = load_dat(case / "postProcessing" / "membrane" / "0"
                   / "membrane.dat")
    return log, mon


def rigidity(t):
    """D of the incompressible neo-Hookean sheet: E/(1 - nu^2) = 4 G."""
    return 4 * MU * t**3 / 12



# Square plate under uniform pressure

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


def plate(env, tmp_path, n, edges, endTime=0.02, bending=True, extra="",
          model="basicShellTriangle"):
    D = rigidity(PT)
    p = 1e-3 * PT * D / PA**4        # w/t ~ 4e-3 (simply supported)
    omega = 2 * np.pi**2 / PA**2 * np.sqrt(D / (RHO * PT))
    bendingEntries = (f"bending {model};\n"
                      f"{model}Coeffs {{ clampedEdges {edges}; }}\n"
                      if bending else "")
    case = rect_case(tmp_path / ("plate%s%d%s" % (model if bending else "",
                                                 n, edges)),
                     n, n, PA, PA, PT,
                     f"""
clampedPatches (left right front rear);
gravity (0 0 0);
pressure constant {p};
damping {2 * omega};
""" + bendingEntries + extra, endTime=endTime)
    log, mon = run(env, case)
    return p, D, log, mon
