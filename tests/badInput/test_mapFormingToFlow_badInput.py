"""Bad input of mapFormingToFlow and of the sheet file (issue 17).

Every case feeds one defect (a non-finite or out-of-range sheet value, a
malformed file, a time without a sheet, a sheet outside the flow mesh, an
absurd subdivision, a bad dictionary entry, an existing field file of the
wrong class) to mapFormingToFlow and asserts that it stops with a non-zero
exit status and a FOAM FATAL (IO) ERROR naming the file and the entry or
field (and the face where there is one), that it did not crash (no sigFpe,
no segmentation fault), and that the flow case is byte for byte what it was
(every file hashed before and after: no partly written fields).

The Python side (formflow.sheetio.read_sheet and check_sheet,
scripts/sheetExport and scripts/sheetImport) is given bad files too: a
ValueError or a one-line error naming the file, no traceback.
"""

import hashlib
import math
import pathlib
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO, run_app, write_foam_dict
from test_mapFormingToFlow import box_case, flat_sheet, quad_grid, \
    write_sheet

from formflow import sheetio  # noqa: E402

SCRIPTS = REPO / "scripts"

# The flow case: 10 x 10 x 4 cells over the flat sheet of
# test_mapFormingToFlow (12 x 12 faces, x and y from 0.02 to 0.08 m, mid-
# plane z = 4.37 mm, h = 3.1 mm)
LO, HI, N = (0, 0, 0), (0.1, 0.1, 0.01), (10, 10, 4)
NF = 144

USER_T = """FoamFile
{
    version 2.0; format ascii; class volScalarField; object T;
}
dimensions      [0 0 0 1 0 0 0];
internalField   uniform 300;
boundaryField
{
    walls
    {
        type        someUserCondition;
        value       uniform 301;
    }
}
"""

CRASH = ("sigFpe", "Floating point exception", "Segmentation", "sigSegv",
         "Traceback")


@pytest.fixture(scope="module")
def pristine(tmp_path_factory, foam_env):
    """A meshed flow case with a user's 0/T and 0/alpha.melt."""
    case = box_case(tmp_path_factory.mktemp("pristine") / "flow", foam_env,
                    LO, HI, N)
    (case / "0").mkdir(exist_ok=True)
    (case / "0" / "T").write_text(USER_T)
    (case / "0" / "alpha.melt").write_text(
        USER_T.replace("object T", "object alpha.melt")
        .replace("[0 0 0 1 0 0 0]", "[0 0 0 0 0 0 0]"))
    (case / "log.blockMesh").unlink()
    return case


def tree_hash(case):
    """Path -> sha256 of every file under case (symlinks by target)."""
    out = {}
    for p in sorted(pathlib.Path(case).rglob("*")):
        if p.is_file():
            out[str(p.relative_to(case))] = hashlib.sha256(
                p.read_bytes()).hexdigest()
    return out


def sheet_lines(path):
    return pathlib.Path(path).read_text().splitlines()


def array_line(lines, name, face):
    """The line index of face's value row of the FIELD array name."""
    for i, line in enumerate(lines):
        w = line.split()
        if len(w) == 4 and w[0] == name and w[3] == "double":
            return i + 1 + face
    raise AssertionError("no FIELD array %s" % name)


def flat_with(path, **extra):
    """The flat sheet of test_mapFormingToFlow with arrays replaced."""
    data = {}
    for key, (face, value) in extra.items():
        base = {"h": 0.0031, "T": 520.0, "theta": 0.5, "X": 0.3}
        if key in base:
            v = np.full(NF, base[key])
            v[face] = value
        elif key in ("A", "Emolten"):
            v = np.tile([0.6, 0.05, 0, 0.3, 0, 0.1] if key == "A"
                        else [0.1, 0, 0, -0.05, 0, -0.05], (NF, 1))
            v = v.astype(float)
            v[face] = value
        elif key == "A9":
            v = np.tile([0.6, 0.05, 0, 0.05, 0.3, 0, 0, 0, 0.1], (NF, 1))
            v[face] = value
            key = "A"
        elif key == "Tlayers":
            v = np.tile(np.linspace(490, 550, 5), (NF, 1))
            v[face] = value
        data[key] = v
    return flat_sheet(path, extra=data)


