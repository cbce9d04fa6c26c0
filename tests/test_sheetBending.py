"""Bending stiffness of the sheet (issue 18): entry bending of
membraneProperties, sheetBending family (src/membrane/sheetBending).

The rotation-free basic shell triangle (bending basicShellTriangle) against
closed forms of Kirchhoff plate theory, static answers from the explicit
solver with mass-proportional damping (c = 2 omega_1, run to a kinetic
energy below 1e-6 of the strain energy):

- cantilever strip under its own weight (plane strain, one face wide):
  tip deflection q L^4/(8 D) with D = E t^3/(12 (1 - nu^2)) the
  cylindrical-bending rigidity of the strip (the beam's E I per width for
  plane strain; neo-Hookean, incompressible: D = 4 G t^3/12);
- simply supported square plate under uniform pressure: centre deflection
  against Navier's double series (Timoshenko and Woinowsky-Krieger,
  Theory of plates and shells, section 30), summed here;
- clamped square plate (slow tier): Timoshenko's table 35,
  w = 0.00126 p a^4/D;
- observed order on three meshes (slow tier);
- bending none is the membrane, bit for bit;
- the inflation of the tutorial inflationVerification with bending on
  (a/t = 50): pole heights within the band of the membrane test (slow);
- the large-deflection cantilever under its own weight (q L^3/D = 5)
  against the elastica solved by scipy's solve_bvp, and its order (slow);
- the viscous (Newtonian melt) strip: the tip velocity of creeping flow
  against q L^4/(8 D_eta), D_eta = eta t^3/3 (elastic-viscous
  correspondence).

Small deflections (w/t < 0.01 for the plates, w/L = 0.0045 for the strip)
keep the membrane action and the geometric nonlinearity below 1e-4 of
the answer.
"""

import shutil

import numpy as np
import pytest

from conftest import run_app
from formflow.bendingCases import (  # noqa: E402
    PA, PT, RHO, navier_centre, plate, rect_case, rigidity, run)

# the models of the sheetBending family under test
MODELS = ["basicShellTriangle", "quadraticFit"]

# ---------------------------------------------------------------------------
# Cantilever strip under its own weight
# ---------------------------------------------------------------------------

CL, CB, CT, CG = 0.1, 0.01, 1e-3, 1.0     # length, width, thickness, g


def cantilever_reference():
    return RHO * CG * CT * CL**4 / (8 * rigidity(CT))


def strip_at_rest(env, case_dir, nx, g, model="basicShellTriangle"):
    """The cantilever strip (nx faces, plane strain, one face wide, the
    left end clamped) under gravity g, explicit with the damping
    2 omega_1 run to rest (0.35 s): the case and its log and monitor."""
    D = rigidity(CT)
    omega1 = 1.875**2 * np.sqrt(D / (RHO * CT)) / CL**2
    case = rect_case(case_dir, nx, 1, CL, CB, CT, f"""
clampedPatches (left);
gravity (0 0 -{g});
pressure constant 0;
planeStrainDirection (0 1 0);
damping {2 * omega1};
bending {model};
""", endTime=0.35)
    log, mon = run(env, case)
    # at rest: a residual oscillation of relative amplitude < 1e-3
    assert mon["kineticEnergy"][-1] < 1e-6 * mon["internalEnergy"][-1]
    return case, log, mon


def cantilever(env, tmp_path, nx, model="basicShellTriangle"):
    _, log, mon = strip_at_rest(env, tmp_path / ("cantilever%s%d" % (model,
                                                                   nx)),
                                nx, CG, model)
    # the tip, the largest displacement (its axial part is O(w^2/L))
    return log, mon["maxDisplacement"][-1] / cantilever_reference() - 1, mon


