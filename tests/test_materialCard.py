"""The material card as a whole: the shipped cards, materialCurves with its
plots, and the aggregator's handling of families and bad files."""

import pathlib
import shutil

import numpy as np
import pytest

from conftest import REPO, run_app, write_foam_dict, CONTROL_DICT

CARDS = ["PA6GF47", "PMMA-opaque", "PMMA-transparent"]

# The tables each family writes (the families' own tests check their values)
FAMILY_TABLES = {
    "equationOfState": ["density"],
    "viscosity": ["viscosity", "zeroShearViscosity"],
    "crystallisation": ["crystallisationRate", "crystallisationIsothermal",
                        "crystallisationCooling"],
    "thermal": ["thermal"],
    "fibreOrientation": ["fibreShear", "closureStates"],
    "solidState": ["solidState"],
    "hyperelastic": ["hyperelastic"],
}

CARD_FAMILIES = {
    "PA6GF47": ["equationOfState", "viscosity", "crystallisation", "thermal",
                "fibreOrientation", "solidState"],
    "PMMA-opaque": ["equationOfState", "hyperelastic", "thermal"],
    "PMMA-transparent": ["equationOfState", "hyperelastic", "thermal"],
}


def card_case(tmp_path, card):
    case = tmp_path / card
    write_foam_dict(case / "system" / "controlDict", CONTROL_DICT)
    write_foam_dict(
        case / "constant" / "materialProperties",
        '#include "$FORMFLOW_DIR/etc/materials/%s"\n' % card)
    return case


@pytest.mark.parametrize("card", CARDS)
def test_shipped_card_tables(tmp_path, foam_env, card):
    """Every family of a shipped card is read and writes finite tables."""
    case = card_case(tmp_path, card)
    proc = run_app(foam_env, ["materialCurves", "-noPlot"], case)
    out = case / "postProcessing" / "materialCurves"
    for family in CARD_FAMILIES[card]:
        assert "Material %s:" % family in proc.stdout
        for table in FAMILY_TABLES[family]:
            path = out / (table + ".csv")
            assert path.is_file(), "%s: no %s" % (card, path.name)
            data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
            assert data.shape[0] > 1
            assert np.all(np.isfinite(data)), "%s: non-finite" % path.name
    # Families the card does not have are not built
    for family in set(FAMILY_TABLES) - set(CARD_FAMILIES[card]):
        assert "Material %s:" % family not in proc.stdout


def test_flagship_tutorial_plots(tmp_path, foam_env):
    """The material-card tutorial writes its CSV tables and PNG plots."""
    case = tmp_path / "PA6GF47"
    shutil.copytree(REPO / "tutorials" / "materialCurves" / "PA6GF47", case)
    run_app(foam_env, ["./Allrun"], case, log="log.Allrun")
    log = (case / "log.materialCurves").read_text()
    assert "Selecting viscosity model CrossWLF" in log
    assert "Selecting equationOfState model Tait" in log
    out = case / "postProcessing" / "materialCurves"
    for family in CARD_FAMILIES["PA6GF47"]:
        for table in FAMILY_TABLES[family]:
            assert (out / (table + ".csv")).is_file()
            if table != "closureStates":
                png = out / (table + ".png")
                assert png.is_file() and png.stat().st_size > 5000, png
    # The tutorial's own sampling was used: the melt temperature of Doerr et al.
    visc = np.loadtxt(out / "viscosity.csv", delimiter=",", skiprows=1)
    assert np.any(np.isclose(visc[:, 0], 560.45))


def test_missing_family(material_curves):
    """Asking for a family the card lacks names the file and the entry.

    materialCurves only builds the families a card has, so the check is made
    through a card with no family at all."""
    run = material_curves("someEntry 1;\n", expect_fail=True)
    assert "FOAM FATAL IO ERROR" in run.log
    assert "materialProperties" in run.log
    assert "No model family" in run.log


def test_missing_card(tmp_path, foam_env):
    """No constant/materialProperties: a FatalError naming the file."""
    case = tmp_path / "noCard"
    write_foam_dict(case / "system" / "controlDict", CONTROL_DICT)
    (case / "constant").mkdir()
    proc = run_app(foam_env, ["materialCurves", "-noPlot"], case, check=False)
    assert proc.returncode != 0
    assert "FOAM FATAL" in proc.stdout
    assert "materialProperties" in proc.stdout


def test_family_not_a_dictionary(material_curves):
    """A family given as a plain entry is not mistaken for a model."""
    run = material_curves("viscosity 1000;\n", expect_fail=True)
    assert "No model family" in run.log
