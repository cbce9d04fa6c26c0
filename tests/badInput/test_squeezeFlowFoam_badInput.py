"""Bad input of squeezeFlowFoam (issue 17).

Every case feeds one defect to the solver on a tiny copy of the
nonIsothermal tutorial (12 + 16 cells along x, 4 across the gap: 112
cells, thermal, crystallisation and fibre orientation on, one step):

- time controls of system/controlDict (deltaT, maxDeltaT, maxCo,
  maxAlphaCo, maxGapFraction, writeInterval, endTime);
- fields: p (absolute, positive), U, alpha.melt (in [0, 1], some melt), T
  (positive, within [Tmin, Tmax], kelvin, a melt that flows), theta, the
  orientation tensor A (0/A and A0: unit trace, positive semi-definite);
- the material card over the case's range (Tait with a negative specific
  volume at the tool temperature).

Each asserts a non-zero exit status, a FOAM FATAL (IO) ERROR naming the
file and the entry or field (and the cell or boundary face where there is
one), no crash (sigFpe, segmentation fault) and no "nan" written by the
solver, and that the case is byte for byte what it was except for the log
(every file hashed before and after).

Also: inputs that look bad but are valid start (checkTemperatureRange
false), a Warning inside the outer iterations is printed with verbose off,
and (slow tier) every squeeze-flow tutorial still starts.
"""

import re
import shutil

import pytest

from conftest import REPO, run_app
from formflow.foamcase import (  # noqa: E402
    get_entry, read_internal, read_list, set_entry)
from badInput.test_mapFormingToFlow_badInput import fatal_part, run_refused

TUTORIALS = REPO / "tutorials" / "squeezeFlowFoam"
BASE = TUTORIALS / "nonIsothermal"
CARD = REPO / "etc" / "materials" / "PA6GF47"
LOG = "log.squeezeFlowFoam"


@pytest.fixture(scope="module")
def pristine(tmp_path_factory, foam_env):
    """The tiny nonIsothermal case, meshed and set, one step."""
    case = tmp_path_factory.mktemp("pristine") / "nonIsothermal"
    shutil.copytree(BASE, case)
    shutil.copytree(case / "0.orig", case / "0")
    bmd = case / "system" / "blockMeshDict"
    set_entry(bmd, "nMelt", 12)
    set_entry(bmd, "nAir", 16)
    set_entry(bmd, "nGap", 4)
    set_entry(case / "system" / "controlDict", "endTime", 1e-4)
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["setFields"], case)
    for log in case.glob("log.*"):
        log.unlink()
    return case


def n_cells(case):
    mesh = case / "constant" / "polyMesh"
    return 1 + int(max(read_list(mesh / "owner").max(),
                       read_list(mesh / "neighbour").max()))


def set_internal(case, field, values):
    """0/<field> with internalField replaced by values (a str: uniform;
    a list: nonuniform)."""
    path = case / "0" / field
    text = path.read_text()
    if isinstance(values, str):
        new = "internalField   uniform %s;" % values
    else:
        kind = "scalar" if isinstance(values[0], str) else "vector"
        new = "internalField   nonuniform List<%s> %d(%s);" % (
            kind, len(values), " ".join(values))
    text = re.sub(r"(?ms)^internalField\s+(uniform[^;]*|nonuniform.*?\)\s*);",
                  lambda m: new, text, count=1)
    path.write_text(text)


def one_bad(case, field, cell, value, good):
    """0/<field> nonuniform: good everywhere, value in cell."""
    vals = [good] * n_cells(case)
    vals[cell] = value
    set_internal(case, field, vals)


def replace(case, rel, old, new):
    path = case / rel
    text = path.read_text()
    assert old in text, (rel, old)
    path.write_text(text.replace(old, new))


def own_card(case, old, new):
    """constant/materialProperties with the card inlined and edited."""
    text = CARD.read_text()
    assert old in text
    replace(case, "constant/materialProperties",
            '#include "$FORMFLOW_DIR/etc/materials/PA6GF47"',
            text.replace(old, new))


