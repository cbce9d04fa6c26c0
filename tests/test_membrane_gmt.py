"""Molten-GMT parts of membraneFormingFoam (issue 4 item 2).

- Thickness from the card's equation of state (entry thickness
  equationOfState, the default of the molten sheet models): a flat,
  motionless melt sheet heated or cooled by convection (PA6GF47 Tait card)
  thickens or thins as h/h0 = v(p, T)/v(p, T0) (two-domain Tait law of
  REFERENCE.md, computed here from the card's coefficients), and its mass
  sum rho(p, T) h A is that of the initial sheet.
- The molten-state strain Emolten = (Fm^T Fm - I)/2 of each face (3x3,
  thickness stretch included): uniform equibiaxial stretch l gives
  diag((l^2 - 1)/2, (l^2 - 1)/2, (l^-4 - 1)/2); in the blend it freezes at
  the onset of crystallisation (X > solidOnsetX).
"""

import numpy as np
import pytest

from conftest import REPO
from foamlib import FoamFile

from formflow import sheetio
from formflow.foamcase import entry_text, get_entry, read_internal, set_entry
from test_membrane_inflation import (
    CROSS_WLF, H0, read_area_scalar, read_faces, read_labels, read_points,
    mesh_and_run, polygon_area, square_case,
    crystallising_blend_case)

CARD = REPO / "etc" / "materials" / "PA6GF47"


def card_block(name):
    """The text of the top-level block 'name { ... }' of the PA6GF47 card
    (through foamlib)."""
    return entry_text(CARD, name)


def tait_coeffs():
    coeffs = FoamFile(CARD)["equationOfState"]["TaitCoeffs"].as_dict()
    return {k: float(v) for k, v in coeffs.items()
            if isinstance(v, (int, float))}


def tait_v(p, T, c):
    """Two-domain modified Tait specific volume [m3/kg] (REFERENCE.md),
    independent of the solver's library."""
    Tt = c["b5"] + c["b6"] * p
    dT = T - c["b5"]
    if T > Tt:
        v0 = c["b1m"] + c["b2m"] * dT
        B = c["b3m"] * np.exp(-c["b4m"] * dT)
        vt = 0.0
    else:
        v0 = c["b1s"] + c["b2s"] * dT
        B = c["b3s"] * np.exp(-c["b4s"] * dT)
        vt = c["b7"] * np.exp(c["b8"] * dT - c["b9"] * p)
    return v0 * (1 - c["C"] * np.log(1 + p / B)) + vt


def set_T(props, T):
    """The sheet temperature entry T of membraneProperties (square_case
    writes 433.15) set to T."""
    assert get_entry(props, "T") == 433.15
    set_entry(props, "T", T)


def equibiaxial_E(lam):
    e = 0.5 * (lam**2 - 1)
    return np.array([e, 0, 0, e, 0, 0.5 * (lam**-4 - 1)])


