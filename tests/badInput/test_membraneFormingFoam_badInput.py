"""Bad input of membraneFormingFoam and refineSheet (issue 17).

Every case feeds one defect to the solver on a tiny sheet (the 6 x 6 face
square of test_membrane_inflation, with heat, fibres and a plate tool): a
bad time control of system/controlDict, an out-of-range or non-finite entry
of constant/membraneProperties, a temperature in degrees Celsius, a bad
initial field (h, T, A), a damaged restart state, a truncated, empty,
degenerate or badly oriented tool STL.  Each asserts a non-zero exit, a
FOAM FATAL (IO) ERROR naming the file and the entry or field (and the face
or facet where there is one), no crash (sigFpe, segmentation fault) and no
NaN in the output, and the case byte for byte what it was (every file but
the logs hashed before and after).

A divergence (a restart at deltaTFactor 10) stops naming the last good
time, whose fields are finite, and writes no later time.  The slow tier
starts every membrane tutorial for one step: no valid input refused.
"""

import math
import re
import shutil
import struct

import numpy as np
import pytest

from conftest import REPO, run_app, write_foam_dict
from formflow.foamcase import read_internal, set_entry  # noqa: E402
from test_membrane_inflation import H0, plate_stl, square_case

from badInput.test_mapFormingToFlow_badInput import CRASH, fatal_part, \
    tree_hash

MEMBRANE = """clampedPatches (edges);
pressure table ((0 0) (0.05 2000));
tools { plate { file plate.stl; contactLaw frictionless; } }
heat { nLayers 2; deltaT 1e-3; }
fibreOrientation { deltaT 1e-3; A0 (0.5 0 0 0.3 0 0.2); }
"""

CARD = ("thermal { Cp constant 1500; kappa constant 0.2; "
        "kappaThickness constant 0.2; emissivity 0.9; }\n"
        "fibreOrientation { model Jeffery; JefferyCoeffs { lambda 1; "
        "CI 0; closure quadratic; } }\n")

T_FIELD = """dimensions [0 0 0 1 0 0 0];
internalField %s;
boundaryField { edges { type zeroGradient; } }
"""

ZPLATE = H0 + 0.01


def nonuniform(n, value, face, bad):
    v = [value] * n
    v[face] = bad
    return "nonuniform List<scalar> %d(%s)" % (n, " ".join(map(str, v)))


@pytest.fixture(scope="module")
def pristine(tmp_path_factory, foam_env):
    """The meshed square sheet (36 faces), ready to run."""
    case = square_case(
        tmp_path_factory.mktemp("pristine"), "sheet", MEMBRANE, end=0.05,
        write=0.025, card=CARD,
        tools={"plate.stl": plate_stl(ZPLATE, -1)},
        fields={"T": T_FIELD % "uniform 433.15"})
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["makeFaMesh"], case)
    for log in case.glob("log.*"):
        log.unlink()
    return case


def run_bad(foam_env, case, app="membraneFormingFoam", args=()):
    """Run app in case expecting failure; the case unchanged but logs."""
    def hashes():
        return {k: v for k, v in tree_hash(case).items()
                if not k.startswith("log.")}
    before = hashes()
    proc = run_app(foam_env, [app, *args], case, check=False, timeout=120)
    out = proc.stdout
    assert proc.returncode != 0, out[-3000:]
    assert "FOAM FATAL" in out, out[-3000:]
    body = "\n".join(line for line in out.splitlines()
                     if not line.startswith("trapFpe:"))
    for word in CRASH:
        assert word not in body, out[-3000:]
    after = hashes()
    assert after == before, (
        "the case changed: %s"
        % sorted(k for k in set(before) | set(after)
                 if before.get(k) != after.get(k)))
    return fatal_part(out)


# ---------------------------------------------------------------------------
# Edits of the pristine case

def control(key, value):
    def edit(case):
        p = case / "system" / "controlDict"
        text = p.read_text()
        new, n = re.subn(r"\b%s\s+[^;]+;" % key, "%s %s;" % (key, value),
                         text, count=1)
        if n == 0:
            new = text + "\n%s %s;\n" % (key, value)
        p.write_text(new)
    return edit


