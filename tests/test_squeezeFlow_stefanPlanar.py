"""Regression tests of squeezeFlowFoam on tutorials/squeezeFlowFoam/stefanPlanar.

Planar Stefan squeeze flow of a Newtonian melt strip (mu = 1e4 Pa s,
rhoConst 1000 kg/m3) between parallel plates closing at V = 1 mm/s from
h0 = 2 mm to 1 mm; the melt half-length grows from L0 = 12 mm as
L = L0 h0/h (constant volume).  Lubrication theory (shared REFERENCE.md):
F/W = 8 mu V L^3/h^3 for the whole strip; the tutorial's forceScale turns
the force on the half-mesh of depth 1 mm into F/W.

The tutorial is copied into tmp_path and run there; numbers are compared
with bands whose origin is written beside them.  The free front is not
flat: the end-corrected closed form of python/formflow/stefanTheory.py
(pressurised length L - c h) is the reference of the refinement study.
"""

import pathlib
import re
import shutil
import sys

import numpy as np
import pytest
from foamlib import FoamFieldFile, FoamFile

from conftest import REPO, assert_png, run_app, run_tutorial_variant
from formflow.foamcase import read_field, set_entry  # noqa: E402  (python/formflow, via conftest)
from formflow.studies import load_dat  # noqa: E402

from formflow import stefanTheory  # noqa: E402

TUTORIAL = REPO / "tutorials" / "squeezeFlowFoam" / "stefanPlanar"

MU = 1e4        # [Pa s], constant/materialProperties
L0 = 12e-3      # [m], setFieldsDict box
H0 = 2e-3       # [m], blockMeshDict
THIN_L0 = 100e-3    # [m], Allrun -thinStrip
THIN_H0 = 1.1e-3    # [m], Allrun -thinStrip


def prepare(tmp_path, foam_env, name="case", mesh=None):
    """Copy the tutorial, optionally re-size its mesh, make mesh and
    fields."""
    case = tmp_path / name
    shutil.copytree(TUTORIAL, case)
    shutil.copytree(case / "0.orig", case / "0")
    if mesh is not None:
        for key, n in zip(("nMelt", "nAir", "nGap"), mesh):
            set_entry(case / "system" / "blockMeshDict", key, n)
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["setFields"], case)
    return case


def force_error(case):
    """Relative error of F/W against 8 mu V L^3/h^3 with L = L0 h0/h, and
    L/h, per time step."""
    d = load_dat(case / "postProcessing" / "pressForce" / "0"
                 / "pressForce.dat")
    h = d["gap"]
    L = L0*H0/h
    F_exact = 8*MU*d["velocity"]*L**3/h**3
    return d, L/h, d["force"]/F_exact - 1


def prepare_short(tmp_path, foam_env, LbyH, travel, nGap, name):
    """A short run of the tutorial that ends at h = 1 mm with L/h = LbyH
    after the front has travelled `travel` final gaps (flat initial front
    at L0 = (LbyH - travel) mm, h0 = LbyH/(LbyH - travel) mm), air up to
    4 mm beyond L, square cells of h/(nGap/2) along x."""
    dx = 2.0/nGap                                   # [mm]
    nMelt = int(round((LbyH - travel)/dx))
    nAir = int(round((travel + 4)/dx))
    L0 = nMelt*dx
    h0 = LbyH/L0
    case = tmp_path / name
    shutil.copytree(TUTORIAL, case)
    shutil.copytree(case / "0.orig", case / "0")
    bm = case / "system" / "blockMeshDict"
    for key, value in [("L0", "%.12g" % L0), ("Lx", "%.12g" % (L0 + nAir*dx)),
                       ("h0", "%.12g" % h0), ("nMelt", nMelt),
                       ("nAir", nAir), ("nGap", nGap)]:
        set_entry(bm, key, value)
    sf = FoamFile(case / "system" / "setFieldsDict")
    [(source, region)] = sf["regions"]               # one boxToCell
    lower, upper = region["box"]
    assert list(lower) == [-1, -1, -1] and list(upper[1:]) == [1, 1], region
    region["box"] = (lower, [L0*1e-3, 1, 1])
    sf["regions"] = [(source, region)]
    cd = case / "system" / "controlDict"
    set_entry(cd, "endTime", "%.12g" % (h0 - 1))   # V = 1 mm/s
    set_entry(cd, "writeInterval", "%.12g" % ((h0 - 1)/4))
    # The outer iterations of the short cases diverge at the default
    # 0.01 s (measured at L/h = 10): 2e-3 s, Courant-limited anyway
    set_entry(cd, "maxDeltaT", "2e-3")
    run_app(foam_env, ["blockMesh"], case)
    run_app(foam_env, ["setFields"], case)
    return case, L0*1e-3, h0*1e-3