def edit_text(path, fun):
    lines = sheet_lines(path)
    path.write_text("\n".join(fun(lines)) + "\n")
    return path


def replace_value(name, face, token, column=None):
    """A text edit: the value of face in array name (one column) becomes
    token (e.g. 1e999, which numpy cannot write)."""
    def fun(lines):
        i = array_line(lines, name, face)
        w = lines[i].split()
        w[column or 0] = token
        lines[i] = " ".join(w)
        return lines
    return fun


# ---------------------------------------------------------------------------
# Sheet files: (id, maker(path), expected message parts)

def _nan_point(path):
    flat_sheet(path)

    def fun(lines):
        i = lines.index([l for l in lines if l.startswith("POINTS")][0])
        w = lines[i + 1 + 4].split()
        w[2] = "nan"
        lines[i + 1 + 4] = " ".join(w)
        return lines
    return edit_text(path, fun)


def _degenerate_face(path):
    """Face 0 (points 0 1 14 13) with 13 and 14 moved onto the line of 0
    and 1: no area, no normal."""
    flat_sheet(path)

    def fun(lines):
        i = lines.index([l for l in lines if l.startswith("POINTS")][0])
        for p in (13, 14):
            w = lines[i + 1 + p].split()
            w[1] = lines[i + 1].split()[1]
            lines[i + 1 + p] = " ".join(w)
        return lines
    return edit_text(path, fun)


def _truncated(path):
    flat_sheet(path)
    lines = sheet_lines(path)
    path.write_text("\n".join(lines[:40]) + "\n3.5")
    return path


def _count(keyword, fun):
    def make(path):
        flat_sheet(path)

        def edit(lines):
            for i, line in enumerate(lines):
                if line.startswith(keyword):
                    lines[i] = fun(line)
                    break
            return lines
        return edit_text(path, edit)
    return make


def _text(path, fun):
    flat_sheet(path)
    return edit_text(path, fun)


