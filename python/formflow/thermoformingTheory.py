"""Closed-form thickness estimates of thermoforming (Dong et al., section 4).

Geometric volume-balance results of the Williams (1970) kind for a sheet
of incompressible material, used by the acrylic thermoforming tutorials
and their tests.  Lengths in metres (any consistent unit works: every
function is homogeneous of degree zero in the lengths, or returns a
length in the unit of its arguments), pressures in Pa, thickness ratios
h/h0 dimensionless.

Contents
--------
Free bubble of a clamped disc of radius a, pole height H, eta = H/a
    uniformThinning(eta)           h/h0 = 1/(1 + eta^2)
    normalGrowth(eta, r0)          h(r0)/h0 = [(1 + eta^2 r0^2)/(1 + eta^2)]^2
                                   (r0 = initial radius / a)
    normalGrowthPole(eta)          (1 + eta^2)^-2
    capRadius(H, a), capArea(H, a) spherical-cap geometry
    capPressure(eta, a, h0, C10, C01)
                                   quasi-static pressure of a uniform
                                   spherical cap of Mooney-Rivlin sheet
    capEtaAtPressure(P, ...)       its inverse on the rising branch
Clamped strip of half-width b (long rectangular window), plane strain
    stripPressure(H, b, h0, C10, C01)
                                   quasi-static pressure of a circular-arc
                                   (cylindrical) bubble of crown height H
    arcCrownThrough(b, y, z)       crown height of the arc through (y, z)
    containerContactRatio(...)     P(waist contact)/P(ceiling contact) of
                                   the two-step container (makeMouldSTL)
Cylindrical female cup, radius a, depth Hd >= a, perfect stick
    WilliamsCup(a, Hd)             the three stages, thickness vs arc
                                   length S along the mould wall (Figs.
                                   12-13 of Dong et al.), sheet volume of each
                                   stage
Conical female mould
    conicalMould(S, H, alpha)      h(S)/h0 along the slant distance S
Thin spherical balloon, Mooney-Rivlin
    balloonPressure(l, R0, h0, C10, C01)
    neoHookeanPeakStretch()        7^(1/6)

The cup (Williams, perfect stick, equibiaxial free bubble of uniform
thickness), with h the thickness and h0 the initial one:

Stage 1, free bubble: the disc of radius a inflates as a spherical cap of
uniform thickness, h/h0 = 1/(1 + eta^2), until the hemisphere eta = 1,
h1 = h0/2.

Stage 2, side wall: a hemisphere of radius a whose equator (the contact
line) is at the depth z below the rim.  Advancing by dz lays a strip
2 pi a dz of the current thickness on the wall, where it sticks; the
free hemisphere 2 pi a^2 keeps the rest:
    d(2 pi a^2 h) = -2 pi a h dz   =>   h(z) = (h0/2) exp(-z/a),
for 0 <= z <= Hd - a, when the pole touches the base.

Stage 3, corner and base (our derivation, same assumptions): the free
sheet is a toroidal fillet, a quarter circle of radius r in the (rho, z)
plane centred at (a - r, Hd - r), tangent to the wall at depth Hd - r and
to the base at radius a - r, of uniform thickness h; r falls from a to 0.
Its area, with rho = a - r + r sin(phi), phi in [0, pi/2], is
    A(r) = 2 pi r int rho dphi = 2 pi r [(a - r) pi/2 + r],
A(a) = 2 pi a^2 (the hemisphere).  When r falls by |dr| the sheet sticks
on a wall strip 2 pi a |dr| and on a base ring 2 pi (a - r) |dr|, both of
thickness h, so
    d(A h)/dr = 2 pi (2a - r) h
    =>  d ln h/dr = [2 pi (2a - r) - A'(r)]/A(r)
                  = [(2 - pi/2) a + (pi - 3) r] / (r [(a - r) pi/2 + r]).
With u = r/a, c = pi/2 - 1 and partial fractions this integrates to
    h(u) = h2 u^p (pi/2 - c u)^(-q),
    p = 4/pi - 1,  q = [(pi - 3) + (2 - pi/2) c/(pi/2)]/c,
from h2 = (h0/2) exp(-(Hd - a)/a) at u = 1.  h -> 0 like u^0.273 in the
corner (u -> 0): perfect stick cannot fill a sharp corner.  The material
laid down at u lies on the wall at depth Hd - u a and on the base at
radius (1 - u) a, so the final profile is symmetric about the corner.

Arc length S along the mould wall from the rim (Dong et al.'s "bottom rim",
its cup is drawn upside down): the wall is 0 <= S <= Hd (depth z = S),
the base Hd <= S <= Hd + a (radius rho = Hd + a - S).  Hence
    0 <= S <= Hd - a:   h/h0 = exp(-S/a)/2
    Hd - a <= S <= Hd:  h/h0 = (h2/h0) g((Hd - S)/a)
    Hd <= S <= Hd + a:  h/h0 = (h2/h0) g((S - Hd)/a),   g(u) = h(u)/h2.
Volume: every stage keeps the sheet volume pi a^2 h0 (tested by numerical
integration in tests/test_thermoformingTheory.py).
"""

