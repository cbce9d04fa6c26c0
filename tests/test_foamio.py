"""formflow.foamcase's readers of OpenFOAM files (foamlib): the same tiny
case written ascii and binary by OpenFOAM itself must read the same, and
the values must be those of the mesh (independent closed forms: cell
centres and volumes of a graded box) or those written.

Scalar, vector, symmTensor and tensor fields (internal and boundary
values), points, owner, neighbour and faces read in both formats (foamlib
1.7.10 gives a binary faceCompactList as offsets and connectivity;
read_list splits it into faces); so do the finite-area fields (area
scalar and symmTensor) and moved points of a membraneFormingFoam run."""

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import run_app, write_foam_dict

from formflow.foamcase import (read_boundary, read_field, read_list,  # noqa: E402
                               set_entry, get_entry)
from formflow.membraneReference import H0  # noqa: E402  (square_case's h0)

BLOCKMESH = """
vertices ((0 0 0) (3 0 0) (3 2 0) (0 2 0) (0 0 1) (3 0 1) (3 2 1) (0 2 1));
blocks (hex (0 1 2 3 4 5 6 7) (3 2 1) simpleGrading (1 3 1));
boundary
(
    walls { type wall; faces ((0 4 7 3) (1 2 6 5)); }
    rest  { type patch; faces ((0 1 5 4) (3 7 6 2) (0 3 2 1) (4 5 6 7)); }
);
"""

CONTROL = """application blockMesh;
startFrom startTime; startTime 0; stopAt endTime; endTime 1; deltaT 1;
writeControl timeStep; writeInterval 1;
writeFormat %s; writePrecision 17; writeCompression off;
"""

SCHEMES = """ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes { default none; }
laplacianSchemes { default none; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""

S_VALUES = np.array([[1, 2, 3, 4, 5, 6], [1.5, 2, 3, 4, 5, 6],
                     [1, 2.5, 3, 4, 5, 6], [1, 2, 3.5, 4, 5, 6],
                     [1, 2, 3, 4.5, 5, 6], [1, 2, 3, 4, 5, 6.125]])

S_FIELD = """dimensions [0 0 0 0 0 0 0];
internalField nonuniform List<symmTensor> 6
(
%s
);
boundaryField
{
    walls { type fixedValue; value uniform (1 0 0 1 0 1); }
    rest  { type zeroGradient; }
}
""" % "\n".join("(%s)" % " ".join("%.17g" % v for v in row)
                for row in S_VALUES)

U_FIELD = """dimensions [0 1 -1 0 0 0 0];
internalField uniform (1 2 3);
boundaryField { walls { type slip; } rest { type zeroGradient; } }
"""


def make_case(root, fmt, env):
    case = root / fmt
    write_foam_dict(case / "system" / "blockMeshDict", BLOCKMESH)
    write_foam_dict(case / "system" / "controlDict", CONTROL % fmt)
    write_foam_dict(case / "system" / "fvSchemes", SCHEMES)
    write_foam_dict(case / "system" / "fvSolution", "")
    write_foam_dict(case / "0" / "S", S_FIELD, cls="volSymmTensorField")
    write_foam_dict(case / "0" / "U", U_FIELD, cls="volVectorField")
    run_app(env, ["blockMesh"], case)
    for func in ("writeCellCentres", "writeCellVolumes", "grad(C)"):
        run_app(env, ["postProcess", "-func", func, "-time", "0"], case,
                log="log.postProcess." + func)
    # S and U written ascii above: rewritten in the case's format
    run_app(env, ["foamFormatConvert", "-time", "0"], case)
    return case


@pytest.fixture(scope="module")
def cases(tmp_path_factory, foam_env):
    root = tmp_path_factory.mktemp("foamio")
    return {fmt: make_case(root, fmt, foam_env)
            for fmt in ("ascii", "binary")}


def test_binary_case_is_binary(cases):
    """The binary case's files really are binary (else the comparison
    below proves nothing)."""
    for name in ("C", "V", "S", "grad(C)"):
        path = cases["binary"] / "0" / name
        assert FoamFile(path).format == "binary", name
        assert b"\0" in path.read_bytes(), name
        assert FoamFile(cases["ascii"] / "0" / name).format == "ascii"
    assert b"\0" in (cases["binary"] / "constant" / "polyMesh"
                     / "points").read_bytes()


@pytest.mark.parametrize("fmt", ["ascii", "binary"])
def test_fields_against_the_mesh(cases, fmt):
    """Cell centres and volumes of the 3 x 2 x 1 box (3 x 2 x 1 cells,
    y grading 3: rows of height 0.5 and 1.5), the symmTensor as written,
    grad(C) the identity in the interior x-y directions."""
    case = cases[fmt]
    C = read_field(case, 0, "C")
    V = read_field(case, 0, "V")
    S = read_field(case, 0, "S")
    G = read_field(case, 0, "grad(C)")
    assert C.shape == (6, 3) and V.shape == (6,) and S.shape == (6, 6) \
        and G.shape == (6, 9)
    x = np.tile([0.5, 1.5, 2.5], 2)
    y = np.repeat([0.25, 1.25], 3)
    # writePrecision 17 round-trips a double: 1e-14 of the values is
    # round-off of blockMesh's point positions only
    assert np.allclose(C, np.column_stack([x, y, np.full(6, 0.5)]),
                       rtol=0, atol=1e-14)
    assert np.allclose(V, np.repeat([0.5, 1.5], 3), rtol=1e-14, atol=0)
    assert np.array_equal(S, S_VALUES)
    # Gauss linear gradient of the linear field C: exact on the box
    assert np.allclose(G[:, [0, 4, 8]], 1.0, atol=1e-12)
    assert np.allclose(G[:, [1, 2, 3, 5, 6, 7]], 0.0, atol=1e-12)
    # uniform internal field, expanded to n cells on request
    assert read_field(case, 0, "U").shape == (1, 3)
    assert np.array_equal(read_field(case, 0, "U", n=6), np.tile([1, 2, 3],
                                                               (6, 1)))
    # boundary: wall face centres at x = 0 and x = 3, S fixed value
    walls = read_boundary(case, 0, "C")["walls"]
    assert walls["type"] == "calculated"
    assert np.allclose(np.sort(walls["value"][:, 0]), [0, 0, 3, 3],
                       atol=1e-14)
    bS = read_boundary(case, 0, "S")
    assert np.array_equal(bS["walls"]["value"], [1, 0, 0, 1, 0, 1])
    assert bS["rest"] == {"type": "zeroGradient"}


def test_binary_reads_as_ascii(cases):
    """Every field and mesh list of the binary case equals that of the
    ascii case (17 digits: equal to the last bit or within 1 ulp)."""
    a, b = cases["ascii"], cases["binary"]
    for name in ("C", "V", "S", "grad(C)", "U"):
        assert np.allclose(read_field(a, 0, name), read_field(b, 0, name),
                           rtol=1e-15, atol=1e-300), name
        for patch, entries in read_boundary(a, 0, name).items():
            other = read_boundary(b, 0, name)[patch]
            assert entries.keys() == other.keys()
            if "value" in entries:
                assert np.allclose(entries["value"], other["value"],
                                   rtol=1e-15), (name, patch)
    mesh = "constant/polyMesh/"
    assert np.allclose(read_list(a / (mesh + "points")),
                       read_list(b / (mesh + "points")), rtol=1e-15)
    for name in ("owner", "neighbour"):
        assert np.array_equal(read_list(a / (mesh + name)),
                              read_list(b / (mesh + name))), name
    faces = read_list(a / (mesh + "faces"))
    assert len(faces) == 29 and all(len(f) == 4 for f in faces)
    assert [list(f) for f in read_list(b / (mesh + "faces"))] == \
        [list(f) for f in faces]


def test_set_entry(tmp_path):
    """set_entry: top-level and nested entries, OpenFOAM text values,
    comments kept, a missing key refused."""
    path = write_foam_dict(tmp_path / "dict", """a 1;     // keep me