# ---------------------------------------------------------------------------
# Thickness from the equation of state
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("Tair", [420.0, 620.0])
def test_thickness_equation_of_state(tmp_path, foam_env, Tair):
    """Flat melt sheet at T0 = 520 K, clamped, no load, convection to air
    at Tair (cooling crosses the Tait transition Tt = 495 K at about
    1.8 s, so both branches are checked; measured thickness and mass
    errors below 3e-12)."""
    T0, pRef = 520.0, 1e5
    c = tait_coeffs()
    # a thin melt (eta < 1 Pa s): the motionless sheet carries no stress
    # and the step is the heat's
    visc = dict(CROSS_WLF, D1=1e3)
    card = (card_block("equationOfState") + "\n"
            "viscosity { model CrossWLF; CrossWLFCoeffs { %s } }\n"
            "hyperelastic { model neoHookean; neoHookeanCoeffs { C10 1e5; } }"
            "\nthermal { Cp constant 1200; kappa constant 0.4; "
            "kappaThickness constant 0.35; emissivity 0.9; }\n"
            % " ".join("%s %g;" % kv for kv in visc.items()))
    case = square_case(
        tmp_path, "eos",
        "clampedPatches (edges);\n"
        "sheetModel viscous;\n"
        "maxDeltaT 1e-3;\n"
        "heat { nLayers 1; hConvection 3000; Tair %g; radiation false; }\n"
        % Tair,
        end=2, write=0.5,
        fields={"T": "dimensions [0 0 0 1 0 0 0];\n"
                     "internalField uniform %g;\n"
                     "boundaryField { edges { type zeroGradient; } }\n"
                     % T0})
    mp = case / "constant" / "membraneProperties"
    set_T(mp, T0)
    (case / "constant" / "materialProperties").write_text(
        (case / "constant" / "materialProperties").read_text().split(
            "equationOfState")[0] + card)
    log = mesh_and_run(foam_env, case)
    assert "Selecting equationOfState model Tait" in log
    assert "thickness equationOfState (default)" in log

    labels = read_labels(case / "constant" / "faMesh" / "faceLabels")
    faces = read_faces(case / "constant" / "polyMesh" / "faces")
    n = len(labels)
    rho0 = 1 / tait_v(pRef, T0, c)
    pts0 = read_points(case / "constant" / "polyMesh" / "points")
    A0 = np.array([polygon_area(pts0[faces[f]]) for f in labels])
    mass0 = rho0 * H0 * A0.sum()
    errs, massErrs, Ts = [], [], []
    for t in ["0.5", "1", "1.5", "2"]:
        T = read_area_scalar(case / t / "T", n)
        h = read_area_scalar(case / t / "h", n)
        pts = read_points(case / t / "polyMesh" / "points")
        A = np.array([polygon_area(pts[faces[f]]) for f in labels])
        ratio = np.array([tait_v(pRef, Tf, c) for Tf in T]) \
            / tait_v(pRef, T0, c)
        errs.append(np.max(np.abs(h / (H0 * ratio) - 1)))
        mass = np.sum(h * A / np.array([tait_v(pRef, Tf, c) for Tf in T]))
        massErrs.append(abs(mass / mass0 - 1))
        Ts.append(T.mean())
    print("T", Ts, "thickness errors", errs, "mass errors", massErrs)
    # the sheet has really changed temperature, across the transition
    # when cooled (Tt = b5 + b6 p)
    if Tair < T0:
        assert Ts[-1] < c["b5"] + c["b6"] * pRef < Ts[0]
    else:
        assert Ts[-1] > T0 + 20
    # h = J h0 exactly (the sheet does not move): 1e-6 (issue brief) is
    # far above the 12-digit output
    assert max(errs) < 1e-6
    # mass rho h A = rho0 h0 A0: rounding of the written fields only
    assert max(massErrs) < 1e-9


def test_thickness_incompressible_switch(tmp_path, foam_env):
    """thickness incompressible on the molten sheet: h stays h0 on the
    flat sheet whatever the temperature (the switch is honoured)."""
    T0 = 520.0
    visc = dict(CROSS_WLF, D1=1e3)
    card = (card_block("equationOfState") + "\n"
            "viscosity { model CrossWLF; CrossWLFCoeffs { %s } }\n"
            "thermal { Cp constant 1200; kappa constant 0.4; "
            "kappaThickness constant 0.35; emissivity 0.9; }\n"
            % " ".join("%s %g;" % kv for kv in visc.items()))
    case = square_case(
        tmp_path, "incomp",
        "clampedPatches (edges);\nsheetModel viscous;\n"
        "thickness incompressible;\nmaxDeltaT 1e-3;\n"
        "heat { nLayers 1; hConvection 1000; Tair 620; radiation false; }\n",
        end=0.5, write=0.5,
        fields={"T": "dimensions [0 0 0 1 0 0 0];\n"
                     "internalField uniform %g;\n"
                     "boundaryField { edges { type zeroGradient; } }\n"
                     % T0})
    mp = case / "constant" / "membraneProperties"
    set_T(mp, T0)
    mat = case / "constant" / "materialProperties"
    text = mat.read_text()
    mat.write_text(text.split("equationOfState")[0] + card
                   + text[text.index("hyperelastic"):])
    log = mesh_and_run(foam_env, case)
    assert "thickness incompressible\n" in log
    T = read_area_scalar(case / "0.5" / "T", 36)
    h = read_area_scalar(case / "0.5" / "h", 36)
    assert T.mean() > T0 + 5
    assert np.allclose(h, H0, rtol=1e-12)


# ---------------------------------------------------------------------------
# Molten-state strain
# ---------------------------------------------------------------------------

def test_molten_strain_equibiaxial(tmp_path, foam_env):
    """Every node of the square clamped (point zone of all the points) and
    moved by clampedStretch: the deformation is exactly homogeneous, and
    Emolten = diag((l^2 - 1)/2, (l^2 - 1)/2, (l^-4 - 1)/2)."""
    lam = 1.4
    case = square_case(
        tmp_path, "Emolten",
        "clampedPatches (edges sheet);\n"
        "clampedStretch table ((0 1) (0.05 %g) (0.1 %g));\n" % (lam, lam),
        end=0.1, write=0.1)
    log = mesh_and_run(foam_env, case)
    assert "Selecting hyperelastic model MooneyRivlin" in log
    E = read_internal(case / "0.1" / "Emolten", 36)
    err = np.max(np.abs(E - equibiaxial_E(lam)))
    print("Emolten", E.mean(axis=0), equibiaxial_E(lam), "error", err)
    # homogeneous stretch of a flat sheet: rounding only (12 digits)
    assert err < 1e-9
    # the sheet file carries it too
    assert "Emolten" in sheetio.sheet_path(case, "0.1").read_text()


