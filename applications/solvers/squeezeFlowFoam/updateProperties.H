// Material state of the outer iteration: densities, velocity gradient,
// shear rate and the mixture viscosity
{
    #include "updateThermo.H"

    gradU = fvc::grad(U);

    // Shear rate sqrt(2 D:D) [1/s]
    shearRate = std::sqrt(2.0)*mag(symm(gradU));

    const scalarField& Xc = X.primitiveField();

    forAll(mu, celli)
    {
        const scalar a1 = min(max(alpha1[celli], scalar(0)), scalar(1));
        const scalar eta =
            meltViscosity.eta(T[celli], shearRate[celli], p[celli]);
        const scalar muMelt = (1 - Xc[celli])*eta + Xc[celli]*etaSolid;

        const scalar muAirEff = max
        (
            muAir,
            airViscosityRatioMin*meltViscosity.eta0(T[celli], p[celli])
        );

        mu[celli] = a1*muMelt + (1 - a1)*muAirEff;
    }

    forAll(mu.boundaryField(), patchi)
    {
        const fvPatchScalarField& pp = p.boundaryField()[patchi];
        const fvPatchScalarField& Tp = T.boundaryField()[patchi];
        const fvPatchScalarField& ap = alpha1.boundaryField()[patchi];
        const fvPatchScalarField& Xp = X.boundaryField()[patchi];
        const scalarField gp
        (
            shearRate.boundaryField()[patchi].patchInternalField()
        );
        fvPatchScalarField& mup = mu.boundaryFieldRef()[patchi];

        forAll(mup, facei)
        {
            const scalar a1 = min(max(ap[facei], scalar(0)), scalar(1));
            const scalar eta =
                meltViscosity.eta(Tp[facei], gp[facei], pp[facei]);
            const scalar muMelt = (1 - Xp[facei])*eta + Xp[facei]*etaSolid;

            const scalar muAirEff = max
            (
                muAir,
                airViscosityRatioMin*meltViscosity.eta0(Tp[facei], pp[facei])
            );

            mup[facei] = a1*muMelt + (1 - a1)*muAirEff;
        }
    }
}

surfaceScalarField muf("muf", fvc::interpolate(mu));
