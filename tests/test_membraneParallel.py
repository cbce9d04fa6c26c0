"""membraneFormingFoam -parallel on a decomposed sheet equals the serial run
(issue 16).

decomposePar splits the sheet's volume mesh and its faMesh (constant/faMesh
and the area fields, v1912's finite-area decomposition); the nodes on the
processor boundary have a copy on each rank, whose element forces and
masses the solver sums (sheetNodes), so that every copy moves identically.
The reference is the serial run of the same case (its physics is checked
against closed forms in test_membrane_inflation.py, test_implicitMembrane.py
and the hat tests): the per-element arithmetic is the same and only the
order of the sums at the shared nodes and of the reductions differs, so
that the issue's tolerance, 1e-8 relative, is far above the round-off
(measured 1e-16 on the positions, 0 in the 12 written digits of the
monitor).

- default tier: explicit inflation of the clamped disc (tutorial
  membraneFormingFoam/inflationVerification, to 0.05 s): node positions
  (each rank's moved points through decomposePar's pointProcAddressing),
  pressure, enclosed volume and energies; the sheet exchange file written
  whole by the master; a restart from a decomposed write time; bending
  (serial only) stops in parallel with a message;
- slow tier: the same implicit, volume control (explicit and implicit),
  and the coarse hat forming
  (hatSection/forming, implicit, activeSet contact, heat, fibres) to 1 s.
"""

import re
import shutil

import numpy as np
import pytest
from scipy.spatial import cKDTree

from conftest import REPO, run_app, write_foam_dict
from formflow.foamcase import read_list, set_entry  # noqa: E402
from formflow.sheetio import read_sheet  # noqa: E402
from formflow.studies import load_dat  # noqa: E402

INFLATION = REPO / "tutorials" / "membraneFormingFoam" / "inflationVerification"
HAT = REPO / "tutorials" / "processChains" / "hatSection" / "forming"

MPI = ["mpirun", "-np", "2"]

# 2 ranks across x: the processor boundary cuts the disc (and the hat
# strip) through its middle
DECOMPOSE = """numberOfSubdomains 2;
method          simple;
simpleCoeffs { n (2 1 1); delta 0.001; }
"""

# The tolerance of serial against 2 ranks
REL = 1e-8

MONITOR = ("pressure", "enclosedVolume", "externalWork", "internalEnergy",
           "kineticEnergy", "dissipatedEnergy", "contactWork",
           "maxDisplacement", "minH", "maxH", "contactFraction")


def prepare(case, env, pre):
    """Mesh the serial case, then a copy decomposed for 2 ranks."""
    write_foam_dict(case / "system" / "decomposeParDict", DECOMPOSE)
    pre(case)
    parallel = case.parent / (case.name + "Parallel")
    shutil.copytree(case, parallel)
    dp = run_app(env, ["decomposePar"], parallel)
    # v1912 decomposes the faMesh and its area fields
    assert "Finite area mesh decomposition" in dp.stdout
    assert "Number of edges shared with processor 1" in dp.stdout
    for rank in (0, 1):
        proc = parallel / ("processor%d" % rank)
        assert (proc / "constant" / "faMesh" / "faceLabels").is_file()
        assert (proc / "constant" / "faMesh" / "pointProcAddressing").is_file()
    return parallel


def run_both(env, serial, parallel):
    ls = run_app(env, ["membraneFormingFoam"], serial, timeout=3600).stdout
    lp = run_app(env, MPI + ["membraneFormingFoam", "-parallel"], parallel,
                 timeout=3600).stdout
    assert "\nEnd\n" in ls and "\nEnd\n" in lp
    return ls, lp


def monitor(case, start="0"):
    return load_dat(case / "postProcessing" / "membrane" / start
                    / "membrane.dat")


def assert_same_monitor(serial, parallel, names=MONITOR):
    ms, mp = monitor(serial), monitor(parallel)
    assert np.array_equal(ms["time"], mp["time"])
    for name in names:
        a, b = np.asarray(ms[name]), np.asarray(mp[name])
        scale = max(np.max(np.abs(a)), 1e-300)
        assert np.max(np.abs(a - b)) <= REL * scale, name
    return ms


def parallel_points(parallel, time):
    """The moved points of each rank with their serial labels."""
    out = []
    for rank in (0, 1):
        proc = parallel / ("processor%d" % rank)
        addr = np.asarray(read_list(proc / "constant" / "polyMesh"
                                    / "pointProcAddressing"), dtype=int)
        x = np.asarray(read_list(proc / time / "polyMesh" / "points"))
        out.append((addr, x))
    return out


