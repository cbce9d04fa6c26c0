"""Restart and interruption of membraneFormingFoam (issue 7, slow tier).

- A run stopped at a write time and restarted from latestTime ends with
  the same fields as the uninterrupted run: the solver writes its whole
  state (reference configuration and thickness, positions, half-step
  velocities, forces, contact state, stresses, energies, heat layers,
  crystallisation integrals, fibre orientation, counters) in full
  precision to <time>/uniform/membraneState and continues from it, so
  the restarted run repeats the same floating-point operations: the
  fields agree to round-off (band 1e-8 relative, of the field's range).
- A run killed with SIGKILL loses at most one write interval (its latest
  complete time is at most one interval behind the time of the kill) and
  restarts cleanly from latestTime to the same end state.
"""

import os
import pathlib
import re
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest

from .membraneCases import (
    cell, field_ranges, mesh, note, read_area_field, read_monitor,
    read_points, set_entry, solve, square_case, time_dirs, tutorial_case,
    write_controlDict)

pytestmark = pytest.mark.slow

FIELDS = ["h", "lambda1", "lambda2", "sigma1", "sigma2", "contact",
          "contactTime"]


def compare(a, b, fields, time):
    """Largest difference of each field between two cases at a time,
    relative to the field's largest magnitude (1 for a zero field)."""
    diffs = {}
    for f in fields + ["points"]:
        if f == "points":
            x = read_points(a / time / "polyMesh" / "points")
            y = read_points(b / time / "polyMesh" / "points")
        else:
            x = read_area_field(a / time / f)
            y = read_area_field(b / time / f)
        scale = max(np.max(np.abs(x)), 1e-300) if np.any(x) else 1.0
        diffs[f] = float(np.max(np.abs(x - y)) / scale)
    return diffs


def restart_pair(tmp_path, env, make, end, stop, write, fields):
    """Run 'make(root, name)' straight to end, and stopped at stop then
    restarted from latestTime to end; returns the two cases."""
    full = make(tmp_path, "full")
    write_controlDict(full, end, write)
    mesh(env, full)
    code, log = solve(env, full)
    assert code == 0, log[-3000:]

    part = make(tmp_path, "restart")
    write_controlDict(part, stop, write)
    mesh(env, part)
    code, log = solve(env, part)
    assert code == 0, log[-3000:]
    assert (part / ("%g" % stop) / "uniform" / "membraneState").is_file()
    write_controlDict(part, end, write, start="latestTime")
    code, log = solve(env, part, args=[])
    assert code == 0, log[-3000:]
    assert "Restart at time %g" % stop in log
    return full, part


def inflation(root, name):
    return tutorial_case(root, name)


def plug_case(root, name):
    """Heat, crystallisation, fibre orientation and a moving plug with
    Coulomb friction on a square patch: every part of the state."""
    card = (
        "thermal { Cp constant 1200; kappa constant 0.4; "
        "kappaThickness constant 0.35; emissivity 0.9; }\n"
        "crystallisation { model Nakamura; NakamuraCoeffs { n 2.5; "
        "dH 2.35e4; Kmax 0.5; Tmax 453.15; D 30; } }\n"
        "fibreOrientation { model Jeffery; JefferyCoeffs "
        "{ lambda 0.9; CI 0.01; closure hybrid; } }\n")
    return square_case(
        root, name,
        "damping 300;\n"
        "tools { plug { file plug.stl; contactLaw Coulomb; mu 0.3; "
        "heatTransferCoeff 500; T 373.15; "
        "displacement table ((0 (0 0 0)) (0.3 (0 0 0.02))); } }\n"
        "heat { nLayers 5; deltaT 1e-3; hConvection 10; radiation true; "
        "crystallisation true; }\n"
        "fibreOrientation { deltaT 1e-3; }\n",
        card=card, n=10, fields={"T": ("[0 0 0 1 0 0 0]", 453.15)},
        tools={"plug.stl": box_stl(0.002 - 1e-4, 0.03, 0.02)})


def box_stl(ztop, height, half, centre=0.05):
    """ASCII STL of a closed box (outward normals), top face at ztop."""
    a, b = centre - half, centre + half
    z0, z1 = ztop - height, ztop
    v = [(a, a, z0), (b, a, z0), (b, b, z0), (a, b, z0),
         (a, a, z1), (b, a, z1), (b, b, z1), (a, b, z1)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5),
             (2, 3, 7, 6), (3, 0, 4, 7)]
    lines = ["solid box"]
    for q in quads:
        for t in [(q[0], q[1], q[2]), (q[0], q[2], q[3])]:
            p = [np.array(v[k]) for k in t]
            n = np.cross(p[1] - p[0], p[2] - p[0])
            n /= np.linalg.norm(n)
            lines.append(" facet normal %g %g %g" % tuple(n))
            lines.append("  outer loop")
            for k in t:
                lines.append("   vertex %g %g %g" % v[k])
            lines.append("  endloop")
            lines.append(" endfacet")
    lines.append("endsolid box")
    return "\n".join(lines) + "\n"


