/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Description
    Write the forming result of this time as
    <case>/postProcessing/sheet/<time>/sheet.vtk (formingSheet::casePath),
    the neutral sheet file that mapFormingToFlow reads (src/sheet/README.md):
    the membrane's mid-surface (the sheet nodes), thickness h, the
    molten-state strain Emolten and, where
    the case models them, the through-thickness temperature profile
    (Tlayers, from the -n to the +n surface), mean T, the mean Nakamura
    integral theta and the fibre orientation A.

\*---------------------------------------------------------------------------*/

{
    formingSheet result(sheet.points(), aMesh.patch().localFaces());

    result.setField("h", h.primitiveField());
    result.setField("Emolten", Emolten.primitiveField());

    if (heatPtr.valid())
    {
        result.setField("T", heatPtr->meanT()());
        result.setTlayers
        (
            heatPtr->thicknessProfile(heatPtr->nLayers() + 1)
        );
        if (material.has("crystallisation"))
        {
            result.setField("theta", heatPtr->meanTheta()());
        }
    }
    else if (TPtr.valid())
    {
        result.setField("T", TPtr().primitiveField());
    }

    if (APtr.valid())
    {
        result.setField("A", APtr().primitiveField());
    }

    result.write
    (
        formingSheet::casePath(runTime.globalPath(), runTime.timeName())
    );
}

// ************************************************************************* //
