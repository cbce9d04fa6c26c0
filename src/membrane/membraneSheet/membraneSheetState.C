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


\*---------------------------------------------------------------------------*/

#include "membraneSheetState.H"
#include "addToRunTimeSelectionTable.H"
#include "vectorField.H"
#include "tensorField.H"
#include "symmTensorField.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(membraneSheetState, 0);
    addToRunTimeSelectionTable(sheetState, membraneSheetState, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneSheetState::membraneSheetState(const dictionary& properties)
:
    sheetState(properties)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::wordList Foam::membraneSheetState::keys() const
{
    return wordList
    ({
        // The sheet: counters and energies
        "nSteps", "dtOld", "externalWork", "internalEnergy",
        "kineticEnergy", "dissipatedEnergy", "dissipationPending",
        "viscousPower", "enclosedVolume", "referenceVolume",
        // Its nodes and faces
        "X0", "h0", "x", "v", "faceT", "faceX"
    });
}


Foam::wordList Foam::membraneSheetState::optionalKeys() const
{
    return wordList
    ({
        // Recomputed from the positions: a refined state lacks them
        "fInt", "fExt", "nodeArea", "triC", "triS", "triEta",
        // A state written before issue 14 lacks it (then 0)
        "schemeDissipation"
    });
}


void Foam::membraneSheetState::map
(
    dictionary& state,
    const sheetStateMap& m
) const
{
    // The nodes: weighted
    mapNodeEntry<vector>(state, "X0", m);
    mapNodeEntry<vector>(state, "x", m);
    mapNodeEntry<vector>(state, "v", m);


    // The faces: children inherit
    mapFaceEntry<scalar>(state, "h0", m);
    mapFaceEntry<scalar>(state, "faceT", m);
    mapFaceEntry<scalar>(state, "faceX", m);


    // Recomputed by the solver from the positions
    for
    (
        const word key
      : {"fInt", "fExt", "nodeArea", "triC", "triS", "triEta"}
    )
    {
        state.remove(key);
    }
}


Foam::pointField Foam::membraneSheetState::referencePoints
(
    const dictionary& state
)
{
    return get<pointField>(state, "X0");
}


Foam::pointField Foam::membraneSheetState::points(const dictionary& state)
{
    return get<pointField>(state, "x");
}


Foam::scalarField Foam::membraneSheetState::referenceThickness
(
    const dictionary& state
)
{
    return get<scalarField>(state, "h0");
}


// ************************************************************************* //
