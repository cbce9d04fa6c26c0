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
        "viscousPower", "contactWork", "enclosedVolume", "referenceVolume",
        // Its nodes and faces
        "X0", "h0", "x", "v", "faceT", "faceX",

        // --- Contact state of the nodes (moves to the contact's owner)
        "nodeTool", "stickPosition", "nodeContactTime", "nodeContactNormal"
        // --- end contact
    });
}


Foam::wordList Foam::membraneSheetState::optionalKeys() const
{
    return wordList
    ({
        // Recomputed from the positions: a refined state lacks them
        "fInt", "fExt", "nodeArea", "triC", "triS", "triEta"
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

    // --- Contact state of the nodes (moves to the contact's owner): a new
    //     node is stuck when all its parents are stuck to the same tool,
    //     at the weighted stick position; touched when all were
    {
        const labelList tool(get<labelList>(state, "nodeTool"));
        const vectorField stick(get<vectorField>(state, "stickPosition"));
        const scalarField tc(get<scalarField>(state, "nodeContactTime"));
        const vectorField nc(get<vectorField>(state, "nodeContactNormal"));

        const List<sheetRefinement::nodeWeightList>& weights = m.weights();
        const label nNew = weights.size();
        labelList toolN(nNew, -1);
        vectorField stickN(nNew, Zero);
        scalarField tcN(nNew, -1);
        vectorField ncN(nNew, Zero);
        label nStuckNew = 0;
        forAll(weights, i)
        {
            const sheetRefinement::nodeWeightList& w = weights[i];
            label k = tool[w[0].first()];
            scalar tFirst = 0;
            bool touched = true;
            vector nSum(Zero);
            for (const auto& wj : w)
            {
                const label j = wj.first();
                if (tool[j] != k)
                {
                    k = -1;
                }
                touched = touched && tc[j] >= 0;
                tFirst = max(tFirst, tc[j]);
                stickN[i] += wj.second()*stick[j];
                nSum += wj.second()*nc[j];
            }
            toolN[i] = k;
            if (touched)
            {
                tcN[i] = tFirst;
                ncN[i] = nSum/max(mag(nSum), VSMALL);
            }
            if (k >= 0 && w.size() > 1)
            {
                ++nStuckNew;
            }
        }
        state.set("nodeTool", m.localOrder(toolN));
        state.set("stickPosition", m.localOrder(stickN));
        state.set("nodeContactTime", m.localOrder(tcN));
        state.set("nodeContactNormal", m.localOrder(ncN));
        Info<< "New nodes in contact (all parents on the same tool): "
            << nStuckNew << endl;
    }
    // --- end contact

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