b { c 2; d { c 3; e (1 2 3); } }
""")
    set_entry(path, "a", "5")
    set_entry(path, "c", 7, nested=True)
    set_entry(path, "e", "(0 0 -9.81)", nested=True)
    assert get_entry(path, "a") == 5
    assert get_entry(path, ("b", "c")) == 7
    assert get_entry(path, ("b", "d", "c")) == 3
    assert list(get_entry(path, ("b", "d", "e"))) == [0, 0, -9.81]
    assert "// keep me" in path.read_text()
    with pytest.raises(LookupError, match="no entry c in"):
        set_entry(path, "c", 1)                 # not top-level
    with pytest.raises(LookupError, match="no entry z in"):
        set_entry(path, "z", 1, nested=True)


# ---------------------------------------------------------------------------
# Finite-area fields of membraneFormingFoam, written ascii and binary
# ---------------------------------------------------------------------------

@pytest.fixture(scope="module")
def area_cases(tmp_path_factory, foam_env):
    """The fibre-orientation square of test_membrane_inflation (equibiaxial
    stretch 1.5 of a 6 x 6 clamped square to 0.3 s, Jeffery fibres) run
    twice, written ascii and binary at 17 digits."""
    from test_membrane_inflation import mesh_and_run, square_case
    root = tmp_path_factory.mktemp("foamioArea")
    card = ("fibreOrientation { model Jeffery; JefferyCoeffs { lambda 1; "
            "CI 0; closure quadratic; } }\n")
    cases = {}
    for fmt in ("ascii", "binary"):
        case = square_case(
            root, fmt,
            "clampedPatches (edges);\n"
            "clampedStretch table ((0 1) (0.1 1.5) (0.3 1.5));\n"
            "damping 200;\n"
            "fibreOrientation { deltaT 1e-4; A0 (0.5 0 0.5 0 0 0.5); }\n",
            card=card)
        set_entry(case / "system" / "controlDict", "writeFormat", fmt)
        set_entry(case / "system" / "controlDict", "writePrecision", 17)
        mesh_and_run(foam_env, case)
        cases[fmt] = case
    return cases


def test_area_fields_binary(area_cases):
    """areaScalarField (h, sigma1), areaSymmTensorField (A) and the moved
    points of the binary run read as those of the ascii run (the same
    deterministic run: equal to 1e-15), and h is the closed form
    h0/lambda^2 of the incompressible equibiaxial stretch (0.1 %, the
    band of test_equibiaxial_square)."""
    a, b = area_cases["ascii"], area_cases["binary"]
    for name in ("h", "sigma1", "A"):
        assert FoamFile(b / "0.3" / name).format == "binary", name
        assert FoamFile(b / "0.3" / name).class_.startswith("area"), name
        x, y = read_field(a, "0.3", name), read_field(b, "0.3", name)
        assert x.shape == y.shape and len(x) == 36, (name, x.shape)
        assert np.allclose(x, y, rtol=1e-15, atol=1e-300), name
    assert read_field(b, "0.3", "A").shape == (36, 6)
    assert np.allclose(read_field(b, "0.3", "h"), H0/1.5**2, rtol=1e-3)
    pa = read_list(a / "0.3" / "polyMesh" / "points")
    pb = read_list(b / "0.3" / "polyMesh" / "points")
    assert pa.shape == pb.shape and pa.shape[1] == 3
    assert np.allclose(pa, pb, rtol=1e-15, atol=1e-300)