def props(old, new=None):
    """Replace old by new in constant/membraneProperties (append old when
    new is None)."""
    def edit(case):
        p = case / "constant" / "membraneProperties"
        text = p.read_text()
        if new is None:
            p.write_text(text + "\n" + old + "\n")
        else:
            assert old in text, old
            p.write_text(text.replace(old, new))
    return edit


def field(name, text, cls="areaScalarField"):
    def edit(case):
        write_foam_dict(case / "0" / name, text, name=name, cls=cls)
    return edit


def stl(text_or_bytes):
    def edit(case):
        p = case / "constant" / "triSurface" / "plate.stl"
        if isinstance(text_or_bytes, bytes):
            p.write_bytes(text_or_bytes)
        else:
            p.write_text(text_or_bytes)
    return edit


def binary_stl(n_declared, tris):
    data = b"binary plate".ljust(80, b" ") + struct.pack("<I", n_declared)
    for t in tris:
        data += struct.pack("<12fH", 0, 0, -1, *sum(t, ()), 0)
    return data


PLATE = plate_stl(ZPLATE, -1)
PLATE_LINES = PLATE.splitlines()
A, B = 0.05 - 0.2, 0.05 + 0.2
TRIS = [((A, A, ZPLATE), (B, B, ZPLATE), (B, A, ZPLATE)),
        ((A, A, ZPLATE), (A, B, ZPLATE), (B, B, ZPLATE))]


def _flipped_plate():
    """The second triangle's vertices reversed: its edge shared with the
    first is used twice in the same direction."""
    lines = list(PLATE_LINES)
    v = [i for i, l in enumerate(lines) if l.strip().startswith("vertex")]
    lines[v[4]], lines[v[5]] = lines[v[5]], lines[v[4]]
    return "\n".join(lines) + "\n"


def _degenerate_plate():
    lines = list(PLATE_LINES)
    v = [i for i, l in enumerate(lines) if l.strip().startswith("vertex")]
    # the first triangle's third vertex on the line of its first two
    lines[v[2]] = "   vertex %g %g %g" % (0.05, 0.05 - 0.2 + 0.2, ZPLATE)
    lines[v[1]] = "   vertex %g %g %g" % (0.25, 0.25, ZPLATE)
    lines[v[0]] = "   vertex %g %g %g" % (-0.15, -0.15, ZPLATE)
    return "\n".join(lines) + "\n"


MP = "constant/membraneProperties"
CD = "system/controlDict"

