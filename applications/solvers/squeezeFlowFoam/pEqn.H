// Pressure: the compressible continuity of the two phases,
//     div(U) = -(alpha1/rho1 Drho1/Dt + alpha2/rho2 Drho2/Dt),
// each D rho_i/Dt split into its explicit change and the implicit part
// psi_i dp/dt of the pressure update (the phase compressibilities)
{
    p.storePrevIter();

    volScalarField rAU("rAU", 1.0/UEqn.A());

    // Face value of 1/A by harmonic interpolation: across the interface
    // (a viscosity ratio up to 1e12) the melt side governs the face flux
    surfaceScalarField rAUf("rAUf", 1.0/fvc::interpolate(UEqn.A()));

    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));

    // Absolute flux (the mesh motion enters through the phase terms,
    // which use the relative flux phi)
    surfaceScalarField phiHbyA("phiHbyA", fvc::flux(HbyA));

    // SIMPLEC (PIMPLE consistent yes): for creeping flow, where the
    // viscous neighbour coefficients dominate A, the pressure operator
    // uses 1/(A - H1) instead of 1/A; A - H1 is kept above a small fraction
    // of A (pressureCouplingFloor) so that it stays positive
    volScalarField rAtU("rAtU", rAU);
    surfaceScalarField rAtUf("rAtUf", rAUf);

    if (pimple.consistent())
    {
        const volScalarField AtU
        (
            max(UEqn.A() - UEqn.H1(), pressureCouplingFloor*UEqn.A())
        );
        rAtU = 1.0/AtU;
        rAtUf = 1.0/fvc::interpolate(AtU);

        phiHbyA += (rAtUf - rAUf)*fvc::snGrad(p)*mesh.magSf();
        HbyA -=
            (rAU - rAtU)*formFlow::reconstruct(fvc::snGrad(p)*mesh.magSf());
    }

    #include "compressibility.H"

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqnIncomp
        (
            fvc::div(phiHbyA)
          - fvm::laplacian(rAtUf, p)
        );

        // Solved for the increment of p (pressureIncrementMatrix.H): the
        // linear solvers' residual normalisation would otherwise weigh the
        // compressible air rows with the mean melt pressure
        pressureIncrementMatrix pEqn
        (
            pEqnComp1.valid()
          ? pEqnComp1() + pEqnComp2() + pEqnIncomp
          : pEqnComp2() + pEqnIncomp
        );

        pResidual = pEqn.solveIncrement
        (
            mesh.solver(p.select(pimple.finalInnerIter())),
            pScale
        ).initialResidual();

        if (pimple.finalNonOrthogonalIter())
        {
            // The melt fraction changes with the melt's own density only
            // (alphaEqn.H); the air's compression is in div(U) alone
            mixtureDilatation = pEqnComp2() & p;
            if (pEqnComp1.valid())
            {
                meltDilatation = pEqnComp1() & p;
                mixtureDilatation += meltDilatation;
            }

            // Velocity from the face-flux correction itself: with the
            // harmonic face coefficients an air cell next to the
            // high-pressure melt gets the small flux the melt side allows,
            // not its own 1/A times the steep pressure gradient
            const surfaceScalarField phiCorr(pEqnIncomp.flux());
            phi = phiHbyA + phiCorr;
            U = HbyA + formFlow::reconstruct(phiCorr);
            U.correctBoundaryConditions();
        }
    }

    // Diverging outer iterations stop here with a clear message
    {
        const word checkStage("outer iteration");
        #include "checkFields.H"
    }

    // Under-relaxation of the outer (SIMPLE) iterations: fvSolution
    // relaxationFactors fields p (the flux above is the unrelaxed one)
    p.relax();

    if (debugPressure)
    {
        Info<< "p in [" << gMin(p.primitiveField()) << ", "
            << gMax(p.primitiveField()) << "] Pa, |U| max "
            << gMax(mag(U.primitiveField())()) << " m/s" << endl;

        // Where the largest velocity is (serial diagnostics)
        const scalarField magU(mag(U.primitiveField()));
        const label celli = findMax(magU);
        if (celli >= 0)
        {
            Info<< "    max |U| at " << mesh.C()[celli] << ": alpha "
                << alpha1[celli] << ", mu " << mixture.mu()[celli]
                << ", A " << UEqn.A()()[celli] << ", U " << U[celli] << endl;
        }
    }

    // Flux relative to the moving mesh for the transport equations
    fvc::makeRelative(phi, U);

    mixture.correctThermo();
}
