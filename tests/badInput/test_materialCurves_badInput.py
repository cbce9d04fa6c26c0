"""Bad input of materialCurves (issue 17).

A copy of tutorials/materialCurves/PA6GF47 with the card inlined and one
defect: Tait coefficients that give a negative specific volume over the
curves' temperature or pressure range (negative density: an error naming
the family, the quantity, T and p, written before any table), an initial
orientation tensor A0 that is not one (trace 3, a negative eigenvalue, a
non-finite component), inverted or non-positive ranges and a rhoConst
density below zero.

Each asserts a non-zero exit status, a FOAM FATAL (IO) ERROR naming the
file and the entry, no crash, no "nan" and the case byte for byte what it
was (no table written; the log goes outside the case).
"""

import re
import shutil

import pytest

from conftest import REPO, run_app
from badInput.test_mapFormingToFlow_badInput import fatal_part, run_refused

TUTORIAL = REPO / "tutorials" / "materialCurves" / "PA6GF47"
CARD = REPO / "etc" / "materials" / "PA6GF47"
INCLUDE = '#include "$FORMFLOW_DIR/etc/materials/PA6GF47"'


@pytest.fixture(scope="module")
def pristine(tmp_path_factory):
    case = tmp_path_factory.mktemp("pristine") / "PA6GF47"
    shutil.copytree(TUTORIAL, case)
    path = case / "constant" / "materialProperties"
    path.write_text(path.read_text().replace(INCLUDE, CARD.read_text()))
    return case


def card(old, new):
    def edit(case):
        path = case / "constant" / "materialProperties"
        text = path.read_text()
        assert old in text, old
        path.write_text(text.replace(old, new))
    return edit


def curves(family, entries):
    """system/materialCurvesDict with entries (text) added at the end of
    the family's sub-dictionary (created if absent): the last entry of a
    keyword wins."""
    def edit(case):
        path = case / "system" / "materialCurvesDict"
        text = path.read_text()
        m = re.search(r"(?ms)^%s\s*\n\{.*?(\n\})" % family, text)
        if m:
            at = m.start(1)
            text = text[:at] + "\n    " + entries + text[at:]
        else:
            text += "\n%s\n{\n    %s\n}\n" % (family, entries)
        path.write_text(text)
    return edit


RHO_CONST = """equationOfState
{
    model           rhoConst;
    rhoConstCoeffs { rho -1000; }
}
"""


def rho_const(case):
    path = case / "constant" / "materialProperties"
    text = path.read_text()
    start = text.index("equationOfState\n{")
    end = text.index("\nviscosity\n{")
    path.write_text(text[:start] + RHO_CONST + text[end:])


# (id, edit(case), expected message parts)
CASES = [
    ("tait_negative_volume_high_p",
     lambda c: (card("C           0.0894;", "C           0.9;")(c),
                curves("equationOfState", "pressures (1e5 1e9);")(c)),
     ["equationOfState", "Tait", "materialProperties", "rho = -",
      "T = ", "p = "]),
    ("tait_negative_volume_low_T",
     card("b2s         6.0e-8;", "b2s         1.0e-5;"),
     ["equationOfState", "Tait", "rho = -", "T = 293.15 K"]),
    ("tait_negative_volume_dict_range",
     lambda c: (card("b2s         6.0e-8;", "b2s         4.0e-6;")(c),
                curves("equationOfState", "Tmin 100;")(c)),
     ["equationOfState", "rho = -", "T = 100 K", "materialCurvesDict"]),
    ("rhoConst_negative", rho_const, ["rho", "materialProperties"]),
    ("A0_trace_3", curves("fibreOrientation", "A0 (1 0 0 1 0 1);"),
     ["A0", "materialCurvesDict", "tr(A) = 3"]),
    ("A0_negative_eigenvalue",
     curves("fibreOrientation", "A0 (1.2 0 0 -0.2 0 0);"),
     ["A0", "materialCurvesDict", "eigenvalue"]),
    ("A0_nan", curves("fibreOrientation", "A0 (0.5 0 0 nan 0 0.5);"),
     ["materialCurvesDict", "'nan'"]),
    ("eos_Tmax_below_Tmin",
     curves("equationOfState", "Tmax 250;"),
     ["Tmax", "Tmin", "materialCurvesDict"]),
    ("viscosity_Tmin_negative",
     curves("viscosity", "Tmin -5;"),
     ["Tmin", "materialCurvesDict"]),
    ("viscosity_shear_range_inverted",
     curves("viscosity", "shearRateMax 1e-6;"),
     ["shearRateMax", "shearRateMin", "materialCurvesDict"]),
]


@pytest.mark.parametrize("name,edit,expect", CASES,
                         ids=[c[0] for c in CASES])
def test_bad_input(name, edit, expect, foam_env, pristine, tmp_path):
    case = tmp_path / "case"
    shutil.copytree(pristine, case)
    edit(case)
    out = run_refused(foam_env, ["materialCurves", "-noPlot"], case,
                      tmp_path / "log.materialCurves")
    if "nan" not in name:
        assert not re.search(r"(?i)\bnan\b", out), out[-3000:]
    msg = fatal_part(out)
    for part in expect:
        assert part in msg, (part, msg)


def test_case_count():
    assert len(CASES) >= 8


def test_pristine_runs(foam_env, pristine, tmp_path):
    """The unedited copy writes its tables: the checks refuse no valid
    card."""
    case = tmp_path / "case"
    shutil.copytree(pristine, case)
    run_app(foam_env, ["materialCurves", "-noPlot"], case)
    assert (case / "postProcessing" / "materialCurves"
            / "density.csv").is_file()