SHEETS = [
    ("nan_T", lambda p: flat_with(p, T=(5, math.nan)),
     ["array T", "face 5", "'nan'", "line"]),
    ("inf_h", lambda p: flat_with(p, h=(3, math.inf)),
     ["array h", "face 3", "'inf'", "not finite"]),
    ("overflow_theta",
     lambda p: edit_text(flat_with(p, theta=(7, 0.5)),
                         replace_value("theta", 7, "1e999")),
     ["array theta", "face 7", "'1e999'", "range of a double"]),
    ("nan_A", lambda p: flat_with(p, A=(9, [0.6, 0.05, math.nan, 0.3, 0,
                                            0.1])),
     ["array A", "face 9 component 2", "'nan'"]),
    ("inf_Emolten", lambda p: flat_with(p, Emolten=(11, [0.1, 0, 0, -math.inf,
                                                         0, -0.05])),
     ["array Emolten", "face 11 component 3", "'-inf'"]),
    ("nan_Tlayers", lambda p: flat_with(p, Tlayers=(2, [490, math.nan, 520,
                                                        535, 550])),
     ["array Tlayers", "face 2 component 1", "'nan'"]),
    ("nan_X", lambda p: flat_with(p, X=(4, math.nan)),
     ["array X", "face 4", "'nan'"]),
    ("nan_point", _nan_point, ["POINTS", "point 4 component 2", "'nan'"]),
    ("word_in_h", lambda p: edit_text(flat_with(p, h=(6, 0.0031)),
                                      replace_value("h", 6, "0.0031abc")),
     ["array h", "face 6", "'0.0031abc' is not a number"]),
    ("zero_h", lambda p: flat_with(p, h=(6, 0.0)),
     ["thickness h = 0", "face 6", "not positive"]),
    ("negative_h", lambda p: flat_with(p, h=(8, -0.001)),
     ["thickness h = -0.001", "face 8"]),
    ("negative_theta", lambda p: flat_with(p, theta=(2, -0.1)),
     ["theta = -0.1", "face 2", "negative"]),
    ("X_above_one", lambda p: flat_with(p, X=(3, 1.2)),
     ["X = 1.2", "face 3", "[0, 1]"]),
    ("A_trace", lambda p: flat_with(p, A=(12, [0.8, 0, 0, 0.3, 0, 0.1])),
     ["fibre orientation A", "face 12", "trace 1.2"]),
    ("A_not_psd", lambda p: flat_with(p, A=(13, [1.2, 0, 0, -0.3, 0, 0.1])),
     ["fibre orientation A", "face 13", "not positive semi-definite",
      "eigenvalues"]),
    ("A_asymmetric",
     lambda p: flat_with(p, A9=(14, [0.6, 0.2, 0, 0.05, 0.3, 0, 0, 0, 0.1])),
     ["array A", "face 14", "not symmetric"]),
    ("T_celsius", lambda p: flat_with(p, T=(0, 20.0)),
     ["T = 20 K", "face 0", "kelvin expected"]),
    ("Tlayers_hot", lambda p: flat_with(p, Tlayers=(1, [490, 505, 1500, 535,
                                                        550])),
     ["Tlayers (layer 2) = 1500 K", "face 1", "above 1000 K"]),
    ("degenerate_face", _degenerate_face,
     ["face 0 4(0 1 14 13) is degenerate", "collinear"]),
    ("truncated", _truncated, ["nexpected end of file", "line"]),
    ("too_many_points", _count("POINTS", lambda l: "POINTS 170 double"),
     ["POINTS", "'POLYGONS' is not a number"]),
    ("huge_count", _count("POINTS", lambda l: "POINTS 999999999 double"),
     ["the number of POINTS 999999999", "more values than the file holds"]),
    ("negative_count", _count("POLYGONS", lambda l: "POLYGONS -3 720"),
     ["the cell count -3", "negative"]),
    ("polygon_list_size", _count("POLYGONS", lambda l: "POLYGONS 144 700"),
     ["POLYGONS 144 700: polygon 140 of size 4", "runs past"]),
    ("cell_data_count", _count("CELL_DATA", lambda l: "CELL_DATA 143"),
     ["CELL_DATA 143", "144 POLYGONS"]),
    ("field_tuples", _count("T 1 144", lambda l: "T 1 140 double"),
     ["FIELD array T", "140 tuples"]),
    ("extra_values",
     lambda p: _text(p, lambda ls: ls[:array_line(ls, "T", 0)] + ["600"]
                     + ls[array_line(ls, "T", 0):]),
     ["Unexpected", "FIELD array", "more values than the count"]),
    ("empty_file", lambda p: (p.write_text(""), p)[1],
     ["nexpected end of file", "version line"]),
]


def run_bad(foam_env, pristine, tmp_path, args, extra_dict=None,
            setup=None):
    """Copy the pristine case, run mapFormingToFlow expecting failure,
    check that the case is unchanged; return the output."""
    case = tmp_path / "flow"
    shutil.copytree(pristine, case, symlinks=True)
    if extra_dict is not None:
        write_foam_dict(case / "system" / "mapFormingToFlowDict", extra_dict)
    if setup:
        setup(case)
    return run_refused(foam_env, ["mapFormingToFlow", *map(str, args)],
                       case, tmp_path / "log.mapFormingToFlow")


