"""Implicit and quasi-static integration of membraneFormingFoam (issue 14).

The entry integration of constant/membraneProperties (explicit, the
default | implicit | quasiStatic, or a table of (time scheme)) under the
existing verifications of the explicit scheme, with their bands:

- free inflation of the clamped Mooney-Rivlin disc against the independent
  axisymmetric shooting reference (formflow.membraneReference), within 2%
  (the band of test_membrane_inflation.py), under implicit, and under
  quasiStatic after an implicit start (the switch of scheme at a time);
- the energy balance W_ext = U + K + D within 2% (same band);
- the gravity sag against the dead-load reference within 2% (same band);
- Newton's quadratic convergence from the logged residual sequences;
- volume control (the bordered system) past the pressure maximum of a
  neo-Hookean disc, under implicit and quasiStatic, against the shooting
  p(H) curve within 3% (the band of the explicit test), its restart past
  the maximum; pressure control cannot pass the maximum (a runaway);
- a restart from a write time under implicit continues the run with the
  saved adaptive step (and an older state without it still restarts);
- every linear solver (linearSolver) gives the default run's result;
- explicit stays the default and is unchanged by naming it;
- bad input: an unknown scheme, linear solver or contact, a Newton failure
  at the smallest step.
"""

import re
import shutil

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import run_app
from formflow.foamcase import get_entry, set_entry  # noqa: E402
from formflow.membraneReference import (H0, reference_pole_height,  # noqa: E402
                                        reference_pressure_curve)
from scipy.interpolate import CubicSpline
from test_membrane_inflation import (copy_tutorial,  # noqa: E402
                                     energy_balance_error, mesh_and_run,
                                     pole_height_errors, read_monitor)

NEWTON_RE = re.compile(
    r"^(implicit|quasiStatic): t = (\S+) dt = (\S+) Newton (\d+)"
    r"( NOT CONVERGED)? \|R\| =([^(]*)\(tol (\S+),", re.M)


def newton_steps(log):
    """[(scheme, t, dt, iterations, converged, residuals, tol)]"""
    out = []
    for m in NEWTON_RE.finditer(log):
        out.append((m.group(1), float(m.group(2)), float(m.group(3)),
                    int(m.group(4)), m.group(5) is None,
                    [float(r) for r in m.group(6).split()],
                    float(m.group(7))))
    return out


def implicit_case(tmp_path, name, integration, coeffs, endTime=None):
    case = copy_tutorial(tmp_path, name)
    props = case / "constant" / "membraneProperties"
    with open(props, "a") as f:
        f.write("\nintegration %s;\n%s\n" % (integration, coeffs))
    cd = case / "system" / "controlDict"
    # a monitor line every step: the implicit steps are few
    text = cd.read_text().replace("writeInterval   10;", "writeInterval   1;")
    cd.write_text(text)
    if endTime is not None:
        set_entry(cd, "endTime", endTime)
    return case


@pytest.fixture(scope="module")
def implicit_inflation(tmp_path_factory, foam_env):
    case = implicit_case(tmp_path_factory.mktemp("implicit"), "case",
                         "implicit",
                         "implicitCoeffs { deltaT 0.01; maxDeltaT 0.02; }")
    log = mesh_and_run(foam_env, case)
    return case, log, read_monitor(case)


def test_implicit_inflation_pole_height(implicit_inflation):
    case, log, mon = implicit_inflation
    assert "Selecting sheet integration implicit" in log
    steps = newton_steps(log)
    assert steps and all(s[4] for s in steps)
    # the whole 1.2 s in steps of 0.01-0.02 s (the explicit run takes
    # thousands)
    assert len(steps) < 150
    errors = pole_height_errors(mon, [1000, 3000, 5000])
    print("implicit pole height errors:", errors, len(steps), "steps")
    # 2%: the band of the explicit scheme (test_membrane_inflation.py;
    # measured there -1.8% at 1000 Pa, -0.6% above; implicit -1.96% to
    # -0.6%, the same damped dynamics)
    for pk, e in errors.items():
        assert abs(e) < 0.02, (pk, e)


