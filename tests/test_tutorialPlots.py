"""The tutorials' pictures (issue 12): python/formflow/tutorialPlots.py and
scripts/plotTutorial on synthetic monitor files and fields written here,
and the Allruns that call them.  No OpenFOAM application runs: the
tutorials' own runs are checked in their tests (a picture assertion beside
each run of an Allrun or a plotTutorial call on the test's case).
"""

import pathlib
import subprocess
import sys

import numpy as np
import pytest

from conftest import REPO, assert_png
from formflow import stefanTheory
from formflow import tutorialPlots as tp

PLOT = REPO / "scripts" / "plotTutorial"


def plot(*args, check=True):
    proc = subprocess.run([sys.executable, str(PLOT), *map(str, args)],
                          capture_output=True, text=True, timeout=300)
    if check:
        assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc


def write_dat(path, names, columns, extra_header=None):
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    rows = np.column_stack(columns)
    head = ("# %s\n" % extra_header if extra_header else "") \
        + "# " + " ".join(names) + "\n"
    path.write_text(head + "\n".join(" ".join("%.12g" % v for v in r)
                                     for r in rows) + "\n")


def press_force_case(case, factor=0.99, n=60):
    """A planar free-front Stefan run: h 2 -> 1 mm at 1 mm/s, the force
    `factor` times the end-corrected closed form."""
    t = np.linspace(0.01, 1.0, n)
    h = 2e-3 - 1e-3*t
    V = np.full_like(t, 1e-3)
    L = stefanTheory.planarLength(0.012, 2e-3, h)
    F = factor*stefanTheory.planarForceEndCorrected(1e4, V, L, h)
    write_dat(case / "postProcessing/pressForce/0/pressForce.dat",
              ["time", "gap", "velocity", "force", "controlMode"],
              [t, h, V, F, np.zeros_like(t)])
    return t


def test_help():
    out = plot("--help").stdout
    for kind in ("stefan", "thermal", "fibres", "inflation", "energy"):
        assert kind in out


def test_stefan_synthetic(tmp_path):
    case = tmp_path / "strip"
    press_force_case(case)
    proc = plot("stefan", case, "--geometry", "planar", "--mu", "1e4",
                "--length0", "0.012", "--h0", "0.002", "--title", "synthetic")
    png = case / "postProcessing" / "plots" / "pressForce.png"
    assert "plotTutorial: wrote %s" % png.resolve() in proc.stdout
    assert_png(png)
    # The error printed is the one written into the data: -1 % against the
    # end-corrected form, and the flat-front error is the larger one
    assert "free front, L - (pi/8) h: -1.00 % to -1.00 %" in proc.stdout, \
        proc.stdout


def test_stefan_references():
    """The film on the wedge: the factor of tests/test_squeezeFlow_stefanFilm
    (72 tan(a) cos(a)^4/pi for a = 2.5 deg)."""
    assert tp.wedgeFilmFactor(2.5, 72) == pytest.approx(0.99683, abs=1e-5)
    d = {"gap": np.array([2e-3, 1e-3]), "velocity": np.array([1e-3, 1e-3])}
    LbyH, refs = tp.stefanReferences(d, "disc", 1e4, 0.02, 2e-3, film=True)
    assert np.allclose(LbyH, [10, 20])
    (F,) = refs.values()
    assert np.allclose(F, stefanTheory.discForce(1e4, 1e-3, 0.02, d["gap"]))


def test_missing_input_names_the_file(tmp_path):
    case = tmp_path / "empty"
    case.mkdir()
    proc = plot("stefan", case, "--geometry", "planar", "--mu", "1e4",
                "--length0", "0.012", "--h0", "0.002", check=False)
    assert proc.returncode == 1
    assert "pressForce.dat" in proc.stderr and str(case) in proc.stderr, \
        proc.stderr
    assert "Traceback" not in proc.stderr
    assert not (case / "postProcessing" / "plots" / "pressForce.png").exists()
    with pytest.raises(tp.PlotInputError, match=r"membrane\.dat"):
        tp.plotEnergy(case)
    # A monitor without a column the picture needs
    write_dat(case / "postProcessing/energy/0/energy.dat",
              ["time", "enthalpy"], [np.arange(3.0), np.arange(3.0)])
    with pytest.raises(tp.PlotInputError,
                       match=r"energy\.dat has no column heatFromTools"):
        tp.plotThermal(case)