import math

import numpy as np

HALF_PI = 0.5*math.pi


# --------------------------------------------------------------------------
# Free bubble

def uniformThinning(eta):
    """Uniform-thinning estimate h/h0 = 1/(1 + eta^2), eta = H/a [-]."""
    eta = np.asarray(eta, dtype=float)
    return 1.0/(1.0 + eta**2)


def normalGrowth(eta, r0=0.0):
    """Normal-growth (equibiaxial) estimate of the free bubble [-]:
    h(r0)/h0 = [(1 + eta^2 r0^2)/(1 + eta^2)]^2, r0 the initial radius of
    the material point over a (0 at the pole, 1 at the clamp)."""
    eta = np.asarray(eta, dtype=float)
    r0 = np.asarray(r0, dtype=float)
    return ((1.0 + eta**2*r0**2)/(1.0 + eta**2))**2


def normalGrowthPole(eta):
    """Pole thickness of the normal-growth estimate (1 + eta^2)^-2 [-]."""
    return normalGrowth(eta, 0.0)


def capRadius(H, a):
    """Radius of the spherical cap of pole height H on a disc of radius a,
    (a^2 + H^2)/(2H) [unit of a]."""
    return (a**2 + H**2)/(2.0*H)


def capArea(H, a):
    """Area of the spherical cap, pi (a^2 + H^2) [unit of a squared]."""
    return math.pi*(a**2 + H**2)


def capPressure(eta, a, h0, C10, C01):
    """Quasi-static pressure [Pa] of a spherical cap of pole height
    eta a on a clamped Mooney-Rivlin disc of radius a [m], thickness h0
    [m] (C10, C01 [Pa]), with the uniform-thinning kinematics: equibiaxial
    stretch l^2 = 1 + eta^2, thickness h0/l^2, Laplace P = 2 sigma h/R,
    sigma = 2 (l^2 - l^-4)(C10 + C01 l^2) (REFERENCE.md, equibiaxial).
    An estimate to size a case (pressure ramps, end times), not a
    solution: a real bubble is thinner at the pole."""
    eta = np.asarray(eta, dtype=float)
    l2 = 1.0 + eta**2
    sigma = 2.0*(l2 - 1.0/l2**2)*(C10 + C01*l2)
    R = a*l2/(2.0*eta)
    return 2.0*sigma*(h0/l2)/R


def capEtaAtPressure(P, a, h0, C10, C01, etaMax=1.0):
    """eta of capPressure = P on its rising branch 0 < eta <= etaMax
    (bisection); raises ValueError when P is out of reach."""
    from scipy.optimize import brentq

    def f(eta):
        return capPressure(eta, a, h0, C10, C01) - P

    if f(etaMax) < 0:
        raise ValueError("pressure %g Pa beyond the cap estimate's reach"
                         " at eta = %g" % (P, etaMax))
    return brentq(f, 1e-9, etaMax, xtol=1e-14, rtol=1e-14)


# --------------------------------------------------------------------------
# Clamped strip, plane strain

def stripPressure(H, b, h0, C10, C01):
    """Quasi-static pressure [Pa] of a clamped strip of half-width b [m]
    and thickness h0 [m] inflated in plane strain into a circular arc of
    crown height H (0 < H < 2b): uniform stretch l = arc/(2b), tension
    N = sigma h0/l with sigma = 2 (l^2 - l^-2)(C10 + C01) (REFERENCE.md,
    planar), Laplace P = N/R, R = (b^2 + H^2)/(2H).  Depends on the
    material through (C10 + C01) h0 only, as a factor."""
    R = (b**2 + H**2)/(2.0*H)
    half = math.asin(min(b/R, 1.0))
    if H > b:
        half = math.pi - half
    l = R*half/b
    sigma = 2.0*(l**2 - l**-2)*(C10 + C01)
    return sigma*h0/l/R


