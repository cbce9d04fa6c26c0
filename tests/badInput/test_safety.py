"""Start-up safety of every application (issue 17, items 2 and 3).

- A number beyond the range of a double (1e999) in a dictionary, a
  material card (#include'd) or a field file stops every application
  with 'File "...", line N: '1e999' is beyond the range of a double'
  (src/common/numberScan), never a sigFpe.
- An unknown entry of the project's dictionaries (squeezeFlowProperties,
  pressProperties, membraneProperties and its sub-dictionaries heat,
  tools and each tool, refinement (membraneFormingFoam and refineSheet),
  massScaling, fibreOrientation, mapFormingToFlowDict, materialCurvesDict,
  the material card's families and <model>Coeffs) stops naming the entry,
  the file and the nearest valid entry (src/common/keywordCheck); a user's
  $variable is not an unknown entry, nor a Function1's <name>Coeffs.
- Nothing a user wrote is changed: a stop in the first step leaves 0/
  byte for byte as it was and writes <startTime>.failedStart (numbered, a
  second one kept); a second incomplete time is kept as
  <time>.incomplete.1 (src/common/keptNames).
- A lock file <case>/.formFlowFoam.lock refuses a second run in the case
  naming the first run's pid; a stale lock (dead pid) is taken over with
  a warning; the lock is gone after a normal and a fatal exit
  (src/common/caseLock).

Each failing case asserts a non-zero exit status, a FOAM FATAL message
naming the file and the entry, no crash, and the case unchanged (every
file hashed before and after, the lock file included).
"""

import os
import pathlib
import re
import shutil
import signal
import socket
import subprocess
import time

import pytest

from conftest import REPO, run_app, write_foam_dict
from formflow.studies import load_dat
from badInput.test_mapFormingToFlow_badInput import CRASH, fatal_part, \
    forming_case, pristine, tree_hash  # noqa: F401  (pristine: fixture)
from badInput.test_membraneFormingFoam_badInput import CARD as SHEET_CARD, \
    MEMBRANE as SHEET, T_FIELD, ZPLATE
from test_membrane_inflation import plate_stl, square_case

LOCK = ".formFlowFoam.lock"
SQUEEZE = REPO / "tutorials" / "squeezeFlowFoam" / "stefanPlanar"
MEMBRANE = REPO / "tutorials" / "membraneFormingFoam" / "inflationVerification"
CURVES = REPO / "tutorials" / "materialCurves" / "PA6GF47"


# ---------------------------------------------------------------------------
# Cases

def _copy_case(src, dst):
    shutil.copytree(src, dst, symlinks=True,
                    ignore=shutil.ignore_patterns("Allrun", "Allclean",
                                                  "*.md", "*.py"))
    if (dst / "0.orig").is_dir():
        shutil.copytree(dst / "0.orig", dst / "0")
    return dst


def _premesh(foam_env, case, apps):
    for app in apps:
        run_app(foam_env, [app], case, log=str(case.parent / ("log." + app)))


@pytest.fixture(scope="module")
def squeeze_case(tmp_path_factory, foam_env):
    """stefanPlanar, meshed, melt set, one step long."""
    case = _copy_case(SQUEEZE, tmp_path_factory.mktemp("sq") / "case")
    _premesh(foam_env, case, ["blockMesh", "setFields"])
    text = (case / "system" / "controlDict").read_text()
    text = re.sub(r"(?m)^endTime\s+[^;]*;", "endTime 2e-4;", text)
    (case / "system" / "controlDict").write_text(text)
    return case


@pytest.fixture(scope="module")
def membrane_case(tmp_path_factory, foam_env):
    """inflationVerification, meshed (blockMesh, makeFaMesh)."""
    case = _copy_case(MEMBRANE, tmp_path_factory.mktemp("mem") / "case")
    _premesh(foam_env, case, ["blockMesh", "makeFaMesh"])
    return case


@pytest.fixture(scope="module")
def curves_case(tmp_path_factory):
    """The materialCurves tutorial (the card #include'd from etc/)."""
    return _copy_case(CURVES, tmp_path_factory.mktemp("mc") / "case")


def _copy(pristine_case, tmp_path):
    case = tmp_path / "case"
    shutil.copytree(pristine_case, case, symlinks=True)
    return case