def test_restart_monitors_joined(tmp_path):
    """Files of two start times: the later one replaces the earlier rows
    from its first time on."""
    write_dat(tmp_path / "postProcessing/pressForce/0/pressForce.dat",
              ["time", "force"], [np.array([1.0, 2.0, 3.0]),
                                  np.array([10.0, 20.0, 30.0])])
    write_dat(tmp_path / "postProcessing/pressForce/2.5/pressForce.dat",
              ["time", "force"], [np.array([2.5, 3.5]),
                                  np.array([25.0, 35.0])])
    d = tp.monitor(tmp_path, "pressForce")
    assert np.allclose(d["time"], [1, 2, 2.5, 3.5])
    assert np.allclose(d["force"], [10, 20, 25, 35])


def test_header_with_leading_blanks(tmp_path):
    """A header line written padded ('      # time a b', the functionObjects'
    files) is read too."""
    path = tmp_path / "postProcessing/energy/0/energy.dat"
    path.parent.mkdir(parents=True)
    path.write_text("          # time enthalpy\n1 2\n3 4\n")
    d = tp.monitor(tmp_path, "energy", ("enthalpy",))
    assert np.allclose(d["time"], [1, 3]) and np.allclose(d["enthalpy"],
                                                          [2, 4])


def test_thermal_synthetic(tmp_path):
    t = np.linspace(0, 0.25, 50)
    Q = -100*t
    write_dat(tmp_path / "postProcessing/energy/0/energy.dat",
              ["time", "enthalpy", "heatFromTools", "sourceHeat",
               "ventEnthalpyOutflow"],
              [t, 1e3 + Q, Q, 0*t, 0*t])
    write_dat(tmp_path / "postProcessing/pressForce/0/pressForce.dat",
              ["time", "gap", "velocity", "force", "controlMode"],
              [t, 2e-3 - 1e-3*t, 1e-3 + 0*t, 1e4*(1 + t), 0*t])
    write_dat(tmp_path / "postProcessing/fieldExtrema/0/fieldExtrema.dat",
              ["time", "minT", "maxT", "minX", "maxX", "maxEigenvalueA"],
              [t, 423 + 0*t, 563 + 0*t, 0*t, t**2, 0.5 + t])
    proc = plot("thermal", tmp_path)
    assert "(+0.000 % of max|heat from tools|)" in proc.stdout, proc.stdout
    assert_png(tmp_path / "postProcessing/plots/thermal.png")


def test_energy_synthetic(tmp_path):
    """membrane.dat with its two comment lines (the names on the second)."""
    names = ["time", "deltaT", "minH", "maxH", "contactFraction",
             "kineticEnergy", "externalWork", "internalEnergy",
             "enclosedVolume", "pressure", "dissipatedEnergy", "contactWork",
             "maxDisplacement"]
    t = np.linspace(0, 1, 40)
    W = t**2
    cols = {n: 0*t for n in names}
    cols.update(time=t, externalWork=W, internalEnergy=0.9*W,
                kineticEnergy=0.05*W, dissipatedEnergy=0.05*W)
    write_dat(tmp_path / "postProcessing/membrane/0/membrane.dat", names,
              [cols[n] for n in names], extra_header="membrane monitor")
    proc = plot("energy", tmp_path, "--title", "synthetic")
    assert "residual at most 0.000 %" in proc.stdout, proc.stdout
    assert_png(tmp_path / "postProcessing/plots/energy.png")


