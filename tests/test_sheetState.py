"""The restart state of membraneFormingFoam has one owner per entry
(issue 13, src/membrane/sheetState): at a restart every entry of
<time>/uniform/membraneState must be claimed by an owner of the case's
set-up (the sheet, its heat layers, its fibres, the solver's monitors, the
refinement flag) and every entry an owner needs must be there; either
fault is a FatalIOError naming the file and the entry.  A state written
before the owners existed (tests/data/sheetState/0.01, written by the
solver of commit e366ae3 on the case of make_case) still restarts and
continues exactly like a straight run."""

import pathlib
import re
import shutil

import numpy as np
import pytest

from conftest import REPO, run_app
from formflow.foamcase import read_internal, set_entry
from test_membrane_inflation import square_case

DATA = REPO / "tests" / "data" / "sheetState"
BIN = REPO / "platforms" / "linux64GccDPInt32Opt" / "bin"

pytestmark = pytest.mark.skipif(
    not (BIN / "membraneFormingFoam").exists(),
    reason="membraneFormingFoam not built")

# Every owner has entries: heat with crystallisation (sheetHeat), fibres
# (sheetFibres), the sheet and the solver's monitors
CARD = (
    "thermal { Cp constant 1200; kappa constant 0.4; "
    "kappaThickness constant 0.35; emissivity 0.9; }\n"
    "crystallisation { model Nakamura; NakamuraCoeffs { n 2; "
    "dH 2e4; Kmax 20; Tmax 533.15; D 30; } }\n"
    "fibreOrientation { model Jeffery; JefferyCoeffs { lambda 1; "
    "CI 0; closure quadratic; } }\n")
MEMBRANE = (
    "clampedPatches (edges);\n"
    "clampedStretch table ((0 1) (0.02 1.2));\n"
    "damping 100;\n"
    "heat { nLayers 3; hConvection 2000; Tair 400; radiation false; "
    "crystallisation true; }\n"
    "fibreOrientation { deltaT 1e-4; A0 (0.5 0 0.5 0 0 0.5); }\n")
T_FIELD = ("dimensions [0 0 0 1 0 0 0];\n"
           "internalField uniform 433.15;\n"
           "boundaryField { edges { type zeroGradient; } }\n")
N_FACES = 36


def make_case(tmp_path, name, env):
    """The square sheet, stretched at its edge while it cools, meshed;
    0.02 s written every 0.01 s."""
    case = square_case(tmp_path, name, MEMBRANE, end=0.02, write=0.01,
                       card=CARD, fields={"T": T_FIELD})
    run_app(env, ["blockMesh"], case)
    run_app(env, ["makeFaMesh"], case)
    return case


def restart_from(env, case, time_dir, check=True):
    """Copy a written time into the case and continue from it to 0.02 s."""
    shutil.copytree(time_dir, case / time_dir.name)
    set_entry(case / "system" / "controlDict", "startFrom", "latestTime")
    return run_app(env, ["membraneFormingFoam"], case, check=check)


def state_text():
    return (DATA / "0.01" / "uniform" / "membraneState").read_text()


@pytest.fixture(scope="module")
def straight(tmp_path_factory, foam_env):
    """The straight run to 0.02 s with this build."""
    case = make_case(tmp_path_factory.mktemp("state"), "straight", foam_env)
    run_app(foam_env, ["membraneFormingFoam"], case)
    return case


def test_baseline_state_restarts(tmp_path, foam_env, straight):
    """The state written before the owners existed is accepted, and the
    restart gives the straight run's fields at 0.02 s."""
    case = make_case(tmp_path, "restart", foam_env)
    out = restart_from(foam_env, case, DATA / "0.01").stdout
    assert "Restart at time 0.01" in out
    for f in ["h", "T", "X", "sigma1", "sigma2"]:
        a = read_internal(straight / "0.02" / f, N_FACES)
        b = read_internal(case / "0.02" / f, N_FACES)
        # the state has 17 digits, the fields 12: 1e-10 relative
        assert np.max(np.abs(a - b)) <= 1e-10 * np.max(np.abs(a)), f
    a = read_internal(straight / "0.02" / "A", N_FACES)
    b = read_internal(case / "0.02" / "A", N_FACES)
    assert np.max(np.abs(a - b)) <= 1e-10


def refused(proc, entry):
    out = proc.stdout
    assert proc.returncode != 0
    assert "FOAM FATAL IO ERROR" in out
    assert "Entry %s " % entry in out
    assert "membraneState" in out
    assert "Segmentation" not in out and "sigSegv" not in out


def test_unknown_entry_refused(tmp_path, foam_env):
    """An entry no owner claims (a state of another set-up, or a typo) is
    refused, naming it."""
    time_dir = tmp_path / "0.01"
    shutil.copytree(DATA / "0.01", time_dir)
    (time_dir / "uniform" / "membraneState").write_text(
        state_text() + "\nsnapKmaxx 0;\n")
    case = make_case(tmp_path, "unknown", foam_env)
    proc = restart_from(foam_env, case, time_dir, check=False)
    refused(proc, "snapKmaxx")
    assert "belongs to no part" in proc.stdout


@pytest.mark.parametrize("entry", ["snapKmax", "heatTheta", "FOld",
                                   "nodeTool", "x"])
def test_missing_entry_refused(tmp_path, foam_env, entry):
    """An entry an owner needs, missing from the state, is refused,
    naming it (not read as a default)."""
    time_dir = tmp_path / "0.01"
    shutil.copytree(DATA / "0.01", time_dir)
    text, n = re.subn(r"(?m)^%s\b[^;]*;\n" % entry, "", state_text())
    assert n == 1
    (time_dir / "uniform" / "membraneState").write_text(text)
    case = make_case(tmp_path, "missing", foam_env)
    proc = restart_from(foam_env, case, time_dir, check=False)
    refused(proc, entry)
    assert "missing from the sheet state" in proc.stdout


def test_entry_of_a_model_switched_off_refused(tmp_path, foam_env):
    """The state of a case with fibres restarted without them: the fibre
    entries belong to no owner of this set-up."""
    case = make_case(tmp_path, "noFibres", foam_env)
    props = case / "constant" / "membraneProperties"
    props.write_text(re.sub(r"fibreOrientation \{[^}]*\}\n", "",
                            props.read_text()))
    proc = restart_from(foam_env, case, DATA / "0.01", check=False)
    refused(proc, "A")


def test_refineSheet_refuses_unknown_entry(tmp_path, foam_env):
    """refineSheet maps every entry through its owner: an entry no owner
    claims is refused, naming it and the file, before anything is
    written."""
    case = make_case(tmp_path, "refine", foam_env)
    props = case / "constant" / "membraneProperties"
    props.write_text(props.read_text()
                     + "refinement { maxAngle 1; maxLevel 1; }\n")
    time_dir = case / "0.01"
    shutil.copytree(DATA / "0.01", time_dir)
    state = time_dir / "uniform" / "membraneState"
    state.write_text(state_text() + "\nbogusEntry 1;\n")
    points = (time_dir / "polyMesh" / "points").read_text()
    proc = run_app(foam_env, ["refineSheet", "-latestTime"], case,
                   check=False)
    refused(proc, "bogusEntry")
    assert (time_dir / "polyMesh" / "points").read_text() == points
    assert not (time_dir / "polyMesh" / "faces").exists()