def test_implicit_inflation_energy_balance(implicit_inflation):
    case, log, mon = implicit_inflation
    err = energy_balance_error(mon, final=True)
    print("implicit energy balance error", err)
    W = mon["externalWork"]
    # 2%, as the explicit scheme (issue 4); average acceleration adds no
    # numerical dissipation of its own for a linear system
    assert err < 0.02
    assert mon["dissipatedEnergy"][-1] > 0.01 * W[-1]


def test_newton_quadratic_convergence(implicit_inflation):
    """Near the solution the residual falls quadratically: with e_k =
    |R_k|/|R_0|, log e_(k+1)/log e_k -> 2 (a linear rate rho gives
    1 + log rho/log e_k -> 1).  The last ratio of every step of at least
    four iterations whose last residual is above the round-off floor
    (1e-3 of the tolerance)."""
    case, log, mon = implicit_inflation
    ratios = []
    for scheme, t, dt, it, ok, res, tol in newton_steps(log):
        if it < 4 or res[-1] < 1e-3 * tol:
            continue
        e = np.array(res) / res[0]
        ratios.append(np.log(e[-1]) / np.log(e[-2]))
    print("log ratios", np.round(ratios, 2))
    assert len(ratios) >= 3
    assert 1.6 < np.median(ratios) < 3.0


def test_quasi_static_inflation_after_switch(tmp_path, foam_env):
    """quasiStatic from 0.2 s (1400 Pa), after an implicit start: a flat
    unstressed membrane has no stiffness across its plane, the static
    problem at p > 0 starts singular there; the dynamic scheme's mass
    carries it off the plane.  The pole height against the reference on
    the ramp above the switch and at the hold within 2%."""
    case = implicit_case(
        tmp_path, "qs", "((0 implicit) (0.2 quasiStatic))",
        "implicitCoeffs { deltaT 0.005; maxDeltaT 0.01; }\n"
        "quasiStaticCoeffs { deltaT 0.01; maxDeltaT 0.05; }")
    log = mesh_and_run(foam_env, case)
    assert "Time = 0.2: sheet integration switches to quasiStatic" in log
    steps = newton_steps(log)
    qs = [s for s in steps if s[0] == "quasiStatic"]
    assert qs and all(s[4] for s in qs)
    assert min(s[1] for s in qs) > 0.2
    mon = read_monitor(case)
    errors = pole_height_errors(mon, [3000, 5000])
    print("quasiStatic pole height errors:", errors, len(qs), "steps")
    for pk, e in errors.items():
        assert abs(e) < 0.02, (pk, e)
    # without inertia no kinetic energy is made: a static state
    assert mon["kineticEnergy"][-1] < 1e-6 * mon["internalEnergy"][-1]


def test_gravity_sag_implicit(tmp_path, foam_env):
    """test_membrane_inflation.test_gravity_sag under implicit: the sag
    under g = 300 m/s2 against the dead-load reference within 2%."""
    g = 300.0
    case = implicit_case(tmp_path, "sag", "implicit",
                         "implicitCoeffs { deltaT 0.005; maxDeltaT 0.02; }",
                         endTime=0.6)
    props = case / "constant" / "membraneProperties"
    del FoamFile(props)["pressure"]
    set_entry(props, "gravity", "(0 0 %g)" % -g)
    log = mesh_and_run(foam_env, case)
    mon = read_monitor(case)
    assert mon["enclosedVolume"][-1] < 0
    assert mon["kineticEnergy"][-1] < 1e-6 * mon["internalEnergy"][-1]
    Hsim = mon["maxDisplacement"][-1]
    Href = reference_pole_height(0.0, w=1200 * H0 * g)
    print("implicit sag", Hsim, Href, Hsim / Href - 1)
    assert Hsim == pytest.approx(Href, rel=0.02)


