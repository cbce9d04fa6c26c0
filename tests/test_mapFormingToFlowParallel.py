"""mapFormingToFlow -parallel on a decomposed flow case equals the serial map.

Every rank reads the whole sheet and maps its own cells; the sheet's
volume outside the mesh is judged against the whole mesh (a sample is
outside only if no rank's part holds it).  The reference is the serial
map of the same case (tests/test_mapFormingToFlow.py checks the serial
map against closed forms): the per-cell work is the same, so the
reconstructed fields must equal it to the written digits (15), and the
volumes to round-off of the summation order.
"""

import re
import shutil

import numpy as np
import pytest
from foamlib import FoamFile

from conftest import run_app, write_foam_dict

from formflow.foamcase import read_boundary, read_internal  # noqa: E402
from test_mapFormingToFlow import (  # noqa: E402
    ARC_CARD, ARC_HI, ARC_LO, ARC_N, arc_sheet, box_case, flat_sheet,
    mapped_volume)

MPI = ["mpirun", "-np", "2"]

# 2 ranks across x: the arc's crown and the sheet's outside part straddle
# the processor boundary
DECOMPOSE = """numberOfSubdomains 2;
method          simple;
simpleCoeffs { n (2 1 1); delta 0.001; }
"""

FIELDS = ("alpha.melt", "T", "theta", "A")


def map_serial_and_parallel(tmp, env, lo, hi, n, sheet_dir, extra_dict="",
                            empty_y=False, card=None):
    """The same flow case mapped in serial and on 2 ranks (decomposePar,
    mpirun mapFormingToFlow -parallel)."""
    serial = box_case(tmp / "serial", env, lo, hi, n, empty_y=empty_y)
    write_foam_dict(serial / "system" / "mapFormingToFlowDict", extra_dict)
    write_foam_dict(serial / "system" / "decomposeParDict", DECOMPOSE)
    if card:
        write_foam_dict(serial / "constant" / "materialProperties", card)
    parallel = tmp / "parallel"
    shutil.copytree(serial, parallel)

    ps = run_app(env, ["mapFormingToFlow", str(sheet_dir)], serial)
    run_app(env, ["decomposePar"], parallel)
    pp = run_app(env, MPI + ["mapFormingToFlow", str(sheet_dir),
                             "-parallel"], parallel)
    return serial, parallel, ps.stdout, pp.stdout


def cell_addressing(parallel, rank):
    """processorN's cells in the undecomposed mesh (decomposePar's
    cellProcAddressing)."""
    f = FoamFile(parallel / ("processor%d" % rank) / "constant" / "polyMesh"
                 / "cellProcAddressing")
    return np.asarray(f[None], dtype=int)


def assert_same_fields(serial, parallel, ncells, names):
    """Each rank's written fields (the utility writes 15 digits whatever
    the case's writePrecision) against the serial map's cells."""
    covered = np.zeros(ncells, dtype=int)
    for rank in (0, 1):
        cells = cell_addressing(parallel, rank)
        covered[cells] += 1
        for name in names:
            a = read_internal(serial / "0" / name, ncells)[cells]
            b = read_internal(parallel / ("processor%d" % rank) / "0" / name,
                              len(cells))
            # The same arithmetic per cell: equal to the written digits
            assert np.max(np.abs(a - b)) <= 1e-13*max(1.0, np.max(np.abs(a))),\
                (name, rank)
    assert np.all(covered == 1)


def processor_faces(parallel, rank, other):
    """The cells of processorRANK next to its faces shared with OTHER, in
    the patch's face order (the two sides list the shared faces alike)."""
    mesh = parallel / ("processor%d" % rank) / "constant" / "polyMesh"
    patch = FoamFile(mesh / "boundary")[None]
    name = "procBoundary%dto%d" % (rank, other)
    entry = dict(next(p for p in patch if p[0] == name)[1])
    owner = np.asarray(FoamFile(mesh / "owner")[None], dtype=int)
    start, n = int(entry["startFace"]), int(entry["nFaces"])
    return name, owner[start:start + n]