def short_run_error(case, L0, h0):
    """Final L/h and force error against the flat-front and the
    cap-corrected closed forms."""
    d = load_dat(case / "postProcessing" / "pressForce" / "0"
                 / "pressForce.dat")
    h, V, F = d["gap"][-1], d["velocity"][-1], d["force"][-1]
    L = stefanTheory.planarLength(L0, h0, h)
    flat = F/stefanTheory.planarForce(MU, V, L, h) - 1
    cap = F/stefanTheory.planarForceEndCorrected(MU, V, L, h) - 1
    return L/h, flat, cap



@pytest.fixture(scope="module")
def default_run(tmp_path_factory, foam_env):
    """The tutorial on its default mesh, serial."""
    tmp_path = tmp_path_factory.mktemp("stefanPlanar")
    case = prepare(tmp_path, foam_env)
    # the log of every step (test_alpha_bounded reads the alpha range)
    set_entry(case / "constant" / "squeezeFlowProperties", "verbose", "on",
              add=True)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case)
    return case, proc.stdout


def test_models_selected(default_run):
    case, log = default_run
    assert "Selecting viscosity model Newtonian" in log
    assert "Selecting equationOfState model rhoConst" in log
    assert "End" in log


def test_force_against_lubrication_theory(default_run):
    case, log = default_run
    d, LbyH, err = force_error(case)
    sel = LbyH >= 10
    assert sel.sum() > 50
    h = d["gap"][sel]
    L = stefanTheory.planarLength(L0, H0, h)
    # Issue 3: within 3 % for L/h >= 10 on the default mesh, against the
    # closed form of a free front: the flat-front formula with the
    # pressurised length L - pi h/8 of a semicircular fountain cap
    # (stefanTheory, no fitted constant).  Measured +1.3 % at L/h = 10 to
    # -1.1 % at L/h = 24 (README, "Measured").
    cap = d["force"][sel]/stefanTheory.planarForceEndCorrected(
        MU, d["velocity"][sel], L, h) - 1
    assert np.all(np.abs(cap) < 0.03), (cap.min(), cap.max())
    # Against the flat-front formula itself the end effect, -3 c h/L:
    # measured -10.2 % at L/h = 10 to -5.8 % at L/h = 24, c from 0.35 to
    # 0.48 (it was -13.0 % to -10.7 % with the air trapped under the melt
    # in the tool cell rows, c up to 0.9; the no-slip wall option
    # -17.4 %).  Band: c in [0.25, 0.6]
    c = stefanTheory.measuredEndCorrection(
        d["force"][sel], stefanTheory.planarForce(
            MU, d["velocity"][sel], L, h), 3)*L/h
    assert np.all((0.25 < c) & (c < 0.6)), (c.min(), c.max())
    assert err[sel].max() < 0.0, err[sel].max()
    # Flat initial front: the first step has no fountain region yet, and
    # the force there must match the flat-front formula within 1 %
    # (measured -0.63 %).
    assert abs(err[0]) < 0.01, err[0]
    # The press followed its velocity profile, no force control
    assert np.all(d["controlMode"] == 0)
    assert d["gap"][-1] == pytest.approx(1e-3, rel=1e-9)


def read_alpha_rows(case, time, nMelt=96, nAir=128, nGap=16):
    """alpha.melt of the default mesh as (nGap, nMelt + nAir) rows, and
    the cell centres and widths along x [mm]."""
    a = read_field(case, time, "alpha.melt")
    rows = np.hstack([a[:nMelt*nGap].reshape(nGap, nMelt),
                      a[nMelt*nGap:].reshape(nGap, nAir)])
    dx = np.hstack([np.full(nMelt, 12.0/nMelt), np.full(nAir, 16.0/nAir)])
    return rows, np.cumsum(dx) - dx/2, dx


