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
    Foam::formingMonitorsState

Description
    The owner (see sheetState) of the restart entries of formingMonitors:
    the solver's step counter and the state of the snap-through and
    quasi-static checks.  Not tied to the mesh: a refinement event keeps
    them.

\*---------------------------------------------------------------------------*/

#include "sheetState.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class formingMonitorsState Declaration
\*---------------------------------------------------------------------------*/

class formingMonitorsState
:
    public sheetState
{
public:

    //- Runtime type information
    TypeName("formingMonitors");

    //- Construct from the case's membraneProperties
    explicit formingMonitorsState(const dictionary& properties)
    :
        sheetState(properties)
    {}

    virtual wordList keys() const
    {
        return wordList
        ({
            "steps", "snapV0", "snapP0", "snapT0", "snapKmax",
            "snapReported", "snapArmed", "overKineticLimit"
        });
    }

    virtual void map(dictionary& state, const sheetStateMap& m) const
    {

    }
};

defineTypeNameAndDebug(formingMonitorsState, 0);
addToRunTimeSelectionTable(sheetState, formingMonitorsState, dictionary);

} // End namespace Foam


// ************************************************************************* //
