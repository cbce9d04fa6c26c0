"""squeezeFlowFoam's Newton linearisation of the shear-thinning viscosity in
the block-coupled solve (PIMPLE viscosityLinearisation Newton, issue 15).

The block matrix carries, besides the frozen-viscosity momentum operator,
the derivative of each face's viscous flux mu_f q_f through mu_f (the
linear interpolate of the cell viscosities, each the law at its cell's
strain rate): -q_f (w_X G_X : dD_X), G = mu m D/(D:D), m the mixture's
dln(mu)/dln(shearRate) (meltAirMixture::viscosityDerivative from
viscosityLaw::dlnEtaDlnShearRate).  The term is deferred (J (U - U_old) on
both sides), so a converged step is the one the Picard iteration converges
to: the test compares the forces of both at the tutorial's residualControl
(max|dp| < 1e-6 of the pressure range; the force is the integral of p),
to 1e-5 relative as tests/test_squeezeFlow_coupled.py does for fresh and
reused LU factors.
"""

import numpy as np

from conftest import run_app
from formflow.studies import load_dat
from test_squeezeFlow_coupledStart import PROGRESS
from test_squeezeFlow_coupledStart import case_of as nonIsothermal_case


def case_of(tmp_path, foam_env, name, coupling, linearisation):
    """tutorials/squeezeFlowFoam/nonIsothermal (Cross-WLF n = 0.3 card,
    Tait, energy, crystallisation, fibres, vents with air), 5 steps of
    1e-4 s, cap 20 (tests/test_squeezeFlow_coupledStart.py's case)."""
    return nonIsothermal_case(tmp_path, foam_env, name, {
        "coupling": coupling, "viscosityLinearisation": linearisation})


def run(foam_env, case):
    log = run_app(foam_env, ["squeezeFlowFoam"], case).stdout
    outer = [int(n) for _, n in PROGRESS.findall(log)]
    force = load_dat(case / "postProcessing" / "pressForce" / "0"
                     / "pressForce.dat")["force"]
    return log, outer, force


def test_newton_same_force_fewer_iterations(tmp_path, foam_env):
    """Newton and Picard both converge every step to residualControl (no
    warning) and give the same force to 1e-5 relative (the converged
    equations are the same; measured 1.3e-9); Newton needs fewer outer
    iterations in all (measured 8 9 7 7 7 against Picard's 10 12 14 10
    10).  About 15 s."""
    picard = run(foam_env, case_of(tmp_path, foam_env, "picard", "coupled",
                                   "Picard"))
    newton = run(foam_env, case_of(tmp_path, foam_env, "newton", "coupled",
                                   "Newton"))
    for log, outer, _ in (picard, newton):
        assert len(outer) == 5, log[-3000:]
        assert "not converged" not in log, log[-3000:]
    assert "viscosityLinearisation Newton" in newton[0]
    assert np.allclose(newton[2], picard[2], rtol=1e-5, atol=0), \
        (newton[2], picard[2])
    assert sum(newton[1]) < sum(picard[1]), (newton[1], picard[1])


def test_newton_needs_coupled(tmp_path, foam_env):
    """The segregated loop's momentum diagonal is its pressure operator:
    Newton there stops at the start with a message naming the entry."""
    case = case_of(tmp_path, foam_env, "segregated", "segregated", "Newton")
    proc = run_app(foam_env, ["squeezeFlowFoam"], case, check=False)
    assert proc.returncode != 0
    msg = proc.stdout[proc.stdout.index("FOAM FATAL"):]
    assert "viscosityLinearisation Newton" in msg, msg
    assert "needs coupling coupled" in msg, msg
    assert "fvSolution" in msg, msg