@pytest.mark.parametrize("model", MODELS)
def test_cantilever_own_weight(tmp_path, foam_env, model):
    """Tip deflection within 2% at the default mesh, 20 faces (issue 18;
    measured basicShellTriangle +0.49%, quadraticFit +0.51%: second
    order, see the mesh study).  The bending
    energy is that of its forces: W_ext = U + K + D within 1e-5 of W_ext
    (measured 3.5e-8), and at rest under the dead load U = W_ext/2
    (Clapeyron, linear elastic) within 1e-4 (measured 0.4999963)."""
    log, err, mon = cantilever(foam_env, tmp_path, 20, model)
    W = mon["externalWork"]
    balance = (mon["internalEnergy"] + mon["kineticEnergy"]
               + mon["dissipatedEnergy"])
    assert np.max(np.abs(W - balance)) < 1e-5 * np.max(np.abs(W))
    assert mon["internalEnergy"][-1] / W[-1] == pytest.approx(0.5, abs=1e-4)
    assert "bending %s" % model in log
    assert "clampedEdges clamped (default)" in log
    print("cantilever error", err)
    assert abs(err) < 0.02


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_cantilever_order(tmp_path, foam_env, model):
    """Error and observed order on 10, 20, 40 faces: second order
    (basicShellTriangle: measured +1.9%, +0.49%, +0.12%: orders 1.96,
    1.99, band 1.8 to 2.2; quadraticFit: +1.65%, +0.51%, +0.13%: orders
    1.70, 1.94, band 1.6 to 2.2, the coarse pair short of 2)."""
    errs = [cantilever(foam_env, tmp_path, n, model)[1]
            for n in (10, 20, 40)]
    print("cantilever errors", errs)
    orders = [np.log2(errs[i] / errs[i + 1]) for i in range(2)]
    print("orders", orders)
    assert abs(errs[-1]) < 0.005
    low = {"basicShellTriangle": 1.8, "quadraticFit": 1.6}[model]
    for p in orders:
        assert low < p < 2.2


# ---------------------------------------------------------------------------
# Square plate under uniform pressure
# ---------------------------------------------------------------------------

@pytest.mark.parametrize("model", MODELS)
def test_simply_supported_plate(tmp_path, foam_env, model):
    """Centre deflection against Navier's series within 2% at the
    default mesh, 16 x 16 faces (issue 18; measured basicShellTriangle
    +1.2%; 10 x 10: +3.3%, 20 x 20: +0.77%, second order; quadraticFit
    +0.91%)."""
    p, D, log, mon = plate(foam_env, tmp_path, 16, "simplySupported",
                           model=model)
    assert "clampedEdges simplySupported" in log
    assert mon["kineticEnergy"][-1] < 1e-12 * mon["internalEnergy"][-1]
    ref = navier_centre(p, PA, D)
    # the series itself: Timoshenko's table 8, alpha = 0.00406
    assert ref * D / (p * PA**4) == pytest.approx(0.00406, abs=5e-6)
    err = mon["maxDisplacement"][-1] / ref - 1
    print("simply supported plate error", err)
    assert abs(err) < 0.02


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_plate_order(tmp_path, foam_env, model):
    """Simply supported: 8, 16, 32 faces a side, second order (band 1.7
    to 2.3; measured basicShellTriangle +4.7%, +1.2%, +0.31%: 1.92, 1.98;
    quadraticFit +3.67%, +0.91%, +0.23%: 2.01, 2.00) and the finest
    within 0.5%."""
    errs = []
    for n in (8, 16, 32):
        p, D, log, mon = plate(foam_env, tmp_path, n, "simplySupported",
                               model=model)
        errs.append(mon["maxDisplacement"][-1] / navier_centre(p, PA, D) - 1)
    print("plate errors", errs)
    orders = [np.log2(errs[i] / errs[i + 1]) for i in range(2)]
    print("orders", orders)
    assert abs(errs[-1]) < 0.005
    for o in orders:
        assert 1.7 < o < 2.3


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_clamped_plate(tmp_path, foam_env, model):
    """Clamped edges (ghost triangles): centre deflection against
    Timoshenko's table 35, w = 0.00126 p a^4/D, on 8, 16, 32 faces a side.
    Too soft on coarse meshes (measured basicShellTriangle +31%, +9.0%,
    +2.7%: the clamped edge is the weak point of the face-mean curvature,
    see src/membrane/README.md; quadraticFit, ghost nodes: +25.4%, +6.7%,
    +2.0%), converging with order above 1.6 (measured 1.78, 1.74;
    quadraticFit 1.93, 1.75); the finest within 4%."""
    errs = []
    for n in (8, 16, 32):
        p, D, log, mon = plate(foam_env, tmp_path, n, "clamped", 0.03,
                               model=model)
        errs.append(mon["maxDisplacement"][-1] / (0.00126 * p * PA**4 / D)
                    - 1)
    print("clamped plate errors", errs)
    orders = [np.log2(errs[i] / errs[i + 1]) for i in range(2)]
    print("orders", orders)
    assert abs(errs[-1]) < 0.04
    for o in orders:
        assert o > 1.6


