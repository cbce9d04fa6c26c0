"""The explicit scheme's membrane verifications under integration implicit
(and quasiStatic where the problem is static), issue 14 deliverable 3:
the explicit tests' cases (their helpers imported, the integration
appended to membraneProperties) and their bands, unchanged.

- the plane-strain strip inflated under a slow ramp
  (test_membrane_hatFeatures.test_plane_strain_strip_inflation): crown
  height against thermoformingTheory.stripPressure within 0.1 %,
  lambda2 = 1 to 1e-10, the nodes keep their y to 1e-14;
- the equibiaxial square patch for each hyperelastic law, neoHookean,
  MooneyRivlin, Ogden (test_membrane_inflation.test_equibiaxial_square):
  sigma1 = sigma2 = the closed form and h = h0/lambda^2 within 0.1 %, the
  edge work = U + K + D within 2 %;
- the viscous Cross-WLF melt in equibiaxial extension at rate 1/s
  (test_viscous_equibiaxial): sigma = 6 eta e within 0.5 % (111 steps,
  2.4 s);
- the GMT blend crystallising during that extension
  (test_blend_equibiaxial): X against Nakamura within 1e-6, sigma1 =
  X sigma_solid + (1 - X) sigma_melt within 0.5 % (408 steps of at most
  0.5 ms, 3.6 s);
- the through-thickness heat (sheetHeat, 60 layers) of a sheet on a
  cold tool (test_contact_cooling_semi_infinite): the contact side
  against the semi-infinite solid with contact conductance within 2 %
  of Ti - Ttool, the free side still at Ti (1 %).  The heat takes one
  step per mechanical step (sheetHeat::advance accumulates the steps to
  its deltaT), so the mechanical step bounds the heat's.
"""

import numpy as np
import pytest
from scipy.optimize import brentq

from test_implicitMembrane import newton_steps
from test_membrane_hatFeatures import (B, C01, C10, H0 as STRIP_H0, N,
                                       sheet_points, strip_case)
from test_membrane_inflation import (CROSS_WLF, H0, LAWS, cross_wlf,
                                     crystallising_blend_case, last_time,
                                     mesh_and_run, plate_stl,
                                     read_area_scalar, read_monitor,
                                     square_case, viscous_stretch_case)

from formflow import thermoformingTheory as tt  # noqa: E402


def all_converged(log, scheme=None):
    steps = [s for s in newton_steps(log) if scheme is None
             or s[0] == scheme]
    assert steps, "no %s step in the log" % (scheme or "implicit")
    assert all(s[4] for s in steps), "a step did not converge"
    return steps


# ---------------------------------------------------------------------------
# Plane strain
# ---------------------------------------------------------------------------

STRIP_SCHEMES = {
    "implicit": "integration implicit;\n"
                "implicitCoeffs { deltaT 0.005; maxDeltaT 0.01; }\n",
    # the flat strip has no stiffness across its plane at p > 0: the
    # dynamic scheme carries it off the plane first (as the disc of
    # test_implicitMembrane.test_quasi_static_inflation_after_switch)
    "quasiStatic": "integration ((0 implicit) (0.1 quasiStatic));\n"
                   "implicitCoeffs { deltaT 0.005; maxDeltaT 0.01; }\n"
                   "quasiStaticCoeffs { deltaT 0.01; maxDeltaT 0.05; }\n",
}