def restart_copy(tmp_path, full, name):
    case = tmp_path / name
    shutil.copytree(full, case, ignore=shutil.ignore_patterns(
        "postProcessing", "0.8", "1", "1.2", "log*"))
    set_entry(case / "system" / "controlDict", "startFrom", "latestTime")
    return case


def test_implicit_restart(tmp_path, foam_env, implicit_inflation):
    """Restart at the write time 0.6 under implicit.  The schemes keep no
    state of their own (the acceleration comes from the equation of
    motion) but the adaptive step, which the restart state holds
    (integrationDeltaT): the restarted run takes the steps of the
    uninterrupted one after 0.6, value for value, and its pole height at
    1.2 s agrees within 1e-4 (the band before the step was saved); its
    nodes within 1e-12 m (the state is written at 17 digits, the restart
    repeats the arithmetic up to the round-off of the time, 1.2 - 1.18:
    measured 7e-17 m on positions of 0.1 m)."""
    full, log, mon = implicit_inflation
    state = (full / "0.6" / "uniform" / "membraneState").read_text()
    assert "integrationDeltaT" in state
    case = restart_copy(tmp_path, full, "restart")
    log2 = run_app(foam_env, ["membraneFormingFoam"], case).stdout
    assert "Selecting sheet integration implicit" in log2
    assert "from the restart state" in log2
    after = [(s[1], s[2]) for s in newton_steps(log) if s[1] > 0.6 + 1e-9]
    steps2 = [(s[1], s[2]) for s in newton_steps(log2)]
    print("steps after 0.6: uninterrupted", after[:3], "restarted",
          steps2[:3])
    assert steps2[0][1] == after[0][1]
    assert steps2 == after
    H = mon["maxDisplacement"][-1]
    mon2 = read_monitor_from(case, "0.6")
    print("restart", mon2["maxDisplacement"][-1], H)
    assert mon2["maxDisplacement"][-1] == pytest.approx(H, rel=1e-4)
    dx = np.abs(final_points(case) - final_points(full)).max()
    print("restart: largest node difference at 1.2 s", dx, "m")
    assert dx < 1e-12


def final_points(case):
    from formflow.foamcase import read_list as read_points
    return np.asarray(read_points(case / "1.2" / "polyMesh" / "points"),
                      dtype=float)


def test_implicit_restart_older_state(tmp_path, foam_env,
                                      implicit_inflation):
    """A state written before integrationDeltaT (the entry removed) still
    restarts: at the first step deltaT 0.01 (the former behaviour), the
    pole height at 1.2 s within 1e-4 of the uninterrupted run."""
    full, log, mon = implicit_inflation
    case = restart_copy(tmp_path, full, "older")
    f = case / "0.6" / "uniform" / "membraneState"
    lines = f.read_text().splitlines(keepends=True)
    kept = [ln for ln in lines if not ln.startswith("integrationDeltaT")]
    assert len(kept) == len(lines) - 1
    f.write_text("".join(kept))
    log2 = run_app(foam_env, ["membraneFormingFoam"], case).stdout
    assert "no integrationDeltaT in the restart state" in log2
    first = newton_steps(log2)[0]
    assert first[1] == pytest.approx(0.61)
    H = mon["maxDisplacement"][-1]
    mon2 = read_monitor_from(case, "0.6")
    assert mon2["maxDisplacement"][-1] == pytest.approx(H, rel=1e-4)


# The linear solvers (entry linearSolver, the sparseSolver family) and
# the factorisation each logs on the Newton lines
LINEAR_SOLVERS = [("direct", "LDLT"), ("LDLT", "LDLT"), ("LU", "LU"),
                  ("BiCGSTAB", "BiCGSTAB"), ("CG", "CG")]