def assert_same_points(serial, parallel, time):
    """Every rank's copy of every point (the shared ones on both) at the
    serial position, to REL of the sheet's extent."""
    xs = np.asarray(read_list(serial / time / "polyMesh" / "points"))
    x0 = np.asarray(read_list(serial / "constant" / "polyMesh" / "points"))
    moved = np.max(np.abs(xs - x0))
    assert moved > 1e-4 * np.max(np.abs(x0))  # the sheet has moved
    scale = np.max(np.abs(xs))
    seen = np.zeros(len(xs), dtype=int)
    for addr, xp in parallel_points(parallel, time):
        assert np.max(np.abs(xs[addr] - xp)) <= REL * scale
        seen[addr] += 1
    assert np.all(seen >= 1)
    assert np.any(seen == 2)  # points shared by the ranks
    return moved


def assert_whole_sheet(serial, parallel, time):
    """postProcessing/sheet/<time>/sheet.vtk of the parallel run: the
    whole sheet (one file, the serial counts), each node at a serial
    node's position, the face fields the serial ones (as sets: the master
    writes the nodes in their global and the faces in processor order)."""
    name = ("postProcessing", "sheet", time, "sheet.vtk")
    ps, fs, ds = read_sheet(serial.joinpath(*name))
    pp, fp, dp = read_sheet(parallel.joinpath(*name))
    assert not list(parallel.glob("processor*/postProcessing/sheet"))
    assert len(pp) == len(ps) and len(fp) == len(fs)
    scale = np.max(np.abs(ps))
    dist, idx = cKDTree(pp).query(ps)
    assert np.max(dist) <= REL * scale
    assert len(set(idx)) == len(ps)  # one to one
    # each parallel face is a serial face (through the node map)
    serial_faces = {tuple(sorted(f)) for f in fs}
    back = np.empty(len(pp), dtype=int)
    back[idx] = np.arange(len(ps))
    assert {tuple(sorted(back[f])) for f in fp} == serial_faces
    for key in ds:
        a = np.sort(np.asarray(ds[key]).ravel())
        b = np.sort(np.asarray(dp[key]).ravel())
        assert np.max(np.abs(a - b)) <= REL * max(np.max(np.abs(a)), 1e-300), key


def inflation(tmp_path, endTime, writeInterval, coeffs=""):
    case = tmp_path / "inflation"
    shutil.copytree(INFLATION, case)
    shutil.copytree(case / "0.orig", case / "0")
    cd = case / "system" / "controlDict"
    set_entry(cd, "endTime", endTime)
    set_entry(cd, "writeInterval", writeInterval)
    if coeffs:
        with open(case / "constant" / "membraneProperties", "a") as f:
            f.write("\n" + coeffs + "\n")
    return case


def mesh_inflation(env):
    def pre(case):
        run_app(env, ["blockMesh"], case)
        run_app(env, ["makeFaMesh"], case)
    return pre


def test_parallel_explicit_inflation(tmp_path, foam_env):
    """Explicit inflation of the clamped disc to 0.05 s (about 500 steps):
    serial and 2 ranks to 1e-8; the sheet file whole; a restart from the
    decomposed write time 0.025 continues the run exactly."""
    serial = inflation(tmp_path, 0.05, 0.025)
    parallel = prepare(serial, foam_env, mesh_inflation(foam_env))
    ls, lp = run_both(foam_env, serial, parallel)

    # The whole sheet's counts in the log of the parallel run
    for pattern in (r"Clamped nodes: (\d+) of (\d+)",
                    r"Membrane elements: (\d+) faces, (\d+)"):
        assert re.search(pattern, lp).groups() == \
            re.search(pattern, ls).groups()

    ms = assert_same_monitor(serial, parallel)
    assert ms["pressure"][-1] > 300  # 7000 Pa/s ramp, 350 Pa at the end
    assert ms["enclosedVolume"][-1] > 0
    for time in ("0.025", "0.05"):
        assert_same_points(serial, parallel, time)
        assert_whole_sheet(serial, parallel, time)

    # Restart on 2 ranks from the decomposed state at 0.025: the same
    # arithmetic as the run through (each rank's state is its own)
    restart = tmp_path / "restart"
    shutil.copytree(parallel, restart,
                    ignore=shutil.ignore_patterns("0.05", "postProcessing"))
    set_entry(restart / "system" / "controlDict", "startFrom", "latestTime")
    lr = run_app(foam_env, MPI + ["membraneFormingFoam", "-parallel"],
                 restart).stdout
    assert "Restart at time 0.025" in lr
    for (a, xa), (b, xb) in zip(parallel_points(parallel, "0.05"),
                                parallel_points(restart, "0.05")):
        assert np.array_equal(a, b)
        assert np.max(np.abs(xa - xb)) <= 1e-12 * np.max(np.abs(xa))

    # What stays serial stops with a message naming the entry: bending
    with open(restart / "constant" / "membraneProperties", "a") as f:
        f.write("\nbending basicShellTriangle;\n")
    fail = run_app(foam_env, MPI + ["membraneFormingFoam", "-parallel"],
                   restart, check=False)
    assert fail.returncode != 0
    assert "Entry bending of" in fail.stdout
    assert "runs serial only" in fail.stdout