def run_refused(foam_env, args, case, log, timeout=120):
    """Run args in case (the log to log, outside the case) and check what
    every refusal must show: non-zero exit, FOAM FATAL, no crash, the case
    byte for byte unchanged; return the output."""
    before = tree_hash(case)
    proc = run_app(foam_env, args, case, log=str(log), check=False,
                   timeout=timeout)
    out = proc.stdout
    assert proc.returncode != 0, out[-3000:]
    assert "FOAM FATAL" in out, out[-3000:]
    body = "\n".join(line for line in out.splitlines()
                     if not line.startswith("trapFpe:"))     # the banner
    for word in CRASH:
        assert word not in body, out[-3000:]
    after = tree_hash(case)
    assert after == before, (
        "the case changed: %s"
        % sorted(k for k in set(before) | set(after)
                 if before.get(k) != after.get(k)))
    return out


def fatal_part(out):
    """The text from the first FOAM FATAL on (the message)."""
    return out[out.index("FOAM FATAL"):]


@pytest.mark.parametrize("name,make,expect", SHEETS,
                         ids=[s[0] for s in SHEETS])
def test_bad_sheet_file(name, make, expect, foam_env, pristine, tmp_path):
    sheet = make(tmp_path / ("bad_%s.vtk" % name))
    out = run_bad(foam_env, pristine, tmp_path, ["-sheet", sheet])
    msg = fatal_part(out)
    assert "bad_%s.vtk" % name in msg, msg
    for part in expect:
        assert part in msg, (part, msg)


# ---------------------------------------------------------------------------
# The map: time, position, subdivision, dictionary, existing fields

def forming_case(tmp_path, times=("2.5",), new_place=("4",)):
    forming = tmp_path / "forming"
    for t in times:
        flat_sheet(forming / t / "sheet.vtk")
    for t in new_place:
        flat_sheet(sheetio.sheet_path(forming, t, existing=False))
    return forming


def shifted_sheet(path, dx=0.0, scale=1.0):
    xs = np.linspace(0.02, 0.08, 13)
    pts, faces = quad_grid(xs, xs, lambda x, y: ((x + dx)*scale, y*scale,
                                                 0.00437*scale))
    return write_sheet(path, pts, faces,
                       {"h": np.full(len(faces), 0.0031*scale),
                        "T": np.full(len(faces), 520.0)})


def test_missing_source_time(foam_env, pristine, tmp_path):
    forming = forming_case(tmp_path)
    out = run_bad(foam_env, pristine, tmp_path,
                  [forming, "-sourceTime", "2.4"])
    msg = fatal_part(out)
    assert "-sourceTime 2.4" in msg and str(forming) in msg, msg
    assert "are: 2.5 4" in msg, msg


def test_source_time_within_printed_digits(foam_env, pristine, tmp_path):
    """The tolerance is relative 1e-6: 2.5000001 is 2.5 (runs), 2.5001 is
    not (stops)."""
    forming = forming_case(tmp_path)
    case = tmp_path / "ok"
    shutil.copytree(pristine, case)
    proc = run_app(foam_env, ["mapFormingToFlow", str(forming),
                              "-sourceTime", "2.5000001"], case)
    assert "forming/2.5/sheet.vtk" in proc.stdout
    out = run_bad(foam_env, pristine, tmp_path,
                  [forming, "-sourceTime", "2.5001"])
    assert "-sourceTime 2.5001" in fatal_part(out)


@pytest.mark.parametrize("args,expect", [
    (["-sourceTime", "abc"], "-sourceTime 'abc' is not a finite number"),
    (["-sourceTime", "1e999"], "-sourceTime '1e999' is not a finite"),
    (["-subdivision", "2.5"], "-subdivision '2.5' is not a usable integer"),
], ids=["time_word", "time_overflow", "subdivision_fraction"])
def test_bad_option(args, expect, foam_env, pristine, tmp_path):
    forming = forming_case(tmp_path)
    out = run_bad(foam_env, pristine, tmp_path, [forming, *args])
    assert expect in fatal_part(out)