def arcCrownThrough(b, y, z):
    """Crown height of the circular arc through (-b, 0), (b, 0) and
    (y, z), |y| < b, z > 0 [unit of b]."""
    zc = (y**2 + z**2 - b**2)/(2.0*z)
    return math.sqrt(b**2 + zc**2) + zc


def containerContactRatio(Ly1, Ly2, z1, Hc):
    """Ratio of the strip pressures at first contact with the waist
    corner (Ly2/2, z1) and with the ceiling z = Hc, for a free cylindrical
    bubble across the opening width Ly1; with a quasi-static linear
    pressure ramp, the ratio of the contact times (the paper: 88/100).
    Independent of the material and of h0."""
    b = 0.5*Ly1
    Hw = arcCrownThrough(b, 0.5*Ly2, z1)
    if Hw >= Hc:
        return float("inf")
    return stripPressure(Hw, b, 1.0, 1.0, 0.0) \
        / stripPressure(Hc, b, 1.0, 1.0, 0.0)


# --------------------------------------------------------------------------
# Cylindrical cup (Williams, perfect stick)

class WilliamsCup:
    """Volume-balance solution of a clamped disc of radius a forming into
    a cylindrical female cup of radius a and depth Hd >= a with perfect
    stick (see the module docstring for the derivation).

    Thickness ratios are h/h0; lengths in the unit of a and Hd.
    """

    #- Exponents of the corner stage h = h2 u^P (pi/2 - C u)^(-Q)
    C = HALF_PI - 1.0
    P = 4.0/math.pi - 1.0
    Q = ((math.pi - 3.0) + (2.0 - HALF_PI)*(HALF_PI - 1.0)/HALF_PI) \
        / (HALF_PI - 1.0)

    def __init__(self, a, Hd):
        if not a > 0:
            raise ValueError("cup radius a must be > 0")
        if not Hd >= a:
            raise ValueError("Williams' solution needs Hd >= a "
                             "(got Hd = %g, a = %g)" % (Hd, a))
        self.a = float(a)
        self.Hd = float(Hd)

    # Stage thicknesses ---------------------------------------------------

    @staticmethod
    def freeBubble(eta):
        """Stage 1: uniform thickness of the free cap, 0 <= eta <= 1."""
        return uniformThinning(eta)

    def wall(self, z):
        """Stage 2: thickness laid on the wall at depth z below the rim,
        and of the free hemisphere when its equator is at z,
        (1/2) exp(-z/a), 0 <= z <= Hd - a."""
        return 0.5*np.exp(-np.asarray(z, dtype=float)/self.a)

    @property
    def h2(self):
        """Thickness at the end of stage 2 (pole on the base)."""
        return float(self.wall(self.Hd - self.a))

    @classmethod
    def cornerFactor(cls, u):
        """g(u) = h(u)/h2 of stage 3, u = r/a the fillet radius over a,
        0 <= u <= 1; g(1) = 1, g(0) = 0."""
        u = np.asarray(u, dtype=float)
        return u**cls.P*(HALF_PI - cls.C*u)**(-cls.Q)

    def corner(self, u):
        """Stage 3: thickness of the free fillet of radius u a, and of the
        sheet it lays on the wall at depth Hd - u a and on the base at
        radius (1 - u) a."""
        return self.h2*self.cornerFactor(u)

    @staticmethod
    def filletArea(r, a):
        """Area of the free toroidal fillet of radius r,
        2 pi r [(a - r) pi/2 + r]."""
        return 2.0*math.pi*r*((a - r)*HALF_PI + r)

    # Final part ----------------------------------------------------------

    @property
    def arcLength(self):
        """Total arc length rim -> corner -> centre of the base, Hd + a."""
        return self.Hd + self.a

    def thickness(self, S):
        """Final relative thickness t/t0 at the arc length S from the rim
        along the mould wall (0 <= S <= Hd + a), as Dong et al. Figs. 12-13."""
        S = np.asarray(S, dtype=float)
        a, Hd = self.a, self.Hd
        if np.any(S < -1e-12*a) or np.any(S > (Hd + a)*(1 + 1e-12)):
            raise ValueError("S outside [0, Hd + a]")
        S = np.clip(S, 0.0, Hd + a)
        u = np.clip(np.abs(S - Hd)/a, 0.0, 1.0)
        return np.where(S <= Hd - a, self.wall(np.minimum(S, Hd - a)),
                        self.corner(u))

    def thinnest(self):
        """(S, t/t0) of the thinnest point: the corner, where t -> 0."""
        return self.Hd, 0.0

    # Sheet volumes (over h0 pi a^2, i.e. 1 when conserved) ---------------

    def volumeFreeBubble(self, eta):
        """Relative sheet volume of stage 1 at eta (cap area x h)."""
        return capArea(eta*self.a, self.a)*self.freeBubble(eta) \
            / (math.pi*self.a**2)

    def volumeWall(self, z, quad=None):
        """Relative sheet volume of stage 2 with the equator at depth z:
        wall strip int_0^z 2 pi a h dz' (numerical quadrature) plus the
        free hemisphere 2 pi a^2 h(z)."""
        from scipy.integrate import quad as _quad
        quad = quad or _quad
        a = self.a
        strip = quad(lambda s: 2*math.pi*a*self.wall(s), 0.0, z,
                     epsabs=0, epsrel=1e-12)[0] if z > 0 else 0.0
        free = 2*math.pi*a**2*self.wall(z)
        return (strip + free)/(math.pi*a**2)

    def volumeCorner(self, u, quad=None):
        """Relative sheet volume of stage 3 with the fillet radius u a:
        the whole side wall of stage 2, the wall below it down to depth
        Hd - u a, the base disc of radius (1 - u) a and the free fillet,
        each integrated numerically."""
        from scipy.integrate import quad as _quad
        quad = quad or _quad
        a, Hd = self.a, self.Hd
        opts = dict(epsabs=0, epsrel=1e-12, limit=200)
        side = quad(lambda z: 2*math.pi*a*self.wall(z), 0.0, Hd - a,
                    **opts)[0] if Hd > a else 0.0
        lower = quad(lambda z: 2*math.pi*a*self.corner((Hd - z)/a),
                     Hd - a, Hd - u*a, **opts)[0] if u < 1 else 0.0
        base = quad(lambda rho: 2*math.pi*rho*self.corner(1 - rho/a),
                    0.0, (1 - u)*a, **opts)[0] if u < 1 else 0.0
        free = self.filletArea(u*a, a)*self.corner(u)
        return (side + lower + base + free)/(math.pi*a**2)