@pytest.mark.parametrize("scheme", sorted(STRIP_SCHEMES))
def test_plane_strain_strip_inflation_implicit(tmp_path, foam_env, scheme):
    """The strip of test_plane_strain_strip_inflation (pressure ramp to
    0.4 s, hold to 0.6 s, damping 150) with the explicit test's bands:
    the crown height within 0.1 % of the closed form (the inscribed
    polygon's 1.2e-4 and the residual dynamics), at rest (E_kin < 1e-3
    E_int), lambda2 = 1 to 1e-10, y kept to 1e-14."""
    P = tt.stripPressure(0.025, B, STRIP_H0, C10, C01)
    case = strip_case(
        tmp_path, "planeStrain",
        "clampedPatches (ends);\n"
        "planeStrainDirection (0 1 0);\n"
        "pressure table ((0 0) (0.4 %.9g) (0.6 %.9g));\n"
        "damping 150;\n" % (P, P) + STRIP_SCHEMES[scheme],
        end=0.6, write=0.6, monitor=1)
    log = mesh_and_run(foam_env, case)
    assert "planeStrainDirection (0 1 0)" in log
    steps = all_converged(log, scheme)
    mon = read_monitor(case)
    H = mon["maxDisplacement"][-1]
    Href = brentq(lambda h: tt.stripPressure(h, B, STRIP_H0, C10, C01) - P,
                  1e-4, 1.9 * B, xtol=1e-14)
    print(scheme, "crown height", H, "closed form", Href, "rel",
          H / Href - 1, len(steps), "steps")
    assert H == pytest.approx(Href, rel=1e-3)
    assert mon["kineticEnergy"][-1] < 1e-3 * mon["internalEnergy"][-1]
    l1 = read_area_scalar(case / "0.6" / "lambda1", N)
    l2 = read_area_scalar(case / "0.6" / "lambda2", N)
    assert np.max(np.abs(l2 - 1)) < 1e-10
    assert l1.min() > 1.05
    pts, ref = sheet_points(case, "0.6")
    assert np.max(np.abs(pts[:, 1] - ref[:, 1])) < 1e-14


# ---------------------------------------------------------------------------
# Equibiaxial patch, each law
# ---------------------------------------------------------------------------

# quasiStatic is not run on the patch: loaded only by its prescribed edge,
# the free nodes carry no external force and, in equilibrium, no net
# internal force, so the force scale of the convergence test (over the
# free nodes) falls with the residual and Newton stops at round-off
# (measured: |R| 5e-14 against a tolerance of 6e-22 after an implicit
# start to 0.02 s); see the report of issue 14
SQUARE_SCHEMES = {
    "implicit": "integration implicit;\n"
                "implicitCoeffs { deltaT 0.005; maxDeltaT 0.01; }\n",
}


@pytest.mark.parametrize("scheme", sorted(SQUARE_SCHEMES))
@pytest.mark.parametrize("law", sorted(LAWS))
def test_equibiaxial_square_implicit(tmp_path, foam_env, law, scheme):
    """test_equibiaxial_square (edge stretched to 1.5 over 0.1 s, held to
    0.3 s, damping 200) with its bands: sigma1, sigma2 and h = h0/l^2
    within 0.1 % of the closed form, the edge work = U + K + D within
    2 %."""
    lam = 1.5
    case = square_case(
        tmp_path, law,
        "clampedPatches (edges);\n"
        "clampedStretch table ((0 1) (0.1 %g) (0.3 %g));\n"
        "damping 200;\n" % (lam, lam) + SQUARE_SCHEMES[scheme], law=law)
    log = mesh_and_run(foam_env, case)
    assert "Selecting hyperelastic model %s" % law in log
    steps = all_converged(log, scheme)
    t = last_time(case)
    assert float(t) == pytest.approx(0.3)
    n = 36
    s1 = read_area_scalar(case / t / "sigma1", n)
    s2 = read_area_scalar(case / t / "sigma2", n)
    h = read_area_scalar(case / t / "h", n)
    sigma = LAWS[law][1](lam)
    mon = read_monitor(case)
    W = (mon["internalEnergy"] + mon["kineticEnergy"]
         + mon["dissipatedEnergy"])
    print(scheme, law, "sigma", s1.min() / sigma - 1, s2.max() / sigma - 1,
          "h", h.max() / (H0 / lam**2) - 1, "energy",
          mon["externalWork"][-1] / W[-1] - 1, len(steps), "steps")
    assert np.allclose(s1, sigma, rtol=1e-3)
    assert np.allclose(s2, sigma, rtol=1e-3)
    assert np.allclose(h, H0 / lam**2, rtol=1e-3)
    assert mon["externalWork"][-1] == pytest.approx(W[-1], rel=0.02)


