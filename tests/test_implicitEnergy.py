"""The energy balance of the implicit scheme with its own dissipation
reported (issue 14): W_ext + W_contact = U + K + D + D_scheme, the column
schemeDissipation of membrane.dat (membraneSheet::schemeDissipation,
accumulated by sheetIntegrators::newmark: the work of the inertia and
damping forces on each step less the change of kinetic energy and the
damping loss the sheet counts).

- Newmark's average acceleration has none of its own where its kinematics
  hold (x1 - x0 = dt (v0 + v1)/2): on the free inflation of the clamped
  disc D_scheme is round-off against W_ext;
- contact activeSet holds a node that lands on a tool with the tool's
  normal velocity (a plastic landing): the kinetic energy of its normal
  velocity is lost.  With it counted the balance of the square patch
  inflated onto the plate (test_contact_plate's case) closes within the
  5 % of the explicit test (without it: measured 5.9 %, over the band), and
  D_scheme is positive;
- penalty frictionless on the same plate closes within the 5 % with it
  (measured 4.77 %; 7.66 % without, the strict xfail of
  test_implicitMembrane.test_contact_plate_implicit_energy, which does not
  count the term).  Not closed, and so not tested here: penalty Coulomb
  (measured 7.99 % with the term) and the kinematic contact (its tools
  move the nodes after the step, outside the scheme: no term accumulated,
  57 x W off as before).
"""

import numpy as np
import pytest

from test_implicitContact import PLATE_LAWS, plate_activeSet
from test_implicitMembrane import implicit_case, plate_implicit
from test_membrane_inflation import mesh_and_run, read_monitor


def balance_error(mon, scheme=True):
    """The largest |W_ext + W_c - (U + K + D [+ D_scheme])| over the
    largest |W_ext + W_c| (energy_balance_error of test_membrane_inflation
    with the scheme's term)."""
    W = mon["externalWork"] + mon["contactWork"]
    E = (mon["internalEnergy"] + mon["kineticEnergy"]
         + mon["dissipatedEnergy"])
    if scheme:
        E = E + mon["schemeDissipation"]
    return np.max(np.abs(W - E)) / np.max(np.abs(W))


def free_inflation(tmp_path, foam_env, coeffs=""):
    case = implicit_case(tmp_path, "free", "implicit",
                         "implicitCoeffs { deltaT 0.01; maxDeltaT 0.02; %s }"
                         % coeffs, endTime=0.3)
    mesh_and_run(foam_env, case)
    mon = read_monitor(case)
    Ds, W = mon["schemeDissipation"], mon["externalWork"]
    print("free inflation", coeffs, ": max |D_scheme| / W_ext",
          np.max(np.abs(Ds)) / W[-1], "final", Ds[-1] / W[-1],
          "balance with", balance_error(mon), "without",
          balance_error(mon, False))
    return Ds, W


def test_free_inflation_average_acceleration(tmp_path, foam_env):
    """gamma = 1/2, beta = 1/4 (average acceleration, conservative): on
    the free inflation of test_implicitMembrane to 0.3 s no constraint
    acts, |D_scheme| below 1e-6 of W_ext (the energy identity of the
    trapezoidal rule holds to the Newton tolerance, 1e-8 of the force
    scale)."""
    Ds, W = free_inflation(tmp_path, foam_env, "gamma 0.5; beta 0.25;")
    assert np.max(np.abs(Ds)) < 1e-6 * W[-1]


@pytest.mark.slow
def test_free_inflation_default_gamma(tmp_path, foam_env):
    """The default gamma 0.6 (beta 0.3025) damps the highest frequencies:
    the scheme dissipates, D_scheme > 0 at the end, a small part of the
    work (below 1e-2 of W_ext; the balance of test_implicitMembrane
    closes within 2 % without it)."""
    Ds, W = free_inflation(tmp_path, foam_env)
    assert 0 < Ds[-1] < 1e-2 * W[-1]


@pytest.mark.parametrize("law,coeffs", PLATE_LAWS)
def test_contact_plate_activeSet_energy(tmp_path, foam_env, law, coeffs):
    above, mon, err, steps = plate_activeSet(tmp_path, foam_env, law,
                                             coeffs)
    with_scheme = balance_error(mon)
    Ds = mon["schemeDissipation"]
    W = mon["externalWork"] + mon["contactWork"]
    print(law, "balance without D_scheme", err, "with", with_scheme,
          "D_scheme / W", Ds[-1] / np.max(np.abs(W)))
    # the landing dissipates: D_scheme positive, more than the free
    # inflation's numerical part (1e-2 of the work)
    assert Ds[-1] > 1e-2 * np.max(np.abs(W))
    # the band of the explicit contact test (test_contact_plate: 5 %)
    assert with_scheme < 0.05


def test_contact_plate_penalty_frictionless_energy(tmp_path, foam_env):
    case, above, mon, err = plate_implicit(tmp_path, foam_env, "penalty",
                                           "frictionless")
    with_scheme = balance_error(mon)
    print("penalty frictionless: balance without D_scheme", err, "with",
          with_scheme)
    assert mon["schemeDissipation"][-1] > 0
    assert with_scheme < 0.05