def test_restart_inflation(tmp_path, foam_env, request):
    """The tutorial stopped at 0.6 s and restarted to 1.2 s."""
    cell(request, "restart", "circularInflation, stop at 0.6 s")
    full, part = restart_pair(tmp_path, foam_env, inflation, 1.2, 0.6,
                              0.2, [])
    d = compare(full, part, FIELDS, "1.2")
    note(request, "largest relative difference %.3g (%s)"
         % (max(d.values()), max(d, key=d.get)))
    assert max(d.values()) < 1e-8, d
    mf, mp = read_monitor(full), read_monitor(part)
    for k in ["externalWork", "internalEnergy", "dissipatedEnergy"]:
        assert mp[k][-1] == pytest.approx(mf[k][-1], rel=1e-8), k


def test_restart_heat_contact_fibres(tmp_path, foam_env, request):
    """Heat, crystallisation, fibre orientation and a moving plug with
    Coulomb friction, stopped at 0.15 s and restarted to 0.3 s."""
    cell(request, "restart", "plug + heat + X + fibres, stop at 0.15 s")
    full, part = restart_pair(tmp_path, foam_env, plug_case, 0.3, 0.15,
                              0.05, [])
    d = compare(full, part, FIELDS + ["T", "Tplus", "Tminus", "X", "A"],
                "0.3")
    note(request, "largest relative difference %.3g (%s)"
         % (max(d.values()), max(d, key=d.get)))
    assert field_ranges(full)["contact"][1] > 0.1, "the plug touches"
    assert max(d.values()) < 1e-8, d


def test_sigkill_restart(tmp_path, foam_env, request):
    """The tutorial killed with SIGKILL during the run: the latest
    complete write is at most one write interval (0.2 s) before the kill
    time, and a restart from latestTime ends with the fields of the
    uninterrupted run."""
    cell(request, "interruption", "SIGKILL, restart from latestTime")
    full = inflation(tmp_path, "full")
    write_controlDict(full, 1.2, 0.2)
    mesh(foam_env, full)
    code, log = solve(foam_env, full)
    assert code == 0

    case = inflation(tmp_path, "killed")
    write_controlDict(case, 1.2, 0.2)
    mesh(foam_env, case)
    logFile = open(case / "log.membraneFormingFoam", "w")
    proc = subprocess.Popen(["membraneFormingFoam"], cwd=case,
                            env=foam_env, stdout=logFile,
                            stderr=subprocess.STDOUT)
    # kill once the sheet has passed 0.5 s (read from the monitor)
    monitor = case / "postProcessing" / "membrane" / "0" / "membrane.dat"
    deadline = time.time() + 300
    tKill = None
    while time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
        try:
            last = monitor.read_text().splitlines()[-1].split()
            if not last[0].startswith("#") and float(last[0]) > 0.5:
                os.kill(proc.pid, signal.SIGKILL)
                tKill = float(last[0])
                break
        except (OSError, IndexError, ValueError):
            pass
    proc.wait(timeout=60)
    logFile.close()
    assert tKill is not None and proc.returncode == -signal.SIGKILL
    complete = [d for d in time_dirs(case)
                if (d / "uniform" / "membraneState").is_file()]
    latest = float(complete[-1].name)
    note(request, "killed at t >= %.4g s, latest complete write %g s"
         % (tKill, latest))
    assert tKill - latest <= 0.2 + 1e-9
    # a directory started but not completed by the write is the only
    # leftover a kill can make: the solver stops on it with a clear
    # message; it is removed, as that message says
    for d in time_dirs(case):
        if float(d.name) > latest:
            shutil.rmtree(d)
    write_controlDict(case, 1.2, 0.2, start="latestTime")
    code, log = solve(foam_env, case)
    assert code == 0, log[-3000:]
    assert "Restart at time %g" % latest in log
    d = compare(full, case, FIELDS, "1.2")
    note(request, "largest relative difference %.3g" % max(d.values()))
    assert max(d.values()) < 1e-8, d


def test_incomplete_write_message(tmp_path, foam_env, request):
    """A time directory with a moved mesh but no state (a write cut by a
    kill) stops the restart with a message naming it."""
    cell(request, "interruption", "incomplete write: clear message")
    case = inflation(tmp_path, "cut")
    write_controlDict(case, 0.4, 0.2)
    mesh(foam_env, case)
    code, log = solve(foam_env, case)
    assert code == 0
    os.remove(case / "0.4" / "uniform" / "membraneState")
    write_controlDict(case, 0.8, 0.2, start="latestTime")
    code, log = solve(foam_env, case)
    assert code != 0 and "FOAM FATAL ERROR" in log
    assert "incomplete write" in log and "0.4" in log
