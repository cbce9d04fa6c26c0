"""toolContact and its run-time selectable families (issue 13).

- The contact laws (toolContact/contactLaws) and the contact offsets
  (toolContact/contactOffsets) are selected from their run-time tables:
  an unknown name is a FatalIOError naming the entry, the file and every
  entry of the table.
- Coulomb reads its friction coefficient frictionCoeff (required; mu, its
  former name, still read, not both); mu given to another law is accepted
  and unused, as before the split.
- The design: no source file outside a law's own folder names a law, so
  that a new law is one folder plus one Make/files line (no switch on
  law names anywhere).
"""

import re

import pytest

from conftest import REPO
from test_membrane_inflation import (
    H0, mesh_and_run, plate_stl, square_case, read_monitor)

LAWS = ["Coulomb", "frictionless", "perfectStick"]
OFFSETS = ["halfThickness", "none"]
MEMBRANE = REPO / "src" / "membrane"


def plate_case(tmp_path, name, tool, extra=""):
    """The square patch inflated onto a plate 10 mm above it."""
    return square_case(
        tmp_path, name,
        "clampedPatches (edges);\n%s"
        "pressure table ((0 0) (0.2 20000) (0.3 20000));\n"
        "damping 200;\n"
        "tools { plate { file plate.stl; %s searchDistance 0.05; } }\n"
        % (extra, tool),
        end=0.05, write=0.05,
        tools={"plate.stl": plate_stl(H0 + 0.01, -1)})


def test_unknown_contact_law_lists_table(tmp_path, foam_env):
    case = plate_case(tmp_path, "law", "contactLaw Colomb; mu 0.3;")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "FOAM FATAL IO ERROR" in log
    assert "Colomb" in log and "membraneProperties" in log
    for law in LAWS:
        assert law in log


def test_unknown_contact_offset_lists_table(tmp_path, foam_env):
    case = plate_case(tmp_path, "offset", "contactLaw frictionless;",
                      "contactOffset quarter;\n")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "FOAM FATAL IO ERROR" in log
    assert "quarter" in log and "membraneProperties" in log
    for offset in OFFSETS:
        assert offset in log


def test_coulomb_needs_mu(tmp_path, foam_env):
    case = plate_case(tmp_path, "mu", "contactLaw Coulomb;")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "FOAM FATAL IO ERROR" in log
    assert "mu" in log and "membraneProperties" in log


def test_frictionCoeff_equals_former_mu(tmp_path, foam_env):
    """frictionCoeff and its former name mu give the same run to the last
    digit (the same number read under either name)."""
    runs = {}
    for key in ("frictionCoeff", "mu"):
        case = plate_case(tmp_path, key, "contactLaw Coulomb; %s 0.3;" % key)
        mesh_and_run(foam_env, case)
        runs[key] = read_monitor(case)
    assert len(runs["mu"]["time"]) > 1
    assert max(runs["mu"]["contactFraction"]) > 0
    for column in runs["mu"]:
        assert list(runs["frictionCoeff"][column]) == list(runs["mu"][column])


def test_frictionCoeff_and_mu_refused_together(tmp_path, foam_env):
    case = plate_case(tmp_path, "both",
                      "contactLaw Coulomb; frictionCoeff 0.3; mu 0.3;")
    log = mesh_and_run(foam_env, case, expect_fail=True)
    assert "FOAM FATAL IO ERROR" in log
    assert "frictionCoeff" in log and "former name mu" in log


@pytest.mark.parametrize("law", ["frictionless", "perfectStick"])
def test_mu_accepted_by_other_laws(tmp_path, foam_env, law):
    """As before the split: mu is a valid tool entry for every law, read by
    Coulomb only."""
    case = plate_case(tmp_path, law, "contactLaw %s; mu 0.3;" % law)
    log = mesh_and_run(foam_env, case)
    assert "contact law %s" % law in log
    assert "contactOffset none (default)" in log
    assert len(read_monitor(case)["time"]) > 1


def _code(path):
    """Source text without its comments."""
    text = path.read_text()
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    return text


def test_no_switch_on_law_names():
    """Only a law's own folder names it in code: the laws and offsets are
    found through their tables."""
    families = {
        MEMBRANE / "toolContact" / "contactLaws": LAWS,
        MEMBRANE / "toolContact" / "contactOffsets": ["halfThickness"],
    }
    sources = [p for p in (REPO / "src").rglob("*")
               if p.suffix in (".C", ".H") and "lnInclude" not in p.parts]
    sources += [p for p in (REPO / "applications").rglob("*")
                if p.suffix in (".C", ".H")]
    assert sources
    for root, names in families.items():
        for name in names:
            own = root / name
            assert (own / (name + ".C")).is_file()
            word = re.compile(r"\b%s\b" % name)
            for p in sources:
                if own in p.parents:
                    continue
                assert not word.search(_code(p)), (name, str(p))
    files = (MEMBRANE / "Make" / "files").read_text()
    for name in LAWS:
        assert ("toolContact/contactLaws/%s/%s.C" % (name, name)) in files
