"""The melt viscosity laws of libformFlowViscosity in numpy, for tests and
closed forms (the same formulas as src/viscosity, REFERENCE.md).

Cross-WLF:

    eta  = etaInf + (eta0 - etaInf)/(1 + (eta0 gd/tauStar)^(1 - n))
    eta0 = min(etaMax, D1 exp(-A1 (T - T*)/(A2(p) + T - T*)))
    T*   = D2 + D3 p
    A2(p) = A2~ + D3 p   (pressureShift TstarAndA2: Moldflow's
                          seven-coefficient form)
          = A2           (pressureShift Tstar: the default, A2 constant)

eta0 = etaMax where A2(p) + T - T* <= 0 (the WLF pole).
"""

import numpy as np

PRESSURE_SHIFTS = ("Tstar", "TstarAndA2")


def crossWLF_A2(p, A2, D3, pressureShift="Tstar"):
    """The WLF constant A2 [K] at absolute pressure p [Pa]."""
    if pressureShift not in PRESSURE_SHIFTS:
        raise ValueError("pressureShift %r: not one of %s"
                         % (pressureShift, PRESSURE_SHIFTS))
    p = np.asarray(p, float)
    return A2 + D3*p if pressureShift == "TstarAndA2" else A2 + 0*p


def crossWLF_eta0(T, p, D1, D2, D3, A1, A2, pressureShift="Tstar",
                  etaMax=1e12):
    """Capped WLF zero-shear viscosity [Pa s], evaluated without
    overflow (the cap is applied on the exponent, as in CrossWLF.C)."""
    T = np.asarray(T, float)
    p = np.asarray(p, float)
    dT = T - (D2 + D3*p)
    den = crossWLF_A2(p, A2, D3, pressureShift) + dT
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        x = np.where(den > 0, -A1*dT/np.where(den > 0, den, 1), np.inf)
        wlf = D1*np.exp(np.minimum(x, 700.0))
    return np.where((den <= 0) | (x >= np.log(etaMax/D1)), etaMax, wlf)


def cross(eta0, gd, tauStar, n, etaInf=0.0):
    """Cross shear thinning [Pa s] of the zero-shear viscosity eta0."""
    eta0 = np.asarray(eta0, float)
    gd = np.maximum(np.asarray(gd, float), 0.0)
    return etaInf + (eta0 - etaInf)/(1 + (eta0*gd/tauStar)**(1 - n))


def powerLaw(gd, K, n, etaMin=0.0, etaMax=1e12):
    """Clipped power law K gd^(n-1) [Pa s] (shear rates below 1e-150 1/s
    raised to 1e-150, as in powerLaw.C)."""
    gd = np.maximum(np.asarray(gd, float), 1e-150)
    return np.clip(K*gd**(n - 1), etaMin, etaMax)
