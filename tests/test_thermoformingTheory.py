"""Checks of python/formflow/thermoformingTheory.py, the closed-form
thickness estimates of the acrylic thermoforming tutorials (issue 6).

Every check compares the module with an independent computation
(numerical quadrature, an ODE integrated numerically, a limit or the
small-strain elastic result) with the tolerance's origin beside it.
"""

import math
import pathlib
import sys

import numpy as np
import pytest
from scipy.integrate import quad, solve_ivp
from scipy.optimize import minimize_scalar


from formflow import thermoformingTheory as tt  # noqa: E402

# Volume conservation is checked to 1e-6 relative (the figure);
# the quadratures run at epsrel 1e-12, so a failure is a wrong formula.
VOLUME_TOL = 1e-6

# Cup geometries: the tutorial's (a = 30 mm, Hd = 40 mm), the limit
# Hd = a (no side-wall stage) and a deep cup.
CUPS = [(0.03, 0.04), (0.03, 0.03), (1.0, 3.0)]


# ---------------------------------------------------------------------------
# Free bubble

def test_free_bubble_limits():
    # eta -> 0: a flat sheet keeps h0 (exact; float round-off only)
    eta = np.array([0.0, 1e-8])
    assert np.allclose(tt.uniformThinning(eta), 1.0, rtol=0, atol=1e-15)
    for r0 in (0.0, 0.5, 1.0):
        assert np.allclose(tt.normalGrowth(eta, r0), 1.0, rtol=0,
                           atol=1e-15)
    # Hemisphere: uniform thinning halves the sheet, normal growth
    # quarters the pole; the clamp (r0 = 1) keeps h0 in normal growth.
    assert tt.uniformThinning(1.0) == pytest.approx(0.5, abs=1e-15)
    assert tt.normalGrowthPole(1.0) == pytest.approx(0.25, abs=1e-15)
    assert tt.normalGrowth(0.7, 1.0) == pytest.approx(1.0, abs=1e-15)
    # Normal growth is thinner at the pole than uniform thinning
    e = np.linspace(0.05, 1.0, 20)
    assert np.all(tt.normalGrowthPole(e) < tt.uniformThinning(e))


@pytest.mark.parametrize("eta", [0.2, 0.6, 1.0])
def test_free_bubble_volumes(eta):
    a, h0 = 0.05, 1.0
    H = eta*a
    R = tt.capRadius(H, a)
    theta = 2*math.atan(H/a)       # half-angle of the cap: tan(theta/2) = H/a
    assert R*math.sin(theta) == pytest.approx(a, rel=1e-14)
    # Cap area by quadrature of the sphere, independent of capArea
    area = quad(lambda t: 2*math.pi*R**2*math.sin(t), 0, theta,
                epsrel=1e-13)[0]
    assert area == pytest.approx(tt.capArea(H, a), rel=1e-12)
    # Uniform thinning keeps the volume (quadrature 1e-13 -> 1e-6 band)
    V = area*tt.uniformThinning(eta)*h0
    assert V == pytest.approx(math.pi*a**2*h0, rel=VOLUME_TOL)

    # Normal growth is the stereographic (conformal, hence equibiaxial)
    # map of the disc onto the cap: the ring r0 (over a) goes to the
    # polar angle t with r0 = tan(t/2)/tan(theta/2), tan(theta/2) = eta.
    # Integrating its thickness over the cap must give pi a^2 h0.
    def h_of_t(t):
        r0 = math.tan(t/2)/math.tan(theta/2)
        return tt.normalGrowth(eta, r0)*h0
    Vn = quad(lambda t: 2*math.pi*R**2*math.sin(t)*h_of_t(t), 0, theta,
              epsrel=1e-13)[0]
    assert Vn == pytest.approx(math.pi*a**2*h0, rel=VOLUME_TOL)


def test_cap_pressure_small_strain_and_inverse():
    a, h0, C10, C01 = 0.05, 2.76e-3, -2.849e4, 4.065e5
    # Small deflection: equibiaxial stress ~ 2 * 3 eta^2 (C10 + C01) with
    # stretch^2 = 1 + eta^2, R ~ a/(2 eta): P ~ 24 (C10 + C01) h0 eta^3/a.
    # The leading-order error is O(eta^2) = 1e-6 at eta = 1e-3.
    eta = 1e-3
    P0 = 24*(C10 + C01)*h0*eta**3/a
    assert tt.capPressure(eta, a, h0, C10, C01) == pytest.approx(
        P0, rel=1e-5)
    # The inverse returns the eta it was given (brentq xtol 1e-14)
    for e in (0.2, 0.375, 0.8):
        P = tt.capPressure(e, a, h0, C10, C01)
        assert tt.capEtaAtPressure(P, a, h0, C10, C01) == pytest.approx(
            e, rel=1e-10)
    with pytest.raises(ValueError):
        tt.capEtaAtPressure(1e9, a, h0, C10, C01)