def field_file(case, name, cls, dims, value):
    (case / "0" / name).write_text(
        "FoamFile\n{\n    version 2.0; format ascii; class %s;"
        " object %s;\n}\ndimensions %s;\ninternalField uniform %s;\n"
        "boundaryField\n{\n    \".*\" { type zeroGradient; }\n"
        "    frontAndBack { type empty; }\n"
        "    symmetry { type symmetryPlane; }\n}\n" % (cls, name, dims, value))


def cd(key, value):
    return lambda c: set_entry(c / "system" / "controlDict", key, value)


def props(key, value):
    return lambda c: set_entry(
        c / "constant" / "squeezeFlowProperties", key, value)


def alpha_cells(case):
    """The internal alpha.melt values of the set case, as strings."""
    return ["%g" % a for a in read_internal(case / "0" / "alpha.melt")]


# (id, edit(case), expected message parts, input holds a nan)
CASES = [
    # Time controls of system/controlDict
    ("deltaT_0", cd("deltaT", 0), ["deltaT", "system/controlDict"], False),
    ("deltaT_negative", cd("deltaT", -1e-4),
     ["deltaT", "system/controlDict"], False),
    ("maxDeltaT_0", cd("maxDeltaT", 0),
     ["maxDeltaT", "system/controlDict"], False),
    ("maxCo_0", cd("maxCo", 0), ["maxCo", "system/controlDict"], False),
    ("maxAlphaCo_negative", cd("maxAlphaCo", -0.5),
     ["maxAlphaCo", "system/controlDict"], False),
    ("maxGapFraction_0", cd("maxGapFraction", 0),
     ["maxGapFraction", "system/controlDict"], False),
    ("maxGapFraction_above_1", cd("maxGapFraction", 2),
     ["maxGapFraction", "at most 1"], False),
    ("writeInterval_0", cd("writeInterval", 0),
     ["writeInterval", "system/controlDict"], False),
    ("endTime_at_startTime", cd("endTime", 0),
     ["endTime", "startTime", "system/controlDict"], False),
    # p
    ("p_negative_cell", lambda c: one_bad(c, "p", 7, "-1e5", "1e5"),
     ["Field p", "0/p", "cell 7", "absolute pressure"], False),
    ("p_zero", lambda c: set_internal(c, "p", "0"),
     ["Field p", "0/p", "cell 0"], False),
    # (a nan is refused by OpenFOAM's reader, naming the file and line)
    ("p_nan_cell", lambda c: one_bad(c, "p", 3, "nan", "1e5"),
     ["0/p", "'nan'", "line"], True),
    ("p_vent_negative",
     lambda c: replace(c, "0/p", "value uniform 1e5; }",
                       "value uniform -1e5; }"),
     ["Field p", "0/p", "patch vent"], False),
    # U
    ("U_nan_cell", lambda c: one_bad(c, "U", 5, "(0 nan 0)", "(0 0 0)"),
     ["0/U", "line"], True),
    # alpha.melt
    ("alpha_above_1", lambda c: one_bad(c, "alpha.melt", 4, "1.5", "1"),
     ["Field alpha.melt", "0/alpha.melt", "cell 4", "[0, 1]"], False),
    ("alpha_negative", lambda c: one_bad(c, "alpha.melt", 9, "-0.1", "0"),
     ["Field alpha.melt", "0/alpha.melt", "cell 9"], False),
    ("alpha_no_melt", lambda c: set_internal(c, "alpha.melt", "0"),
     ["0/alpha.melt", "no melt: alpha.melt is 0 everywhere"], False),
    # T
    ("T_negative", lambda c: set_internal(c, "T", "-10"),
     ["Field T", "0/T", "cell 0", "kelvin"], False),
    ("T_nan_cell", lambda c: one_bad(c, "T", 2, "nan", "563.15"),
     ["0/T", "'nan'", "line"], True),
    ("T_vent_negative",
     lambda c: replace(c, "0/T", "inletValue  uniform 563.15;\n"
                       "        value       uniform 563.15;",
                       "inletValue  uniform 563.15;\n"
                       "        value       uniform -5;"),
     ["Field T", "0/T", "patch vent"], False),
    ("T_above_Tmax", lambda c: set_internal(c, "T", "2000"),
     ["Field T", "0/T", "Tmin, Tmax", "squeezeFlowProperties"], False),
    ("T_celsius_tools",
     lambda c: (set_internal(c, "T", "287.3"),
                replace(c, "0/T", "Ttool           423.15",
                        "Ttool           150")),
     ["0/T", "Ttool 150", "lowerWall", "kelvin expected; Celsius?",
      "checkTemperatureRange"], False),
    ("T_celsius_melt", lambda c: set_internal(c, "T", "290"),
     ["Field T", "0/T", "no-flow temperature", "Celsius?", "CrossWLF"],
     False),
    ("T_celsius_cell", lambda c: one_bad(c, "T", 11, "200", "563.15"),
     ["Field T", "0/T", "cell 11", "kelvin expected; Celsius?"], False),
    ("Ttool_below_Tmin",
     lambda c: replace(c, "0/T", "Ttool           423.15", "Ttool 100"),
     ["0/T", "Ttool 100", "lowerWall", "Tmin, Tmax"], False),
    ("Ttool_negative",
     lambda c: replace(c, "0/T", "Ttool           423.15", "Ttool -5"),
     ["0/T", "Ttool", "lowerWall"], False),
    # theta, A
    ("theta_negative",
     lambda c: field_file(c, "theta", "volScalarField", "[0 0 0 0 0 0 0]",
                          "-1"),
     ["Field theta", "0/theta", "cell 0", ">= 0"], False),
    ("A0_trace_3", props("A0", "(1 0 0 1 0 1)"),
     ["A0", "squeezeFlowProperties", "tr(A) = 3"], False),
    ("A0_negative_eigenvalue", props("A0", "(1.2 0 0 -0.2 0 0)"),
     ["A0", "squeezeFlowProperties", "eigenvalue", "semi-definite"], False),
    ("A_file_trace_3",
     lambda c: field_file(c, "A", "volSymmTensorField", "[0 0 0 0 0 0 0]",
                          "(1 0 0 1 0 1)"),
     ["Field A", "0/A", "cell 0", "orientation tensor"], False),
    ("A_file_nan",
     lambda c: field_file(c, "A", "volSymmTensorField", "[0 0 0 0 0 0 0]",
                          "(0.5 0 0 nan 0 0.5)"),
     ["0/A", "'nan'", "line"], True),
    # The card over the case's range
    ("tait_negative_volume",
     lambda c: own_card(c, "b2s         6.0e-8;", "b2s         1.0e-5;"),
     ["equationOfState", "Tait", "materialProperties",
      "negative or infinite specific volume", "T = 423.15"], False),
]


