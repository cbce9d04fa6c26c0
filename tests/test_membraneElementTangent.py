"""The analytic tangent of the implicit membrane element
(src/membrane/membraneElement, used by newmark and quasiStatic): for every
entry of the membraneLaw run-time table and both solid parts of the blend,
with each hyperelastic card law (neoHookean, MooneyRivlin, Ogden) and the
Cross-WLF melt, checked by membraneElementTangent outside the solver
against the central difference of the element force (the element tangent
of earlier versions).

- 20 random states a law: a random reference triangle, tensile stretches
  1.1-1.6 (no wrinkling switch), shear, a random rotation in space, random
  node velocities at rates 1e-2 to 1e1 1/s (the Cross-WLF melt well into
  shear thinning), a follower pressure, dv/dx = 2/dt at dt = 1e-3 s;
- agreement to 1e-6 of the largest entry: the reference's step is 1e-5 of
  the longest edge, truncation ~(1e-5)^2 = 1e-10 and round-off ~1e-16/1e-5
  = 1e-11 relative; the hyperelastic laws' dS/dC is a central difference
  with step 1e-6 (truncation 1e-12, round-off 1e-10).  A wrong term
  (e.g. the rate part dS/dEdot, whose share of the tangent is printed and
  checked to be large for the melts) fails by orders of magnitude.  The
  reference is a Richardson extrapolation of two central differences
  whose velocity step dv/dx h stays below 1 % of the node velocities.
"""
import re

import pytest

from conftest import run_app
from test_membrane_inflation import CROSS_WLF, square_case
from test_membrane_gmt import SVK
from formflow.foamcase import set_entry


@pytest.mark.parametrize("law", ["neoHookean", "MooneyRivlin", "Ogden"])
def test_element_tangent_every_law(tmp_path, foam_env, law):
    card = ("viscosity { model CrossWLF; CrossWLFCoeffs { %s } }\n"
            "solidState { model StVenantKirchhoff; "
            "StVenantKirchhoffCoeffs { E %g; nu %g; } }\n"
            % (" ".join("%s %g;" % kv for kv in CROSS_WLF.items()),
               SVK["E"], SVK["nu"]))
    case = square_case(tmp_path, "element", "clampedPatches (edges);\n",
                       law=law, card=card)
    # the melt at its processing temperature (CrossWLF above Tg)
    set_entry(case / "constant" / "membraneProperties", "T", 533.15)
    proc = run_app(foam_env, ["membraneElementTangent"], case)
    laws = re.findall(
        r"^membraneElement (\S+): tangent error ([-+.eE0-9]+), "
        r"rate share ([-+.eE0-9]+)(.*)$", proc.stdout, re.M)
    names = [name for name, _, _, _ in laws]
    for name in ["hyperelastic", "viscous", "blend(hyperelastic)",
                 "blend(solidState)"]:
        assert name in names, proc.stdout[-3000:]
    for name, err, share, rest in laws:
        assert float(err) < 1e-6, (name, err)
        assert rest.endswith("ok"), (name, rest)
        if name == "hyperelastic":
            # no rate dependence: the rate part vanishes
            assert float(share) < 1e-6, (name, share)
        else:
            # the melt's rate part dominates at dt = 1e-3 s
            assert float(share) > 0.1, (name, share)
    assert "%d passed, 0 failed" % len(laws) in proc.stdout