def test_source_and_latest_time(foam_env, pristine, tmp_path):
    forming = forming_case(tmp_path)
    out = run_bad(foam_env, pristine, tmp_path,
                  [forming, "-sourceTime", "2.5", "-latestTime"])
    assert "-sourceTime or -latestTime" in fatal_part(out)


def test_no_sheet_in_forming_case(foam_env, pristine, tmp_path):
    forming = tmp_path / "forming"
    (forming / "1").mkdir(parents=True)
    out = run_bad(foam_env, pristine, tmp_path, [forming])
    msg = fatal_part(out)
    assert str(forming) in msg and "postProcessing/sheet" in msg, msg


@pytest.mark.parametrize("name,dx,scale,fraction", [
    ("wholly_outside", 0.5, 1.0, "a fraction 1 "),
    ("partly_outside", 0.04, 1.0, "a fraction 0.3333"),
    ("in_millimetres", 0.0, 1000.0, "a fraction 1 "),
])
def test_sheet_outside_mesh(name, dx, scale, fraction, foam_env, pristine,
                            tmp_path):
    sheet = shifted_sheet(tmp_path / ("%s.vtk" % name), dx, scale)
    out = run_bad(foam_env, pristine, tmp_path, ["-sheet", sheet])
    msg = fatal_part(out)
    assert "%s.vtk" % name in msg, msg
    assert fraction in msg, msg
    assert "outsideTolerance 0.001" in msg and "mapFormingToFlowDict" in msg
    assert "sheet mid-surface bounding box" in msg
    assert "flow mesh bounding box         (0 0 0) (0.1 0.1 0.01)" in msg


def test_outside_tolerance_allows(foam_env, pristine, tmp_path):
    """The same partly outside sheet maps with outsideTolerance 0.5; the
    default is echoed."""
    sheet = shifted_sheet(tmp_path / "part.vtk", 0.04)
    case = tmp_path / "ok"
    shutil.copytree(pristine, case)
    proc = run_app(foam_env, ["mapFormingToFlow", "-sheet", str(sheet)],
                   case, check=False)
    assert proc.returncode != 0
    assert re.search(r"outsideTolerance\s+0.001 \(default\)", proc.stdout)
    write_foam_dict(case / "system" / "mapFormingToFlowDict",
                    "outsideTolerance 0.5;\n")
    proc = run_app(foam_env, ["mapFormingToFlow", "-sheet", str(sheet)],
                   case)
    assert "not in the flow mesh: 0.3333" in proc.stdout


@pytest.mark.parametrize("name,args,dict_text,expect", [
    ("subdivision_option", ["-subdivision", "1000"], None,
     ["-subdivision must be from 1 to 100", "1000"]),
    ("subdivision_zero", ["-subdivision", "0"], None,
     ["-subdivision must be from 1 to 100"]),
    ("subdivision_entry", [], "subdivision 500;\n",
     ["mapFormingToFlowDict", "subdivision", "at most 100"]),
    ("max_samples", ["-subdivision", "10"], "maxSamples 1e5;\n",
     ["400 cells is 400000 samples", "maxSamples 100000",
      "mapFormingToFlowDict"]),
    ("outside_tolerance_entry", [], "outsideTolerance 2;\n",
     ["mapFormingToFlowDict", "outsideTolerance"]),
    ("interpolation_entry", [], "interpolation cubic;\n",
     ["mapFormingToFlowDict", "interpolation"]),
    ("air_T_entry", [], "air { T -5; }\n",
     ["mapFormingToFlowDict", "air", "T"]),
    ("entry_overflow", [], "air { T 1e999; }\n",
     ["mapFormingToFlowDict", "line", "'1e999' is beyond the range"]),
])
def test_bad_settings(name, args, dict_text, expect, foam_env, pristine,
                      tmp_path):
    sheet = flat_sheet(tmp_path / "sheet.vtk")
    out = run_bad(foam_env, pristine, tmp_path, ["-sheet", sheet, *args],
                  extra_dict=dict_text)
    msg = fatal_part(out)
    for part in expect:
        assert part in msg, (part, msg)