CASES = [
    # Time controls of system/controlDict
    ("deltaT_zero", control("deltaT", 0), [CD, "'deltaT'", "positive"]),
    ("deltaT_negative", control("deltaT", -1e-5), [CD, "'deltaT'"]),
    ("writeInterval_zero", control("writeInterval", 0),
     [CD, "'writeInterval'"]),
    ("endTime_at_start", control("endTime", 0), [CD, "'endTime'",
                                                 "startTime = 0"]),
    ("maxDeltaT_zero", control("maxDeltaT", 0), [CD, "'maxDeltaT'"]),
    # Entries of constant/membraneProperties
    ("T_celsius", props("T 433.15;", "T 160;"),
     [MP, "'T'", "T = 160 K", "kelvin expected; Celsius?", "plausibleT"]),
    ("T_hot", props("T 433.15;", "T 4000;"), [MP, "'T'", "[200, 1000]"]),
    ("plausibleT_reversed", props("plausibleT (500 300);"),
     [MP, "'plausibleT'"]),
    ("damping_negative", props("damping -1;"), [MP, "damping"]),
    ("deltaTFactor_zero", props("deltaTFactor 0;"), [MP, "deltaTFactor"]),
    ("deltaTFactor_huge", props("deltaTFactor 50;"), [MP, "deltaTFactor"]),
    ("maxDeltaT_zero", props("maxDeltaT 0;"), [MP, "maxDeltaT"]),
    ("massScaling_zero", props("massScaling { deltaT 0; }"),
     [MP, "deltaT", "massScaling"]),
    ("minStretch_above_one", props("minStretch 2;"), [MP, "minStretch"]),
    ("reportInterval_zero", props("reportInterval 0;"),
     [MP, "reportInterval"]),
    ("quadraticFit_stabilisation_negative",
     props("bending quadraticFit;\n"
           "quadraticFitCoeffs { stabilisation -1; }"),
     [MP, "stabilisation", "quadraticFitCoeffs", "non-negative"]),
    ("quadraticFit_clampedEdges_unknown",
     props("bending quadraticFit;\n"
           "quadraticFitCoeffs { clampedEdges pinned; }"),
     [MP, "clampedEdges pinned", "quadraticFitCoeffs"]),
    ("quadraticFit_moving_clamps",
     props("bending quadraticFit;\n"
           "clampedStretch table ((0 1) (0.05 1.2));"),
     [MP, "clampedStretch", "quadraticFit", "reference positions"]),
    ("clamped_patch_missing",
     props("clampedPatches (edges);", "clampedPatches (edgez);"),
     [MP, "clampedPatches", "edgez"]),
    ("pressure_table_nan",
     props("(0.05 2000)", "(0.05 nan)"), [MP, "'pressure'", "nan"]),
    ("clampedStretch_zero",
     props("clampedStretch table ((0 1) (0.05 0));"),
     [MP, "'clampedStretch'", "not positive"]),
    ("Tair_celsius", props("deltaT 1e-3; }", "deltaT 1e-3; Tair 20; }"),
     [MP, "'Tair'", "kelvin expected; Celsius?"]),
    ("tool_T_celsius",
     props("contactLaw frictionless;", "contactLaw frictionless; T 150;"),
     [MP, "plate", "'T'", "T = 150 K", "kelvin expected; Celsius?"]),
    ("A0_trace_three",
     props("A0 (0.5 0 0 0.3 0 0.2)", "A0 (1 0 0 1 0 1)"),
     [MP, "entry A0", "face 0", "unit trace, tr(A) = 3"]),
    ("A0_not_psd",
     props("A0 (0.5 0 0 0.3 0 0.2)", "A0 (1.2 0 0 -0.3 0 0.1)"),
     [MP, "entry A0", "not positive semi-definite"]),
    # Initial fields
    ("h_zero_face", field("h", "dimensions [0 1 0 0 0 0 0];\n"
                          "internalField %s;\n"
                          "boundaryField { edges { type zeroGradient; } }"
                          % nonuniform(36, H0, 7, 0)),
     ["0/h", "face 7", "h = 0", "thickness must be positive"]),
    ("h_negative", field("h", "dimensions [0 1 0 0 0 0 0];\n"
                         "internalField uniform -0.002;\n"
                         "boundaryField { edges { type zeroGradient; } }"),
     ["0/h", "face 0", "h = -0.002"]),
    ("T_field_celsius", field("T", T_FIELD % "uniform 160"),
     ["0/T", "face 0", "T = 160", "kelvin expected; Celsius?"]),
    ("T_field_negative_face",
     field("T", T_FIELD % nonuniform(36, 433.15, 11, -5)),
     ["0/T", "face 11", "T = -5"]),
    ("A_field_not_psd",
     field("A", "dimensions [0 0 0 0 0 0 0];\n"
           "internalField nonuniform List<symmTensor> 36(%s);\n"
           "boundaryField { edges { type zeroGradient; } }"
           % " ".join(["(0.5 0 0 0.3 0 0.2)"] * 5 + ["(0.5 0.6 0 0.3 0 0.2)"]
                      + ["(0.5 0 0 0.3 0 0.2)"] * 30),
           cls="areaSymmTensorField"),
     ["0/A", "face 5", "not positive semi-definite"]),
    # Tool surfaces
    ("stl_no_endsolid", stl("\n".join(PLATE_LINES[:-1]) + "\n"),
     ["plate.stl", "endsolid", "truncated"]),
    ("stl_facet_cut", stl("\n".join(PLATE_LINES[:10]) + "\n"),
     ["plate.stl", "facet 1", "cut short"]),
    ("stl_bad_number",
     stl(PLATE.replace("vertex", "vertex x", 1)),
     ["plate.stl", "facet 0", "vertex component 0", "not a finite"]),
    ("stl_binary_truncated", stl(binary_stl(3, TRIS)),
     ["plate.stl", "declares 3 triangles", "234 bytes", "184 bytes"]),
    ("stl_binary_empty", stl(binary_stl(0, [])),
     ["plate.stl", "empty"]),
    ("stl_ascii_empty", stl("solid plate\nendsolid plate\n"),
     ["plate.stl", "no facet", "empty"]),
    ("stl_empty_file", stl(""), ["plate.stl", "file is empty"]),
    ("stl_degenerate", stl(_degenerate_plate()),
     ["plate.stl", "triangle", "degenerate"]),
    ("stl_normals_inconsistent", stl(_flipped_plate()),
     ["plate.stl", "same direction", "normals are inconsistent"]),
    ("stl_open_but_closed",
     props("contactLaw frictionless;", "contactLaw frictionless; "
           "closed true;"),
     ["plate.stl", "open", "entry closed is true"]),
]


