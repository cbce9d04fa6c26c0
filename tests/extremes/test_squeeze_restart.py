"""Restart and interruption of squeezeFlowFoam (issue 7, slow tier).

The case: stefanFilm on half its mesh (80 x 8 cells), closing at 1 mm/s
with maxForce 1.5e5 N (F/W reaches it at t = 0.393 s, h = 1.61 mm, and
the press holds it under force control to the end at 0.6 s), written every
0.1 s with writePrecision 17 so that a restart reads the exact state (the
tutorial's 10 digits alone would give about 1e-10).

- A run stopped at 0.4 s (force control already on) and restarted from
  latestTime ends with the fields of the uninterrupted run: the press
  writes its state (gap, closing speed, force, control mode) to
  <time>/uniform/pressState and the solver its monitor sums to
  <time>/uniform/squeezeFlowState; the restart repeats the same
  operations (measured: 5e-14 relative, band 1e-8).  Without the press
  state (deleted by hand) the restart began in profile control and ended
  3.6e-3 (U) off.
- A run killed with SIGKILL after its 2nd write time loses at most one
  write interval (its latest complete time is at most 0.1 s behind the
  time of the kill) and restarts from latestTime to the same end state.
  A time directory left half written (here made on purpose: a later time
  with a truncated U and no squeezeFlowState) is moved aside to
  <time>.incomplete by the restart, with a warning.
"""

import os
import pathlib
import shutil
import signal
import subprocess
import time

import numpy as np
import pytest

from .test_squeeze_extremes import (
    FILM, cell, film_case, internal_values, note, run, set_entry, solve)

pytestmark = pytest.mark.slow

END = 0.6
WRITE = 0.1
MAX_FORCE = 1.5e5
FIELDS = ["U", "p", "alpha.melt", "mu"]


def make_case(root, name):
    case = film_case(root, name, tutorial=FILM, end=END)
    cd = case / "system" / "controlDict"
    set_entry(cd, "writeInterval", "%g" % WRITE)
    set_entry(cd, "writePrecision", "17")
    set_entry(cd, "timePrecision", "12")
    with open(case / "constant" / "pressProperties", "a") as f:
        f.write("\nmaxForce        %g;\n" % MAX_FORCE)
    return case


def time_dirs(case):
    out = []
    for d in pathlib.Path(case).iterdir():
        try:
            out.append((float(d.name), d))
        except ValueError:
            pass
    return sorted(out)


def complete(d):
    state = d / "uniform" / "squeezeFlowState"
    return state.is_file() and "writeComplete" in state.read_text()


def difference(a, b):
    """Largest difference of each field at the end, relative to the
    field's largest magnitude, and of the press state entries."""
    ta, tb = time_dirs(a)[-1][1], time_dirs(b)[-1][1]
    assert ta.name == tb.name, (ta, tb)
    diffs = {}
    for name in FIELDS:
        x = internal_values(ta / name)
        y = internal_values(tb / name)
        scale = max(np.max(np.abs(x)), 1e-300)
        diffs[name] = float(np.max(np.abs(x - y)) / scale)
    sa = press_state(ta)
    sb = press_state(tb)
    assert sa["controlMode"] == sb["controlMode"] == "force", (sa, sb)
    for key in ["gap", "velocity", "force"]:
        diffs["press " + key] = abs(float(sa[key]) / float(sb[key]) - 1)
    return diffs


def press_state(t):
    state = {}
    for line in (t / "uniform" / "pressState").read_text().splitlines():
        parts = line.rstrip(";").split()
        if len(parts) == 2 and line.endswith(";"):
            state[parts[0]] = parts[1]
    return state


@pytest.fixture(scope="module")
def whole(tmp_path_factory, foam_env):
    """The uninterrupted run."""
    case = make_case(tmp_path_factory.mktemp("squeezeRestart"), "whole")
    code, log = solve(foam_env, case)
    assert code == 0, log[-3000:]
    assert "switching to force control" in log
    return case


def test_restart(whole, tmp_path, foam_env, request):
    """Stopped at 0.4 s, restarted from latestTime to 0.6 s: the fields
    and the press state within 1e-8 relative of the uninterrupted run,
    force control restored."""
    cell(request, "restart", "stop at 0.4 s (force control), latestTime")
    case = make_case(tmp_path, "restart")
    cd = case / "system" / "controlDict"
    set_entry(cd, "endTime", "0.4")
    code, log = solve(foam_env, case)
    assert code == 0, log[-3000:]
    assert "switching to force control" in log
    set_entry(cd, "endTime", "%g" % END)
    set_entry(cd, "startFrom", "latestTime")
    code, log = run(foam_env, ["squeezeFlowFoam"], case)
    assert code == 0, log[-3000:]
    assert "control force" in log, "press state not read on restart"
    diffs = difference(whole, case)
    worst = max(diffs.values())
    note(request, "max relative difference %.3g (%s)" % (
        worst, ", ".join("%s %.2g" % kv for kv in diffs.items())))
    assert worst <= 1e-8, diffs


def test_sigkill(whole, tmp_path, foam_env, request):
    """SIGKILL after the 2nd write time: at most one write interval lost,
    the last complete time readable, a half-written later time moved
    aside by the restart, and the restarted run ends with the fields of
    the uninterrupted run (1e-8 relative)."""
    cell(request, "restart", "SIGKILL after 2nd write, latestTime")
    case = make_case(tmp_path, "killed")
    code, log = run(foam_env, ["blockMesh"], case)
    assert code == 0, log[-2000:]

    logfile = open(case / "log.killed", "w")
    proc = subprocess.Popen(["squeezeFlowFoam"], cwd=case, env=foam_env,
                            stdout=logfile, stderr=subprocess.STDOUT)
    deadline = time.time() + 600
    try:
        while time.time() < deadline and proc.poll() is None:
            if sum(1 for t, d in time_dirs(case)
                   if t > 0 and complete(d)) >= 2:
                break
            time.sleep(0.02)
        assert proc.poll() is None, \
            "the run ended before it could be killed"
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
        logfile.close()
    assert proc.returncode == -signal.SIGKILL

    text = (case / "log.killed").read_text()
    reached = max(float(l.split()[2]) for l in text.splitlines()
                  if l.startswith("Time = "))
    times = time_dirs(case)
    last = [(t, d) for t, d in times if complete(d)][-1]
    lost = reached - last[0]
    note(request, "killed at t = %.4g s, last complete time %g s, lost "
         "%.3g s (write interval %g s)" % (reached, last[0], lost, WRITE))
    assert lost <= WRITE + 1e-9
    for name in FIELDS:
        assert np.all(np.isfinite(internal_values(last[1] / name)))

    # A half-written later time, as a kill during the write leaves it
    half = case / ("%g" % (round(last[0] / WRITE) * WRITE + WRITE))
    if half.exists():
        shutil.rmtree(half)
    shutil.copytree(last[1], half)
    (half / "uniform" / "squeezeFlowState").unlink()
    text = (half / "U").read_text()
    (half / "U").write_text(text[:len(text) // 2])

    set_entry(case / "system" / "controlDict", "startFrom", "latestTime")
    code, log = run(foam_env, ["squeezeFlowFoam"], case)
    assert code == 0, log[-3000:]
    assert "is incomplete" in log and "moved to" in log, log[:3000]
    assert (case / (half.name + ".incomplete")).is_dir()
    diffs = difference(whole, case)
    worst = max(diffs.values())
    note(request, "restart from %g s: max relative difference %.3g"
         % (last[0], worst))
    assert worst <= 1e-8, diffs