def WilliamsCupThickness(S, a, Hd):
    """t/t0 against the arc length S from the rim along the mould wall of
    a cylindrical cup of radius a and depth Hd (WilliamsCup.thickness)."""
    return WilliamsCup(a, Hd).thickness(S)


# --------------------------------------------------------------------------
# Conical mould

def conicalMould(S, H, alpha):
    """h(S)/h0 of a conical female mould, wall angle alpha [rad] from the
    horizontal, depth H to the apex, slant distance S from the rim
    (0 <= S <= H/sin alpha):
    [(1 + cos alpha)/2] [(H - S sin alpha)/H]^(sec alpha - 1)."""
    S = np.asarray(S, dtype=float)
    x = np.clip((H - S*math.sin(alpha))/H, 0.0, None)
    return 0.5*(1 + math.cos(alpha))*x**(1.0/math.cos(alpha) - 1.0)


# --------------------------------------------------------------------------
# Thin spherical balloon

def balloonPressure(l, R0, h0, C10, C01):
    """Inflation pressure [Pa] of a thin spherical Mooney-Rivlin balloon
    of radius R0, wall h0 [m] at the hoop stretch l:
    P = (h0/R0) 4 (1/l - 1/l^7)(C10 + C01 l^2)."""
    l = np.asarray(l, dtype=float)
    return h0/R0*4.0*(1.0/l - 1.0/l**7)*(C10 + C01*l**2)


def neoHookeanPeakStretch():
    """Stretch of the neo-Hookean balloon's pressure maximum, 7^(1/6)."""
    return 7.0**(1.0/6.0)


def MooneyRivlinFromOgden(mu, alpha):
    """(C10, C01) [Pa] of a two-term Ogden card with alpha = (2, -2):
    W = sum mu_p/alpha_p (...) with mu = (2 C10, -2 C01) (Dong et al.'s
    PAM-FORM convention beta1 = 2 C10, beta2 = -2 C01)."""
    if len(mu) != 2 or tuple(alpha) != (2, -2):
        raise ValueError("needs a two-term Ogden card with alpha (2 -2)")
    return 0.5*mu[0], -0.5*mu[1]
