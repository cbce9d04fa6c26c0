"""The membrane laws (src/membrane/membraneLaws): every entry of the
membraneLaw run-time table, and both solid parts of the blend, checked by
membraneLawTangent outside the solver.

- the tangent dS/dC (for the implicit integrator) against a central
  difference of the stress with a hundred times the step: agreement to
  1e-5 of the largest entry (the truncation error of the coarser
  difference, ~(1e-4)^2 C''' / C', is about 1e-8 for these smooth laws);
- for the elastic laws, S = 2 dW/dC (the energy is the potential of the
  stress) and the major symmetry of the tangent, to 1e-3 (differences of
  W with step 1e-5: round-off ~1e-16 W/1e-5).
"""
import re

from conftest import run_app
from test_membrane_inflation import CROSS_WLF, square_case
from test_membrane_gmt import SVK
from formflow.foamcase import set_entry


def test_every_membrane_law(tmp_path, foam_env):
    card = ("viscosity { model CrossWLF; CrossWLFCoeffs { %s } }\n"
            "solidState { model StVenantKirchhoff; "
            "StVenantKirchhoffCoeffs { E %g; nu %g; } }\n"
            % (" ".join("%s %g;" % kv for kv in CROSS_WLF.items()),
               SVK["E"], SVK["nu"]))
    case = square_case(tmp_path, "laws", "clampedPatches (edges);\n",
                       card=card)
    # the melt at its processing temperature (CrossWLF above Tg)
    set_entry(case / "constant" / "membraneProperties", "T", 533.15)
    proc = run_app(foam_env, ["membraneLawTangent"], case)
    laws = re.findall(
        r"^membraneLaw (\S+): tangent error ([-+.eE0-9]+)(.*)$",
        proc.stdout, re.M)
    names = [name for name, _, _ in laws]
    # every selectable law (a new law is checked without editing this
    # list: the tool walks the table; this names today's entries)
    for name in ["hyperelastic", "viscous", "blend(hyperelastic)",
                 "blend(solidState)"]:
        assert name in names, proc.stdout[-3000:]
    for name, err, rest in laws:
        assert float(err) < 1e-5, (name, err)
        assert rest.endswith("ok"), (name, rest)
    assert "%d passed, 0 failed" % len(laws) in proc.stdout