def test_bending_none_is_membrane(tmp_path, foam_env):
    """bending none (the default) gives the membrane of before, bit for
    bit: the monitor of a short plate run without the entry and with
    bending none written."""
    _, _, log_a, mon_a = plate(foam_env, tmp_path, 6, "none", 0.02,
                               bending=False)
    assert "bending none (default)" in log_a
    b = tmp_path / "withEntry"
    b.mkdir()
    for d in ["system", "constant", "0"]:
        shutil.copytree(tmp_path / "plate6none" / d, b / d,
                        ignore=shutil.ignore_patterns("polyMesh", "faMesh"))
    shutil.copytree(tmp_path / "plate6none" / "constant" / "faMesh",
                    b / "constant" / "faMesh",
                    ignore=shutil.ignore_patterns("faceLabels", "faBoundary"))
    props = b / "constant" / "membraneProperties"
    props.write_text(props.read_text() + "bending none;\n")
    log_b, mon_b = run(foam_env, b)
    assert "bending none\n" in log_b
    assert len(mon_a["maxDisplacement"]) > 10
    for k in mon_a:
        assert np.array_equal(mon_a[k], mon_b[k]), k


# ---------------------------------------------------------------------------
# The inflation with bending on
# ---------------------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_inflation_with_bending(tmp_path, foam_env, model):
    """The tutorial inflationVerification (a/t = 50) with bending on: the
    pole heights within the 2% of test_inflation_pole_height."""
    from formflow.foamcase import set_entry
    from test_membrane_inflation import (copy_tutorial, mesh_and_run,
                                         pole_height_errors, read_monitor)
    case = copy_tutorial(tmp_path)
    set_entry(case / "constant" / "membraneProperties", "bending",
              model, add=True)
    log = mesh_and_run(foam_env, case)
    assert "bending %s" % model in log
    errors = pole_height_errors(read_monitor(case), [1000, 3000, 5000])
    print("pole height errors with bending:", errors)
    for pk, e in errors.items():
        assert abs(e) < 0.02, (pk, e)


@pytest.mark.parametrize("model", MODELS)
def test_bending_with_implicit(tmp_path, foam_env, model):
    """The implicit schemes have the bending tangent (issue 18,
    tests/test_sheetBendingImplicit.py): bending with integration
    implicit, which stopped with "needs integration explicit" before,
    runs and its step converges."""
    case = rect_case(tmp_path / "implicit", 4, 1, CL, CB, CT, f"""
clampedPatches (left);
gravity (0 0 -1);
planeStrainDirection (0 1 0);
wrinkling false;
bending {model};
integration implicit;
""", endTime=1e-3)
    for app in ["blockMesh", "makeFaMesh"]:
        run_app(foam_env, [app], case)
    proc = run_app(foam_env, ["membraneFormingFoam"], case, check=False)
    assert proc.returncode == 0
    assert "needs integration explicit" not in proc.stdout
    assert "NOT CONVERGED" not in proc.stdout


# ---------------------------------------------------------------------------
# Large-deflection cantilever (elastica)
# ---------------------------------------------------------------------------

ALPHA = 5.0       # q L^3/D: tip rotation 40 deg, w/L 0.496 (linear: 0.625)