def _edit(path, pattern, repl, count=1):
    text = path.read_text()
    new, n = re.subn(pattern, repl, text, count=count, flags=re.M)
    assert n == count, (path, pattern)
    path.write_text(new)


def _append(path, text):
    path.write_text(path.read_text() + "\n" + text + "\n")


def run_refused(foam_env, case, args, tmp_path, timeout=120):
    """Run expecting failure, check the case unchanged; return the
    message (from the first FOAM FATAL on)."""
    before = tree_hash(case)
    proc = run_app(foam_env, args, case, check=False, timeout=timeout,
                   log=str(tmp_path / ("log.%s" % args[0])))
    out = proc.stdout
    assert proc.returncode != 0, out[-3000:]
    assert "FOAM FATAL" in out, out[-3000:]
    body = "\n".join(line for line in out.splitlines()
                     if not line.startswith("trapFpe:"))
    for word in CRASH:
        assert word not in body, out[-3000:]
    after = tree_hash(case)
    assert after == before, (
        "the case changed: %s"
        % sorted(k for k in set(before) | set(after)
                 if before.get(k) != after.get(k)))
    return fatal_part(out)


# ---------------------------------------------------------------------------
# 1e999 in every application's files

def _overflow_msg(msg, name):
    assert re.search(r'File "[^"]*%s", line \d+: \'-?1e999\' is beyond the '
                     r'range of a double' % re.escape(name), msg), msg


OVERFLOW = [
    ("squeeze_controlDict", "squeeze", "squeezeFlowFoam",
     "system/controlDict", r"^endTime\s+[^;]*;", "endTime 1e999;"),
    ("squeeze_properties", "squeeze", "squeezeFlowFoam",
     "constant/squeezeFlowProperties", r"^thermal\s", "etaSolid 1e999;\n"
     "thermal "),
    ("squeeze_press", "squeeze", "squeezeFlowFoam",
     "constant/pressProperties", r"^forceScale\s+[^;]*;",
     "forceScale 1e999;"),
    ("squeeze_field_U", "squeeze", "squeezeFlowFoam", "0/U",
     r"^internalField\s+[^;]*;", "internalField uniform (1e999 0 0);"),
    ("squeeze_fvSolution", "squeeze", "squeezeFlowFoam", "system/fvSolution",
     r"^([ \t]*)tolerance\s+[^;]*;", r"\1tolerance 1e999;"),
    ("membrane_properties", "membrane", "membraneFormingFoam",
     "constant/membraneProperties", r"^damping\s+[^;]*;", "damping 1e999;"),
    ("membrane_field_h", "membrane", "membraneFormingFoam", "0/h",
     r"^internalField\s+[^;]*;", "internalField uniform 1e999;"),
    ("refineSheet_properties", "membrane", "refineSheet",
     "constant/membraneProperties", r"^damping\s+[^;]*;", "damping -1e999;"),
    ("curves_dict", "curves", "materialCurves", "system/materialCurvesDict",
     None, "equationOfState { Tmax 1e999; }"),
]


@pytest.mark.parametrize("name,which,app,rel,pattern,repl", OVERFLOW,
                         ids=[o[0] for o in OVERFLOW])
def test_overflow(name, which, app, rel, pattern, repl, foam_env, tmp_path,
                  request):
    case = _copy(request.getfixturevalue(which + "_case"), tmp_path)
    path = case / rel
    if pattern is None:
        write_foam_dict(path, repl + "\n")
    else:
        _edit(path, pattern, repl)
    msg = run_refused(foam_env, case, [app], tmp_path)
    _overflow_msg(msg, rel)


def test_overflow_in_included_card(foam_env, curves_case, tmp_path):
    """The card #include'd from outside the case is scanned too."""
    case = _copy(curves_case, tmp_path)
    card = tmp_path / "cards" / "myCard"
    card.parent.mkdir()
    text = (REPO / "etc" / "materials" / "PA6GF47").read_text()
    card.write_text(re.sub(r"(?m)^(\s*b5\s+)[^;]*;", r"\g<1>1e999;", text,
                           count=1))
    mp = case / "constant" / "materialProperties"
    _edit(mp, r'^#include\s+"[^"]*"', '#include "%s"' % card)
    msg = run_refused(foam_env, case, ["materialCurves", "-noPlot"],
                      tmp_path)
    _overflow_msg(msg, "cards/myCard")