# ---------------------------------------------------------------------------
# Cup

@pytest.mark.parametrize("a,Hd", CUPS)
def test_cup_volume_every_stage(a, Hd):
    cup = tt.WilliamsCup(a, Hd)
    for eta in np.linspace(0, 1, 6):
        assert cup.volumeFreeBubble(eta) == pytest.approx(1, rel=VOLUME_TOL)
    for z in np.linspace(0, Hd - a, 6):
        assert cup.volumeWall(z) == pytest.approx(1, rel=VOLUME_TOL)
    for u in (1.0, 0.8, 0.5, 0.2, 0.05, 1e-4):
        assert cup.volumeCorner(u) == pytest.approx(1, rel=VOLUME_TOL)


@pytest.mark.parametrize("a,Hd", CUPS)
def test_cup_final_profile_volume(a, Hd):
    # Volume of the final part from t/t0(S) alone, independent of the
    # stage bookkeeping: wall 2 pi a t dS, base 2 pi rho t dS with
    # rho = Hd + a - S.  The corner singularity (t ~ u^0.27) is
    # integrable; quad at epsrel 1e-12 meets the 1e-6 band.
    cup = tt.WilliamsCup(a, Hd)
    opts = dict(epsabs=0, epsrel=1e-12, limit=200)
    wall = quad(lambda S: 2*math.pi*a*cup.thickness(S), 0, Hd,
                points=[Hd - a] if Hd > a else None, **opts)[0]
    base = quad(lambda S: 2*math.pi*(Hd + a - S)*cup.thickness(S),
                Hd, Hd + a, **opts)[0]
    assert (wall + base)/(math.pi*a**2) == pytest.approx(1, rel=VOLUME_TOL)


@pytest.mark.parametrize("a,Hd", CUPS)
def test_cup_continuity(a, Hd):
    cup = tt.WilliamsCup(a, Hd)
    # Stage 1 -> 2: hemisphere h0/2 (exact)
    assert cup.freeBubble(1.0) == pytest.approx(cup.wall(0.0), abs=1e-15)
    # Stage 2 -> 3: corner stage starts from h2 (exact, g(1) = 1)
    assert cup.corner(1.0) == pytest.approx(cup.h2, rel=1e-14)
    # t/t0(S) is continuous: jumps across the stage boundaries vanish
    # with the step (|dt/dS| <= 1/(2a) on the wall; near the corner
    # t ~ u^0.27, so the jump at the corner is ~ (eps/a)^0.27).
    eps = 1e-9*a
    if Hd > a:
        S = Hd - a
        jump = abs(cup.thickness(S + eps) - cup.thickness(S - eps))
        assert jump < 1e-8
    assert cup.thickness(Hd) == 0.0
    assert cup.thickness(Hd - eps) < 0.02 and cup.thickness(Hd + eps) < 0.02
    # Symmetric about the corner (the fillet lays wall and base at once)
    s = np.linspace(0, a, 11)
    assert np.allclose(cup.thickness(Hd - s), cup.thickness(Hd + s),
                       rtol=1e-14, atol=0)
    # Monotone decrease rim -> corner
    S = np.linspace(0, Hd, 200)
    assert np.all(np.diff(cup.thickness(S)) < 0)


@pytest.mark.parametrize("a,Hd", CUPS)
def test_cup_corner_stage_against_ode(a, Hd):
    # Independent numerical integration of the volume balance of the
    # corner stage: the free volume V = A h obeys dV/dr = 2 pi (2a - r) h
    # (sheet laid on the wall 2 pi a |dr| and on the base 2 pi (a - r)
    # |dr|).  The fillet area is computed here by quadrature of the
    # surface of revolution of the quarter circle, not by filletArea.
    def area(r):
        return quad(lambda p: 2*math.pi*(a - r + r*math.sin(p))*r,
                    0, math.pi/2, epsrel=1e-13)[0]

    cup = tt.WilliamsCup(a, Hd)

    def rhs(r, y):
        return [2*math.pi*(2*a - r)*y[0]/area(r)]

    rEnd = 1e-3*a
    rs = np.linspace(a, rEnd, 40)
    sol = solve_ivp(rhs, (a, rEnd), [2*math.pi*a**2*cup.h2],
                    t_eval=rs, rtol=1e-11, atol=1e-16, method="DOP853")
    assert sol.success
    h_ode = sol.y[0]/np.array([area(r) for r in rs])
    # rtol 1e-11 of the integrator -> agreement to 1e-8 relative
    assert np.allclose(h_ode, cup.corner(rs/a), rtol=1e-8, atol=0)