def elastica_tip(alpha):
    """Tip of the inextensible cantilever under its own weight (dead
    load q per length, vertical), s = arc length/L, theta the slope:
    D theta'' = q L^3 (1 - s) cos(theta), theta(0) = 0, theta'(1) = 0
    (moment-free tip); x' = cos(theta), z' = sin(theta).  Solved by
    scipy's collocation (solve_bvp, tolerance 1e-10); returns the tip
    (x/L, z/L) and its slope."""
    from scipy.integrate import solve_bvp
    s = np.linspace(0, 1, 201)

    def f(s, y):
        return np.vstack([y[1], alpha * (1 - s) * np.cos(y[0]),
                          np.cos(y[0]), np.sin(y[0])])

    def bc(ya, yb):
        return np.array([ya[0], yb[1], ya[2], ya[3]])

    y0 = np.zeros((4, s.size))
    y0[2] = s
    sol = solve_bvp(f, bc, s, y0, tol=1e-10, max_nodes=100000)
    assert sol.status == 0, sol.message
    return sol.y[2, -1], sol.y[3, -1], sol.y[0, -1]


def tip_position(case, time):
    """Mean position of the two tip nodes (reference x = L) of the strip
    at a written time, and their reference position."""
    from formflow.foamcase import read_list
    pts = np.asarray(read_list(case / time / "polyMesh" / "points"))
    ref = np.asarray(read_list(case / "constant" / "polyMesh" / "points"))
    tip = (ref[:, 2] > 0.5 * CT) & (ref[:, 0] > CL * (1 - 1e-9))
    assert tip.sum() == 2
    return pts[tip].mean(axis=0), ref[tip].mean(axis=0)


def test_elastica_reference():
    """The collocation solution: its small-load limit is q L^4/(8 D)
    (alpha 0.01: within 1e-5 of alpha/8, the O(alpha^3) geometric term),
    and it does not depend on the collocation grid."""
    x, z, _ = elastica_tip(0.01)
    assert z == pytest.approx(-0.01 / 8, rel=1e-5)
    x, z, th = elastica_tip(ALPHA)
    print("elastica alpha", ALPHA, "tip", x, z, "slope", th)
    assert -0.5 < z < -0.49 and 0.84 < x < 0.85


def elastica_errors(env, tmp_path, nx, model="basicShellTriangle"):
    """The strip of test_cantilever_own_weight (nx faces, plane strain,
    one face wide) under q L^3/D = ALPHA (g = 138.9 m/s2), explicit with
    the damping 2 omega_1 to rest: the relative errors of the tip's
    deflection and of its horizontal draw-in (x/L - 1) against the
    inextensible elastica (elastica_tip)."""
    g = ALPHA * rigidity(CT) / (RHO * CT * CL**3)
    case, log, mon = strip_at_rest(env, tmp_path / ("elastica%s%d"
                                                    % (model, nx)),
                                   nx, g, model)
    xt, zt, _ = elastica_tip(ALPHA)
    p, p0 = tip_position(case, "0.35")
    ez = (p[2] - p0[2]) / (zt * CL) - 1
    ex = (p[0] - p0[0]) / ((xt - 1) * CL) - 1
    print("elastica %d faces: tip" % nx, (p - p0) / CL, "reference",
          xt - 1, zt, "errors deflection", ez, "draw-in", ex)
    return ez, ex


@pytest.mark.parametrize("model", MODELS)
def test_cantilever_elastica(tmp_path, foam_env, model):
    """Large deflection (q L^3/D = 5, tip rotation 40 deg) at the default
    mesh, 20 faces: the tip's deflection and draw-in against the elastica
    within 2 % (issue 18; measured basicShellTriangle +0.40 % and
    +0.51 %, quadraticFit +0.60 % and +0.89 %).  The membrane
    strain is q L/(4 G t) = 4e-5 (inextensible to that); the moment of
    the neo-Hookean sheet is linear in the curvature at that strain (D =
    4 G t^3/12).  At rest: the explicit test's criterion, kinetic energy
    below 1e-6 of the strain energy (measured 3e-18)."""
    ez, ex = elastica_errors(foam_env, tmp_path, 20, model)
    assert abs(ez) < 0.02
    assert abs(ex) < 0.02


