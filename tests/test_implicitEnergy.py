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
  count the term);
- D_scheme is restart state (and an older state without it restarts);
- the strip dropped 1 mm on a flat tool without damping: the gravity work
  m g dz all lost in the plastic landing, -W_contact + D_scheme = m g dz.
  Not closed, and so not tested here: penalty Coulomb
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


def test_drop_plastic_landing_closed_form(tmp_path, foam_env):
    """The unclamped strip of test_drop_on_tool_half_thickness_activeSet
    without damping, dropped 1 mm onto the flat tool: it falls as a rigid
    body (Newmark is exact under a constant force, no D_scheme in the
    fall) and lands plastically on every node, at rest.  Closed form: the
    gravity work m g dz (m = rho h0 2B W, dz = 1 mm), all of it lost in
    the landing (U = 0 flat, K = 0 at rest, D = 0 undamped), shared
    between the trapezoidal work of the tool's reaction (W_contact < 0)
    and D_scheme: -W_contact + D_scheme = m g dz to 1e-6 (measured
    4.8e-12 of the work; without D_scheme the balance is 20 % off)."""
    from test_implicitContact import IMPLICIT
    from test_membrane_hatFeatures import B, H0, LOWER, RHO, W, strip_case
    case = strip_case(
        tmp_path, "drop",
        "planeStrainDirection (0 1 0);\n"
        "contactOffset halfThickness;\n"
        "gravity (0 0 -9.81);\ndamping 0;\n"
        "tools { lower { file lower.stl; contactLaw Coulomb; mu 0.3;"
        " searchDistance 0.01; } }\n" + IMPLICIT,
        z=0.5 * H0 + 0.001, end=0.1, write=0.1, monitor=1,
        tools={"lower.stl": LOWER})
    mesh_and_run(foam_env, case)
    mon = read_monitor(case)
    mgdz = RHO * H0 * 2 * B * W * 9.81 * 0.001
    Wext, Wc = mon["externalWork"][-1], mon["contactWork"][-1]
    Ds = mon["schemeDissipation"][-1]
    print("drop: W_ext", Wext, "m g dz", mgdz, "W_contact", Wc,
          "D_scheme", Ds, "balance with", balance_error(mon), "without",
          balance_error(mon, False))
    assert Wext == pytest.approx(mgdz, rel=1e-6)
    assert mon["kineticEnergy"][-1] < 1e-12 * mgdz
    assert mon["dissipatedEnergy"][-1] == 0
    assert Ds > 0
    assert Ds - Wc == pytest.approx(mgdz, rel=1e-6)


def test_scheme_dissipation_restart(tmp_path, foam_env):
    """schemeDissipation is restart state of the sheet: the implicit
    inflation (default gamma) restarted at the write time 0.2 s ends at
    0.3 s with the uninterrupted run's D_scheme within 1e-6 of the work
    (a restart starts the step's acceleration from the equation of motion
    instead of the last step's, equal to the Newton tolerance); a state
    without the entry (written before issue 14) restarts from 0."""
    import shutil
    from formflow.foamcase import set_entry
    from test_implicitMembrane import read_monitor_from
    from conftest import run_app
    full = implicit_case(tmp_path, "full", "implicit",
                         "implicitCoeffs { deltaT 0.01; maxDeltaT 0.02; }",
                         endTime=0.3)
    mesh_and_run(foam_env, full)
    mon = read_monitor(full)
    state = (full / "0.2" / "uniform" / "membraneState").read_text()
    assert "schemeDissipation" in state
    results = {}
    for name in ("restart", "older"):
        case = tmp_path / name
        shutil.copytree(full, case, ignore=shutil.ignore_patterns(
            "postProcessing", "0.3", "log*"))
        set_entry(case / "system" / "controlDict", "startFrom",
                  "latestTime")
        if name == "older":
            f = case / "0.2" / "uniform" / "membraneState"
            lines = f.read_text().splitlines(keepends=True)
            kept = [ln for ln in lines
                    if not ln.startswith("schemeDissipation")]
            assert len(kept) == len(lines) - 1
            f.write_text("".join(kept))
        run_app(foam_env, ["membraneFormingFoam"], case)
        results[name] = read_monitor_from(case, "0.2")
    Ds, W = mon["schemeDissipation"], mon["externalWork"]
    D02 = np.interp(0.2, mon["time"], Ds)
    print("D_scheme at 0.3 s: uninterrupted", Ds[-1], "restarted",
          results["restart"]["schemeDissipation"][-1], "older state",
          results["older"]["schemeDissipation"][-1], "at 0.2 s", D02)
    assert results["restart"]["schemeDissipation"][-1] == pytest.approx(
        Ds[-1], abs=1e-6 * W[-1])
    assert results["older"]["schemeDissipation"][0] == 0
    assert results["older"]["schemeDissipation"][-1] == pytest.approx(
        Ds[-1] - D02, abs=1e-6 * W[-1])
