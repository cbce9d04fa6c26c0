/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Description
    Refinement check at the top of the time loop, when the last step was
    written (a write time at least checkInterval after the last check):
    when a face of level below maxLevel turns by more than maxAngle to a
    neighbour, the run ends at that written time; the utility refineSheet
    then rebuilds the refined sheet in that time directory and the solver
    continues from it (startFrom latestTime; the Allrun loop of the
    acrylicContainer tutorial).  Events at write times keep the write
    grid of the controlDict across the restarts (OpenFOAM counts the
    write interval from the start time of a run).  The faMesh cannot be
    refined in place: an event costs the rebuild and a start-up.

\*---------------------------------------------------------------------------*/

if
(
    refinementPtr.valid()
 && runTime.writeTime()
 && runTime.value() >= nextRefinementCheck - SMALL
 && runTime.value() < runTime.endTime().value() - SMALL
)
{
    nextRefinementCheck =
        runTime.value() + refinementPtr().checkInterval();

    const boolList marked
    (
        refinementPtr().markFaces
        (
            sheet.points(),
            aMesh.patch().localFaces(),
            faceNeighbours,
            faceLevel
        )
    );
    const label nMarked = std::count(marked.begin(), marked.end(), true);

    if (nMarked > 0)
    {
        Info<< "Refinement event at time " << runTime.timeName() << ": "
            << nMarked << " of " << marked.size() << " faces above "
            << refinementPtr().maxAngle()*180/constant::mathematical::pi
            << " degrees to a neighbour: stopping for refineSheet" << endl;
        refinementEvent = true;
        break;
    }
}

// ************************************************************************* //
