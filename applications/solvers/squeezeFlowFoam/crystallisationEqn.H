// Crystallisation: the Nakamura integral theta travels with the material
// (implicit upwind transport: a convex combination of neighbours, so
// theta >= 0 at any Courant number), then grows in the melt by
// int K(T) dt over the step; X = 1 - exp(-theta^n) is in [0, 1]
if (crystallisation)
{
    volScalarField& theta = thetaPtr();

    carryWithMaterial(theta, phi, dilatation);

    const scalar deltaT = runTime.deltaTValue();
    const scalar rDeltaT = 1.0/deltaT;

    forAll(theta, celli)
    {
        const scalar a1 = min(max(alpha1[celli], scalar(0)), scalar(1));
        const scalar T0 = thermal ? T.oldTime()[celli] : T[celli];
        const scalar T1 = T[celli];

        theta[celli] = max(theta[celli], scalar(0))
          + a1*crystPtr->thetaIncrement(T0, T1, deltaT, (T0 - T1)*rDeltaT);

        X[celli] = crystPtr->X(theta[celli]);
    }

    theta.correctBoundaryConditions();

    forAll(X.boundaryField(), patchi)
    {
        const fvPatchScalarField& thetap = theta.boundaryField()[patchi];
        fvPatchScalarField& Xp = X.boundaryFieldRef()[patchi];
        forAll(Xp, facei)
        {
            Xp[facei] = crystPtr->X(max(thetap[facei], scalar(0)));
        }
    }

    Info<< "min/max(X) = " << gMin(X.primitiveField()) << ", "
        << gMax(X.primitiveField()) << endl;
}