def test_overflow_map_field(foam_env, pristine, tmp_path):   # noqa: F811
    """mapFormingToFlow: 1e999 in the flow case's 0/T."""
    case = _copy(pristine, tmp_path)
    _edit(case / "0" / "T", r"^internalField\s+[^;]*;",
          "internalField uniform 1e999;")
    forming = forming_case(tmp_path)
    msg = run_refused(foam_env, case, ["mapFormingToFlow", str(forming)],
                      tmp_path)
    _overflow_msg(msg, "0/T")


# ---------------------------------------------------------------------------
# Unknown entries: named, with the nearest valid one

UNKNOWN = [
    ("squeeze_thermall", "squeeze", ["squeezeFlowFoam"],
     "constant/squeezeFlowProperties", r"^thermal(\s)", r"thermall\1",
     "thermall", "thermal"),
    ("squeeze_air", "squeeze", ["squeezeFlowFoam"],
     "constant/squeezeFlowProperties", r"^air\s*\n\{", "air\n{\n    muu 1;",
     "muu", "mu"),
    ("press_forceScal", "squeeze", ["squeezeFlowFoam"],
     "constant/pressProperties", r"^forceScale(\s)", r"forceScal\1",
     "forceScal", "forceScale"),
    ("membrane_dampnig", "membrane", ["membraneFormingFoam"],
     "constant/membraneProperties", r"^damping(\s)", r"dampnig\1",
     "dampnig", "damping"),
    ("card_TaitCoeffs", "curves", ["materialCurves", "-noPlot"],
     "constant/materialProperties", None,
     "equationOfState { model Tait; TaitCoeffs { b1n 1; } }",
     "b1n", "b1m"),
    ("card_viscosity_family", "curves", ["materialCurves", "-noPlot"],
     "constant/materialProperties", None,
     "viscosity { model CrossWLF; CrossWLFCoefs { n 0.3; } }",
     "CrossWLFCoefs", "CrossWLFCoeffs"),
    ("card_CrossWLFCoeffs", "curves", ["materialCurves", "-noPlot"],
     "constant/materialProperties", None,
     "viscosity { model CrossWLF; CrossWLFCoeffs { tauStr 1; } }",
     "tauStr", "tauStar"),
    ("card_thermal", "curves", ["materialCurves", "-noPlot"],
     "constant/materialProperties", None,
     "thermal { kapa constant 0.45; }", "kapa", "kappa"),
    ("curves_dict", "curves", ["materialCurves", "-noPlot"],
     "system/materialCurvesDict", "dict",
     "viscosity { Tmaxx 600; }", "Tmaxx", "Tmax"),
    ("curves_family", "curves", ["materialCurves", "-noPlot"],
     "system/materialCurvesDict", "dict",
     "viscosty { Tmax 600; }", "viscosty", "viscosity"),
]


@pytest.mark.parametrize("name,which,args,rel,pattern,repl,bad,near",
                         UNKNOWN, ids=[u[0] for u in UNKNOWN])
def test_unknown_entry(name, which, args, rel, pattern, repl, bad, near,
                       foam_env, tmp_path, request):
    case = _copy(request.getfixturevalue(which + "_case"), tmp_path)
    path = case / rel
    if pattern is None:
        # A family of the card replaced after the #include
        _append(path, repl)
    elif pattern == "dict":
        write_foam_dict(path, repl + "\n")
    else:
        _edit(path, pattern, repl)
    msg = run_refused(foam_env, case, args, tmp_path)
    assert "unknown entry '%s'" % bad in msg, msg
    assert "(did you mean '%s'?)" % near in msg, msg
    assert pathlib.PurePath(rel).name in msg, msg


def test_unknown_entry_map(foam_env, pristine, tmp_path):   # noqa: F811
    case = _copy(pristine, tmp_path)
    write_foam_dict(case / "system" / "mapFormingToFlowDict",
                    "subdivison 2;\n")
    forming = forming_case(tmp_path)
    msg = run_refused(foam_env, case, ["mapFormingToFlow", str(forming)],
                      tmp_path)
    assert "unknown entry 'subdivison'" in msg, msg
    assert "(did you mean 'subdivision'?)" in msg, msg
    assert "mapFormingToFlowDict" in msg, msg


