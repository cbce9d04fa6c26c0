"""Independent axisymmetric reference of the clamped circular membrane.

The inflation of a clamped circular Mooney-Rivlin (or neo-Hookean) disc
computed independently of membraneFormingFoam, by shooting on the
axisymmetric membrane equilibrium equations (scipy).  Shared by
tests/test_membrane_inflation.py, the speed-accuracy study of
tutorials/membraneFormingFoam/inflationVerification and the extremes tests.

Defaults: the data of the inflationVerification tutorial
(constant/materialProperties, system/blockMeshDict).
"""

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

C10, C01 = 1e5, 2e4      # [Pa]
H0 = 0.002               # [m]
RADIUS = 0.1             # [m]


def mr_tension(l1, l2, c10=C10, c01=C01):
    """Meridional tension T1 = sigma1 h [N/m] of the Mooney-Rivlin membrane
    (sigma1 = 2 (l1^2 - l3^2)(C10 + C01 l2^2), h = h0 l3)."""
    l3 = 1.0 / (l1 * l2)
    return 2 * H0 * (l1**2 - l3**2) * (c10 + c01 * l2**2) * l3


def axisymmetric_shot(l0, p, c10=C10, c01=C01, w=0.0):
    """Integrate the axisymmetric equilibrium of the inflated membrane from
    the pole (stretch l0) to the rim, in the reference radius R.

    State (r, l1, phi, z): deformed radius, meridional stretch, slope angle
    of the meridian, depth below the pole.  l2 = r/R.
        r'   = l1 cos(phi)
        z'   = l1 sin(phi)
        phi' = l1 (pn - T2 sin(phi)/r)/T1      (normal equilibrium)
        (r T1)' = l1 T2 cos(phi) + R w sin(phi)  (meridional equilibrium)
    with pn = p + w cos(phi)/(l1 l2): a follower pressure p and a dead
    load w per unit reference area along the axis (the weight rho h0 g of
    a sagging sheet), whose tangential part enters the meridional
    equation.
    """
    eps = 1e-6 * RADIUS
    d = 1e-7

    def tension(l1, l2):
        return mr_tension(l1, l2, c10, c01)

    def rhs(R, y):
        r, l1, phi, _ = y
        l2 = r / R
        t1 = tension(l1, l2)
        t2 = tension(l2, l1)
        dt1dl1 = (tension(l1 * (1 + d), l2)
                  - tension(l1 * (1 - d), l2)) / (2 * d * l1)
        dt1dl2 = (tension(l1, l2 * (1 + d))
                  - tension(l1, l2 * (1 - d))) / (2 * d * l2)
        dr = l1 * np.cos(phi)
        dl2 = (dr - l2) / R
        dl1 = (l1 * t2 * np.cos(phi) + R * w * np.sin(phi)
               - dr * t1 - r * dt1dl2 * dl2) / (r * dt1dl1)
        pn = p + w * np.cos(phi) / (l1 * l2)
        dphi = l1 * (pn - t2 * np.sin(phi) / r) / t1
        return [dr, dl1, dphi, l1 * np.sin(phi)]

    # Near the pole the cap is spherical: phi = kappa s, kappa = p/(2 T0)
    pn0 = p + w / l0**2
    y0 = [l0 * eps, l0, pn0 * l0 * eps / (2 * tension(l0, l0)), 0.0]
    sol = solve_ivp(rhs, (eps, RADIUS), y0, method="DOP853",
                    rtol=1e-10, atol=1e-13)
    return sol.y[:, -1]


def pole_stretch(p, w=0.0, c10=C10, c01=C01):
    """Pole stretch of the first branch at pressure p [Pa] and dead load
    w [Pa]: the smallest pole stretch whose meridian ends on the clamped
    rim, r(a) = a."""
    def miss(l0):
        return axisymmetric_shot(l0, p, c10, c01, w=w)[0] / RADIUS - 1
    grid = np.linspace(1.0001, 2.5, 50)
    values = [miss(l) for l in grid]
    for i in range(len(grid) - 1):
        if values[i] * values[i + 1] < 0:
            return brentq(miss, grid[i], grid[i + 1], xtol=1e-13)
    raise AssertionError("no axisymmetric solution at p = %g" % p)


def reference_pole_height(p, w=0.0, full=False, c10=C10, c01=C01):
    """Pole height [m] at pressure p [Pa] and dead load w [Pa] (first
    branch); with full=True the state (r, l1, phi, z) at the rim."""
    l0 = pole_stretch(p, w, c10, c01)
    end = axisymmetric_shot(l0, p, c10, c01, w=w)
    return end if full else end[3]


def reference_pressure_curve(c10, c01, l0s):
    """(pole height, pressure) of the clamped disc parametrised by the pole
    stretch l0: for each l0 the pressure whose meridian ends on the rim.
    Follows the curve past the pressure maximum."""
    def miss(p, l0):
        return axisymmetric_shot(l0, p, c10, c01)[0] / RADIUS - 1
    H, P = [], []
    guess = 100.0
    for l0 in l0s:
        # bracket by expanding about the previous pressure
        lo, hi = guess / 1.5, guess * 1.5
        while miss(lo, l0) * miss(hi, l0) > 0:
            lo, hi = lo / 1.5, hi * 1.5
        p = brentq(miss, lo, hi, args=(l0,), xtol=1e-8)
        H.append(axisymmetric_shot(l0, p, c10, c01)[3])
        P.append(p)
        guess = p
    return np.array(H), np.array(P)


def read_monitor(path):
    """Columns of a membrane.dat as a dict of numpy arrays
    (studies.load_dat)."""
    from .studies import load_dat
    return load_dat(path)
