// Monitors of the step: press, filling, melt mass, field extrema, energy
{
    thePress.writeData();

    const scalarField& V = mesh.V().field();
    const scalarField& a1 = alpha1.primitiveField();

    const scalar cavityVolume = gSum(V);
    const scalar meltVolume = gSum(a1*V);
    const scalar meltMass = gSum(a1*rho1.primitiveField()*V);

    // Melt leaving through the vents in this step (alphaPhi1 is the
    // volumetric melt flux of the alpha equation)
    {
        scalar meltOutflow = 0;
        for (const label patchi : thePress.ventPatches())
        {
            meltOutflow += sum
            (
                alphaPhi1.boundaryField()[patchi]
               *rho1.boundaryField()[patchi]
            );
        }
        reduce(meltOutflow, sumOp<scalar>());
        meltMassOut += meltOutflow*runTime.deltaTValue();
    }

    // Melt-weighted extrema: only cells holding melt (alpha1 > 0.5)
    const scalarField inMelt(pos0(a1 - 0.5));
    const scalar minT = gMin(T.primitiveField() + (1 - inMelt)*GREAT);
    const scalar maxT = gMax(T.primitiveField() - (1 - inMelt)*GREAT);
    const scalar minX = gMin(X.primitiveField() + (1 - inMelt)*GREAT);
    const scalar maxX = gMax(X.primitiveField() - (1 - inMelt)*GREAT);

    scalar maxEigenA = 0;
    if (fibreOrientation)
    {
        const volSymmTensorField& A = APtr();
        forAll(A, celli)
        {
            if (inMelt[celli] > 0.5)
            {
                maxEigenA = max
                (
                    maxEigenA,
                    fibreOrientationModel::principalValues(A[celli]).z()
                );
            }
        }
        reduce(maxEigenA, maxOp<scalar>());
    }

    scalar enthalpy = 0;
    if (thermal)
    {
        const scalar deltaT = runTime.deltaTValue();

        enthalpy = gSum
        (
            (
                a1*rho1.primitiveField()*Cp1.primitiveField()
              + (1 - a1)*rho2.primitiveField()*CpAir
            )*T.primitiveField()*V
        );

        scalar toolPower = 0;
        for
        (
            const label patchi
          : {thePress.lowerPatch(), thePress.upperPatch()}
        )
        {
            toolPower += sum
            (
                kappa.boundaryField()[patchi]
               *T.boundaryField()[patchi].snGrad()
               *mesh.magSf().boundaryField()[patchi]
            );
        }

        scalar ventPower = 0;
        for (const label patchi : thePress.ventPatches())
        {
            const scalarField& ap = alpha1.boundaryField()[patchi];
            const scalarField& phip = phi.boundaryField()[patchi];
            const scalarField rhoCpp
            (
                ap*rho1.boundaryField()[patchi]*Cp1.boundaryField()[patchi]
              + (1 - ap)*rho2.boundaryField()[patchi]*CpAir
            );
            ventPower += sum(rhoCpp*phip*T.boundaryField()[patchi]);
        }

        reduce(toolPower, sumOp<scalar>());
        reduce(ventPower, sumOp<scalar>());

        heatFromTools += toolPower*deltaT;
        sourceHeat += latentAndViscousPower*deltaT;
        ventEnthalpyOutflow += ventPower*deltaT;
    }

    Info<< "fillFraction = " << meltVolume/cavityVolume
        << "  meltMass = " << meltMass << endl;

    if (Pstream::master())
    {
        const scalar t = runTime.value();

        fillFractionFile()
            << t << tab << meltVolume/cavityVolume << tab
            << meltVolume << tab << cavityVolume << endl;

        meltMassFile()
            << t << tab << meltMass << tab << meltMassOut << endl;

        fieldExtremaFile()
            << t << tab << minT << tab << maxT << tab
            << minX << tab << maxX << tab << maxEigenA << endl;

        if (energyFile.valid())
        {
            energyFile()
                << t << tab << enthalpy << tab << heatFromTools << tab
                << sourceHeat << tab << ventEnthalpyOutflow << endl;
        }
    }
}
