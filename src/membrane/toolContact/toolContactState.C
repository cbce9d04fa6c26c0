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

#include "sheetState.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class toolContactState Declaration
\*---------------------------------------------------------------------------*/

//- The restart entries of toolContact and their map onto a refined sheet
class toolContactState
:
    public sheetState
{
public:

    //- Runtime type information
    TypeName("toolContact");


    // Constructors

        //- Construct from the case's membraneProperties
        explicit toolContactState(const dictionary& properties)
        :
            sheetState(properties)
        {}


    //- Destructor
    virtual ~toolContactState() = default;


    // Member Functions

        //- Written with or without tools (no node in contact then)
        virtual wordList keys() const
        {
            return
            {
                "contactWork", "nodeTool", "stickPosition",
                "nodeContactTime", "nodeContactNormal"
            };
        }

        //- A new node is on a tool when all its parents are on the same
        //  one (stuck, for a law that sticks), at the weighted stick
        //  position; its first contact is the last of its parents' when
        //  all have touched, its normal their weighted mean normalised.
        //  The contact work is the sheet's, unchanged
        virtual void map(dictionary& state, const sheetStateMap& m) const;
};


defineTypeNameAndDebug(toolContactState, 0);
addToRunTimeSelectionTable(sheetState, toolContactState, dictionary);

} // End namespace Foam


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::toolContactState::map
(
    dictionary& state,
    const sheetStateMap& m
) const
{
    const labelList tool(get<labelList>(state, "nodeTool"));
    const vectorField stick(get<vectorField>(state, "stickPosition"));
    const scalarField tc(get<scalarField>(state, "nodeContactTime"));
    const vectorField nc(get<vectorField>(state, "nodeContactNormal"));

    const label nOld = m.nOldNodes();
    if
    (
        tool.size() != nOld || stick.size() != nOld || tc.size() != nOld
     || nc.size() != nOld
    )
    {
        FatalIOErrorInFunction(state)
            << "The contact entries of the sheet state " << state.name()
            << " (nodeTool, stickPosition, nodeContactTime, "
            << "nodeContactNormal) do not have one value for each of the "
            << nOld << " nodes of the sheet" << exit(FatalIOError);
    }

    // In the numbering of the refinement, then in the faMesh's order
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


// ************************************************************************* //
