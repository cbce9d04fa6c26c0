"""Shared fixtures of the formFlowFoam test suite.

Tests run OpenFOAM applications of this project in throw-away cases under
pytest's tmp_path, never in the source tree.  The OpenFOAM environment comes
from etc/bashrc, sourced once per session.

Tiers: the default tier runs in ./Alltest; tests marked ``slow`` run only
with ``--full`` (./Alltest --full).
"""

import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

REPO = pathlib.Path(__file__).resolve().parents[1]

from formflow.foamcase import write_foam_dict  # noqa: E402,F401  (for the tests)
from formflow.foamcase import foam_env as _foam_env  # noqa: E402
from formflow.studies import CONTROL_DICT  # noqa: E402,F401  (for the tests)


def pytest_addoption(parser):
    parser.addoption(
        "--full", action="store_true", default=False,
        help="also run the slow tier (long verification and studies)")


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "slow: slow tier, run with --full (./Alltest --full)")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--full"):
        return
    skip = pytest.mark.skip(reason="slow tier: run with --full")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip)


@pytest.fixture(scope="session")
def foam_env():
    """The environment of etc/bashrc, as a dict (a copy per session)."""
    return dict(_foam_env())


def run_app(env, args, cwd, log=None, check=True, timeout=1800):
    """Run an application in cwd; write its output to log.<app>.

    Returns the CompletedProcess, with output (stdout and stderr) as text.
    """
    cwd = pathlib.Path(cwd)
    proc = subprocess.run(
        args, cwd=cwd, env=env, text=True, timeout=timeout,
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    (cwd / (log or "log." + pathlib.Path(args[0]).name)).write_text(
        proc.stdout)
    if check and proc.returncode != 0:
        raise AssertionError(
            "%s failed (exit %d) in %s:\n%s"
            % (" ".join(map(str, args)), proc.returncode, cwd,
               proc.stdout[-4000:]))
    return proc


def run_tutorial_variant(env, tutorial, tmp_path, option, variant):
    """Copy a tutorial into tmp_path and run `./Allrun <option>`, which
    builds and runs the variant in its sub-directory `variant`; returns
    that directory after checking that its solver ended."""
    top = pathlib.Path(tmp_path) / pathlib.Path(tutorial).name
    shutil.copytree(tutorial, top)
    run_app(env, ["./Allrun", option], top)
    case = top / variant
    logs = sorted(case.glob("log.*Foam"))
    assert logs and "\nEnd\n" in logs[-1].read_text(), \
        "%s %s: no solver log ending in End" % (top, option)
    return case


def read_csv(path):
    """A CSV file with a header line as a dict of numpy columns."""
    path = pathlib.Path(path)
    with path.open() as f:
        names = [n.strip() for n in f.readline().lstrip("#").split(",")]
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(names)}


class MaterialCurvesRun:
    """The outcome of one materialCurves run."""

    def __init__(self, case, proc):
        self.case = case
        self.log = proc.stdout
        self.returncode = proc.returncode
        self.outputDir = case / "postProcessing" / "materialCurves"

    def csv(self, name):
        return read_csv(self.outputDir / (name + ".csv"))


@pytest.fixture
def material_curves(tmp_path, foam_env):
    """Run materialCurves on a material card.

    material_curves(card, curves=None, expect_fail=False, name="case")
      card:   body of constant/materialProperties (no FoamFile header)
      curves: body of system/materialCurvesDict, or None for the defaults
      expect_fail: the run must exit non-zero (bad-card tests)
    Returns a MaterialCurvesRun.
    """
    def run(card, curves=None, expect_fail=False, name="case", args=()):
        case = tmp_path / name
        write_foam_dict(case / "system" / "controlDict", CONTROL_DICT)
        write_foam_dict(case / "constant" / "materialProperties", card)
        if curves is not None:
            write_foam_dict(case / "system" / "materialCurvesDict", curves)
        proc = run_app(
            foam_env, ["materialCurves", "-noPlot", *args], case,
            check=not expect_fail)
        if expect_fail:
            assert proc.returncode != 0, (
                "materialCurves should have failed:\n" + proc.stdout[-3000:])
        return MaterialCurvesRun(case, proc)

    return run


def assert_fatal_io(run, entry, file="materialProperties"):
    """The run stopped with a FatalIOError naming file and entry."""
    assert "FOAM FATAL IO ERROR" in run.log, run.log[-3000:]
    assert file in run.log, run.log[-3000:]
    assert entry in run.log, run.log[-3000:]


MIN_PNG_BYTES = 10000       # a figure with axes, lines and text


def assert_png(path, min_bytes=MIN_PNG_BYTES):
    """path is a PNG file of at least min_bytes (issue 12: the tutorials'
    pictures)."""
    path = pathlib.Path(path)
    assert path.is_file(), "no picture %s" % path
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path
    assert path.stat().st_size > min_bytes, (path, path.stat().st_size)


def plot_tutorial(env, kind, case, *args):
    """scripts/plotTutorial <kind> <case> [args] on a test's case; returns
    the picture postProcessing/plots/<name>.png after assert_png."""
    args = [str(a) for a in args]
    proc = run_app(env, [sys.executable, str(REPO / "scripts" / "plotTutorial"),
                         kind, str(case), *args], case,
                   log="log.plotTutorial." + kind)
    name = args[args.index("--name") + 1] if "--name" in args else \
        {"stefan": "pressForce"}.get(kind, kind)
    png = pathlib.Path(case) / "postProcessing" / "plots" / (name + ".png")
    assert "plotTutorial: wrote %s" % png.resolve() in proc.stdout, \
        proc.stdout
    assert_png(png)
    return png