def test_user_variable_is_not_unknown(foam_env, curves_case, tmp_path):
    """An entry used as $variable in its file is the user's, not a typo."""
    case = _copy(curves_case, tmp_path)
    write_foam_dict(case / "system" / "materialCurvesDict",
                    "myTmax 560;\nequationOfState { Tmax $myTmax; "
                    "points 5; }\n")
    proc = run_app(foam_env, ["materialCurves", "-noPlot"], case,
                   log=str(tmp_path / "log.materialCurves"), check=False)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert not (case / LOCK).exists()


# ---------------------------------------------------------------------------
# Unknown entries of the sub-dictionaries: each checked by its reader

@pytest.fixture(scope="module")
def sheet_case(tmp_path_factory, foam_env):
    """The square sheet of test_membraneFormingFoam_badInput (heat, fibres,
    a plate tool), meshed."""
    case = square_case(
        tmp_path_factory.mktemp("sheet"), "case", SHEET, end=0.002,
        write=0.001, card=SHEET_CARD,
        tools={"plate.stl": plate_stl(ZPLATE, -1)},
        fields={"T": T_FIELD % "uniform 433.15"})
    _premesh(foam_env, case, ["blockMesh", "makeFaMesh"])
    return case


MP = "constant/membraneProperties"

SUB_UNKNOWN = [
    ("heat_Tiar", "sheet", ["membraneFormingFoam"], MP,
     r"^heat \{", "heat { Tiar 300;", "Tiar", "Tair"),
    ("tool_frictoin", "sheet", ["membraneFormingFoam"], MP,
     r"contactLaw frictionless;", "contactLaw frictionless; frictoin 0.3;",
     "frictoin", None),
    ("tool_searchDistanse", "sheet", ["membraneFormingFoam"], MP,
     r"contactLaw frictionless;",
     "contactLaw frictionless; searchDistanse 0.01;",
     "searchDistanse", "searchDistance"),
    ("tool_displacementCoefs", "sheet", ["membraneFormingFoam"], MP,
     r"contactLaw frictionless;",
     "contactLaw frictionless; displacementCoefs { file d.dat; }",
     "displacementCoefs", "displacementCoeffs"),
    ("tools_not_a_tool", "sheet", ["membraneFormingFoam"], MP,
     r"^tools \{", "tools { plte 1;", "plte", "plate"),
    ("refinement_maxLevle", "sheet", ["membraneFormingFoam"], MP,
     None, "refinement { maxAngle 10; maxLevle 1; }", "maxLevle",
     "maxLevel"),
    ("refineSheet_maxLevle", "sheet", ["refineSheet"], MP,
     None, "refinement { maxAngle 10; maxLevle 1; }", "maxLevle",
     "maxLevel"),
    ("massScaling_deltaTT", "sheet", ["membraneFormingFoam"], MP,
     None, "massScaling { deltaTT 1e-6; }", "deltaTT", "deltaT"),
    ("fibreOrientation_deltT", "sheet", ["membraneFormingFoam"], MP,
     r"^fibreOrientation \{", "fibreOrientation { deltT 1e-3;", "deltT",
     "deltaT"),
    ("membrane_pressureCoefs", "sheet", ["membraneFormingFoam"], MP,
     None, "pressureCoefs { file p.dat; }", "pressureCoefs",
     "pressureCoeffs"),
    ("press_velocityCoefs", "squeeze", ["squeezeFlowFoam"],
     "constant/pressProperties", None, "velocityCoefs { file v.dat; }",
     "velocityCoefs", "velocityCoeffs"),
]


def _nearest(key, valid):
    """The first entry of valid at the least edit distance from key (as
    keywordCheck::nearest)."""
    def dist(a, b):
        prev = list(range(len(b) + 1))
        for i, ca in enumerate(a, 1):
            cur = [i]
            for j, cb in enumerate(b, 1):
                cur.append(min(prev[j] + 1, cur[j - 1] + 1,
                               prev[j - 1] + (ca != cb)))
            prev = cur
        return prev[-1]
    return min(valid, key=lambda w: dist(key, w))


TOOL_ENTRIES = ["file", "contactLaw", "frictionCoeff", "mu", "searchDistance",
                "heatTransferCoeff", "T", "closed", "displacement",
                "displacementCoeffs"]


@pytest.mark.parametrize("name,which,args,rel,pattern,repl,bad,near",
                         SUB_UNKNOWN, ids=[u[0] for u in SUB_UNKNOWN])