def test_no_air_under_the_melt(default_run):
    """The tool cell rows fill behind the front: no air layer trapped
    under the melt (the defect of the incompressible interface air)."""
    case, log = default_run
    rows, x, dx = read_alpha_rows(case, "1")
    behind = x < 24.0 - 2.0                         # 2 gaps behind L
    air = ((1 - rows[:, behind])*dx[behind]).sum(axis=1)    # [mm]
    # Measured 0.014 mm of air in each tool row under 22 mm of melt
    # (2.19 mm before the melt-mass form of alphaEqn.H); the rows inside
    # the gap hold none
    assert air[0] < 0.05 and air[-1] < 0.05, air
    assert np.all(air[2:-2] < 1e-3), air


def test_thin_strip_flat_front_formula(tmp_path, foam_env):
    """./Allrun -thinStrip: the lubrication regime (L/h >= 90), where the
    flat-front formula itself holds within 3 % for a free front."""
    thin = run_tutorial_variant(foam_env, TUTORIAL, tmp_path, "-thinStrip",
                                "thinStrip")
    # Issue 12: the Allrun ends with the force picture
    assert_png(thin / "postProcessing" / "plots" / "pressForce.png")
    d = load_dat(thin / "postProcessing" / "pressForce" / "0"
                 / "pressForce.dat")
    h = d["gap"]
    L = stefanTheory.planarLength(THIN_L0, THIN_H0, h)
    err = d["force"]/stefanTheory.planarForce(MU, d["velocity"], L, h) - 1
    assert (L/h).min() >= 90 and h[-1] == pytest.approx(1e-3, rel=1e-9)
    # Issue 3: within 3 % of F/W = 8 mu V L^3/h^3 (L/h >= 10) on the
    # default mesh of the tutorial (16 cells across the gap, 0.125 mm
    # along x at the front).  Measured -1.01 % at the flat start, -2.71 %
    # after 1.3 gaps of travel while the fountain forms, -2.09 % at
    # L/h = 110 (about -1 % of it the discretisation across the gap)
    assert np.all(np.abs(err) < 0.03), (err.min(), err.max())
    assert err.max() < 0.0, err.max()
    m = load_dat(thin / "postProcessing" / "meltMass" / "0" / "meltMass.dat")
    # Melt mass within 0.5 % (measured: no change in its 6 digits)
    assert abs(m["meltMass"][-1]/m["meltMass"][0] - 1) < 5e-3