@pytest.mark.parametrize("solver,used", LINEAR_SOLVERS)
def test_linear_solvers(tmp_path, foam_env, implicit_inflation, solver,
                        used):
    """The implicit inflation with each linear solver: every step
    converged, the pole height against the shooting reference within
    the 2% band of the default run, and its nodes at 1.2 s within 1e-9 m
    of the default (direct) run: every solver converges Newton to the
    same tolerance, 1e-8 of the force scale, about 1e-9 m of the 0.065 m
    pole height; the iterative ones solve to 1e-12 (measured: at most
    7.8e-17 m, round-off; direct is the default run itself).  The log
    names the solver of each step's last solve: LDLT for direct here
    (the tangent symmetric to 1e-10)."""
    case = implicit_case(
        tmp_path, solver, "implicit",
        "implicitCoeffs { deltaT 0.01; maxDeltaT 0.02; linearSolver %s; }"
        % solver)
    log = mesh_and_run(foam_env, case)
    assert "linearSolver %s" % solver in log
    steps = newton_steps(log)
    assert steps and all(s[4] for s in steps)
    assert all(", %s) solve" % used in ln for ln in log.splitlines()
               if ln.startswith("implicit: t ="))
    mon = read_monitor(case)
    errors = pole_height_errors(mon, [1000, 3000, 5000])
    print(solver, "pole height errors", errors, len(steps), "steps")
    for pk, e in errors.items():
        assert abs(e) < 0.02, (pk, e)
    dx = np.abs(final_points(case)
                - final_points(implicit_inflation[0])).max()
    print(solver, "largest node difference to direct", dx, "m")
    assert dx < 1e-9


def test_unknown_linear_solver(tmp_path, foam_env):
    """An unknown linearSolver stops naming the file, the entry and the
    valid solvers."""
    case = implicit_case(
        tmp_path, "badSolver", "implicit",
        "implicitCoeffs { deltaT 0.01; linearSolver GMRES; }")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "GMRES" in log
    assert "linearSolver" in log
    assert "membraneProperties" in log
    for name in ("direct", "LDLT", "LU", "BiCGSTAB", "CG"):
        assert name in log


def read_monitor_from(case, start):
    from formflow.studies import load_dat
    return load_dat(case / "postProcessing" / "membrane" / start
                    / "membrane.dat")


def test_explicit_is_the_default(tmp_path, foam_env):
    """integration explicit names the default: the same files, bit for
    bit (the explicit step is today's central difference)."""
    runs = []
    # the second case's membraneProperties ends with
    #     integration explicit;
    for name, extra in [("default", ""), ("named", "integration explicit;")]:
        case = copy_tutorial(tmp_path, name)
        props = case / "constant" / "membraneProperties"
        with open(props, "a") as f:
            f.write("\n" + extra + "\n")
        set_entry(case / "system" / "controlDict", "endTime", 0.02)
        set_entry(case / "system" / "controlDict", "writeInterval", 0.02)
        log = mesh_and_run(foam_env, case)
        assert "Selecting sheet integration explicit" in log
        runs.append(case)
    for f in ["polyMesh/points", "h", "sigma1"]:
        a = (runs[0] / "0.02" / f).read_bytes()
        b = (runs[1] / "0.02" / f).read_bytes()
        assert a == b, f


def test_unknown_scheme(tmp_path, foam_env):
    case = copy_tutorial(tmp_path)
    with open(case / "constant" / "membraneProperties", "a") as f:
        f.write("\nintegration semiImplicit;\n")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "semiImplicit" in log
    assert "integration" in log
    assert "membraneProperties" in log
    assert "implicit" in log and "quasiStatic" in log


def test_newton_failure_at_min_step(tmp_path, foam_env):
    """One Newton iteration allowed, a tolerance no step reaches and the
    smallest step equal to the first: the run stops naming the entry and
    keeps the last good time (the start)."""
    case = implicit_case(
        tmp_path, "fail", "implicit",
        "implicitCoeffs { deltaT 0.01; minDeltaT 0.005; maxIterations 1; "
        "tolerance 1e-30; displacementTolerance 1e-30; }")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "implicitCoeffs/minDeltaT" in log
    assert "the last good time is 0 (the start time)" in log
    assert "NOT CONVERGED" in log
    assert not (case / "0.2").exists()


