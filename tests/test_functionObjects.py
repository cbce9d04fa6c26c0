"""The monitors of libformFlowFunctionObjects (src/functionObjects) as a
user lists them in system/controlDict's functions block.

- A listed monitor writes postProcessing/<name>/0/<name>.dat under the
  documented header; a monitor removed from the list writes no file and
  leaves every other result of the run identical (the solvers compute
  nothing for a monitor).
- fillFraction against the alpha.melt and cell volume fields read back
  with foamlib; meltMass + meltMassOut conserved.
- writeControl timeStep; writeInterval 2 writes every second step.
- meltMassOut continues through a restart, from the functionObject state
  and from the uniform/squeezeFlowState of an older squeezeFlowFoam.
- A monitor that cannot find what it needs stops naming it.
- The membrane monitor of membraneFormingFoam: header, first line at the
  start time, no file when removed, sheet results unchanged.

Short cases: the stefanFilm squeeze film on half its mesh to t = 0.01 s
(about 20 steps) and the inflationVerification disc to t = 0.02 s.
"""

import pathlib
import re
import shutil

import numpy as np
import pytest
from foamlib import FoamCase, FoamFile

from conftest import REPO, run_app
from formflow.foamcase import get_entry, set_entry  # noqa: E402
from formflow.studies import load_dat  # noqa: E402

FILM = REPO / "tutorials" / "squeezeFlowFoam" / "stefanFilm"
INFLATION = (REPO / "tutorials" / "membraneFormingFoam"
             / "inflationVerification")
END = 0.01
HALF = 0.005

HEADERS = {
    "fillFraction": "# time fillFraction meltVolume cavityVolume",
    "meltMass": "# time meltMass meltMassOut",
    "fieldExtrema": "# time minT maxT minX maxX maxEigenvalueA",
    "membrane": "# time deltaT minH maxH contactFraction kineticEnergy "
                "externalWork internalEnergy enclosedVolume pressure "
                "dissipatedEnergy contactWork maxDisplacement schemeDissipation",
}