def test_pressurised_length(default_run):
    """The mid-plane pressure falls to ambient where the fountain cap
    begins, at the cap model's contact line L - pi h/8 = L - 0.39 h."""
    case, log = default_run
    p = read_field(case, "1", "p")
    nMelt, nAir, nGap = 96, 128, 16
    P = np.hstack([p[:nMelt*nGap].reshape(nGap, nMelt),
                   p[nMelt*nGap:].reshape(nGap, nAir)]) - 1e5
    x = np.hstack([(np.arange(nMelt) + 0.5)*12e-3/nMelt,
                   12e-3 + (np.arange(nAir) + 0.5)*16e-3/nAir])
    mid = P[nGap//2 - 1:nGap//2 + 1].mean(axis=0)
    # Lubrication centre pressure 6 mu V L^2/h^3 at h = 1 mm, L = 24 mm:
    # measured 0.957 of it, that of a length L - 0.52 h (0.894, L - 1.31 h,
    # with the air trapped in the tool rows)
    p0 = 6*MU*1e-3*0.024**2/1e-9
    assert 0.93 < mid[0]/p0 < 0.98, mid[0]/p0
    # Where the mid-plane pressure falls to 1 % of the centre value:
    # measured L - 0.44 h at h = 1 mm (L = 24 mm); band L - 0.8 h to
    # L + 0.2 h
    i = np.nonzero(mid < 0.01*mid[0])[0][0]
    assert 0.0232 < x[i] < 0.0242, x[i]


def test_melt_mass_conserved(default_run):
    case, log = default_run
    m = load_dat(case / "postProcessing" / "meltMass" / "0" / "meltMass.dat")
    drift = abs(m["meltMass"][-1]/m["meltMass"][0] - 1)
    # Issue 3: within 0.5 % (measured below the 6 digits of meltMass.dat;
    # the fill fraction 24/28 to 1e-10)
    assert drift < 5e-3, drift
    # Nothing leaves through the vent: the melt never reaches it
    assert abs(m["meltMassOut"][-1]) < 1e-6*m["meltMass"][0]


def test_fill_fraction(default_run):
    case, log = default_run
    f = load_dat(case / "postProcessing" / "fillFraction" / "0"
                 / "fillFraction.dat")
    # Melt volume L0 h0 W over the cavity 28 mm x h x W: at h = 1 mm the
    # melt fills 24/28 of the cavity.  The melt volume is conserved to the
    # pressure tolerance (alphaEqn.H): measured 24/28 to 1e-10, band 1e-6
    assert f["fillFraction"][-1] == pytest.approx(24.0/28.0, rel=1e-6)
    V0 = L0*H0*1e-3                     # half strip, depth 1 mm [m3]
    assert np.all(np.abs(f["meltVolume"]/V0 - 1) < 1e-6), \
        np.abs(f["meltVolume"]/V0 - 1).max()


def test_alpha_bounded(default_run):
    case, log = default_run
    mins = [float(x) for x in re.findall(r"Min\(alpha.melt\) = (\S+)", log)]
    maxs = [float(x) for x in re.findall(r"Max\(alpha.melt\) = (\S+)", log)]
    # MULES keeps alpha in [0, 1] to round-off
    assert min(mins) > -1e-6
    assert max(maxs) < 1 + 1e-6


def test_force_control(tmp_path, foam_env):
    """maxForce 5e4 N/m: the press switches to force control and holds it."""
    case = prepare(tmp_path, foam_env)
    press = case / "constant" / "pressProperties"
    assert "maxForce" not in FoamFile(press)
    set_entry(press, "maxForce", 5e4, add=True)
    set_entry(case / "system" / "controlDict", "endTime", "0.6")
    proc = run_app(foam_env, ["squeezeFlowFoam"], case)
    assert "switching to force control" in proc.stdout
    d = load_dat(case / "postProcessing" / "pressForce" / "0"
                 / "pressForce.dat")
    mode = d["controlMode"]
    assert mode[0] == 0 and mode[-1] == 1
    # Without force control the force reaches 5e4 N/m at h = 1.64 mm
    # (t ~ 0.36 s); from then on the speed adapts so that the force stays
    # near maxForce.  Band 5 %: the speed update is relaxed (exponent 0.5,
    # at most a factor 2 per step), the force lags the speed by a step.
    after = np.nonzero(mode == 1)[0]
    hold = after[len(after)//4:]
    assert np.all(np.abs(d["force"][hold]/5e4 - 1) < 0.05), \
        d["force"][hold]
    # Under force control the press slows down below the profile speed
    assert d["velocity"][-1] < 0.9e-3


# Bad input: each stops at start-up with a FatalIOError naming the entry

def bad_case(tmp_path, foam_env, edit):
    case = prepare(tmp_path, foam_env)
    edit(case)
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False)
    assert proc.returncode != 0, proc.stdout[-3000:]
    return proc.stdout


def test_bad_no_vents(tmp_path, foam_env):
    log = bad_case(tmp_path, foam_env, lambda c: set_entry(
        c / "constant" / "pressProperties", "vents", "()"))
    assert "FOAM FATAL IO ERROR" in log
    assert "pressProperties" in log and "vents" in log


def test_bad_closed_vent(tmp_path, foam_env):
    def edit(case):
        p = FoamFieldFile(case / "0" / "p")
        assert p.boundary_field["vent"]["type"] == "fixedValue"
        p.boundary_field["vent"] = {"type": "zeroGradient"}
    log = bad_case(tmp_path, foam_env, edit)
    assert "FOAM FATAL IO ERROR" in log
    assert "vents" in log and "does not fix the pressure" in log


def test_bad_opening_profile(tmp_path, foam_env):
    log = bad_case(tmp_path, foam_env, lambda c: set_entry(
        c / "constant" / "pressProperties", "velocity", "constant -1e-3"))
    assert "FOAM FATAL IO ERROR" in log
    assert "pressProperties" in log and "velocity" in log
    assert "opens the tools" in log


def test_bad_profile_through_the_charge(tmp_path, foam_env):
    log = bad_case(tmp_path, foam_env, lambda c: set_entry(
        c / "constant" / "pressProperties", "velocity", "constant 3e-3"))
    assert "FOAM FATAL IO ERROR" in log
    assert "velocity" in log and "through the charge" in log


def test_bad_negative_gap(tmp_path, foam_env):
    log = bad_case(tmp_path, foam_env, lambda c: set_entry(
        c / "constant" / "pressProperties", "finalGap", "-1e-3"))
    assert "FOAM FATAL IO ERROR" in log
    assert "pressProperties" in log and "finalGap" in log


def test_bad_missing_material_entry(tmp_path, foam_env):
    def edit(case):
        del FoamFile(case / "constant" / "materialProperties")["viscosity"]
    log = bad_case(tmp_path, foam_env, edit)
    assert "FOAM FATAL IO ERROR" in log
    assert "materialProperties" in log and "viscosity" in log


def test_unbounded_run_stops(tmp_path, foam_env):
    """A run whose field leaves its bounds stops, writes the last good
    time and names the field (forced here by Umax far below the flow)."""
    def edit(case):
        props = case / "constant" / "squeezeFlowProperties"
        props.write_text(props.read_text() + "\nUmax 1e-3;\n")
        set_entry(case / "system" / "controlDict", "endTime", "0.05")
    log = bad_case(tmp_path, foam_env, edit)
    assert "FOAM FATAL ERROR" in log
    assert "Field U went unbounded" in log
    m = re.search(r'The last good time (\S+) s has been written to "?([^"\n]+)',
                  log)
    assert m, log[-2000:]
    case = tmp_path / "case"
    kept = pathlib.Path(m.group(2).strip())
    assert kept.parent == case, kept
    assert (kept / "U").exists()
    assert (kept / "polyMesh" / "points").exists()
    # a stop in the first step keeps the user's start time as it was
    if float(m.group(1)) == 0:
        assert kept.name.startswith("0.failedStart"), kept
        assert not (case / "0" / "polyMesh").exists()


def test_unbounded_parallel_run_keeps_every_rank(tmp_path, foam_env):
    """A decomposed run that stops unbounded writes the last good time
    whole on every rank: the first rank at FatalError aborts the others,
    so the stop waits until all have written (the fine hat flow's
    processor0 was cut off in the middle of p, issue 16).  The ranks are
    unbalanced (1:30 of 35,840 cells) to favour that race; at this size
    it did not cut a rank off without the wait either (measured with 35,840
    and 143,360 cells, compressed), so this checks the whole result, the
    fine case showed the race."""
    case = prepare(tmp_path, foam_env, mesh=(960, 1280, 16))
    props = case / "constant" / "squeezeFlowProperties"
    props.write_text(props.read_text() + "\nUmax 1e-3;\n")
    nCells = (960 + 1280)*16
    n0 = nCells//31
    (case / "constant" / "cellDecomposition").write_text(
        "FoamFile { version 2.0; format ascii; class labelList;"
        " object cellDecomposition; }\n%d\n(\n%s\n)\n"
        % (nCells, "\n".join(["0"]*n0 + ["1"]*(nCells - n0))))
    (case / "system" / "decomposeParDict").write_text(
        "FoamFile { version 2.0; format ascii; class dictionary;"
        " object decomposeParDict; }\n"
        "numberOfSubdomains 2;\nmethod manual;\n"
        "coeffs { dataFile \"cellDecomposition\"; }\n")
    run_app(foam_env, ["decomposePar"], case)
    proc = run_app(foam_env, ["mpirun", "-np", "2", "squeezeFlowFoam",
                              "-parallel"], case, check=False)
    log = proc.stdout
    assert proc.returncode != 0, log[-3000:]
    assert "Field U went unbounded" in log, log[-3000:]
    m = re.search(r'The last good time (\S+) s has been written to "?([^"\n]+)',
                  log)
    assert m, log[-2000:]
    name = pathlib.Path(m.group(2).strip()).name
    for rank in (0, 1):
        kept = case / ("processor%d" % rank) / name
        for field in ("U", "p", "alpha.melt"):
            assert (kept / field).exists(), (kept, field)
            # the whole field: its closing line is there
            assert "// ****" in (kept / field).read_text()[-200:], \
                (kept, field)
        state = (kept / "uniform" / "squeezeFlowState").read_text()
        assert "writeComplete" in state, kept


# Slow tier: refinement and parallel

@pytest.mark.slow
def test_error_converges_to_the_end_effect(tmp_path, foam_env):
    """Three meshes (8, 16, 32 cells across the gap) of a short run ending
    at L/h = 10 after 3 gaps of front travel: the error against the
    flat-front formula falls with refinement and converges to the end
    effect of the free front, not to zero."""
    flat, cap = [], []
    for nGap in (8, 16, 32):
        case, L0s, h0s = prepare_short(tmp_path, foam_env, 10, 3, nGap,
                                       "g%d" % nGap)
        run_app(foam_env, ["squeezeFlowFoam"], case)
        LbyH, e, c = short_run_error(case, L0s, h0s)
        assert LbyH == pytest.approx(10, rel=1e-3)
        flat.append(e)
        cap.append(c)
    # Measured -19.46 %, -10.97 %, -8.84 % (cap +0.40 % on 16 cells,
    # +2.80 % on 32): differences 8.5 % and 2.1 %
    assert flat[0] < flat[1] < flat[2] < 0, flat
    d1, d2 = flat[1] - flat[0], flat[2] - flat[1]
    assert 0 < d2 < d1, (d1, d2)
    # Richardson limit with the observed order (measured -8.1 %, order
    # 2.0): far from zero, the end effect of a pressurised length L - c h
    # with c = 0.28 (the cap model's pi/8 = 0.39 gives -11.3 %)
    order = np.log2(d1/d2)
    limit = flat[2] + d2/(2**order - 1)
    assert -0.11 < limit < -0.06, (limit, order)
    # The default mesh (16 cells) within 3 % of the cap-corrected form
    assert abs(cap[1]) < 0.03, cap


@pytest.mark.slow
def test_end_effect_scales_with_h_over_L(tmp_path, foam_env):
    """The same front travel (3 gaps) ending at L/h = 10 and 20: the error
    against the flat-front formula is the end effect of a pressurised
    length L - c h, with one c."""
    errs, cs = {}, {}
    for LbyH in (10, 20):
        case, L0s, h0s = prepare_short(tmp_path, foam_env, LbyH, 3, 16,
                                       "n%d" % LbyH)
        run_app(foam_env, ["squeezeFlowFoam"], case)
        errs[LbyH] = short_run_error(case, L0s, h0s)[1]
        cs[LbyH] = stefanTheory.measuredEndCorrection(
            1 + errs[LbyH], 1, 3)*LbyH
    # Measured -10.97 % and -6.56 %: c = 0.38 and 0.45 (cap model 0.39);
    # the error at L/h = 20 is 0.60 of that at 10 (0.5 for a constant c)
    for LbyH, c in cs.items():
        assert 0.3 < c < 0.55, (LbyH, c, errs)
    assert 0.45 < errs[20]/errs[10] < 0.75, errs


@pytest.mark.slow
def test_parallel_matches_serial(tmp_path, foam_env, default_run):
    serial_case, _ = default_run
    case = prepare(tmp_path, foam_env, name="parallel")
    run_app(foam_env, ["decomposePar"], case)
    run_app(foam_env, ["mpirun", "-np", "2", "squeezeFlowFoam", "-parallel"],
            case)
    ds, _, _ = force_error(serial_case)
    dp, _, _ = force_error(case)
    # Issue 3: the final force of serial and 2-processor runs agree within
    # 1e-3 relative
    assert dp["force"][-1] == pytest.approx(ds["force"][-1], rel=1e-3)