def run_bad(foam_env, case, log):
    """Run squeezeFlowFoam in case (its log to log, outside the case);
    return the output after checking the common demands: non-zero exit,
    FOAM FATAL, no crash, the case byte for byte unchanged."""
    return run_refused(foam_env, ["squeezeFlowFoam"], case, log)


@pytest.mark.parametrize("name,edit,expect,has_nan", CASES,
                         ids=[c[0] for c in CASES])
def test_bad_input(name, edit, expect, has_nan, foam_env, pristine,
                   tmp_path):
    case = tmp_path / "case"
    shutil.copytree(pristine, case)
    edit(case)
    out = run_bad(foam_env, case, tmp_path / LOG)
    msg = fatal_part(out)
    for part in expect:
        assert part in msg, (part, msg)
    if not has_nan:
        assert not re.search(r"(?i)\bnan\b", out), out[-3000:]
    # Stopped at start-up, before the time loop
    assert "Starting time loop" not in out


def test_case_count():
    assert len(CASES) >= 25


def test_no_flow_names_the_melt_cell(foam_env, pristine, tmp_path):
    """The no-flow check looks at melt cells only: a cold air cell (300 K)
    passes, a cold melt cell is named."""
    case = tmp_path / "case"
    shutil.copytree(pristine, case)
    alpha = alpha_cells(case)
    melt = len(alpha) - 1 - alpha[::-1].index("1")
    air = alpha.index("0")
    vals = ["563.15"] * len(alpha)
    vals[air] = vals[melt] = "300"
    set_internal(case, "T", vals)
    msg = fatal_part(run_bad(foam_env, case, tmp_path / LOG))
    assert "no-flow temperature" in msg
    assert "cell %d at" % melt in msg, msg


