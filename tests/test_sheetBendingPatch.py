"""Pure-bending patch test of the rotation-free bending (issue 18): the
flat sheet of tests/test_sheetBending.py's plate (0.1 m square, 1 mm
neo-Hookean, D = 4 G t^3/12, free edges) put onto the cylinder of
curvature kappa about y (imposed positions: arc length kept along x, the
chords of the triangles on the cylinder) by applications/test/
sheetBendingPatch, which evaluates the bending model there: its energy,
every face's curvature tensor (file faceCurvature) and the forces.

Exact state: kappa_f = kappa e_x e_x on every face (trace kappa,
determinant 0), energy density D kappa^2/2 (the incompressible plate,
D/2 [(1 - nu) k:k + nu tr(k)^2] with nu = 1/2, is D kappa^2/2 for the
cylinder whatever nu).  Faces on a free edge miss that edge's hinge (no
term: the basic shell triangle's free edge) and are left out; the
interior faces are those without a boundary edge.

- regular quads: exact to round-off (measured 0 on 8 x 8, 16 x 16,
  32 x 32, kappa L = 1: the dihedral angles of the chords are exact);
- quads with the interior nodes moved at random by up to 20 % of the
  face size in x and y: the face curvature is not constant (measured
  trace/kappa - 1 from -0.27 to +0.33, |det|/kappa^2 up to 0.15 on
  16 x 16; -0.30 to +0.46 and 0.15 on 32 x 32): an O(1) error per face,
  linear in the distortion (+-9 %, +-19 %, +-38 % at 5, 10, 20 %, 32 x
  32) and not falling with the mesh size; the energy of the interior
  faces is biased by the variance of that error (+0.10 %, +0.35 %,
  +1.38 % at 5, 10, 20 %: quadratic in the distortion).  The constant
  curvature per face on the distorted mesh is an expected failure
  (xfail, strict: it flags when it starts to pass).

bending quadraticFit (the least-squares quadratic of every face's patch)
passes it: its curvature is exact for a quadratic mid-surface, so on the
distorted meshes the face curvature is constant to O((kappa h)^2) and
falls with second order (test_fit_patch_distorted_order).
"""

import numpy as np
import pytest

from conftest import run_app
from formflow.bendingCases import rect_case, rigidity
from formflow.foamcase import read_list

PL, PTH = 0.1, 1e-3       # side, thickness [m]
KAPPA = 10.0              # [1/m]: kappa L = 1


def patch(env, tmp_path, n, amp, kappa=KAPPA, seed=1,
          model="basicShellTriangle"):
    """The n x n sheet, its interior nodes moved by up to amp face sizes
    in x and y (the same for the two layers of the one-cell mesh), on
    the cylinder: the faceCurvature table and the application's log."""
    case = rect_case(tmp_path / ("patch%s%d_%g" % (model, n, amp)), n, n,
                     PL, PL, PTH, "clampedPatches ();\ngravity (0 0 0);\n"
                     "pressure constant 0;\nbending %s;\n" % model,
                     endTime=1e-6)
    run_app(env, ["blockMesh"], case)
    pf = case / "constant" / "polyMesh" / "points"
    pts = np.asarray(read_list(pf), dtype=float)
    d = PL / n
    rng = np.random.default_rng(seed)
    shift = {}
    for i, p in enumerate(pts):
        if min(p[0], p[1]) > 1e-9 and max(p[0], p[1]) < PL - 1e-9:
            key = (round(p[0] / d), round(p[1] / d))
            if key not in shift:
                shift[key] = rng.uniform(-amp, amp, 2) * d
            pts[i, :2] += shift[key]
    text = pf.read_text()
    head = text[:text.index("\n%d\n(" % len(pts))]
    pf.write_text(head + "\n%d\n(\n" % len(pts)
                  + "\n".join("(%.15g %.15g %.15g)" % tuple(p) for p in pts)
                  + "\n)\n")
    run_app(env, ["makeFaMesh"], case)
    log = run_app(env, ["sheetBendingPatch", "-kappa", str(kappa)],
                  case).stdout
    return np.loadtxt(case / "faceCurvature"), log


def interior_errors(F, kappa=KAPPA):
    """Trace/kappa - 1, |det|/kappa^2 of the interior faces and their
    energy over D kappa^2 A/2 - 1."""
    inner = F[:, 0] == 0
    A, kxx, kxy, kyy = F[inner, 1], F[inner, 2], F[inner, 3], F[inner, 4]
    tr = kxx + kyy
    D = rigidity(PTH)
    w = D / 4 * (kxx**2 + 2 * kxy**2 + kyy**2 + tr**2)
    return (tr / kappa - 1, np.abs(kxx * kyy - kxy**2) / kappa**2,
            (w * A).sum() / (D * kappa**2 * A.sum() / 2) - 1)