@pytest.mark.slow
def test_parallel_implicit_inflation(tmp_path, foam_env):
    """The disc under the implicit scheme (Newmark, Newton with the
    system gathered and solved on the master) to 0.3 s: serial and 2 ranks
    to 1e-8, the same Newton iterations."""
    serial = inflation(tmp_path, 0.3, 0.15,
                       "integration implicit;\n"
                       "implicitCoeffs { deltaT 0.01; maxDeltaT 0.02; }")
    parallel = prepare(serial, foam_env, mesh_inflation(foam_env))
    ls, lp = run_both(foam_env, serial, parallel)
    newton = r"implicit: t = \S+ dt = \S+ Newton (\d+)"
    assert re.findall(newton, lp) == re.findall(newton, ls)
    assert len(re.findall(newton, ls)) > 10
    assert_same_monitor(serial, parallel)
    for time in ("0.15", "0.3"):
        assert_same_points(serial, parallel, time)
        assert_whole_sheet(serial, parallel, time)


@pytest.mark.slow
def test_parallel_hat_forming(tmp_path, foam_env):
    """The coarse hat forming (implicit, activeSet contact, heat with
    in-plane conduction and crystallisation, fibres, mass scaling) to 1 s
    (the blank sagging onto the lower tool): serial and 2 ranks to 1e-8.
    The damped membrane of before issue 18: the tutorial's bending runs
    serial only (test_parallel_explicit_inflation checks the stop)."""
    serial = tmp_path / "forming"
    shutil.copytree(HAT, serial)
    props = serial / "constant" / "membraneProperties"
    set_entry(props, "bending", "none")
    set_entry(props, "damping", 5)
    cd = serial / "system" / "controlDict"
    set_entry(cd, "endTime", 1)
    set_entry(cd, "writeInterval", 0.5)

    def pre(case):
        run_app(foam_env, ["./Allrun.pre"], case)

    parallel = prepare(serial, foam_env, pre)
    ls, lp = run_both(foam_env, serial, parallel)
    # The same steps; the Newton iterations of a step may differ by one
    # where the residual of an iteration lies within round-off of the
    # tolerance (the master's tangent sums its triplets in another order:
    # measured 5.338e-11 against 5.347e-11 for the tolerance 6.853e-11 at
    # t = 0.081 s), which moves the step's result by less than the
    # Newton tolerance (1e-8 of the force scale)
    steps = r"implicit: t = (\S+) dt = (\S+) Newton (\d+)"
    ss, sp = re.findall(steps, ls), re.findall(steps, lp)
    assert [s[:2] for s in sp] == [s[:2] for s in ss]
    ns = np.array([int(s[2]) for s in ss])
    npar = np.array([int(s[2]) for s in sp])
    assert np.max(np.abs(ns - npar)) <= 1
    assert np.count_nonzero(ns != npar) <= 0.05 * len(ns)
    assert_same_monitor(serial, parallel)
    for time in ("0.5", "1"):
        assert_same_points(serial, parallel, time)
        assert_whole_sheet(serial, parallel, time)


@pytest.mark.slow
@pytest.mark.parametrize("scheme", ["explicit", "implicit"])
def test_parallel_volume_control(tmp_path, foam_env, scheme):
    """Volume control (the pressure an unknown of each step: the sums over
    the nodes of all ranks, explicit; the bordered Newton system gathered
    on the master, implicit): serial and 2 ranks to 1e-8 (measured 5e-11
    on the explicit pressure, 0 implicit)."""
    coeffs = ("integration implicit;\n"
              "implicitCoeffs { deltaT 0.01; maxDeltaT 0.02; }"
              if scheme == "implicit" else "")
    end = 0.3 if scheme == "implicit" else 0.05
    serial = inflation(tmp_path, end, end, coeffs)
    props = serial / "constant" / "membraneProperties"
    text = props.read_text()
    text = re.sub(r"pressure\s+table\s*\((?:\s*\([^)]*\))*\s*\);",
                  "volume table ((0 0) (2 0.004) (2.2 0.004));", text)
    assert "volume table" in text
    props.write_text(text)
    parallel = prepare(serial, foam_env, mesh_inflation(foam_env))
    ls, lp = run_both(foam_env, serial, parallel)
    assert "Volume control" in lp
    ms = assert_same_monitor(serial, parallel)
    assert ms["pressure"][-1] > 0
    assert_same_points(serial, parallel, "%g" % end)
    assert_whole_sheet(serial, parallel, "%g" % end)