def test_unknown_sub_entry(name, which, args, rel, pattern, repl, bad, near,
                           foam_env, tmp_path, request):
    case = _copy(request.getfixturevalue(which + "_case"), tmp_path)
    path = case / rel
    if pattern is None:
        _append(path, repl)
    else:
        _edit(path, pattern, repl)
    msg = run_refused(foam_env, case, args, tmp_path)
    near = near or _nearest(bad, TOOL_ENTRIES)
    assert "unknown entry '%s'" % bad in msg, msg
    assert "(did you mean '%s'?)" % near in msg, msg
    assert pathlib.PurePath(rel).name in msg, msg


def _table_file(case, name, rows):
    (case / "constant" / name).write_text(
        "(\n%s\n)\n" % "\n".join("    (%s)" % r for r in rows))


def test_function1_coeffs_accepted(foam_env, sheet_case, tmp_path):
    """Valid input is not refused: a Function1 by its type with its
    <name>Coeffs (pressure tableFile), a tool's closed false, a tool's
    displacement table, a $variable in a sub-dictionary."""
    case = _copy(sheet_case, tmp_path)
    _table_file(case, "p.dat", ["0 0", "0.05 2000"])
    mp = case / MP
    _edit(mp, r"^pressure .*;$", 'pressure tableFile;\npressureCoeffs '
          '{ file "$FOAM_CASE/constant/p.dat"; }')
    _edit(mp, r"contactLaw frictionless;",
          "contactLaw frictionless; closed false; "
          "displacement table ((0 (0 0 0)) (1 (0 0 0)));")
    _edit(mp, r"^heat \{ nLayers 2;", "myLayers 2;\nheat { nLayers $myLayers;")
    proc = run_app(foam_env, ["membraneFormingFoam"], case, check=False,
                   log=str(tmp_path / "log.membraneFormingFoam"),
                   timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert "unknown entry" not in proc.stdout


def test_press_function1_coeffs_accepted(foam_env, squeeze_case, tmp_path):
    """pressProperties: the displacement profile a tableFile with its
    displacementCoeffs."""
    case = _copy(squeeze_case, tmp_path)
    _table_file(case, "d.dat", ["0 0", "1 1e-3"])
    pp = case / "constant" / "pressProperties"
    _edit(pp, r"^profile\s+[^;]*;", "profile displacement;")
    _edit(pp, r"^velocity\s+[^;]*;",
          'displacement tableFile;\ndisplacementCoeffs '
          '{ file "$FOAM_CASE/constant/d.dat"; }')
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False,
                   log=str(tmp_path / "log.squeezeFlowFoam"), timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert "unknown entry" not in proc.stdout


def test_press_velocity_table_runs(foam_env, squeeze_case, tmp_path):
    """pressProperties: a velocity profile given as a table runs (it was a
    heap corruption, 'free(): invalid pointer': OpenFOAM v1912 integrates a
    table of zero length at a sample time past its lists) and closes the
    press as the same constant velocity does, to round-off."""
    runs = {}
    for name, velocity in (("constant", "constant 1e-3"),
                           ("table", "table ((0 1e-3) (1 1e-3))")):
        case = _copy(squeeze_case, tmp_path / name)
        _edit(case / "constant" / "pressProperties", r"^velocity\s+[^;]*;",
              "velocity %s;" % velocity)
        proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False,
                       log=str(tmp_path / ("log." + name)), timeout=300)
        assert proc.returncode == 0, proc.stdout[-3000:]
        runs[name] = load_dat(case / "postProcessing" / "pressForce" / "0"
                              / "pressForce.dat")
    for key in ("gap", "force"):
        a, b = runs["constant"][key], runs["table"][key]
        assert len(a) == len(b) > 0
        assert abs(b - a).max() <= 1e-9*abs(a).max(), key


# ---------------------------------------------------------------------------
# A stop in the first step: 0/ unchanged, the state elsewhere

