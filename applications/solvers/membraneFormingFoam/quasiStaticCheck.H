/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

// Quasi-static check: warn when the kinetic energy exceeds kineticLimit of
// the internal energy (once per excursion above the limit)
if (quasiStatic)
{
    const scalar ratio =
        sheet.kineticEnergy()/max(sheet.internalEnergy(), VSMALL);

    if (ratio > kineticLimit && !overKineticLimit)
    {
        WarningInFunction
            << "Run declared quasiStatic, but at time " << runTime.timeName()
            << " s the kinetic energy is " << ratio
            << " times the internal energy (limit " << kineticLimit << ")"
            << endl;
    }
    overKineticLimit = (ratio > kineticLimit);
}
