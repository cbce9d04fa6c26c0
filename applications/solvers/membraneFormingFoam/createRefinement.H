/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Description
    Adaptive refinement of the sheet (sub-dictionary refinement of
    membraneProperties, see Foam::sheetRefinement; off without it or with
    -noRefinement): the level of every face (faMesh/faceLevel of the mesh's
    facesInstance, written by refineSheet; 0 without it) and the time of
    the next check.

\*---------------------------------------------------------------------------*/

autoPtr<sheetRefinement> refinementPtr;
if (!args.found("noRefinement"))
{
    refinementPtr = sheetRefinement::New(membraneProperties);
}
else
{
    Info<< "Sheet refinement: off (-noRefinement)" << endl;
}

labelList faceLevel(aMesh.nFaces(), 0);
labelListList faceNeighbours;
scalar nextRefinementCheck = runTime.value();

// Did the run stop at a refinement event (it continues after refineSheet)?
bool refinementEvent = false;

if (refinementPtr.valid() && Pstream::parRun())
{
    // refineSheet rewrites the whole sheet's mesh (serial)
    FatalIOErrorInFunction(membraneProperties)
        << "Sub-dictionary refinement of "
        << membraneProperties.objectPath() << ": the sheet refinement "
        << "(refineSheet) runs serial only; run without -parallel, or "
        << "with -noRefinement" << exit(FatalIOError);
}

if (refinementPtr.valid())
{
    faceLevel = sheetRefinement::readFaceLevels(mesh, aMesh.nFaces());
    faceNeighbours =
        sheetRefinement::faceNeighbours(aMesh.patch().localFaces());

    // No check at the start of a restart: the sheet was just refined
    if (restartStatePtr.valid())
    {
        nextRefinementCheck += refinementPtr().checkInterval();
    }

    Info<< "    faces " << aMesh.nFaces() << ", levels " << min(faceLevel)
        << " to " << max(faceLevel) << endl;
}

// ************************************************************************* //