def test_unknown_contact(tmp_path, foam_env):
    """An unknown contact (the implicitContact family) stops naming the
    file, the entry and the valid models."""
    case = implicit_case(
        tmp_path, "badContact", "implicit",
        "implicitCoeffs { deltaT 0.01; contact glue; }")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "glue" in log
    assert "contact" in log
    assert "membraneProperties" in log
    assert "kinematic" in log and "penalty" in log


def plate_implicit(tmp_path, foam_env, contact, law):
    """test_membrane_inflation.test_contact_plate under implicit: the
    square patch inflated onto a flat plate 10 mm above it.  Returns the
    case, the highest point above the plate [m], the monitor and the
    energy balance error with the contact work."""
    from test_membrane_inflation import last_time, plate_stl, square_case
    from formflow.foamcase import read_list as read_points
    zPlate = H0 + 0.01
    mu = "mu 0.3;" if law == "Coulomb" else ""
    case = square_case(
        tmp_path, law,
        "clampedPatches (edges);\n"
        "pressure table ((0 0) (0.2 20000) (0.3 20000));\n"
        "damping 200;\n"
        "integration implicit;\n"
        "implicitCoeffs { deltaT 0.002; maxDeltaT 0.01; contact %s; }\n"
        "tools { plate { file plate.stl; contactLaw %s; %s "
        "searchDistance 0.05; } }\n" % (contact, law, mu),
        tools={"plate.stl": plate_stl(zPlate, -1)})
    log = mesh_and_run(foam_env, case)
    assert "contact %s" % contact in log
    steps = newton_steps(log)
    print(contact, law, len(steps), "steps",
          sum(1 for s in steps if not s[4]), "cut")
    pts = np.asarray(read_points(case / last_time(case) / "polyMesh"
                                 / "points"), dtype=float)
    above = pts[:, 2].max() - zPlate
    mon = read_monitor(case)
    err = energy_balance_error(mon)
    print(contact, law, "highest point above the plate", above,
          "energy balance error", err)
    return case, above, mon, err


CONTACTS = [("kinematic", "Coulomb"), ("penalty", "frictionless"),
            ("penalty", "Coulomb")]


@pytest.mark.parametrize("contact,law", CONTACTS)
def test_contact_plate_implicit(tmp_path, foam_env, contact, law):
    """No node above the plate (kinematic: to 1e-9 m as explicit; penalty:
    to its penetrationTolerance 1e-5 m; measured -5e-6, 2.3e-6, 1.6e-6
    m) and part of the sheet in contact (0.2, the explicit test's)."""
    case, above, mon, err = plate_implicit(tmp_path, foam_env, contact, law)
    assert above <= (1e-9 if contact == "kinematic" else 1e-5)
    assert mon["contactFraction"][-1] > 0.2


@pytest.mark.xfail(strict=True, reason=(
    "issue 14 open: the implicit contact's energy is not balanced "
    "(measured: kinematic 57x W, penalty frictionless 7.7 %, Coulomb "
    "11 %: the kinematic contact work assumes the explicit half-step "
    "velocities; the penalty spring energy and the scheme's own "
    "dissipation at impact are not reported)"))
@pytest.mark.parametrize("contact,law", CONTACTS)
def test_contact_plate_implicit_energy(tmp_path, foam_env, contact, law):
    """The energy balance with the contact work within 5% (the band of
    the explicit test)."""
    case, above, mon, err = plate_implicit(tmp_path, foam_env, contact, law)
    assert err < 0.05


# ---------------------------------------------------------------------------
# Volume control: the bordered Newton system (pressure as an unknown)
# ---------------------------------------------------------------------------

