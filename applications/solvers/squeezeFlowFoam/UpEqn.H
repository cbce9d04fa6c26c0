// One block-coupled solve of velocity and pressure (PIMPLE coupling
// coupled, coupledUpSolver.H): the momentum matrix (not under-relaxed)
// and the continuity with the phase compressibilities in one system, so
// that an outer iteration is left with the non-linearities only
{
    #include "UEqnMatrix.H"

    p.storePrevIter();

    #include "compressibility.H"

    fvScalarMatrix pEqnComp(pEqnComp2());
    if (pEqnComp1.valid())
    {
        pEqnComp += pEqnComp1();
    }

    // Newton for the factors 1/rho_i (meltAirMixture)
    mixture.addCompressibilityNewton(pEqnComp, pEqnComp2(), mixture.rho2());
    if (pEqnComp1.valid())
    {
        mixture.addCompressibilityNewton
        (
            pEqnComp, pEqnComp1(), mixture.rho1()
        );
    }

    // The phases of the convective part of the compressibilities
    // (linearised in the block solve), each as beta_i (r_Up - r_X) per unit
    // flux with d r/dp = psi_r: the air's pressure part alpha2c (p_Up -
    // p_X)/p_X (beta = alpha2c/p, r = p, psi_r = 1; its thermal part is on
    // the energy equation's flux, meltAirMixture::airCompressibility), the
    // melt's alpha1 (rho1_Up - rho1_X)/rho1_X
    const volScalarField beta2(mixture.airPressureWeight());
    const volScalarField onePsi
    (
        IOobject("one.air", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar("one", dimless, 1.0)
    );

    List<coupledUpSolver::phase> phases(1, {&beta2, &p, &onePsi});

    autoPtr<volScalarField> beta1Ptr;
    if (pEqnComp1.valid())
    {
        beta1Ptr.reset(new volScalarField("beta.melt", alpha1/mixture.rho1()));
        phases.append({&beta1Ptr(), &mixture.rho1(), &mixture.psi1()});
    }

    // Newton once the outer iterations of the step are near the answer
    // (the measure of the last below viscosityNewtonResidual): from far
    // (the first iteration of a step, where p is the last step's) the
    // tangent of a strongly shear-thinning law overshoots (n = 0.2 film:
    // the shear rate of an iterate up to 1e6 times the answer's)
    // ... and back to Picard for the rest of the step once a Newton
    // iteration raised the measure
    if (pimple.firstIter())
    {
        newtonFailed = false;
    }
    else if
    (
        newtonLast && pResidual > viscosityNewtonMaxRate*pResidualBefore
    )
    {
        newtonFailed = true;
    }
    // ... from the first iteration where the step started from the
    // extrapolation of the last two (PIMPLE initialGuess extrapolated):
    // that start is near the answer
    bool newtonNow =
        viscosityNewton && !newtonFailed
     && (
            pimple.firstIter()
          ? initialGuess.extrapolated()
          : pResidual < viscosityNewtonResidual
        );

    // Newton: the viscosity's derivative with respect to the strain rate
    // (none for a Newtonian melt: no term, no refactorisation)
    tmp<volSymmTensorField> tdmudD;
    if (newtonNow)
    {
        tdmudD = mixture.viscosityDerivative(gradU);
        if (gMax(mag(tdmudD().primitiveField())()) == 0)
        {
            tdmudD.clear();
            newtonNow = false;
        }
    }

    const bool refactorise =
        pimple.firstIter() || !reuseFactors
     || pResidual > reuseFactorsMaxRate*pResidualBefore
     || newtonNow != newtonLast;
    newtonLast = newtonNow;
    const scalar pResidualLast = pResidual;

    phi = coupledUp().solve
    (
        UEqn, pEqnComp, phases, phi, tmp<surfaceScalarField>(muf), U, p,
        refactorise, tdmudD.valid() ? &tdmudD() : nullptr
    );

    // The convergence measure of the segregated loop
    // (pressureIncrementMatrix.H): the largest change of p relative to
    // the pressure scale of the flow
    {
        const scalar range =
            gMax(p.primitiveField()) - gMin(p.primitiveField());
        pResidual =
            gMax(mag(p.primitiveField() - p.prevIter().primitiveField())())
           /max(max(range, pScale), VSMALL);
        pResidualBefore = pimple.firstIter() ? GREAT : pResidualLast;

        // ... and what is compared with residualControl p
        // (convergenceMeasure)
        pMeasure = convergence.measure(pResidual, pimple.firstIter());

        solverPerformance report("coupledUpSolver", p.name());
        report.initialResidual() = pMeasure;
        report.finalResidual() = pMeasure;
        report.nIterations() = 1;
        mesh.setSolverPerformance(p.name(), report);

        Info<< "coupledUpSolver: max|dp|/max(range(p), pScale) = "
            << pResidual;
        if (convergence.name() != "increment")
        {
            Info<< ", " << convergence.name() << " " << pMeasure;
        }
        Info<< endl;
    }

    mixtureDilatation = pEqnComp2() & p;
    if (pEqnComp1.valid())
    {
        meltDilatation = pEqnComp1() & p;
        mixtureDilatation += meltDilatation;
    }

    if (debugPressure)
    {
        // The continuity error the block solve left, against the flux
        // scale of the cells
        const scalarField err
        (
            mag(fvc::div(phi)().primitiveField() + mixtureDilatation)
        );
        if (err.size())
        {
            // ... and where (the air near a vent: its density, old and new)
            const label ce = findMax(err);
            Info<< "    largest at " << mesh.C()[ce] << ": alpha "
                << alpha1[ce] << ", T " << T[ce] << ", rho.air "
                << mixture.rho2()[ce] << " (old "
                << mixture.rho2().oldTime()[ce] << "), div(phi) "
                << fvc::div(phi)()[ce] << ", dilatation "
                << mixtureDilatation[ce] << " 1/s" << endl;
        }
        Info<< "coupledUpSolver: max |div(phi) + dilatation| = "
            << gMax(err) << " 1/s, p in [" << gMin(p.primitiveField())
            << ", " << gMax(p.primitiveField()) << "] Pa, |U| max "
            << gMax(mag(U.primitiveField())()) << " m/s" << endl;

        // Where p changed most (serial diagnostics)
        const scalarField dp
        (
            mag(p.primitiveField() - p.prevIter().primitiveField())
        );
        const label celli = findMax(dp);
        if (celli >= 0)
        {
            Info<< "    max |dp| " << dp[celli] << " Pa at "
                << mesh.C()[celli] << ": alpha " << alpha1[celli]
                << ", mu " << mixture.mu()[celli] << ", p " << p[celli]
                << ", U " << U[celli] << endl;
        }
    }

    {
        const word checkStage("outer iteration");
        #include "checkFields.H"
    }

    // Flux relative to the moving mesh for the transport equations
    fvc::makeRelative(phi, U);

    mixture.correctThermo();
}
