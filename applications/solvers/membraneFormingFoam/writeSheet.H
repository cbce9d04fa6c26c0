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
    the neutral sheet file that mapFormingToFlow reads (src/formingSheet/README.md):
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

    if (heat.valid())
    {
        result.setField("T", heat.heat().meanT()());
        result.setTlayers
        (
            heat.heat().thicknessProfile(heat.heat().nLayers() + 1)
        );
        if (material.has("crystallisation"))
        {
            result.setField("theta", heat.heat().meanTheta()());
        }
    }

    if (fibresPtr.valid())
    {
        result.setField("A", fibresPtr->A().primitiveField());
    }

    result.write
    (
        formingSheet::casePath(runTime.globalPath(), runTime.timeName())
    );
}

// ************************************************************************* //