def volume_controlled_case(tmp_path, name, integration, coeffs):
    """test_membrane_inflation.test_volume_control_past_maximum's case: the
    neo-Hookean disc (C10 = 1.2e5 Pa) inflated by the volume table
    0 -> 0.004 m3 over 2 s, held to 2.2 s."""
    case = implicit_case(tmp_path, name, integration, coeffs, endTime=2.2)
    props = case / "constant" / "membraneProperties"
    del FoamFile(props)["pressure"]
    set_entry(props, "volume", "table ((0 0) (2 0.004) (2.2 0.004))",
              add=True)
    card = case / "constant" / "materialProperties"
    set_entry(card, "C10", "1.2e5", nested=True)
    set_entry(card, "C01", "0", nested=True)
    return case


def check_volume_control_past_maximum(mon, label):
    """The bands of test_volume_control_past_maximum (explicit), with the
    place of the maximum in time (the implicit steps are not uniform)."""
    p, H, V = mon["pressure"], mon["maxDisplacement"], mon["enclosedVolume"]
    t = mon["time"]
    target = np.interp(t, [0, 2, 2.2], [0, 0.004, 0.004])
    verr = np.max(np.abs(V - target))
    # the explicit band 1e-3 of the final volume; the constraint row of
    # the bordered system holds V = V(t) to the Newton tolerance
    assert verr < 1e-3 * 0.004
    # a pressure maximum inside the run (30-90% of it), then a fall of
    # at least 2%
    imax = np.argmax(p)
    assert 0.3 * 2.2 < t[imax] < 0.9 * 2.2
    assert p[-1] < 0.98 * p[imax]
    # the pressure rises before the maximum and falls after it
    # the pressure rises before the maximum and falls after it, above
    # 10% of the maximum: before, the start from rest (the volume rate
    # jumps to 0.002 m3/s at t = 0, a flat disc without stiffness across
    # its plane) leaves a decaying oscillation of period 2 dt in the
    # pressure, Newmark's multiplier of a position constraint (measured
    # under implicit: down to -88 Pa, 1% of the maximum, gone by 0.1 s)
    istart = np.argmax(p > 0.1 * p[imax])
    assert imax - istart > 10
    assert np.all(np.diff(p[istart: imax + 1]) > 0)
    assert p.min() > -0.02 * p[imax]
    assert np.all(np.diff(p[imax:]) < 0.01 * p[imax])
    Href, Pref = reference_pressure_curve(
        1.2e5, 0.0, np.linspace(1.02, 3.2, 24))
    pref = CubicSpline(Href, Pref)
    assert Href[-1] > H[-1]
    errs = {}
    for Hk in [0.05, 0.08, 0.11, H[-1]]:
        i = np.argmin(np.abs(H - Hk))
        errs[Hk] = p[i] / pref(H[i]) - 1
    print(label, "volume error", verr / 0.004, "pressure errors", errs,
          "max p", p[imax], "at t", t[imax], "reference max", Pref.max(),
          "final p", p[-1])
    # 3%: the band of the explicit test (the coarse-mesh error)
    for Hk, e in errs.items():
        assert abs(e) < 0.03, (Hk, e)
    assert p[imax] == pytest.approx(Pref.max(), rel=0.03)


@pytest.fixture(scope="module")
def implicit_volume_control(tmp_path_factory, foam_env):
    case = volume_controlled_case(
        tmp_path_factory.mktemp("volume"), "vc", "implicit",
        "implicitCoeffs { deltaT 0.01; maxDeltaT 0.02; }")
    log = mesh_and_run(foam_env, case)
    return case, log, read_monitor(case)


def test_volume_control_past_maximum_implicit(implicit_volume_control):
    """Volume control under implicit (the bordered system): the pressure
    rises, peaks and falls along the shooting reference p(H) (within the
    explicit test's 3%), the volume follows its table, and Newton
    converges in every step, also through the pressure maximum where the
    tangent at fixed pressure loses its stiffness."""
    case, log, mon = implicit_volume_control
    assert "Volume control" in log
    steps = newton_steps(log)
    assert steps and all(s[4] for s in steps)
    its = [s[3] for s in steps]
    print("implicit volume control:", len(steps), "steps, Newton",
          np.mean(its), "mean", max(its), "max")
    check_volume_control_past_maximum(mon, "implicit")


