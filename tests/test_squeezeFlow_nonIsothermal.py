"""Regression tests of squeezeFlowFoam on tutorials/squeezeFlowFoam/nonIsothermal.

PA6/GF47 card (Tait, Cross-WLF, Nakamura, thermal, Jeffery/IBOF), melt at
290 C between tools at 150 C through a contact conductance, all physics on.
Compared with the same case run isothermally (thermal off).
"""

import re
import shutil

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import REPO, run_app
from formflow.foamcase import read_internal, set_entry  # noqa: E402
from formflow.studies import load_dat  # noqa: E402  (python/formflow, via conftest)

TUTORIAL = REPO / "tutorials" / "squeezeFlowFoam" / "nonIsothermal"

N_MELT, N_AIR, N_GAP = 96, 128, 16     # blockMeshDict


def run_case(tmp_path, foam_env, name, thermal):
    case = tmp_path / name
    shutil.copytree(TUTORIAL, case)
    shutil.copytree(case / "0.orig", case / "0")
    if not thermal:
        props = case / "constant" / "squeezeFlowProperties"
        for key in ("thermal", "crystallisation", "fibreOrientation"):
            set_entry(props, key, "off")
        # the energy monitor needs thermal on
        del FoamFile(case / "system" / "controlDict")["functions", "energy"]
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["setFields"], case)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case)
    return case, proc.stdout


@pytest.fixture(scope="module")
def runs(tmp_path_factory, foam_env):
    tmp_path = tmp_path_factory.mktemp("nonIsothermal")
    return (run_case(tmp_path, foam_env, "thermal", True),
            run_case(tmp_path, foam_env, "isothermal", False))


def test_models_selected(runs):
    (case, log), _ = runs
    for family, model in [("equationOfState", "Tait"),
                          ("viscosity", "CrossWLF"),
                          ("crystallisation", "Nakamura"),
                          ("fibreOrientation", "Jeffery")]:
        assert "Selecting %s model %s" % (family, model) in log, family


def test_force_above_isothermal(runs):
    (case, _), (iso, _) = runs
    f = load_dat(case / "postProcessing/pressForce/0/pressForce.dat")
    g = load_dat(iso / "postProcessing/pressForce/0/pressForce.dat")
    # The cooled skin is far more viscous (Cross-WLF); at 0.5 s the
    # measured ratio is 1.85.  Demand at least 20 % above isothermal.
    assert f["force"][-1] > 1.2*g["force"][-1], (f["force"][-1],
                                                  g["force"][-1])


def test_crystallinity_rises_first_at_walls(runs):
    (case, _), _ = runs
    last = sorted((d for d in case.iterdir()
                   if re.fullmatch(r"[0-9.e+-]+", d.name) and d.name != "0"),
                  key=lambda d: float(d.name))[-1]
    X = read_internal(last / "X")
    X = X[:N_MELT*N_GAP].reshape(N_GAP, N_MELT)     # the melt block
    column = X[:, N_MELT//2]
    # The walls cool first: the wall cells crystallise, mid-gap cells not
    # yet (Nakamura with Ziabicki K peaking at 180 C)
    assert column[0] > 0 and column[-1] > 0
    assert column[0] > 1e6*column[N_GAP//2]
    assert column[-1] > 1e6*column[N_GAP//2 - 1]
    assert np.all((X >= 0) & (X <= 1))


def test_energy_balance(runs):
    (case, _), _ = runs
    e = load_dat(case / "postProcessing/energy/0/energy.dat")
    dH = e["enthalpy"][-1] - e["enthalpy"][0]
    rhs = (e["heatFromTools"][-1] + e["sourceHeat"][-1]
           - e["ventEnthalpyOutflow"][-1])
    # Issue 3: heat to the tools against the change of enthalpy within 2 %
    # (measured -0.38 % at 0.5 s)
    assert abs(dH - rhs) < 0.02*abs(e["heatFromTools"][-1]), (dH, rhs)
    assert e["heatFromTools"][-1] < 0     # the tools take heat


def test_melt_mass_conserved(runs):
    for case, _ in runs:
        m = load_dat(case / "postProcessing/meltMass/0/meltMass.dat")
        # Issue 3: within 0.5 % (measured 1.3e-4 with Tait and cooling)
        assert abs(m["meltMass"][-1]/m["meltMass"][0] - 1) < 5e-3


def test_pictures(runs, foam_env):
    """Issue 12: the Allrun's pictures on this run: the energy balance,
    force and crystallinity, and the fibre orientation with the cell
    centres of writeCellCentres."""
    from conftest import plot_tutorial
    (case, _), _ = runs
    run_app(foam_env, ["postProcess", "-func", "writeCellCentres",
                       "-latestTime"], case)
    plot_tutorial(foam_env, "thermal", case)
    plot_tutorial(foam_env, "fibres", case)
    log = (case / "log.plotTutorial.fibres").read_text()
    assert "melt cells" in log, log


def test_orientation_realisable(runs):
    (case, _), _ = runs
    fe = load_dat(case / "postProcessing/fieldExtrema/0/fieldExtrema.dat")
    # Largest eigenvalue of a realisable A lies in [1/3, 1]
    lam = fe["maxEigenvalueA"]
    assert np.all(lam >= 1.0/3.0 - 1e-9) and np.all(lam <= 1 + 1e-9)