@pytest.mark.parametrize("name,setup,expect", CASES,
                         ids=[c[0] for c in CASES])
def test_bad_input(name, setup, expect, foam_env, pristine, tmp_path):
    case = tmp_path / "case"
    shutil.copytree(pristine, case, symlinks=True)
    setup(case)
    msg = run_bad(foam_env, case)
    for part in expect:
        assert part in msg, (part, msg)
    if "nan" not in name:
        assert not re.search(r"\bnan\b", msg, re.I), msg


def test_pristine_runs(foam_env, pristine, tmp_path):
    """The pristine case itself is valid (the checks refuse nothing)."""
    case = tmp_path / "case"
    shutil.copytree(pristine, case, symlinks=True)
    proc = run_app(foam_env, ["membraneFormingFoam"], case, timeout=120)
    assert "surface open: one-sided contact" in proc.stdout
    assert (case / "0.05" / "uniform" / "membraneState").is_file()


# ---------------------------------------------------------------------------
# Restart states and divergence

@pytest.fixture(scope="module")
def written(tmp_path_factory, foam_env, pristine):
    """The pristine case run to 0.05 (writes 0.025 and 0.05)."""
    case = tmp_path_factory.mktemp("written") / "case"
    shutil.copytree(pristine, case, symlinks=True)
    run_app(foam_env, ["membraneFormingFoam"], case, timeout=120)
    for log in case.glob("log.*"):
        log.unlink()
    return case


def edit_state(case, key, fun):
    """Replace the first value of the list entry key of the state at 0.05
    by fun(its components) (a uniform N{v} list is expanded)."""
    p = case / "0.05" / "uniform" / "membraneState"
    text = p.read_text()
    m = re.search(r"\n%s\s+" % key, text)
    assert m, key
    i = m.end()
    u = re.match(r"(\d+)\{([^}]*)\}", text[i:])
    if u:
        n, v = int(u.group(1)), u.group(2)
        vals = [v] * n
        inner = v.strip("()").split()
        vals[0] = ("(%s)" if v.startswith("(") else "%s") % " ".join(
            fun(inner))
        text = text[:i] + "%d(%s)" % (n, " ".join(vals)) + text[i + u.end():]
    else:
        k = text.index("(", i) + 1
        while text[k].isspace():
            k += 1
        if text[k] == "(":                  # a vector list: the first one
            e = text.index(")", k)
            text = (text[:k + 1] + " ".join(fun(text[k + 1:e].split()))
                    + text[e:])
        else:
            e = k
            while not text[e].isspace() and text[e] != ")":
                e += 1
            text = text[:k] + fun([text[k:e]])[0] + text[e:]
    p.write_text(text)


RESTARTS = [
    ("faceX_above_one", "faceX", lambda v: ["1.5"],
     ["faceX", "value 0 = 1.5", "[0, 1]"]),
    ("theta_negative", "heatTheta", lambda v: ["-0.2"],
     ["heatTheta", "value 0 = -0.2"]),
    ("x_nan", "x", lambda v: ["nan", v[1], v[2]],
     ["'x'", "non-finite value nan", "diverged or damaged"]),
]


@pytest.mark.parametrize("name,key,fun,expect", RESTARTS,
                         ids=[r[0] for r in RESTARTS])
def test_bad_restart_state(name, key, fun, expect, foam_env, written,
                           tmp_path):
    case = tmp_path / "case"
    shutil.copytree(written, case, symlinks=True)
    edit_state(case, key, fun)
    control("startFrom", "latestTime")(case)
    control("endTime", 0.1)(case)
    msg = run_bad(foam_env, case)
    assert "0.05/uniform/membraneState" in msg, msg
    for part in expect:
        assert part in msg, (part, msg)