def test_clamp_only_quasi_static_square(tmp_path, foam_env):
    """A loading by the clamps alone (no pressure, gravity or inertia): the
    neoHookean square's edges stretched to 1.3 over 0.1 s, quasiStatic.
    The free nodes carry no force at equilibrium, so a convergence force
    scale of the free nodes only falls with |R| itself and Newton never
    converges (the step is cut to minDeltaT); over all nodes it includes
    the clamps' reactions.  Bands: every step converged, sigma1 = sigma2
    = the closed form 2 C10 (l^2 - l^-4) and h = h0/l^2 within 0.1 % at
    0.1 and 0.2 s (test_equibiaxial_square's)."""
    lam = 1.3
    law = "neoHookean"
    case = square_case(
        tmp_path, law,
        "clampedPatches (edges);\n"
        "clampedStretch table ((0 1) (0.1 %g) (0.2 %g));\n"
        "integration quasiStatic;\n"
        "quasiStaticCoeffs { deltaT 0.01; maxDeltaT 0.02; minDeltaT 1e-5; }\n"
        % (lam, lam), law=law, end=0.2)
    log = mesh_and_run(foam_env, case)
    steps = all_converged(log, "quasiStatic")
    assert float(last_time(case)) == pytest.approx(0.2)
    n = 36
    sigma = LAWS[law][1](lam)
    for t in ("0.1", "0.2"):
        s1 = read_area_scalar(case / t / "sigma1", n)
        s2 = read_area_scalar(case / t / "sigma2", n)
        h = read_area_scalar(case / t / "h", n)
        print(t, "sigma", s1.min() / sigma - 1, s2.max() / sigma - 1,
              "h", h.max() / (H0 / lam**2) - 1, len(steps), "steps")
        assert np.allclose(s1, sigma, rtol=1e-3)
        assert np.allclose(s2, sigma, rtol=1e-3)
        assert np.allclose(h, H0 / lam**2, rtol=1e-3)


VISCOUS_SCHEMES = {
    # the edge table has segments of 2 ms: the steps follow them
    "implicit": "integration implicit;\n"
                "implicitCoeffs { deltaT 1e-5; maxDeltaT 0.002; }\n",
}


@pytest.mark.parametrize("scheme", sorted(VISCOUS_SCHEMES))
def test_viscous_equibiaxial_implicit(tmp_path, foam_env, scheme):
    """test_viscous_equibiaxial: the Cross-WLF melt at the rate 1/s,
    sigma = 6 eta(sqrt(12) e) e within 0.5 %, h = h0/l^2 within 0.1 %
    (the explicit test's bands)."""
    case, rate, lam = viscous_stretch_case(tmp_path, "viscous", "viscous",
                                           VISCOUS_SCHEMES[scheme])
    log = mesh_and_run(foam_env, case)
    assert "Selecting viscosity model CrossWLF" in log
    steps = all_converged(log, scheme)
    s1 = read_area_scalar(case / "0.2" / "sigma1", 36)
    s2 = read_area_scalar(case / "0.2" / "sigma2", 36)
    h = read_area_scalar(case / "0.2" / "h", 36)
    sigma = 6 * cross_wlf(533.15, np.sqrt(12) * rate) * rate
    print(scheme, "viscous sigma", s1.mean() / sigma - 1,
          s2.mean() / sigma - 1, "h", h.min() / (H0 / lam**2) - 1,
          h.max() / (H0 / lam**2) - 1, len(steps), "steps")
    assert np.allclose(s1, sigma, rtol=5e-3)
    assert np.allclose(s2, sigma, rtol=5e-3)
    assert np.allclose(h, H0 / lam**2, rtol=1e-3)


# The heat and crystallisation follow the converged mechanical step
# (operator splitting): the stress of a step has the X of the step before,
# a lag of dX/dt dt (sigma_solid - sigma_melt), 0.58 % of sigma1 at
# dt = 2 ms (measured -0.576 %, over the 0.5 % band), 0.15 % at 0.5 ms
BLEND_SCHEMES = {
    "implicit": "integration implicit;\n"
                "implicitCoeffs { deltaT 1e-5; maxDeltaT 5e-4; }\n",
}


