// Energy: rho Cp DT/Dt = div(kappa grad T) + latent heat + viscous heating,
// in the conservative form corrected by the mixture continuity so that T
// stays bounded.  Latent heat: alpha1 rho1 dH dX/dt with the Nakamura rate.
if (thermal)
{
    const volScalarField rhoCp(mixture.rhoCp());
    const surfaceScalarField rhoCpPhi(mixture.rhoCpPhi(alphaPhi1, phi));
    const surfaceScalarField kappaf
    (
        "kappaf",
        fvc::interpolate(mixture.kappa())
    );

    // The source field is registered for the energy monitor (createFields.H)
    volScalarField::Internal& Q = heatSourcePtr();
    Q = dimensionedScalar(dimPower/dimVolume, Zero);

    if (crystallisation)
    {
        const volScalarField& theta = thetaPtr();
        const volScalarField& rho1 = mixture.rho1();
        const scalar rDeltaT = 1.0/runTime.deltaTValue();

        forAll(Q, celli)
        {
            const scalar a1 = min(max(alpha1[celli], scalar(0)), scalar(1));
            const scalar coolingRate =
                (T.oldTime()[celli] - T[celli])*rDeltaT;

            Q[celli] +=
                a1*crystPtr->latentHeatSource
                (
                    rho1[celli],
                    crystPtr->dXdt(theta[celli], T[celli], coolingRate)
                );
        }
    }

    if (viscousHeating)
    {
        Q += mixture.viscousDissipation();
    }

    fvScalarMatrix TEqn
    (
        fvm::ddt(rhoCp, T) + fvm::div(rhoCpPhi, T)
      - fvm::Sp(fvc::ddt(rhoCp) + fvc::div(rhoCpPhi), T)
      - fvm::laplacian(kappaf, T)
     ==
        Q
    );

    TEqn.relax();
    TEqn.solve();

    Info<< "min/max(T) = " << gMin(T.primitiveField()) << ", "
        << gMax(T.primitiveField()) << endl;
}
