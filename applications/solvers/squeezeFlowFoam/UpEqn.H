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

    // The phases' beta_i = alpha_i/rho_i and rho_i of the convective part
    // of the compressibilities (linearised in the block solve); the air's
    // beta from its matrix's implicit part, alpha2c psi2/rho2 V/dt (Euler),
    // which holds the share of the air that is compressible
    List<Tuple2<tmp<volScalarField>, tmp<volScalarField>>> phases;
    {
        tmp<volScalarField> tbeta2
        (
            volScalarField::New
            (
                "beta.air",
                mesh,
                dimensionedScalar(dimVolume/dimMass, Zero)
            )
        );
        tbeta2.ref().primitiveFieldRef() =
            pEqnComp2().diag()
           /(mesh.V().field()*mixture.psi2().primitiveField()*rDeltaT.value());
        phases.append
        (
            Tuple2<tmp<volScalarField>, tmp<volScalarField>>
            (
                tbeta2, tmp<volScalarField>(mixture.rho2())
            )
        );
    }
    if (pEqnComp1.valid())
    {
        phases.append
        (
            Tuple2<tmp<volScalarField>, tmp<volScalarField>>
            (
                alpha1/mixture.rho1(), tmp<volScalarField>(mixture.rho1())
            )
        );
    }

    phi = coupledUp().solve
    (
        UEqn, pEqnComp, phases, phi, tmp<surfaceScalarField>(muf), U, p,
        pimple.firstIter() || !reuseFactors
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

        solverPerformance report("coupledUpSolver", p.name());
        report.initialResidual() = pResidual;
        report.finalResidual() = pResidual;
        report.nIterations() = 1;
        mesh.setSolverPerformance(p.name(), report);

        Info<< "coupledUpSolver: max|dp|/max(range(p), pScale) = "
            << pResidual << endl;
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