def test_cup_tutorial_numbers():
    # The acrylicCup tutorial's mould (a = 30 mm, Hd = 40 mm): the side
    # wall ends at S = 10 mm with h2/h0 = exp(-1/3)/2 (closed form).
    cup = tt.WilliamsCup(0.03, 0.04)
    assert cup.h2 == pytest.approx(0.5*math.exp(-1/3), rel=1e-14)
    assert cup.arcLength == pytest.approx(0.07, rel=1e-14)
    with pytest.raises(ValueError):
        tt.WilliamsCup(0.03, 0.02)          # Hd < a
    with pytest.raises(ValueError):
        cup.thickness(0.08)                 # beyond the centre


# ---------------------------------------------------------------------------
# Cone

@pytest.mark.parametrize("alphaDeg", [15, 45, 70])
def test_conical_mould_volume(alphaDeg):
    # The conical formula conserves the volume of the disc of radius
    # a = H/tan(alpha): int 2 pi rho h dS over the slant, rho = a - S cos
    # alpha.  Quadrature at epsrel 1e-12 -> 1e-6 band.
    alpha = math.radians(alphaDeg)
    H = 0.04
    a = H/math.tan(alpha)
    V = quad(lambda S: 2*math.pi*(a - S*math.cos(alpha))
             * tt.conicalMould(S, H, alpha), 0, H/math.sin(alpha),
             epsabs=0, epsrel=1e-12, limit=200)[0]
    assert V/(math.pi*a**2) == pytest.approx(1, rel=VOLUME_TOL)
    # At the rim the free bubble has reached the cone: (1 + cos a)/2
    assert tt.conicalMould(0.0, H, alpha) == pytest.approx(
        0.5*(1 + math.cos(alpha)), rel=1e-14)


def test_conical_mould_flat_limit():
    # alpha -> 0: a flat mould, no stretching (sec - 1 = O(alpha^2))
    assert tt.conicalMould(0.01, 0.04, 1e-6) == pytest.approx(1, abs=1e-11)


# ---------------------------------------------------------------------------
# Balloon

def test_balloon_neo_hookean_peak():
    # Numerical maximum of the neo-Hookean pressure (xatol 1e-10)
    res = minimize_scalar(lambda l: -tt.balloonPressure(l, 1, 1, 1, 0),
                          bounds=(1.01, 3), method="bounded",
                          options=dict(xatol=1e-10))
    assert res.x == pytest.approx(tt.neoHookeanPeakStretch(), abs=1e-7)
    assert tt.neoHookeanPeakStretch() == pytest.approx(7**(1/6), rel=1e-15)


def test_balloon_small_strain():
    # Linear elastic thin sphere, E = 6 (C10 + C01), nu = 1/2:
    # P = 2 E h0 eps/(R0 (1 - nu)) = 24 (C10 + C01) h0 eps/R0; the
    # relative error of the linearisation is O(eps) = 1e-6.
    C10, C01, h0, R0, eps = 1e5, 2e4, 2e-3, 0.1, 1e-6
    P = tt.balloonPressure(1 + eps, R0, h0, C10, C01)
    assert P == pytest.approx(24*(C10 + C01)*h0*eps/R0, rel=1e-5)
    assert tt.balloonPressure(1.0, R0, h0, C10, C01) == 0


def test_ogden_mooney_rivlin_equivalence():
    # Dong et al.'s convention: Ogden alpha (2, -2), mu = (2 C10, -2 C01).
    # Equibiaxial stresses of REFERENCE.md agree to round-off.
    mu = (-1.14e4, -4.9e5)
    C10, C01 = tt.MooneyRivlinFromOgden(mu, (2, -2))
    assert (C10, C01) == (pytest.approx(-5.7e3), pytest.approx(2.45e5))
    l = np.linspace(1.0, 3.0, 21)
    ogden = mu[0]*(l**2 - l**-4) + mu[1]*(l**-2 - l**4)
    mr = 2*(l**2 - l**-4)*(C10 + C01*l**2)
    assert np.allclose(ogden, mr, rtol=1e-12, atol=1e-6)
