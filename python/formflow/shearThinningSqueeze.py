"""Squeeze film of a generalised Newtonian melt in the lubrication limit:
closed forms for a power law and quadratures for a Cross law with a
Newtonian plateau (issue 15, deliverable 4; derivation in
doc/shearThinningSqueeze.md).

Conventions of REFERENCE.md: h the full gap, V = -dh/dt, no slip on both
plates, the melt edge (plate edge x = L, disc rim r = R) at the ambient
pressure; planar forces per unit depth W of the whole strip (width 2L),
disc forces on the whole disc.

Lubrication: across the gap the shear stress is linear, tau = G s with s
the distance from the mid-plane and G = -dp/dx; the flow rate (per unit
depth or circumference) through the section at x (r) is V x (V r/2).
With the shear rate as a function of the stress, gd(tau), the flow rate
of a pressure gradient G is

    q(G) = 2 int_0^{h/2} s gd(G s) ds = (2/G^2) int_0^{G h/2} tau gd(tau) dtau

and, with G(x) the root of q(G) = V x (planar) or q(G) = V r/2 (disc),

    F/W = 2 int_0^L x G(x) dx          F = pi int_0^R r^2 G(r) dr

(integration by parts of F = int p dA with p(edge) = 0).

Power law tau = K gd^n: q = (2n/(2n+1)) (G/K)^(1/n) (h/2)^(2+1/n), hence

    F/W = 2 K ((2n+1) V/(2n))^n (2/h)^(2n+1) L^(n+2)/(n+2)
    F   = pi K ((2n+1) V/(4n))^n (2/h)^(2n+1) R^(n+3)/(n+3)

(n = 1: 8 mu V L^3/h^3 and 3 pi mu V R^4/(2 h^3), the Stefan forces).

Free front (constant melt volume, L h = L0 h0 or R^2 h = R0^2 h0): the
same forms with the current L or R (flat front); the fountain end
correction of formflow.stefanTheory shortens the pressurised length to
L - c h.
"""

import numpy as np


# ---------------------------------------------------------------------------
# Power law

def powerLawPlanarForce(K, n, V, L, h):
    """F/W [N/m] of a power-law film between plates of half-length L."""
    h = np.asarray(h, float)
    return (2*K*((2*n + 1)*V/(2*n))**n*(2/h)**(2*n + 1)
            * np.asarray(L, float)**(n + 2)/(n + 2))


def powerLawDiscForce(K, n, V, R, h):
    """F [N] of a power-law film between discs of radius R."""
    h = np.asarray(h, float)
    return (np.pi*K*((2*n + 1)*V/(4*n))**n*(2/h)**(2*n + 1)
            * np.asarray(R, float)**(n + 3)/(n + 3))


def powerLawWallShearRate(n, V, x, h, geometry="planar"):
    """Shear rate at the plates [1/s] at x (or r): gd_w = (G h/(2K))^(1/n)
    = (2n+1)/n q/(h/2)^2 with q = V x (planar) or V r/2 (disc)."""
    q = V*np.asarray(x, float)*(0.5 if geometry == "disc" else 1.0)
    return (2*n + 1)/n*q/(np.asarray(h, float)/2)**2


# ---------------------------------------------------------------------------
# Generalised Newtonian by quadrature (Cross with a Newtonian plateau)

def crossShearRate(tau, eta0, tauStar, n, etaInf=0.0):
    """The shear rate of the Cross law at shear stress tau >= 0: the root
    of eta(gd) gd = tau (monotone in gd for n in (0, 1]), by bisection in
    log(gd) to round-off."""
    tau = np.atleast_1d(np.asarray(tau, float))
    out = np.zeros_like(tau)
    pos = tau > 0
    t = tau[pos]

    def stress(gd):
        with np.errstate(over="ignore"):
            eta = etaInf + (eta0 - etaInf)/(1 + (eta0*gd/tauStar)**(1 - n))
            return eta*gd

    # Bracket in y = eta0 gd/tauStar, with t = tau/tauStar: the Cross
    # stress (etaInf = 0) is tauStar y/(1 + y^(1-n)) <= tauStar y, so
    # y >= t; and >= tauStar y/(2 max(1, y^(1-n))), so y <= max(2t,
    # (2t)^(1/n)); etaInf > 0 only raises the stress (the bounds hold)
    lt = np.log(t) - np.log(tauStar)
    lo = lt + np.log(tauStar/eta0)
    hi = np.maximum(np.log(2) + lt, (np.log(2) + lt)/n) + np.log(tauStar/eta0)
    hi = np.maximum(hi, lo) + 1e-12
    for _ in range(100):
        mid = 0.5*(lo + hi)
        s = stress(np.exp(mid))
        lo = np.where(s < t, mid, lo)
        hi = np.where(s < t, hi, mid)
        if np.all(hi - lo < 1e-15*np.maximum(1, np.abs(hi))):
            break
    out[pos] = np.exp(0.5*(lo + hi))
    return out


