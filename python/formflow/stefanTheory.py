"""Stefan squeeze flow of a Newtonian melt between parallel plates: the
flat-front lubrication forces and their free-front (fountain) end
correction.

Conventions as in the shared REFERENCE.md: h the full gap, V = -dh/dt the
closing speed, mu the viscosity; planar strip of half-length L (force per
unit depth of the whole strip), disc of radius R.  At constant melt volume
L h = L0 h0 (planar) and R^2 h = R0^2 h0 (disc).

Flat front (lubrication, no slip, p = ambient at the melt edge):

    F/W = 8 mu V L^3/h^3            F = 3 pi mu V R^4/(2 h^3)

End correction of a free front.  The melt edge is not a flat face at L but
a fountain front: the melt leaves the mid-plane, rolls onto the plates and
meets them tangentially (180 degree contact angle of a rolling front, no
surface tension).  Model it as a semicircular cap of diameter h, tangent
to both plates at the contact line x_c, ahead of a melt slab that fills
the gap.  With the same melt volume:

    planar:    L h = x_c h + pi h^2/8          ->  x_c = L - (pi/8) h
    disc:      R^2 h = r_c^2 h + (pi h^2/8)(2 r_c + 4 h/(3 pi))
               (Pappus: cap area pi h^2/8, centroid 2 h/(3 pi) ahead of r_c)
               ->  r_c = R - (pi/8) h + O(h^2/R)

Lubrication holds behind the contact line, and the cap, a stress-free
region a gap wide, carries no lubrication pressure: p = ambient at x_c.
The closed forms then hold with the pressurised length Le = L - c h
(Re = R - c h), c = pi/8 = 0.39 for the cap alone:

    F/W = 8 mu V Le^3/h^3           F = 3 pi mu V Re^4/(2 h^3)

so that the flat-front formula is high by about 3 c h/L (planar) and
4 c h/R (disc).  The cap model leaves out the wall shear deficit behind
the contact line (the melt there moves with the wall, which shortens the
pressurised length), the pressure inside the cap and its true shape (a
tip flatter than a semicircle holds less melt, which moves the contact
line forward): c = pi/8 is an estimate, not a bound.  Measured with squeezeFlowFoam
(tutorials/squeezeFlowFoam/stefanPlanar/README.md): c = 0.35 to 0.48 on the
default mesh for L/h = 10 to 24 (force within 1.3 % of the cap model),
and a Richardson limit of about 0.3 from three meshes at L/h = 10.
"""

import math

import numpy as np

CAP_END_CORRECTION = math.pi/8.0


def planarLength(L0, h0, h):
    """Melt half-length at gap h from the volume L0 h0."""
    return L0*h0/np.asarray(h, dtype=float)


def discRadius(R0, h0, h):
    """Melt radius at gap h from the volume pi R0^2 h0."""
    return R0*np.sqrt(h0/np.asarray(h, dtype=float))


def planarForce(mu, V, L, h):
    """Flat-front force per unit depth of the whole strip [N/m]."""
    return 8.0*mu*np.asarray(V)*np.asarray(L)**3/np.asarray(h)**3


def discForce(mu, V, R, h):
    """Flat-front force on the disc [N]."""
    return 3.0*math.pi*mu*np.asarray(V)*np.asarray(R)**4 \
        /(2.0*np.asarray(h)**3)


def planarContactLine(L, h):
    """Cap model: contact line of the semicircular front, x_c = L - pi h/8."""
    return np.asarray(L) - CAP_END_CORRECTION*np.asarray(h)


def discContactLine(R, h):
    """Cap model: contact-line radius r_c of the half-torus front with the
    melt volume pi R^2 h, root of r_c^2 + (pi h/4) r_c + h^2/6 = R^2."""
    R = np.asarray(R, dtype=float)
    h = np.asarray(h, dtype=float)
    b = math.pi*h/4.0
    return 0.5*(-b + np.sqrt(b**2 - 4.0*(h**2/6.0 - R**2)))


def planarForceEndCorrected(mu, V, L, h, c=CAP_END_CORRECTION):
    """Force per unit depth with the pressurised length L - c h [N/m]."""
    return planarForce(mu, V, np.asarray(L) - c*np.asarray(h), h)


def discForceEndCorrected(mu, V, R, h, c=CAP_END_CORRECTION):
    """Disc force with the pressurised radius R - c h [N]."""
    return discForce(mu, V, np.asarray(R) - c*np.asarray(h), h)


def measuredEndCorrection(F, F_flat, exponent):
    """c from a measured force: F/F_flat = (1 - c h/L)^exponent, returned
    as c h/L (exponent 3 planar, 4 disc); divide by h/L for c."""
    return 1.0 - (np.asarray(F)/np.asarray(F_flat))**(1.0/exponent)


def fitInverseLength(hByL, err):
    """Least-squares c of err = -c h/L through the origin."""
    x = np.asarray(hByL, dtype=float)
    y = np.asarray(err, dtype=float)
    return -float(np.dot(x, y)/np.dot(x, x))


__all__ = [
    "CAP_END_CORRECTION", "planarLength", "discRadius", "planarForce",
    "discForce", "planarContactLine", "discContactLine",
    "planarForceEndCorrected", "discForceEndCorrected",
    "measuredEndCorrection", "fitInverseLength",
]


def slipPlanarForce(mu, V, L, h):
    """Full slip on both plates, Newtonian, traction-free edge: uniform
    plane-strain extension, F/W = 8 mu L V/h (REFERENCE.md, lubricated
    squeeze and free edges): the normal stress -p + 2 mu dv/dy =
    -4 mu V/h on the plates of width 2L (p = 2 mu V/h from the free
    edge, where -p + 2 mu du/dx = 0)."""
    return 8.0*mu*np.asarray(L, float)*V/np.asarray(h, float)


def slipDiscForce(mu, V, R, h):
    """Full slip on both discs, Newtonian, traction-free edge: uniform
    biaxial extension u_r = V r/(2h), F = 3 pi mu R^2 V/h (p = mu V/h
    from the free edge, normal stress -p - 2 mu V/h on the discs)."""
    return 3.0*np.pi*mu*np.asarray(R, float)**2*V/np.asarray(h, float)