@pytest.mark.parametrize("scheme", sorted(BLEND_SCHEMES))
def test_blend_equibiaxial_implicit(tmp_path, foam_env, scheme):
    """test_blend_equibiaxial: the GMT blend crystallising isothermally
    during the extension; X against Nakamura within 1e-6 (the heat and
    crystallisation advance with the mechanical step), sigma1 within
    0.5 % of the blend X sigma_solid + (1 - X) sigma_melt."""
    Kmax, n = 5.0, 2.0
    case, rate, lam = crystallising_blend_case(tmp_path, "blend", Kmax, n)
    with open(case / "constant" / "membraneProperties", "a") as f:
        f.write("\n" + BLEND_SCHEMES[scheme])
    log = mesh_and_run(foam_env, case)
    assert "model blend" in log
    steps = all_converged(log, scheme)
    X = read_area_scalar(case / "0.2" / "X", 36)
    s1 = read_area_scalar(case / "0.2" / "sigma1", 36)
    Xref = 1 - np.exp(-(Kmax * 0.2)**n)
    sMelt = 6 * cross_wlf(533.15, np.sqrt(12) * rate) * rate
    sSolid = 2 * (lam**2 - lam**-4) * (1e5 + 2e4 * lam**2)
    sBlend = X * sSolid + (1 - X) * sMelt
    print(scheme, "blend X", X.mean() / Xref - 1, "sigma",
          s1.mean() / sBlend.mean() - 1, len(steps), "steps")
    assert np.allclose(X, Xref, rtol=1e-6)
    assert 0.3 < Xref < 0.9
    assert np.allclose(s1, sBlend, rtol=5e-3)


# ---------------------------------------------------------------------------
# Through-thickness heat
# ---------------------------------------------------------------------------

# quasiStatic is not run: the flat sheet under its weight has no stiffness
# across its plane in the first static step (singular, as the flat disc)
@pytest.mark.parametrize("scheme", ["implicit"])
def test_contact_cooling_semi_infinite_implicit(tmp_path, foam_env, scheme):
    """test_contact_cooling_semi_infinite: a 4 mm sheet, 60 layers, at
    rest on a flat tool, 287 C onto 150 C; the contact side against the
    semi-infinite solid with conductance h_c within 2 % of Ti - Ttool,
    the free side at Ti within 1 %.  The heat steps are the mechanical
    steps (at most 1e-3 s, the explicit test's heat deltaT).  Unlike the
    explicit case the sheet's weight presses it on the tool: an unloaded
    sheet at rest has no force scale for the Newton convergence test (its
    residual is round-off, 6e-14 N, against a tolerance of 4e-22 N:
    measured, the step cut to minDeltaT), see the report of issue 14."""
    from scipy.special import erfcx
    Ti, Ttool, hc = 287 + 273.15, 150 + 273.15, 1000.0
    rho, Cp, k, h0 = 1800.0, 1200.0, 0.35, 0.004
    alpha = k / (rho * Cp)
    tEnd = 2.0
    assert 4 * np.sqrt(alpha * tEnd) < 0.6 * h0
    card = ("thermal { Cp constant %g; kappa constant %g; "
            "kappaThickness constant %g; emissivity 0.9; }\n"
            % (Cp, k, k))
    coeffs = "%sCoeffs { deltaT 1e-3; maxDeltaT 1e-3; }\n" % scheme
    case = square_case(
        tmp_path, "cooling",
        "clampedPatches (edges);\n"
        "gravity (0 0 -9.81);\n"
        "tools { mould { file plate.stl; contactLaw perfectStick; "
        "heatTransferCoeff %g; T %g; } }\n"
        "heat { nLayers 60; deltaT 1e-3; hConvection 0; "
        "radiation false; }\n"
        "integration %s;\n%s" % (hc, Ttool, scheme, coeffs),
        h0=h0, end=tEnd, write=0.25, card=card, rho=rho,
        tools={"plate.stl": plate_stl(h0, 1)},
        fields={"T": "dimensions [0 0 0 1 0 0 0];\n"
                     "internalField uniform %g;\n"
                     "boundaryField { edges { type zeroGradient; } }\n"
                     % Ti})
    log = mesh_and_run(foam_env, case)
    assert "Heat on the sheet: nLayers 60" in log
    assert "Selecting sheet integration %s" % scheme in log
    errs = []
    for t in ["0.25", "0.5", "1", "1.5", "2"]:
        Ts = read_area_scalar(case / t / "Tminus", 36)
        Tfree = read_area_scalar(case / t / "Tplus", 36)
        b = hc * np.sqrt(alpha * float(t)) / k
        Tref = Ti - (Ti - Ttool) * (1 - erfcx(b))
        errs.append(np.max(np.abs(Ts - Tref)) / (Ti - Ttool))
        assert np.all(np.abs(Tfree - Ti) < 0.01 * (Ti - Ttool))
    print(scheme, "contact-side temperature errors / (Ti - Ttool):", errs)
    assert max(errs) < 0.02