def test_first_step_failure_keeps_start_time(foam_env, squeeze_case,
                                             tmp_path):
    case = _copy(squeeze_case, tmp_path)
    _append(case / "constant" / "squeezeFlowProperties", "Umax 1e-20;")
    zero = {k: v for k, v in tree_hash(case).items()
            if k.startswith("0/")}
    for n, name in enumerate(("0.failedStart", "0.failedStart.1")):
        proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False,
                       log=str(tmp_path / ("log.%d" % n)), timeout=300)
        out = proc.stdout
        assert proc.returncode != 0, out[-3000:]
        msg = fatal_part(out)
        assert "has been written to" in msg and name in msg, msg
        assert (case / name / "U").is_file()
        assert (case / "0.failedStart" / "U").is_file()   # the first kept
        now = {k: v for k, v in tree_hash(case).items()
               if k.startswith("0/")}
        assert now == zero, "0/ changed"
        assert not (case / "0" / "polyMesh").exists()
        assert not (case / LOCK).exists()


# ---------------------------------------------------------------------------
# Incomplete times: every one kept

def test_incomplete_times_numbered(foam_env, squeeze_case, tmp_path):
    case = _copy(squeeze_case, tmp_path)
    _edit(case / "system" / "controlDict", r"^startFrom\s+[^;]*;",
          "startFrom latestTime;")
    # The run stops at start-up (after the incomplete times are moved)
    _edit(case / "constant" / "squeezeFlowProperties", r"^thermal(\s)",
          r"thermall\1")
    for n, aside in enumerate(("0.5.incomplete", "0.5.incomplete.1")):
        (case / "0.5").mkdir()
        (case / "0.5" / "U").write_text("half written %d\n" % n)
        proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False,
                       log=str(tmp_path / ("log.%d" % n)))
        assert "is incomplete" in proc.stdout and aside in proc.stdout, \
            proc.stdout[-3000:]
        assert not (case / "0.5").exists()
    assert (case / "0.5.incomplete" / "U").read_text() == "half written 0\n"
    assert (case / "0.5.incomplete.1" / "U").read_text() == \
        "half written 1\n"


# ---------------------------------------------------------------------------
# The lock

def _host():
    return socket.gethostname().split(".")[0]


def test_lock_held_refuses(foam_env, curves_case, tmp_path):
    """A lock of a live process (this test's) refuses materialCurves."""
    case = _copy(curves_case, tmp_path)
    (case / LOCK).write_text("%d %s squeezeFlowFoam\n" % (os.getpid(),
                                                         _host()))
    msg = run_refused(foam_env, case, ["materialCurves", "-noPlot"],
                      tmp_path)
    assert "in use by another run" in msg, msg
    assert "pid %d" % os.getpid() in msg and LOCK in msg, msg
    assert (case / LOCK).is_file()


def test_stale_lock_taken_over(foam_env, curves_case, tmp_path):
    case = _copy(curves_case, tmp_path)
    dead = subprocess.Popen(["true"])
    dead.wait()
    (case / LOCK).write_text("%d %s materialCurves\n" % (dead.pid, _host()))
    proc = run_app(foam_env, ["materialCurves", "-noPlot"], case,
                   log=str(tmp_path / "log.materialCurves"), check=False)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert "stale lock file" in proc.stdout and str(dead.pid) in \
        proc.stdout, proc.stdout[-3000:]
    assert not (case / LOCK).exists()      # removed at the normal exit


def test_second_solver_refused(foam_env, squeeze_case, tmp_path):
    """squeezeFlowFoam running in the background; a second one (and
    mapFormingToFlow-like utilities) are refused naming its pid."""
    case = _copy(squeeze_case, tmp_path)
    _edit(case / "system" / "controlDict", r"^endTime\s+[^;]*;",
          "endTime 1;")
    log = open(tmp_path / "log.first", "w")
    first = subprocess.Popen(["squeezeFlowFoam"], cwd=case, env=foam_env,
                             stdout=log, stderr=subprocess.STDOUT,
                             start_new_session=True)
    try:
        for _ in range(300):
            if (case / LOCK).exists() and (case / LOCK).read_text():
                break
            time.sleep(0.05)
        assert (case / LOCK).read_text().split()[0] == str(first.pid)
        proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False,
                       log=str(tmp_path / "log.second"), timeout=120)
        assert proc.returncode != 0
        msg = fatal_part(proc.stdout)
        assert "pid %d" % first.pid in msg, msg
        assert first.poll() is None, "the first run was disturbed"
    finally:
        first.send_signal(signal.SIGTERM)
        first.wait(timeout=60)
        log.close()
    assert not (case / LOCK).exists()      # removed on SIGTERM