def test_molten_strain_frozen_at_onset(tmp_path, foam_env):
    """Blend sheet stretched equibiaxially at the rate 1/s (l = exp(t))
    while crystallising isothermally, X = 1 - exp(-(K t)^n): Emolten is
    the strain at the onset t_on, X(t_on) = solidOnsetX = 0.01."""
    Kmax, n = 5.0, 2.0
    case, rate, lam = crystallising_blend_case(tmp_path, "frozen", Kmax, n)
    # all the nodes follow the edge: homogeneous, as in the test above
    mem = case / "constant" / "membraneProperties"
    assert list(get_entry(mem, "clampedPatches")) == ["edges"]
    set_entry(mem, "clampedPatches", "(edges sheet)")
    log = mesh_and_run(foam_env, case)
    assert "model blend" in log
    tOn = (-np.log(1 - 0.01))**(1 / n) / Kmax
    E = read_internal(case / "0.2" / "Emolten", 36)
    Eref = equibiaxial_E(np.exp(tOn))
    err = np.max(np.abs(E - Eref)) / Eref[0]
    print("t_on", tOn, "Emolten", E.mean(axis=0), Eref, "rel error", err)
    # the freeze happens at the first step past t_on (steps of a few
    # microseconds against dE/dt = l^2 = 1/s and E = 0.02: 1e-4 of E);
    # the edge table is piecewise linear in 2 ms segments (error
    # (2e-3)^2/8 = 5e-7): 2e-3 (measured 1.4e-4)
    assert err < 2e-3
    # and not the final strain
    assert E[:, 0].mean() < 0.5 * 0.5 * (lam**2 - 1)


# ---------------------------------------------------------------------------
# Solid part of the blend from the solidState family
# ---------------------------------------------------------------------------

SVK = dict(E=1e7, nu=0.35)


def test_blend_solid_state_plane_stress(tmp_path, foam_env):
    """Blend with solidLaw solidState (St. Venant-Kirchhoff): the sheet
    is stretched equibiaxially to l0, crystallises there (Kmax = 500/s:
    X > 0.01 after 0.2 ms, X = 1 to rounding after 20 ms), then is
    stretched further to l and held.  The in-plane Cauchy stress is the
    plane-stress St. Venant-Kirchhoff stress of E - E(l0) (Doerr et al. eq. 9):
    e = (l^2 - l0^2)/2, S = E e/(1 - nu), sigma = l^2 S/J with J = 1
    (rhoConst card)."""
    l0, lam, Kmax, n = 1.2, 1.5, 500.0, 2.0
    card = ("viscosity { model CrossWLF; CrossWLFCoeffs { %s } }\n"
            "thermal { Cp constant 1200; kappa constant 0.4; "
            "kappaThickness constant 0.35; emissivity 0.9; }\n"
            "crystallisation { model Nakamura; NakamuraCoeffs { n %g; "
            "dH 0; Kmax %g; Tmax 533.15; D 30; } }\n"
            "solidState { model StVenantKirchhoff; "
            "StVenantKirchhoffCoeffs { E %g; nu %g; } }\n"
            % (" ".join("%s %g;" % kv for kv in CROSS_WLF.items()),
               n, Kmax, SVK["E"], SVK["nu"]))
    case = square_case(
        tmp_path, "svk",
        "clampedPatches (edges sheet);\n"
        "sheetModel blend;\nsolidLaw solidState;\n"
        "clampedStretch table ((0 %g) (0.02 %g) (0.05 %g) (0.06 %g));\n"
        "heat { nLayers 1; hConvection 0; radiation false; "
        "crystallisation true; }\n" % (l0, l0, lam, lam),
        end=0.06, write=0.06, card=card, rho=1800,
        fields={"T": "dimensions [0 0 0 1 0 0 0];\n"
                     "internalField uniform 533.15;\n"
                     "boundaryField { edges { type zeroGradient; } }\n"})
    mp = case / "constant" / "membraneProperties"
    set_T(mp, 533.15)
    log = mesh_and_run(foam_env, case)
    assert "Selecting solidState model StVenantKirchhoff" in log
    assert "solidLaw solidState" in log
    assert "Selecting hyperelastic model" not in log
    t = "0.06"
    X = read_area_scalar(case / t / "X", 36)
    s1 = read_area_scalar(case / t / "sigma1", 36)
    s2 = read_area_scalar(case / t / "sigma2", 36)
    E = read_internal(case / t / "Emolten", 36)
    e = 0.5 * (lam**2 - l0**2)
    sigma = lam**2 * SVK["E"] * e / (1 - SVK["nu"])
    err = max(np.max(np.abs(s1 / sigma - 1)), np.max(np.abs(s2 / sigma - 1)))
    print("X", X.min(), "sigma", s1.mean(), s2.mean(), sigma, "rel", err)
    assert np.all(X == 1.0)
    # the held, homogeneous state: no rate, X = 1 (no melt stress);
    # rounding of the plane-stress condensation only: 1e-6 (brief)
    assert err < 1e-6
    # the reference of the solid state is the stretch l0
    assert np.max(np.abs(E - equibiaxial_E(l0))) < 1e-9


