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
    // In parallel the whole sheet, gathered on the master (the nodes in
    // their global order, the faces processor after processor), which
    // writes it: the readers see one file as from a serial run
    const sheetNodes& nodes = sheet.nodes();

    formingSheet result
    (
        pointField(nodes.gather(sheet.points())),
        sheetNodes::gatherList
        (
            nodes.globalFaces(aMesh.patch().localFaces())
        )
    );

    result.setField("h", sheetNodes::gatherField(h.primitiveField()));
    result.setField
    (
        "Emolten", sheetNodes::gatherField(Emolten.primitiveField())
    );

    if (heat.valid())
    {
        result.setField("T", sheetNodes::gatherField(heat.heat().meanT()()));
        const List<scalarField> profile
        (
            heat.heat().thicknessProfile(heat.heat().nLayers() + 1)
        );
        List<scalarField> wholeProfile(profile.size());
        forAll(profile, k)
        {
            wholeProfile[k] = sheetNodes::gatherField(profile[k]);
        }
        result.setTlayers(wholeProfile);
        if (material.has("crystallisation"))
        {
            result.setField
            (
                "theta", sheetNodes::gatherField(heat.heat().meanTheta()())
            );
        }
    }

    if (fibresPtr.valid())
    {
        result.setField
        (
            "A", sheetNodes::gatherField(fibresPtr->A().primitiveField())
        );
    }

    if (Pstream::master())
    {
        result.write
        (
            formingSheet::casePath(runTime.globalPath(), runTime.timeName())
        );
    }
}

// ************************************************************************* //
