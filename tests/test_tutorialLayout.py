"""The layout of tutorials/ (issue 13 item 3): grouped by solver, every
case listed in tutorials/README.md, one mould generator
(scripts/makeMouldSTL) whose tools are those the cases had before."""

import pathlib
import re
import subprocess
import sys

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]
TUT = REPO / "tutorials"
SCRIPT = REPO / "scripts" / "makeMouldSTL"
GROUPS = ("membraneFormingFoam", "squeezeFlowFoam", "processChains",
          "materialCurves")

from formflow import hatGeometry, mouldGeometry as mg  # noqa: E402


def cases():
    """Case directories: a group's sub-folder with an Allrun (the chain's
    stages are part of their chain)."""
    return sorted(str(p.parent.relative_to(TUT))
                  for p in TUT.glob("*/*/Allrun"))


def test_grouped_by_solver():
    top = sorted(p.name for p in TUT.iterdir() if p.is_dir())
    assert top == sorted(GROUPS)
    assert "processChains/hatSection" in cases()
    assert len(cases()) == 13, cases()      # 12 + boxTray (issue 19)


def test_readme_lists_every_case():
    text = (TUT / "README.md").read_text()
    for case in cases():
        assert "`%s`" % case in text, case


def test_old_paths_named_nowhere():
    """No file outside src/ and applications/ (other owners) names a
    folder of the old layout, but the README's table of where they went."""
    old = re.compile(r"tutorials/(membraneForming|thermoforming|squeezeFlow"
                     r"|hatSection)\b")
    proc = subprocess.run(["git", "ls-files"], cwd=REPO, text=True,
                          capture_output=True, check=True)
    bad = []
    for name in proc.stdout.split():
        if name.startswith(("src/", "applications/")) \
                or name == "tutorials/README.md":
            continue
        path = REPO / name
        if path.suffix in (".png", ".stl", ".vtk") or not path.is_file():
            continue
        try:
            text = path.read_text()
        except UnicodeDecodeError:
            continue
        bad += ["%s: %s" % (name, m.group(0)) for m in old.finditer(text)]
    assert not bad, bad


def make(tmp_path, *args):
    proc = subprocess.run([sys.executable, str(SCRIPT)] + list(args),
                          cwd=tmp_path, text=True, capture_output=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return proc.stdout


def test_open_cup_is_the_committed_mould(tmp_path):
    """makeMouldSTL openCup writes the contactVerification mould as
    committed (the former makeMould.py's numbers)."""
    out = make(tmp_path, "openCup")
    assert "360 triangles, open" in out
    new = (tmp_path / "constant" / "triSurface" / "mould.stl").read_text()
    ref = (TUT / "membraneFormingFoam" / "contactVerification" / "constant"
           / "triSurface" / "mould.stl").read_text()
    assert new == ref
    m = mg.openCupMould()
    assert m.check() is None
    # the rim at z0 is open, every other edge shared once each way
    assert m.edgeDefects() == 0 and m.openEdges == 72
    # a closed surface given as open is refused
    bad = mg.Mould("x", m.points, m.triangles[:-1], None, area=m.area(),
                   openEdges=72)
    assert bad.check() is not None


def test_hat_tools_are_those_of_hatGeometry(tmp_path):
    """makeMouldSTL hat writes what hatGeometry.toolSolid and writeSTL
    wrote for the hat-section case (coarse strip, D0 = 0.06)."""
    for tool, d in (("lower", 0.0), ("upper", 0.06)):
        out = make(tmp_path, "hat", "--tool", tool, "--displacement",
                   str(d), "-o", tool + ".stl")
        assert "36 triangles" in out
        ref = tmp_path / ("ref_" + tool + ".stl")
        tris = hatGeometry.toolSolid(tool, displacement=d, width=0.005)
        hatGeometry.writeSTL(ref, tris, tool)
        assert (tmp_path / (tool + ".stl")).read_text() == ref.read_text()
        m = hatGeometry.toolMould(tool, displacement=d, width=0.005)
        assert m.check() is None
        assert np.isclose(m.volume(), hatGeometry.solidVolume(tris),
                          rtol=1e-12)