def test_patch_regular(tmp_path, foam_env):
    """Regular 8 x 8 quads: every interior face has kappa e_x e_x and the
    energy D kappa^2 A/2 to round-off (1e-10); the log's energy is the
    interior faces' plus the free-edge faces' (which carry half the
    curvature across x: trace kappa/2)."""
    F, log = patch(foam_env, tmp_path, 8, 0.0)
    tr, det, eW = interior_errors(F)
    print("regular: trace", tr.min(), tr.max(), "det", det.max(), "W", eW)
    assert (F[:, 0] == 0).sum() == 36
    assert np.abs(tr).max() < 1e-10 and det.max() < 1e-10
    assert abs(eW) < 1e-10
    edge = F[:, 0] == 1
    assert (F[edge, 2] + F[edge, 4]).min() == pytest.approx(KAPPA / 2,
                                                            rel=1e-10)
    assert "bending energy" in log


def test_patch_irregular_energy(tmp_path, foam_env):
    """Interior nodes moved by up to 20 % of the face size (16 x 16): the
    energy of the interior faces within 2 % of D kappa^2 A/2 (measured
    +0.99 %) and every face's curvature error below 0.5 (measured trace
    -0.27 to +0.33 of kappa, |det| 0.15 kappa^2): the measured state of
    the distorted mesh (module docstring), a band, not an exact test."""
    F, _ = patch(foam_env, tmp_path, 16, 0.2)
    tr, det, eW = interior_errors(F)
    print("irregular: trace", tr.min(), tr.max(), "det", det.max(), "W", eW)
    assert abs(eW) < 0.02
    assert np.abs(tr).max() < 0.5 and det.max() < 0.25


def test_patch_irregular_distortion_linear(tmp_path, foam_env):
    """The face curvature error is linear in the distortion (16 x 16, 5 %
    and 10 % of the face size, the same random directions): ratio of the
    largest trace errors 2 within 15 % (measured 2.12).  (The energy bias
    is small against the sampling at these distortions on 16 x 16:
    measured -0.010 % and +0.13 %; on 32 x 32 +0.10 %, +0.35 %.)"""
    e = [interior_errors(patch(foam_env, tmp_path, 16, a)[0])
         for a in (0.05, 0.1)]
    r_tr = np.abs(e[1][0]).max() / np.abs(e[0][0]).max()
    print("distortion ratio: trace", r_tr, "energy", e[0][2], e[1][2])
    assert r_tr == pytest.approx(2, rel=0.15)


@pytest.mark.parametrize("model", [
    pytest.param("basicShellTriangle", marks=pytest.mark.xfail(
        strict=True, reason="the basic shell triangle's face curvature is "
        "not constant on a distorted mesh (issue 18: O(1) per face, linear "
        "in the distortion)")),
    "quadraticFit"])
def test_patch_irregular_constant_curvature(tmp_path, foam_env, model):
    """The classical patch test on the distorted mesh: constant
    curvature on every interior face within 1 % (quadraticFit: measured
    trace -0.105 % .. -0.065 %, |det| 8.7e-5 kappa^2)."""
    F, _ = patch(foam_env, tmp_path, 16, 0.2, model=model)
    tr, det, _ = interior_errors(F)
    assert np.abs(tr).max() < 0.01 and det.max() < 1e-4


# ---------------------------------------------------------------------------
# quadraticFit: the least-squares quadratic of every face's patch
# ---------------------------------------------------------------------------

def test_fit_patch_distorted_order(tmp_path, foam_env):
    """bending quadraticFit on the distorted meshes (interior nodes moved
    by up to 20 % of the face size) of 8 x 8, 16 x 16, 32 x 32 faces: the
    fit is exact for a quadratic mid-surface, the chords on the cylinder
    are quadratic to O(kappa^3 X^4), so the face curvature is constant to
    O((kappa h)^2), h = L/n:
    - every interior face: |trace/kappa - 1| < 0.5 (kappa h)^2 (measured
      0.25, 0.27, 0.27 (kappa h)^2) and |det|/kappa^2 < 0.05 (kappa h)^2
      (measured 0.010, 0.022, 0.024);
    - the largest trace error and the interior faces' energy error fall
      with second order: band 1.7 to 2.3 (measured trace 3.9e-3,
      1.05e-3, 2.6e-4: 1.89, 2.00; energy -6.7e-3, -1.7e-3, -4.3e-4:
      1.98, 2.00);
    - the regular 8 x 8 mesh within the same band (measured trace
      -3.25e-3 = 0.21 (kappa h)^2 on every face)."""
    F, _ = patch(foam_env, tmp_path, 8, 0.0, model="quadraticFit")
    tr, det, _ = interior_errors(F)
    assert np.abs(tr).max() < 0.5 * (KAPPA * PL / 8)**2
    trs, eWs = [], []
    for n in (8, 16, 32):
        F, log = patch(foam_env, tmp_path, n, 0.2, model="quadraticFit")
        assert "bending quadraticFit" in log
        tr, det, eW = interior_errors(F)
        kh2 = (KAPPA * PL / n)**2
        print("quadraticFit %d: trace" % n, tr.min(), tr.max(), "det",
              det.max(), "W", eW, "per (kappa h)^2",
              np.abs(tr).max() / kh2, det.max() / kh2)
        assert np.abs(tr).max() < 0.5 * kh2
        assert det.max() < 0.05 * kh2
        trs.append(np.abs(tr).max())
        eWs.append(abs(eW))
    for e in (trs, eWs):
        orders = np.log2(np.array(e[:-1]) / np.array(e[1:]))
        print("orders", orders)
        assert np.all((1.7 < orders) & (orders < 2.3))
