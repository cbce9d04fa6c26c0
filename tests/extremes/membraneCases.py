"""Cases and field checks of the membrane extremes and restart tests."""

import math
import pathlib
import re
import shutil
import subprocess
import sys

import numpy as np
from foamlib import FoamFile

REPO = pathlib.Path(__file__).resolve().parents[2]

from formflow.foamcase import set_entry, write_foam_dict  # noqa: E402,F401
# (area fields and points through foamlib: read_area_field(path) is the
# internal field, one row when uniform; read_points(path) an (n, 3) array)
from formflow.foamcase import read_internal as read_area_field  # noqa: E402
from formflow.foamcase import read_list as read_points  # noqa: E402
from formflow.membraneReference import read_monitor as _read_monitor  # noqa: E402

TUTORIAL = REPO / "tutorials" / "membraneFormingFoam" / "inflationVerification"
H0 = 0.002      # [m]

SQUARE_BLOCKMESH = """
convertToMeters 1;
vertices
(
    (0 0 0) (0.1 0 0) (0.1 0.1 0) (0 0.1 0)
    (0 0 %(h)g) (0.1 0 %(h)g) (0.1 0.1 %(h)g) (0 0.1 %(h)g)
);
blocks ( hex (0 1 2 3 4 5 6 7) (%(n)d %(n)d 1) simpleGrading (1 1 1) );
boundary
(
    sheet { type patch; faces ((4 5 6 7)); }
    back  { type patch; faces ((0 3 2 1)); }
    edges { type patch; faces ((0 1 5 4) (1 2 6 5) (2 3 7 6) (3 0 4 7)); }
);
"""

FA_DEFINITION = """
polyMeshPatches 1(sheet);
boundary
{
    edges { type patch; ownerPolyPatch sheet; neighbourPolyPatch edges; }
}
"""

CONTROL = """
application membraneFormingFoam;
startFrom %(start)s; startTime 0; stopAt endTime; endTime %(end)g;
deltaT 1e-5; writeControl adjustableRunTime; writeInterval %(write)g;
writeFormat ascii; writePrecision 17; timeFormat general; timePrecision 8;
runTimeModifiable false;
functions
{
    membrane
    {
        type membraneMonitor; libs ("libformFlowFunctionObjects.so");
        writeControl timeStep; writeInterval 1;
    }
}
"""

AREA_FIELD = """
dimensions %s;
internalField uniform %g;
boundaryField { edges { type zeroGradient; } }
"""


def cell(request, row, column):
    """Name the matrix cell of a test (printed by conftest.py)."""
    request.node.user_properties.append(("cell", (row, column)))


def note(request, text):
    request.node.user_properties.append(("note", text))
    print(text)



def tutorial_case(root, name, pressure=None, card=None, end=None,
                  extra=""):
    """A copy of the inflationVerification tutorial; pressure: the text of a
    pressure (or volume) entry replacing the tutorial's ramp."""
    case = pathlib.Path(root) / name
    shutil.copytree(TUTORIAL, case)
    shutil.copytree(case / "0.orig", case / "0")
    props = case / "constant" / "membraneProperties"
    if pressure is not None:
        del FoamFile(props)["pressure"]
        extra = pressure + "\n" + extra
    props.write_text(props.read_text() + extra)
    if card is not None:
        (case / "constant" / "materialProperties").write_text(
            card((case / "constant" / "materialProperties").read_text()))
    if end is not None:
        set_entry(case / "system" / "controlDict", "endTime", end)
    set_entry(case / "system" / "controlDict", "writePrecision", 17)
    return case


