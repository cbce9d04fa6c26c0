/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of formFlowFoam.

    formFlowFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.  See <http://www.gnu.org/licenses/>.

Application
    refineSheet

Group
    formFlowFoam utilities

Description
    Refinement event of membraneFormingFoam (see Foam::sheetRefinement):
    splits the faces of the sheet whose normal turns by more than maxAngle
    to a neighbour's (level below maxLevel) at the selected (latest) time
    and writes, into that time directory, the refined sheet:

    - polyMesh (points: the current configuration; points0: the
      reference one; faces, owner, neighbour, boundary): the one-cell
      thick volume mesh rebuilt from the refined mid-surface, the side
      faces in the patch of their parent's (the clamp stays clamped);
    - faMesh (faceLabels, faBoundary from constant/faMesh/faMeshDefinition,
      faceLevel: the refinement level of every face);
    - every area field of the time, mapped (children inherit);
    - uniform/membraneState mapped, marked "refined": the nodes'
      reference and current positions, velocities and contact state (a
      new node stuck when all its parents are stuck to the same tool, at
      the mapped position), the faces' reference thickness, temperature,
      crystallinity, heat layers and fibre orientation (inherited); the
      stresses and forces are recomputed by the solver at the restart.

    One line per event is appended to postProcessing/refinement/faces.dat
    (faces before and after, the sheet volume sum(h0 A0) and sum(h A)
    before and after).  membraneFormingFoam then continues from the time
    (startFrom latestTime): the restart path of a written time, so that
    an event costs one write, one rebuild and one solver start-up.

Usage
    refineSheet [-latestTime | -time T]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "numberScan.H"
#include "caseLock.H"
#include "faCFD.H"
#include "timeSelector.H"
#include "IFstream.H"
#include "OFstream.H"
#include "membraneInputCheck.H"
#include "sheetRefinement.H"
#include "refinedSheetMesh.H"
#include "sheetState.H"
#include "membraneSheetState.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Refinement event of membraneFormingFoam: split the sheet's faces "
        "above the angle criterion at the selected time, write the refined "
        "sheet (polyMesh, faMesh, fields, state) into that time"
    );
    timeSelector::addOptions(false, false);
    argList::noParallel();

    #include "setRootCase.H"

    // Numbers beyond a double in the case's files (a sigFpe in OpenFOAM's
    // reader), then the case's lock: no second run writes into it
    formFlow::numberScan::checkCase(args);
    formFlow::caseLock caseLock(args);
    #include "createTime.H"

    const instantList times = timeSelector::select0(runTime, args);
    runTime.setTime(times.last(), times.size() - 1);
    const word timeName(runTime.timeName());

    Info<< "Refinement event at time " << timeName << nl << endl;

    IOdictionary membraneProperties
    (
        IOobject
        (
            "membraneProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );
    autoPtr<sheetRefinement> refinementPtr
    (
        sheetRefinement::New(membraneProperties)
    );
    if (!refinementPtr.valid())
    {
        FatalIOErrorInFunction(membraneProperties)
            << "No sub-dictionary refinement in "
            << membraneProperties.objectPath() << ": nothing to refine"
            << exit(FatalIOError);
    }
    const sheetRefinement& refinement = refinementPtr();

    const fileName stateFile(runTime.timePath()/"uniform"/"membraneState");
    if (!isFile(stateFile))
    {
        FatalErrorInFunction
            << "No sheet state " << stateFile << ": refineSheet refines a "
            << "time written by membraneFormingFoam" << exit(FatalError);
    }
    dictionary state;
    {
        IFstream is(stateFile);
        state.read(is);
        state.name() = is.name();
    }

    // A diverged or incomplete source time is refused (issue 17): every
    // number of the state finite and in range, and the fields of the
    // write present
    membraneInputCheck::checkRestartState(state, stateFile);
    const PtrList<sheetState> owners(sheetState::owners(membraneProperties));
    sheetState::check(state, owners);
    for (const word& f : wordList({"h", "lambda1", "lambda2"}))
    {
        if (!isFile(runTime.timePath()/f))
        {
            FatalErrorInFunction
                << "Time " << timeName << " has the sheet state "
                << stateFile << " but no field " << runTime.timePath()/f
                << ": an incomplete write, not refined" << exit(FatalError);
        }
    }

    // The sheet before the event
    fvMesh mesh
    (
        IOobject
        (
            polyMesh::defaultRegion,
            timeName,
            runTime,
            IOobject::MUST_READ
        )
    );
    faMesh aMesh(mesh);

    refinedSheetMesh refined
    (
        mesh,
        aMesh,
        refinement,
        membraneSheetState::referencePoints(state),
        membraneSheetState::points(state)
    );

    if (refined.nMarked() == 0)
    {
        Info<< "Nothing to refine: time " << timeName << " unchanged"
            << nl << "End\n" << endl;
        return 0;
    }

    refined.refine(refinement, membraneSheetState::referenceThickness(state));
    refined.write();

    // The state: every owner maps its entries (an unknown entry, a missing
    // one, is an error), the solver recomputes the forces at the restart
    sheetState::mapAll(state, owners, refined.stateMap());
    {
        OFstream os(stateFile + ".tmp");
        os.precision(17);
        os  << "// membraneFormingFoam restart state at time " << timeName
            << ", refined by refineSheet" << nl;
        state.write(os, false);
    }
    mv(stateFile + ".tmp", stateFile);

    refined.writeEvent(runTime.globalPath()/"postProcessing"/"refinement");

    Info<< nl << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
        << "  ClockTime = " << runTime.elapsedClockTime() << " s"
        << nl << nl << "End\n" << endl;

    return 0;
}


// ************************************************************************* //
