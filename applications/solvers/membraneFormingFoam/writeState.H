/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

// Restart state at a write time: <time>/uniform/membraneState, in full
// precision (the sheet, the heat layers, the fibre orientation, the
// solver's monitors and the implicit schemes' steps: each owner's
// entries, see sheetState), written to a
// temporary file and renamed, so that a run killed while writing leaves no
// state (see createFields.H)
{
    const fileName dir(runTime.timePath()/"uniform");
    mkDir(dir);
    {
        OFstream os(dir/"membraneState.tmp");
        os.precision(17);
        os  << "// membraneFormingFoam restart state at time "
            << runTime.timeName() << nl;
        sheet.writeState(os);
        if (heat.valid())
        {
            heat.writeState(os);
        }
        if (fibresPtr.valid())
        {
            fibresPtr->writeState(os);
        }
        monitors.writeState(os);
        integration.writeState(os);
    }
    mv(dir/"membraneState.tmp", dir/"membraneState");
}