def test_bad_existing_field_writes_nothing(foam_env, pristine, tmp_path):
    """0/A of the wrong class: stops before alpha.melt and T (read and
    mapped first) are written."""
    def setup(case):
        (case / "0" / "A").write_text(USER_T.replace("object T",
                                                     "object A"))
    sheet = flat_sheet(tmp_path / "sheet.vtk")
    out = run_bad(foam_env, pristine, tmp_path, ["-sheet", sheet],
                  setup=setup)
    msg = fatal_part(out)
    assert "0/A" in msg and "volSymmTensorField" in msg, msg


def test_success_writes_only_mapped_fields(foam_env, pristine, tmp_path):
    """A map that succeeds changes the mapped fields of the start time and
    nothing else of the case (the user's boundary conditions kept)."""
    case = tmp_path / "ok"
    shutil.copytree(pristine, case)
    before = tree_hash(case)
    run_app(foam_env, ["mapFormingToFlow", "-sheet",
                       str(flat_sheet(tmp_path / "sheet.vtk"))], case,
            log=str(tmp_path / "log.mapFormingToFlow"))
    after = tree_hash(case)
    changed = sorted(k for k in set(before) | set(after)
                     if before.get(k) != after.get(k))
    assert changed == ["0/A", "0/Emolten", "0/T", "0/alpha.melt"], changed
    assert "someUserCondition" in (case / "0" / "T").read_text()


def test_write_sheet_after_checks(foam_env, pristine, tmp_path):
    """-writeSheet writes nothing when the map fails (sheet outside)."""
    sheet = shifted_sheet(tmp_path / "out.vtk", 0.5)
    copy = tmp_path / "copy.vtk"
    run_bad(foam_env, pristine, tmp_path,
            ["-sheet", sheet, "-writeSheet", copy])
    assert not copy.exists()


def test_progress_lines(foam_env, pristine, tmp_path):
    """A large subdivision prints progress every 10 % of the cells with the
    elapsed time."""
    sheet = flat_sheet(tmp_path / "sheet.vtk")
    case = tmp_path / "ok"
    shutil.copytree(pristine, case)
    proc = run_app(foam_env, ["mapFormingToFlow", "-sheet", str(sheet),
                              "-subdivision", "30"], case)
    lines = re.findall(r"^    (\d+) % of the cells, (\S+) s$", proc.stdout,
                       re.M)
    assert [int(p) for p, _ in lines] == list(range(10, 100, 10)), \
        proc.stdout[-3000:]


# ---------------------------------------------------------------------------
# Python: sheetio and the scripts

def test_read_sheet_bad_values(tmp_path):
    f = flat_with(tmp_path / "nan.vtk", T=(5, math.nan))
    with pytest.raises(ValueError) as err:
        sheetio.read_sheet(f)
    msg = str(err.value)
    line = array_line(sheet_lines(f), "T", 5) + 1
    assert "nan.vtk, line %d" % line in msg and "array T, face 5" in msg, msg

    f = edit_text(flat_with(tmp_path / "big.vtk", theta=(7, 0.5)),
                  replace_value("theta", 7, "1e999"))
    with pytest.raises(ValueError, match=r"big\.vtk, line \d+: CELL_DATA"
                       r" array theta, face 7: '1e999' is not finite"):
        sheetio.read_sheet(f)


@pytest.mark.parametrize("name,make,expect", [
    s for s in SHEETS if s[0] in ("truncated", "too_many_points",
                                  "huge_count", "negative_count",
                                  "polygon_list_size", "cell_data_count",
                                  "field_tuples", "extra_values",
                                  "word_in_h", "empty_file")
], ids=lambda v: v if isinstance(v, str) else "")
def test_read_sheet_malformed(name, make, expect, tmp_path):
    f = make(tmp_path / ("bad_%s.vtk" % name))
    with pytest.raises(ValueError, match=r"bad_%s\.vtk, line \d+: " % name):
        sheetio.read_sheet(f)


