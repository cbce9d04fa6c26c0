/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

// Restart state at a write time: <time>/uniform/membraneState, in full
// precision (the sheet, the heat layers, the fibre orientation and the
// solver's counters), written to a temporary file and renamed, so that a
// run killed while writing leaves no state (see createFields.H)
{
    const fileName dir(runTime.timePath()/"uniform");
    mkDir(dir);
    {
        OFstream os(dir/"membraneState.tmp");
        os.precision(17);
        os  << "// membraneFormingFoam restart state at time "
            << runTime.timeName() << nl;
        sheet.writeState(os);
        if (heatPtr.valid())
        {
            heatPtr->writeState(os);
        }
        if (APtr.valid())
        {
            os.writeEntry("A", APtr().primitiveField());
            os.writeEntry("FOld", FOld);
            os.writeEntry("fibrePending", fibrePending);
        }
        os.writeEntry("steps", nSteps);
        os.writeEntry("snapV0", snapV0);
        os.writeEntry("snapP0", snapP0);
        os.writeEntry("snapT0", snapT0);
        os.writeEntry("snapKmax", snapKmax);
        os.writeEntry("snapReported", snapReported);
        os.writeEntry("snapArmed", snapArmed);
        os.writeEntry("overKineticLimit", overKineticLimit);
    }
    mv(dir/"membraneState.tmp", dir/"membraneState");
}