def test_alpha_within_the_solver_bound_starts(foam_env, pristine, tmp_path):
    """A time the solver wrote may hold alpha.melt a little outside [0, 1]
    (the fine hat flow wrote 1.000001073 at a vent cell): within the
    running solver's bound alphaTolerance (default 0.01) the case starts
    and runs its step, so a stopped run's last good time can be restarted
    from; beyond it (alpha_above_1: 1.5) the start is refused."""
    case = tmp_path / "case"
    shutil.copytree(pristine, case)
    alpha = alpha_cells(case)
    alpha[alpha.index("1")] = "1.000001073"
    set_internal(case, "alpha.melt", alpha)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, log=LOG,
                   check=False, timeout=120)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert "step 1" in proc.stdout


def test_temperature_check_can_be_switched_off(foam_env, pristine,
                                               tmp_path):
    """Tools at 250 K are not kelvin-plausible; with
    checkTemperatureRange false the case runs its step."""
    case = tmp_path / "case"
    shutil.copytree(pristine, case)
    replace(case, "0/T", "Ttool           423.15", "Ttool           250")
    out = run_bad(foam_env, case, tmp_path / LOG)
    assert "Ttool 250" in fatal_part(out)
    sfp = case / "constant" / "squeezeFlowProperties"
    sfp.write_text(sfp.read_text() + "\ncheckTemperatureRange false;\n")
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, log=LOG,
                   check=False, timeout=120)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert "step 1" in proc.stdout


def test_warning_printed_without_verbose(foam_env, pristine, tmp_path):
    """A Warning raised inside the outer iterations (the vent pressure, a
    table with outOfBounds warn, evaluated past its end in the pressure
    equation) is printed with verbose off; the solver lines stay muted
    and the step still ends with its progress line."""
    case = tmp_path / "case"
    shutil.copytree(pristine, case)
    replace(case, "0/p", "vent            { type fixedValue; value uniform"
            " 1e5; }",
            "vent\n    {\n        type            uniformFixedValue;\n"
            "        uniformValue    table ((0 1e5) (1e-6 1e5));\n"
            "        outOfBounds     warn;\n"
            "        value           uniform 1e5;\n    }")
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, log=LOG,
                   check=False, timeout=120)
    out = proc.stdout
    assert proc.returncode == 0, out[-3000:]
    assert "Starting time loop" in out
    loop = out[out.index("Starting time loop"):]
    assert "--> FOAM Warning" in loop
    assert "greater than upper bound" in loop
    assert "Solving for" not in loop and "PIMPLE: iteration" not in loop
    assert re.search(r"(?m)^Time = \S+  step 1  outer \d+", loop)


def first_step(case):
    """controlDict of a tutorial copy: end after its first step."""
    cdict = case / "system" / "controlDict"
    set_entry(cdict, "endTime", float(get_entry(cdict, "deltaT")))


@pytest.mark.slow
@pytest.mark.parametrize("tutorial", sorted(
    p.name for p in TUTORIALS.iterdir() if (p / "Allrun").is_file()))
def test_tutorial_starts(tutorial, foam_env, tmp_path):
    """No valid input refused: every squeeze-flow tutorial, meshed as its
    Allrun does, runs its first step."""
    case = tmp_path / tutorial
    shutil.copytree(TUTORIALS / tutorial, case)
    shutil.copytree(case / "0.orig", case / "0")
    first_step(case)
    run_app(foam_env, ["blockMesh"], case)
    if (case / "system" / "setFieldsDict").is_file():
        run_app(foam_env, ["setFields"], case)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, log=LOG,
                   check=False, timeout=600)
    assert proc.returncode == 0, proc.stdout[-3000:]
    assert re.search(r"(?m)^Time = \S+  step 1 ", proc.stdout)
