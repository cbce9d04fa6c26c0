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
    Foam::sheetIntegrationState

Description
    The owner (see sheetState) of the restart entry integrationDeltaT of
    sheetIntegration: the adaptive step of every scheme of the schedule
    (0 for explicit).  Optional: a state written before it restarts at the
    first deltaT.  Not tied to the mesh: a refinement event keeps it.

\*---------------------------------------------------------------------------*/

#include "sheetState.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class sheetIntegrationState Declaration
\*---------------------------------------------------------------------------*/

class sheetIntegrationState
:
    public sheetState
{
public:

    //- Runtime type information
    TypeName("sheetIntegration");

    //- Construct from the case's membraneProperties
    explicit sheetIntegrationState(const dictionary& properties)
    :
        sheetState(properties)
    {}

    virtual wordList keys() const
    {
        return wordList();
    }

    virtual wordList optionalKeys() const
    {
        return wordList({"integrationDeltaT"});
    }

    virtual void map(dictionary& state, const sheetStateMap& m) const
    {}
};

defineTypeNameAndDebug(sheetIntegrationState, 0);
addToRunTimeSelectionTable(sheetState, sheetIntegrationState, dictionary);

} // End namespace Foam


// ************************************************************************* //