def test_bad_solid_law(tmp_path, foam_env):
    """solidLaw solidState without the blend, and an unknown thickness
    model, stop with a message naming the entry."""
    case = square_case(tmp_path, "badSolid",
                       "clampedPatches (edges);\nsolidLaw solidState;\n")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "solidLaw solidState is the solid part of sheetModel blend" in log
    assert "membraneProperties" in log
    case = square_case(tmp_path, "badThickness",
                       "clampedPatches (edges);\nthickness Tait;\n")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "Tait" in log and "thickness" in log
    assert "incompressible" in log and "equationOfState" in log


def test_restart_blend_eos_exact(tmp_path, foam_env):
    """Restart is exact with the new state (volume ratio from T, frozen
    molten configuration): a cooling blend sheet (Tait card, solidLaw
    solidState) run straight to 0.06 s and stopped at 0.03 s, then
    restarted, gives the same fields at 0.06 s to the written digits."""
    from conftest import run_app
    card = (card_block("equationOfState") + "\n"
            "viscosity { model CrossWLF; CrossWLFCoeffs { %s } }\n"
            "thermal { Cp constant 1200; kappa constant 0.4; "
            "kappaThickness constant 0.35; emissivity 0.9; }\n"
            "crystallisation { model Nakamura; NakamuraCoeffs { n 2; "
            "dH 2e4; Kmax 20; Tmax 533.15; D 30; } }\n"
            "solidState { model StVenantKirchhoff; "
            "StVenantKirchhoffCoeffs { E %g; nu %g; } }\n"
            % (" ".join("%s %g;" % kv for kv in CROSS_WLF.items()),
               SVK["E"], SVK["nu"]))

    def make(name):
        case = square_case(
            tmp_path, name,
            "clampedPatches (edges);\n"
            "sheetModel blend;\nsolidLaw solidState;\n"
            "clampedStretch table ((0 1) (0.02 1.2) (0.06 1.4));\n"
            "damping 100;\n"
            "heat { nLayers 3; hConvection 2000; Tair 400; "
            "radiation false; crystallisation true; }\n",
            end=0.06, write=0.03, card="", rho=1800,
            fields={"T": "dimensions [0 0 0 1 0 0 0];\n"
                         "internalField uniform 533.15;\n"
                         "boundaryField { edges { type zeroGradient; } }\n"})
        mp = case / "constant" / "membraneProperties"
        set_T(mp, 533.15)
        mat = case / "constant" / "materialProperties"
        mat.write_text(mat.read_text().split("equationOfState")[0] + card)
        return case

    full = make("full")
    log = mesh_and_run(foam_env, full)
    assert "thickness equationOfState (default)" in log
    part = make("part")
    cd = part / "system" / "controlDict"
    assert get_entry(cd, "endTime") == 0.06
    set_entry(cd, "endTime", 0.03)
    mesh_and_run(foam_env, part)
    set_entry(cd, "endTime", 0.06)
    set_entry(cd, "startFrom", "latestTime")
    proc = run_app(foam_env, ["membraneFormingFoam"], part)
    assert "Restart at time 0.03" in proc.stdout
    n = 36
    X = read_area_scalar(full / "0.06" / "X", n)
    assert 0.05 < X.min() and X.max() < 0.99   # both parts of the blend
    diffs = {}
    for f in ["h", "T", "X", "sigma1", "sigma2"]:
        a = read_area_scalar(full / "0.06" / f, n)
        b = read_area_scalar(part / "0.06" / f, n)
        diffs[f] = np.max(np.abs(a - b)) / np.max(np.abs(a))
    a = read_internal(full / "0.06" / "Emolten", n)
    b = read_internal(part / "0.06" / "Emolten", n)
    diffs["Emolten"] = np.max(np.abs(a - b)) / np.max(np.abs(a))
    h = read_area_scalar(full / "0.06" / "h", n)
    print("restart differences", diffs, "h/h0", h.min() / H0, h.max() / H0)
    # the state is written with 17 digits, the fields with 12: 1e-10
    assert max(diffs.values()) < 1e-10