def test_parallel_processor_patches_hold_the_neighbours(tmp_path, foam_env):
    """Each rank's processor patch values are the other rank's cells next
    to the shared faces (squeezeFlowFoam checks every patch value at its
    start: zeros there stopped the fine hat flow, an orientation tensor A
    of trace 0)."""
    arc_sheet(tmp_path / "forming" / "1" / "sheet.vtk")
    _, parallel, _, _ = map_serial_and_parallel(
        tmp_path, foam_env, ARC_LO, ARC_HI, ARC_N, tmp_path / "forming",
        empty_y=True, card=ARC_CARD)
    for name in FIELDS:
        for rank, other in ((0, 1), (1, 0)):
            patch, _ = processor_faces(parallel, rank, other)
            _, cells = processor_faces(parallel, other, rank)
            own = read_boundary(parallel / ("processor%d" % rank), 0,
                                name)[patch]["value"]
            nbr = read_internal(parallel / ("processor%d" % other) / "0"
                                / name, None)[cells]
            own = np.asarray(own, dtype=float).reshape(nbr.shape)
            assert len(cells) > 0
            # The same numbers written twice: equal to the written digits
            assert np.max(np.abs(own - nbr)) <= \
                1e-13*max(1.0, np.max(np.abs(nbr))), (name, rank)


def test_parallel_map_equals_serial(tmp_path, foam_env):
    """The curved sheet of test_mapFormingToFlow (T, X -> theta, A) on a
    2-rank case: fields and volumes as the serial map."""
    arc_sheet(tmp_path / "forming" / "1" / "sheet.vtk")
    serial, parallel, ls, lp = map_serial_and_parallel(
        tmp_path, foam_env, ARC_LO, ARC_HI, ARC_N, tmp_path / "forming",
        empty_y=True, card=ARC_CARD)
    ncells = int(np.prod(ARC_N))
    assert_same_fields(serial, parallel, ncells, FIELDS)

    vs, ss = mapped_volume(ls)
    vp, sp = mapped_volume(lp)
    assert sp == ss
    assert vp == pytest.approx(vs, rel=1e-12)
    # The count of mapped cells is of the whole mesh
    count = r"Mapped (\d+) of (\d+) cells"
    assert re.search(count, lp).groups() == re.search(count, ls).groups()
    assert re.search(count, lp).group(2) == str(ncells)
    assert "outside the flow mesh" not in lp
    # both ranks hold melt (the decomposition splits the sheet)
    for rank in (0, 1):
        a = read_internal(parallel / ("processor%d" % rank) / "0"
                          / "alpha.melt", None)
        assert np.max(a) > 0.5


def test_parallel_outside_fraction_is_global(tmp_path, foam_env):
    """A flat sheet half outside the mesh: on 2 ranks the outside fraction
    and the face count are the whole mesh's (a rank's own part would see
    about three quarters of the sheet outside its cells and stop at
    outsideTolerance 0.6)."""
    flat_sheet(tmp_path / "forming" / "0" / "sheet.vtk")
    serial, parallel, ls, lp = map_serial_and_parallel(
        tmp_path, foam_env, (0, 0, 0), (0.05, 0.1, 0.01), (10, 20, 10),
        tmp_path / "forming", extra_dict="outsideTolerance 0.6;\n")
    frac = r"fraction of the sheet's volume not in the flow mesh: (\S+)"
    fs = float(re.search(frac, ls).group(1))
    fp = float(re.search(frac, lp).group(1))
    assert fs == pytest.approx(0.5, abs=1e-9)
    assert fp == fs
    assert re.search(r"72 of 144 sheet face centres are outside", lp), lp
    vs, _ = mapped_volume(ls)
    vp, _ = mapped_volume(lp)
    assert vp == pytest.approx(vs, rel=1e-12)
    assert_same_fields(serial, parallel, 10*20*10, ("alpha.melt", "T", "A"))