def write_field(path, cls, kind, values):
    body = "\n".join("(%s)" % " ".join("%.10g" % x for x in v)
                     for v in values)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class %s;\n"
        "    object %s;\n}\n\ndimensions [0 0 0 0 0 0 0];\n\n"
        "internalField nonuniform List<%s>\n%d\n(\n%s\n)\n;\n\n"
        "boundaryField\n{\n}\n" % (cls, path.name, kind, len(values), body))


def test_fibres_synthetic(tmp_path):
    """A 20 x 4 grid of cells, A aligned with x in the lower half and at
    45 degrees in the upper half: eigenvalues and directions recovered."""
    x, y = np.meshgrid((np.arange(20) + 0.5)*1e-3, (np.arange(4) + 0.5)*25e-5)
    x, y = x.ravel(), y.ravel()
    lam1 = 0.8
    c = np.where(y < 5e-4, 1.0, np.sqrt(0.5))
    s = np.where(y < 5e-4, 0.0, np.sqrt(0.5))
    # A = lam1 e e^T + (1 - lam1)/2 (I - e e^T), e = (c, s, 0)
    r = (1 - lam1)/2
    A = np.column_stack([r + (lam1 - r)*c*c, (lam1 - r)*c*s, 0*c,
                         r + (lam1 - r)*s*s, 0*c, r + 0*c])
    lam, v, _ = tp.principal(A)
    assert np.allclose(lam, lam1)
    assert np.allclose(np.abs(v[:, 0]), c) and np.allclose(np.abs(v[:, 1]), s)

    case = tmp_path / "fibres"
    (case / "system").mkdir(parents=True)
    (case / "system" / "controlDict").write_text("FoamFile{}\n")
    write_field(case / "0.5" / "A", "volSymmTensorField", "symmTensor", A)
    with pytest.raises(tp.PlotInputError,
                       match=r"0\.5/C .*writeCellCentres"):
        tp.plotFibres(case)
    write_field(case / "0.5" / "C", "volVectorField", "vector",
                np.column_stack([x, y, 0*x]))
    proc = plot("fibres", case)
    assert "largest eigenvalue 0.8000 to 0.8000 over 80 melt cells" \
        in proc.stdout, proc.stdout
    assert_png(case / "postProcessing/plots/fibres.png")


# Every tutorial's Allrun ends by writing pictures

TUTORIAL_PICTURES = {
    "squeezeFlowFoam/stefanPlanar": "plotTutorial stefan",
    "squeezeFlowFoam/stefanAxisymmetric": "plotTutorial stefan",
    "squeezeFlowFoam/stefanFilm": "plotTutorial stefan",
    "squeezeFlowFoam/stefanFilmAxisymmetric": "plotTutorial stefan",
    "squeezeFlowFoam/nonIsothermal": "plotTutorial fibres",
    "membraneFormingFoam/inflationVerification": "plotTutorial inflation",
    "membraneFormingFoam/contactVerification": "plotTutorial energy",
    "membraneFormingFoam/acrylicBubble": "plotTutorial energy",
    "membraneFormingFoam/acrylicCup": "plotTutorial energy",
    "membraneFormingFoam/acrylicContainer": "plotTutorial energy",
    "materialCurves/PA6GF47": "materialCurves: wrote",
    "processChains/hatSection": "hatSection: wrote",
    "processChains/boxTray": "scripts/plotPart",
}


def test_every_tutorial_plots():
    allruns = {str(p.parent.relative_to(REPO / "tutorials"))
               for p in (REPO / "tutorials").glob("**/Allrun")
               if p.parent.parent.name not in ("hatSection", "fine",
                                               "overlay")}
    assert allruns == set(TUTORIAL_PICTURES), allruns ^ set(TUTORIAL_PICTURES)
    for name, call in TUTORIAL_PICTURES.items():
        text = (REPO / "tutorials" / name / "Allrun").read_text()
        assert call in text, name
        if call.startswith("plotTutorial"):
            assert "scripts/CaseFunctions" in text, name
