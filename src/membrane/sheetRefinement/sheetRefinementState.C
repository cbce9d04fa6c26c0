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


Class
    Foam::sheetRefinementState

Description
    The owner (see sheetState) of the restart entry refined: true in a
    state mapped by refineSheet (the solver then recomputes the forces
    from the positions), absent from the states the solver writes.

\*---------------------------------------------------------------------------*/

#include "sheetState.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class sheetRefinementState Declaration
\*---------------------------------------------------------------------------*/

class sheetRefinementState
:
    public sheetState
{
public:

    //- Runtime type information
    TypeName("sheetRefinement");

    //- Construct from the case's membraneProperties
    explicit sheetRefinementState(const dictionary& properties)
    :
        sheetState(properties)
    {}

    virtual wordList keys() const
    {
        return wordList();
    }

    virtual wordList optionalKeys() const
    {
        return wordList({"refined"});
    }

    virtual void map(dictionary& state, const sheetStateMap& m) const
    {
        state.set("refined", true);
    }
};

defineTypeNameAndDebug(sheetRefinementState, 0);
addToRunTimeSelectionTable(sheetState, sheetRefinementState, dictionary);

} // End namespace Foam


// ************************************************************************* //