def test_refineSheet_refuses_diverged_time(foam_env, written, tmp_path):
    case = tmp_path / "case"
    shutil.copytree(written, case, symlinks=True)
    props("refinement { maxAngle 1; maxLevel 1; }")(case)
    edit_state(case, "v", lambda v: ["inf", v[1], v[2]])
    msg = run_bad(foam_env, case, "refineSheet", ["-latestTime"])
    assert "0.05/uniform/membraneState" in msg, msg
    assert "'v'" in msg and "non-finite value inf" in msg, msg


def test_refineSheet_refuses_incomplete_time(foam_env, written, tmp_path):
    case = tmp_path / "case"
    shutil.copytree(written, case, symlinks=True)
    props("refinement { maxAngle 1; maxLevel 1; }")(case)
    (case / "0.05" / "lambda1").unlink()
    msg = run_bad(foam_env, case, "refineSheet", ["-latestTime"])
    assert "0.05/lambda1" in msg and "incomplete write" in msg, msg


def test_divergence_keeps_last_good_time(foam_env, written, tmp_path):
    """A restart from 0.05 at deltaTFactor 10 (five times the stable
    limit) with a write every step: the run stops at the first state out
    of bounds, unwritten, naming the last good time, which is the latest
    time on disk and finite."""
    case = tmp_path / "case"
    shutil.copytree(written, case, symlinks=True)
    props("deltaTFactor 10;")(case)
    control("startFrom", "latestTime")(case)
    control("endTime", 0.2)(case)
    control("writeControl", "timeStep")(case)
    control("writeInterval", 1)(case)
    proc = run_app(foam_env, ["membraneFormingFoam"], case, check=False,
                   timeout=120)
    out = proc.stdout
    assert proc.returncode != 0, out[-3000:]
    body = "\n".join(line for line in out.splitlines()
                     if not line.startswith("trapFpe:"))
    for word in CRASH:
        assert word not in body, out[-3000:]
    msg = fatal_part(out)
    m = re.search(r"The sheet diverged by time (\S+) s.*\n.*Time \1 is not "
                  r"written; the last good time is ([0-9.eE+-]*[0-9])", msg)
    assert m, msg
    bad, good = m.group(1), m.group(2)
    times = {d.name: float(d.name) for d in case.iterdir()
             if re.fullmatch(r"[0-9.eE+-]+", d.name)}
    assert good in times and max(times.values()) == times[good], times
    assert float(bad) > times[good] >= 0.05 and bad not in times
    for f in ["h", "lambda1", "sigma1", "T"]:
        v = read_internal(case / good / f, 36)
        assert np.all(np.isfinite(v)), f
    assert np.all(read_internal(case / good / "h", 36) > 0)
    state = (case / good / "uniform" / "membraneState").read_text()
    assert not re.search(r"\b(nan|inf)\b", state)


# ---------------------------------------------------------------------------
# Every membrane tutorial still starts (slow tier)

TUTORIALS = ["membraneFormingFoam/inflationVerification",
             "membraneFormingFoam/contactVerification",
             "membraneFormingFoam/acrylicBubble",
             "membraneFormingFoam/acrylicCup",
             "membraneFormingFoam/acrylicContainer",
             "processChains/hatSection/forming"]


@pytest.mark.slow
@pytest.mark.parametrize("tutorial", TUTORIALS)
def test_tutorial_starts(tutorial, foam_env, tmp_path):
    case = tmp_path / tutorial.replace("/", "_")
    shutil.copytree(REPO / "tutorials" / tutorial, case, symlinks=True)
    if (case / "Allrun.pre").exists():
        run_app(foam_env, ["./Allrun.pre"], case, timeout=1200)
    else:
        shutil.copytree(case / "0.orig", case / "0")
        run_app(foam_env, ["blockMesh"], case)
        run_app(foam_env, ["makeFaMesh"], case)
    set_entry(case / "system" / "controlDict", "stopAt", "writeNow")
    proc = run_app(foam_env, ["membraneFormingFoam"], case, timeout=1200)
    assert "\nEnd\n" in proc.stdout, proc.stdout[-3000:]