@pytest.mark.parametrize("field,value,expect", [
    ("T", 20.0, "T = 20 K of face 3 is below 200 K: kelvin expected"),
    ("theta", -1.0, "theta = -1 of face 3 is negative"),
    ("h", 0.0, "thickness h = 0 of face 3"),
    ("A", [0.9, 0, 0, 0.3, 0, 0.1],
     "fibre orientation A of face 3 has trace 1.3"),
    ("A", [1.2, 0, 0, -0.3, 0, 0.1],
     r"fibre orientation A of face 3 is not positive semi-definite:"
     r" eigenvalues \[-0.3 "),
    ("X", 1.5, r"X = 1.5 of face 3 is outside \[0, 1\]"),
    ("Tlayers", [500, 500, 1200, 500, 500],
     "Tlayers = 1200 K of face 3 is above 1000 K"),
    ("Emolten", [0, math.nan, 0, 0, 0, 0], "Emolten of face 3 is not finite"),
    ("points", None, r"face 0 \[0, 1, 14, 13\] is degenerate"),
])
def test_check_sheet(field, value, expect, tmp_path):
    f = flat_with(tmp_path / "good.vtk", theta=(0, 0.5), X=(0, 0.5))
    points, faces, data = sheetio.read_sheet(f)
    sheetio.check_sheet(points, faces, data, "good.vtk")
    if field == "points":
        points = np.array(points)
        points[[13, 14], 1] = points[0, 1]
    else:
        data[field] = np.array(data[field], float)
        data[field][3] = value
    with pytest.raises(ValueError, match="good.vtk: " + expect):
        sheetio.check_sheet(points, faces, data, "good.vtk")


def run_script(env, name, args, cwd):
    return subprocess.run([sys.executable, str(SCRIPTS / name),
                           *map(str, args)], cwd=cwd, env=env, text=True,
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=120)


def test_sheet_export_bad_file(foam_env, tmp_path):
    f = flat_with(tmp_path / "bad.vtk", h=(3, math.inf))
    proc = run_script(foam_env, "sheetExport", [f, "-o", tmp_path / "x.vtu"],
                      tmp_path)
    assert proc.returncode != 0
    assert "Traceback" not in proc.stdout, proc.stdout
    assert "bad.vtk" in proc.stdout and "array h, face 3" in proc.stdout
    assert not (tmp_path / "x.vtu").exists()


@pytest.mark.parametrize("name,text,expect", [
    ("celsius", None, "celsius.vtk: T = 20 K of face 0 is below 200 K"),
    ("nan_node.inp", "*NODE\n1, 0, 0, nan\n2, 1, 0, 0\n3, 0, 1, 0\n"
     "*ELEMENT, TYPE=S3\n1, 1, 2, 3\n", "nan_node.inp: point 0"),
    ("garbage.vtk", "# vtk DataFile Version 4.2\nx\nASCII\nDATASET"
     " POLYDATA\nPOINTS 3 double\n0 0 0 1 0\n", "garbage.vtk"),
    ("notes.inp", "*HEADING\nno nodes here\n", "notes.inp"),
])
def test_sheet_import_bad_file(name, text, expect, foam_env, tmp_path):
    if text is None:
        path = flat_with(tmp_path / "celsius.vtk", T=(0, 20.0))
    else:
        path = tmp_path / name
        path.write_text(text)
    proc = run_script(foam_env, "sheetImport",
                      [path, "-o", tmp_path / "s.vtk", "--thickness",
                       "0.003"], tmp_path)
    assert proc.returncode != 0, proc.stdout
    assert "Traceback" not in proc.stdout, proc.stdout
    assert expect in proc.stdout, proc.stdout
    assert not (tmp_path / "s.vtk").exists()