def film_case(root, name):
    case = pathlib.Path(root) / name
    shutil.copytree(FILM, case)
    shutil.copytree(case / "0.orig", case / "0")
    bmd = case / "system" / "blockMeshDict"
    for key in ["nX", "nGap"]:
        set_entry(bmd, key, max(int(get_entry(bmd, key)) // 2, 1))
    cd = case / "system" / "controlDict"
    set_entry(cd, "endTime", END)
    set_entry(cd, "writeInterval", HALF)
    # full precision: a restart continues the run to round-off
    set_entry(cd, "writePrecision", 17)
    set_entry(cd, "timePrecision", 12)
    return case


def solve(env, case):
    run_app(env, ["blockMesh"], case)
    return run_app(env, ["squeezeFlowFoam"], case).stdout


def dat(case, name, start="0"):
    return load_dat(case / "postProcessing" / name / start / (name + ".dat"))


def header(case, name, start="0"):
    path = case / "postProcessing" / name / start / (name + ".dat")
    return [line for line in path.read_text().splitlines()
            if line.startswith("#")]


def internal(case, time, name):
    return np.asarray(FoamCase(case)[time][name].internal_field, float)


@pytest.fixture(scope="module")
def film(tmp_path_factory, foam_env):
    """The film with the tutorial's monitors, and the same case with
    fillFraction removed and fieldExtrema re-timed to every second step."""
    root = tmp_path_factory.mktemp("functionObjects")
    full = film_case(root, "full")
    solve(foam_env, full)
    thin = film_case(root, "thin")
    f = FoamFile(thin / "system" / "controlDict")
    del f["functions", "fillFraction"]
    f["functions", "fieldExtrema", "writeControl"] = "timeStep"
    f["functions", "fieldExtrema", "writeInterval"] = 2
    solve(foam_env, thin)
    return full, thin


def test_listed_monitors_write_headers(film):
    full, _ = film
    for name in ["fillFraction", "meltMass", "fieldExtrema"]:
        assert header(full, name) == [HEADERS[name]], name
        assert len(dat(full, name)["time"]) > 10, name
    # energy is not listed by the isothermal film
    assert not (full / "postProcessing" / "energy").exists()


def test_removed_monitor_writes_nothing_and_changes_nothing(film):
    full, thin = film
    assert not (thin / "postProcessing" / "fillFraction").exists()
    # The solver computes nothing for a monitor: the fields and the other
    # monitors agree to the last digit written
    for name in ["U", "p", "alpha.melt", "T"]:
        a = internal(full, END, name)
        b = internal(thin, END, name)
        assert np.array_equal(a, b), name
    for name in ["meltMass", "pressForce"]:
        a = (full / "postProcessing" / name / "0" / (name + ".dat"))
        b = (thin / "postProcessing" / name / "0" / (name + ".dat"))
        assert a.read_text() == b.read_text(), name


def test_fill_fraction_against_fields(film, foam_env):
    """fillFraction, meltVolume, cavityVolume at the written times against
    sum(alpha V)/sum(V) of the fields read back (17 digits written; the
    monitor has 12: 1e-10 relative)."""
    full, _ = film
    run_app(foam_env, ["postProcess", "-func", "writeCellVolumes"], full)
    f = dat(full, "fillFraction")
    for t in [HALF, END]:
        alpha = internal(full, t, "alpha.melt")
        V = internal(full, t, "V")
        i = int(np.argmin(np.abs(f["time"] - t)))
        assert f["time"][i] == pytest.approx(t, rel=1e-9)
        assert f["cavityVolume"][i] == pytest.approx(V.sum(), rel=1e-10)
        assert f["meltVolume"][i] == pytest.approx((alpha*V).sum(),
                                                   rel=1e-10)
        assert f["fillFraction"][i] == pytest.approx(
            (alpha*V).sum()/V.sum(), rel=1e-10)


def test_melt_mass_conserved(film):
    """Melt leaves through the vent; what leaves is counted: meltMass +
    meltMassOut stays at its initial value to the pressure tolerance
    (1e-6, as tests/test_squeezeFlow_stefanFilm.py)."""
    full, _ = film
    m = dat(full, "meltMass")
    assert m["meltMassOut"][-1] > 1e-3*m["meltMass"][0]
    total = m["meltMass"] + m["meltMassOut"]
    assert np.all(np.abs(total/total[0] - 1) < 1e-6)


def test_retimed_monitor_every_second_step(film):
    full, thin = film
    every = dat(full, "fieldExtrema")["time"]     # every step
    second = dat(thin, "fieldExtrema")["time"]
    assert len(every) >= 10
    # steps 2, 4, ...: the same times as the full case's odd rows
    assert np.array_equal(second, every[1::2])


def test_restart_continues_sums(film, tmp_path, foam_env):
    """A restart at t = 0.005 continues meltMassOut from the state of the
    functionObject (uniform/functionObjects) and, for a case written by an
    older squeezeFlowFoam, from uniform/squeezeFlowState; both end at the
    value of the run without a restart (1e-9: the state has 16 digits,
    the fields 17)."""
    full, _ = film
    end = dat(full, "meltMass")["meltMassOut"][-1]
    mid = dat(full, "meltMass")
    mid = mid["meltMassOut"][np.argmin(np.abs(mid["time"] - HALF))]

    for legacy in [False, True]:
        case = tmp_path / ("legacy" if legacy else "state")
        shutil.copytree(full, case, ignore=shutil.ignore_patterns(
            "postProcessing", "%g" % END, "log.*"))
        uniform = case / ("%g" % HALF) / "uniform"
        if legacy:
            shutil.rmtree(uniform / "functionObjects")
            state = uniform / "squeezeFlowState"
            state.write_text(state.read_text().replace(
                "writeComplete", "meltMassOut %.17g;\nwriteComplete" % mid))
        set_entry(case / "system" / "controlDict", "startFrom", "latestTime")
        log = run_app(foam_env, ["squeezeFlowFoam"], case).stdout
        m = dat(case, "meltMass", "%g" % HALF)
        assert m["time"][0] > HALF
        assert m["meltMassOut"][-1] == pytest.approx(end, rel=1e-9), legacy
        if legacy:
            assert "meltMassOut from" in log


def test_missing_input_stops_naming_it(tmp_path, foam_env):
    """energy needs the heat source that squeezeFlowFoam registers with
    thermal on: listed in the isothermal film it stops at the start."""
    case = film_case(tmp_path, "energy")
    FoamFile(case / "system" / "controlDict")["functions", "energy"] = {
        "type": "energyBalance",
        "libs": ["libformFlowFunctionObjects.so"]}
    run_app(foam_env, ["blockMesh"], case)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False)
    assert proc.returncode != 0
    assert "functionObject energy (energyBalance)" in proc.stdout
    assert "heatSource" in proc.stdout and "thermal on" in proc.stdout


def test_progress_line(film):
    """One line per step without verbose: time, step, outer iterations,
    gap, force, % done and remaining h:mm:ss; no solver lines."""
    full, _ = film
    log = (full / "log.squeezeFlowFoam").read_text()
    lines = re.findall(
        r"(?m)^Time = (\S+)  step (\d+)  outer (\d+)  gap (\S+) m  "
        r"force (\S+) N  (\S+) % done, remaining (\d+:\d\d:\d\d)$", log)
    steps = len(dat(full, "meltMass")["time"])
    assert len(lines) == steps
    assert [int(x[1]) for x in lines] == list(range(1, steps + 1))
    assert float(lines[-1][0]) == pytest.approx(END)
    assert float(lines[-1][5]) == pytest.approx(100.0)
    assert all(int(x[2]) >= 1 for x in lines)
    assert "Solving for" not in log and "PIMPLE: iteration" not in log


def inflation_case(root, name, monitor=True):
    case = pathlib.Path(root) / name
    shutil.copytree(INFLATION, case)
    shutil.copytree(case / "0.orig", case / "0")
    set_entry(case / "system" / "controlDict", "endTime", 0.02)
    set_entry(case / "system" / "controlDict", "writeInterval", 0.02)
    set_entry(case / "constant" / "membraneProperties", "reportInterval", 50)
    if not monitor:
        del FoamFile(case / "system" / "controlDict")["functions", "membrane"]
    return case


def test_membrane_monitor(tmp_path, foam_env):
    """The membrane monitor: a first line at the start time (deltaT 0),
    then every writeInterval (10) steps; removed, no file and the same
    sheet at the end."""
    runs = []
    for name, monitor in [("with", True), ("without", False)]:
        case = inflation_case(tmp_path, name, monitor)
        run_app(foam_env, ["blockMesh"], case)
        run_app(foam_env, ["makeFaMesh"], case)
        log = run_app(foam_env, ["membraneFormingFoam"], case).stdout
        runs.append((case, log))
    (case, log), (bare, _) = runs
    assert header(case, "membrane")[-1] == HEADERS["membrane"]
    m = dat(case, "membrane")
    steps = int(re.search(r"(?m)^(\d+) steps, ", log)[1])
    assert m["time"][0] == 0 and m["deltaT"][0] == 0
    assert len(m["time"]) == 1 + steps // 10
    # external work = kinetic + internal + dissipated (energy balance of
    # the sheet, 1 % early in the ramp)
    W = m["externalWork"][-1]
    assert W > 0
    assert (m["kineticEnergy"][-1] + m["internalEnergy"][-1]
            + m["dissipatedEnergy"][-1]) == pytest.approx(W, rel=0.01)
    assert not (bare / "postProcessing" / "membrane").exists()
    a = (case / "0.02" / "h").read_text()
    b = (bare / "0.02" / "h").read_text()
    assert a == b
    assert re.search(r"\d+\.\d % done, remaining \d+:\d\d:\d\d", log)