@pytest.mark.slow
@pytest.mark.parametrize("model", MODELS)
def test_elastica_order(tmp_path, foam_env, model):
    """10, 20, 40 faces: second order (basicShellTriangle: measured
    deflection +1.49 %, +0.40 %, +0.106 %: orders 1.91, 1.91; draw-in
    +2.04 %, +0.51 %, +0.133 %: 1.99, 1.95; band 1.7 to 2.3), the finest
    within 0.3 %.  quadraticFit: deflection +2.54 %, +0.60 %, +0.069 %
    (orders 2.08, 3.13), draw-in +4.03 %, +0.89 %, +0.097 % (2.19, 3.20):
    not in the asymptotic range at 40 faces (the fit's softening and the
    stabilisation's stiffening, both O(h^2), of opposite signs), band
    1.7 to 3.5."""
    errs = np.array([elastica_errors(foam_env, tmp_path, n, model)
                     for n in (10, 20, 40)])
    orders = np.log2(errs[:-1] / errs[1:])
    print("elastica errors", errs, "orders", orders)
    assert np.all(np.abs(errs[-1]) < 0.003)
    high = {"basicShellTriangle": 2.3, "quadraticFit": 3.5}[model]
    assert np.all((1.7 < orders) & (orders < high))


# ---------------------------------------------------------------------------
# Viscous melt strip under gravity
# ---------------------------------------------------------------------------

VISCOSITY = {
    "Newtonian": "viscosity { model Newtonian; NewtonianCoeffs { eta 1e6; } }",
    # at the plateau: eta0 gammaDot/tauStar < 1e-6 at the strip's rates
    # (below 1e-3 1/s), (1e-6)^0.7 = 6e-5 off eta0
    "Cross": "viscosity { model Cross; CrossCoeffs { eta0 1e6; "
             "tauStar 1e9; n 0.3; } }",
}


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("law", ["Newtonian", "Cross"])
def test_viscous_cantilever_tip_velocity(tmp_path, foam_env, law, model):
    """The strip of test_cantilever_own_weight as a Newtonian melt, or a
    Cross melt at its plateau (sheetModel viscous, eta = 1e6 Pa s,
    thickness incompressible) under
    its own weight, quasiStatic (no inertia: creeping flow).  By the
    elastic-viscous correspondence (E -> 3 eta, incompressible; plane
    strain D = E t^3/(12 (1 - nu^2)) -> D_eta = eta t^3/3) the tip sinks
    at q L^4/(8 D_eta); backward Euler of the first-order (creeping)
    system moves it by exactly that velocity times the step, so the tip
    displacement after 5 steps of 0.01 s over 0.05 s is that velocity,
    within 2 % at 20 faces (the elastic test's band; the discretisation
    is the elastic cantilever's, +0.49 % there; measured +0.487 % for
    both laws; quadraticFit +0.506 %, +0.51 % there).  w/L = 0.0023 at
    the end: the geometric nonlinearity is below 1e-5."""
    eta, g = 1e6, 0.1          # eta0 of both laws
    case = rect_case(tmp_path / "viscous", 20, 1, CL, CB, CT, f"""
clampedPatches (left);
gravity (0 0 -{g});
pressure constant 0;
planeStrainDirection (0 1 0);
sheetModel viscous;
thickness incompressible;
wrinkling false;
bending {model};
integration quasiStatic;
quasiStaticCoeffs {{ deltaT 0.01; maxDeltaT 0.01; }}
""", endTime=0.05, monitor=1)
    (case / "constant" / "materialProperties").write_text(
        (case / "constant" / "materialProperties").read_text().split(
            "hyperelastic")[0]
        + VISCOSITY[law] + "\n")
    log, mon = run(foam_env, case)
    assert "Selecting viscosity model %s\n" % law in log
    v_ref = RHO * g * CT * CL**4 / (8 * eta * CT**3 / 3)
    p, p0 = tip_position(case, "0.05")
    v = -(p[2] - p0[2]) / 0.05
    err = v / v_ref - 1
    print("viscous cantilever: tip velocity", v, "reference", v_ref,
          "error", err)
    assert abs(err) < 0.02