def square_case(root, name, membrane, card="", end=0.3, write=0.1, n=6,
                fields=None, tools=None):
    """A clamped square patch 0.1 m x 0.1 m x 2 mm of n x n faces."""
    case = pathlib.Path(root) / name
    (case / "system").mkdir(parents=True)
    for f in ["faSchemes", "faSolution", "fvSchemes", "fvSolution"]:
        shutil.copy(TUTORIAL / "system" / f, case / "system" / f)
    write_controlDict(case, end, write)
    write_foam_dict(case / "system" / "blockMeshDict",
                    SQUARE_BLOCKMESH % {"h": H0, "n": n})
    write_foam_dict(case / "constant" / "faMesh" / "faMeshDefinition",
                    FA_DEFINITION)
    allFields = {"h": ("[0 1 0 0 0 0 0]", H0)}
    allFields.update(fields or {})
    for fname, (dims, value) in allFields.items():
        write_foam_dict(case / "0" / fname, AREA_FIELD % (dims, value),
                        cls="areaScalarField")
    write_foam_dict(
        case / "constant" / "materialProperties",
        "equationOfState { model rhoConst; rhoConstCoeffs { rho 1200; } }\n"
        "hyperelastic { model MooneyRivlin; "
        "MooneyRivlinCoeffs { C10 1e5; C01 2e4; } }\n" + card)
    write_foam_dict(case / "constant" / "membraneProperties",
                    "T 433.15;\nclampedPatches (edges);\n" + membrane)
    for fname, text in (tools or {}).items():
        p = case / "constant" / "triSurface" / fname
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)
    return case


def write_controlDict(case, end, write, start="startTime"):
    write_foam_dict(pathlib.Path(case) / "system" / "controlDict",
                    CONTROL % {"end": end, "write": write, "start": start})


def run(env, args, case, timeout, log=None):
    """Run an application; returns (returncode, output).  A timeout
    raises subprocess.TimeoutExpired (a hang fails the test)."""
    case = pathlib.Path(case)
    proc = subprocess.run(args, cwd=case, env=env, text=True,
                          timeout=timeout, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT)
    (case / (log or "log." + pathlib.Path(args[0]).name)).write_text(
        proc.stdout)
    return proc.returncode, proc.stdout


def mesh(env, case):
    for app in ["blockMesh", "makeFaMesh"]:
        code, out = run(env, [app], case, timeout=300)
        assert code == 0, out[-3000:]


def solve(env, case, timeout=600, args=()):
    return run(env, ["membraneFormingFoam"] + list(args), case, timeout)


def assert_clean_end(code, log):
    """Either a normal end or a clear error message: never a crash by a
    signal (negative code, e.g. a segfault) or a silent failure."""
    assert code >= 0, "killed by signal %d:\n%s" % (-code, log[-3000:])
    if code != 0:
        assert "FOAM FATAL" in log, log[-3000:]
        assert "sigFpe" not in log and "Segmentation" not in log, \
            log[-3000:]


def time_dirs(case):
    return sorted((d for d in pathlib.Path(case).iterdir()
                   if d.is_dir() and re.fullmatch(r"[0-9.eE+-]+", d.name)),
                  key=lambda d: float(d.name))


def field_ranges(case, time=None):
    """min/max of every written area field and the points of a time
    directory (the last by default); asserts that all are finite."""
    d = time_dirs(case)[-1] if time is None else pathlib.Path(case) / time
    ranges = {}
    for f in sorted(d.iterdir()):
        if f.is_file() and b"internalField" in f.read_bytes()[:5000]:
            v = read_area_field(f)
            assert np.all(np.isfinite(v)), "non-finite %s in %s" % (f.name,
                                                                   d)
            ranges[f.name] = (float(v.min()), float(v.max()))
    pts = d / "polyMesh" / "points"
    if pts.exists():
        x = read_points(pts)
        assert np.all(np.isfinite(x)), "non-finite points in %s" % d
        ranges["points"] = (float(x.min()), float(x.max()))
    return ranges


def read_monitor(case):
    d = sorted((pathlib.Path(case) / "postProcessing" / "membrane")
               .iterdir(), key=lambda p: float(p.name))
    return _read_monitor(d[-1] / "membrane.dat")


def finite(x):
    return all(math.isfinite(v) for v in np.ravel(x))