def test_volume_control_restart(tmp_path, foam_env,
                                implicit_volume_control):
    """The pressure of volume control is restart state (the loads' p):
    a restart at 1.6 s, past the maximum, takes the uninterrupted run's
    steps and ends at its pressure within 1e-9 (the state is written at
    17 digits; the restart repeats the arithmetic up to round-off)."""
    full, log, mon = implicit_volume_control
    case = tmp_path / "vcrestart"
    shutil.copytree(full, case, ignore=shutil.ignore_patterns(
        "postProcessing", "1.8", "2", "2.2", "log*"))
    set_entry(case / "system" / "controlDict", "startFrom", "latestTime")
    log2 = run_app(foam_env, ["membraneFormingFoam"], case).stdout
    after = [(s[1], s[2]) for s in newton_steps(log) if s[1] > 1.6 + 1e-9]
    steps2 = [(s[1], s[2]) for s in newton_steps(log2)]
    assert steps2 == after
    mon2 = read_monitor_from(case, "1.6")
    print("volume control restart: p at 2.2 s", mon2["pressure"][-1],
          mon["pressure"][-1])
    assert mon2["pressure"][-1] == pytest.approx(mon["pressure"][-1],
                                                 rel=1e-9)


def test_volume_control_past_maximum_quasi_static(tmp_path, foam_env):
    """The same under quasiStatic after an implicit start to 0.2 s (the
    flat unstressed disc has no stiffness across its plane): past the
    maximum the static tangent at fixed pressure is indefinite, the
    bordered system is not."""
    case = volume_controlled_case(
        tmp_path, "vcqs", "((0 implicit) (0.2 quasiStatic))",
        "implicitCoeffs { deltaT 0.005; maxDeltaT 0.01; }\n"
        "quasiStaticCoeffs { deltaT 0.01; maxDeltaT 0.02; }")
    log = mesh_and_run(foam_env, case)
    steps = newton_steps(log)
    qs = [s for s in steps if s[0] == "quasiStatic"]
    assert qs and all(s[4] for s in qs)
    its = [s[3] for s in qs]
    print("quasiStatic volume control:", len(qs), "steps, Newton",
          np.mean(its), "mean", max(its), "max")
    check_volume_control_past_maximum(read_monitor(case), "quasiStatic")


def test_pressure_control_cannot_pass_maximum_implicit(tmp_path, foam_env):
    """The same disc under pressure control, ramped to 9.5 kPa (above the
    reference maximum 9.02 kPa): no equilibrium exists above the maximum,
    the implicit run snaps through (the pole height runs away once the
    ramp passes the maximum) and stops at minDeltaT keeping the last good
    time; the volume control above passes the same maximum."""
    case = implicit_case(tmp_path, "pc", "implicit",
                         "implicitCoeffs { deltaT 0.01; maxDeltaT 0.02; }",
                         endTime=2.2)
    props = case / "constant" / "membraneProperties"
    set_entry(props, "pressure", "table ((0 0) (2 9500) (2.2 9500))")
    card = case / "constant" / "materialProperties"
    set_entry(card, "C10", "1.2e5", nested=True)
    set_entry(card, "C01", "0", nested=True)
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "implicitCoeffs/minDeltaT" in log
    assert "the last good time is" in log
    mon = read_monitor(case)
    p, H = mon["pressure"], mon["maxDisplacement"]
    Href, Pref = reference_pressure_curve(
        1.2e5, 0.0, np.linspace(1.02, 3.2, 24))
    # the runaway: beyond the reference curve's largest pole height
    # (pole stretch 3.2), first reached above the maximum pressure
    run = np.argmax(H > Href[-1])
    assert H[run] > Href[-1]
    print("pressure control: runaway at p", p[run], "reference max",
          Pref.max(), "last H", H[-1])
    assert 0.98 * Pref.max() < p[run] < 9500
    assert H[-1] > 10 * Href[-1]
