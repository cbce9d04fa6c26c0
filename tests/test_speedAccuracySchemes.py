"""scripts/speedAccuracy --schemes (issue 14 deliverable 4): the circular
inflation study under implicit on its coarsest level (256 faces), one
run: the table and CSV name the scheme, the pole height at the end of the
ramp is within the 2 % band of test_implicitMembrane against the shooting
reference, and the recommendation names the scheme (slow tier: 6 s
unloaded, 18-21 s on the shared machine).  The hat forming
study needs its explicit reference run (--reference, about 6 CPU
minutes): without it the script stops with the message naming the
options."""

import csv
import subprocess
import sys

import pytest

from conftest import REPO

SCRIPT = REPO / "scripts" / "speedAccuracy"


def run(env, *args):
    return subprocess.run([sys.executable, str(SCRIPT), *args], env=env,
                          text=True, capture_output=True, timeout=600)


@pytest.mark.slow
def test_inflation_implicit_row(tmp_path, foam_env):
    proc = run(foam_env, "membraneFormingFoam/inflationVerification",
               "--levels", "1", "--dt-factors", "1", "--schemes",
               "implicit", "--work", str(tmp_path / "work"), "--out",
               str(tmp_path / "out"))
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    with open(tmp_path / "out" / "circularInflation.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 1
    row = rows[0]
    print(row)
    assert row["integration"] == "implicit"
    assert int(row["cells"]) == 256
    # the implicit run's steps (0.01-0.02 s over 1.2 s), not thousands
    assert int(row["steps"]) < 150
    assert float(row["error"]) < 0.02
    assert "within 3%: implicit, level 0" in proc.stdout


def test_hat_needs_reference(tmp_path, foam_env):
    proc = run(foam_env, "processChains/hatSection/forming", "--levels",
               "1", "--schemes", "implicit", "--work", str(tmp_path))
    assert proc.returncode != 0
    assert "--reference" in proc.stderr
    assert "--reference-case" in proc.stderr