def _gaussLegendre(nodes):
    x, w = np.polynomial.legendre.leggauss(nodes)
    return 0.5*(x + 1), 0.5*w


def flowRate(G, h, shearRate, nodes=32):
    """q(G) = 2 int_0^{h/2} s gd(G s) ds [m^2/s] for the shear-rate
    function shearRate(tau) (Gauss-Legendre on nodes points; gd is smooth
    in s for a Cross law)."""
    G = np.atleast_1d(np.asarray(G, float))
    xi, w = _gaussLegendre(nodes)
    s = 0.5*h*xi[None, :]
    gd = shearRate((G[:, None]*s).ravel()).reshape(len(G), -1)
    return 2*0.5*h*np.sum(w[None, :]*s*gd, axis=1)


def pressureGradient(q, h, shearRate, nodes=32):
    """The pressure gradient G with flowRate(G) = q, by bisection in
    log(G) (q increases with G)."""
    q = np.atleast_1d(np.asarray(q, float))
    out = np.zeros_like(q)
    pos = q > 0
    qq = q[pos]
    # Bracket: any G of double precision; 64 halvings of ln-width 1200
    # leave 7e-17 in ln(G)
    lo = np.full_like(qq, -600.0)
    hi = np.full_like(qq, 600.0)
    for _ in range(64):
        mid = 0.5*(lo + hi)
        with np.errstate(over="ignore", invalid="ignore"):
            f = flowRate(np.exp(mid), h, shearRate, nodes)
        lo = np.where(f < qq, mid, lo)
        hi = np.where(f < qq, hi, mid)
    out[pos] = np.exp(0.5*(lo + hi))
    return out


def squeezeForce(shearRate, V, L, h, geometry="planar", nodes=32,
                 xNodes=32):
    """Lubrication squeeze force by quadrature for any shear-rate
    function shearRate(tau): F/W = 2 int_0^L x G dx (planar) or
    F = pi int_0^R r^2 G dr (disc), Gauss-Legendre in x on xNodes points
    with the substitution x = L t^2 (G ~ x^n near the centre for a
    shear-thinning law: the substituted integrand is smooth)."""
    t, w = _gaussLegendre(xNodes)
    x = L*t**2
    dx = 2*L*t*w
    if geometry == "planar":
        G = pressureGradient(V*x, h, shearRate, nodes)
        return 2*np.sum(x*G*dx)
    if geometry == "disc":
        G = pressureGradient(V*x/2, h, shearRate, nodes)
        return np.pi*np.sum(x**2*G*dx)
    raise ValueError("geometry %r: planar or disc" % geometry)


def crossSqueezeForce(eta0, tauStar, n, V, L, h, geometry="planar",
                      etaInf=0.0, nodes=32, xNodes=32):
    """Cross-law squeeze force (F/W planar, F disc) by quadrature."""
    return squeezeForce(
        lambda tau: crossShearRate(tau, eta0, tauStar, n, etaInf),
        V, L, h, geometry, nodes, xNodes)


def powerLawFilmVelocity(n, V, x, y, h):
    """Lubrication velocity (u, v) of a power-law film between a fixed
    lower plate (y = 0) and an upper plate closing at V (y = h), planar,
    centre x = 0: u = V x/h phi(y), v = -V/h int_0^y phi, with
    phi = (2n+1)/(n+1) (1 - |2y/h - 1|^(1 + 1/n)) (mean 1 over the gap);
    a start field for a squeeze-film run (the viscosity of a shear-thinning
    law at U = 0 is its cap)."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    e = 1 + 1/n
    c = (2*n + 1)/(n + 1)
    z = 2*y/h - 1
    u = V*x/h*c*(1 - np.abs(z)**e)
    v = -V/h*c*(y - 0.5*h/(e + 1)*(np.sign(z)*np.abs(z)**(e + 1) + 1))
    return u, v
