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
    Foam::sheetHeatState

Description
    The owner (see sheetState) of the restart entries of sheetHeat (the
    layer temperatures, Nakamura integrals, surface temperatures and the
    pending time), there when membraneProperties has a heat
    sub-dictionary.  A refinement event lets the children inherit their
    parent's layers.

\*---------------------------------------------------------------------------*/

#include "sheetState.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class sheetHeatState Declaration
\*---------------------------------------------------------------------------*/

class sheetHeatState
:
    public sheetState
{
public:

    //- Runtime type information
    TypeName("sheetHeat");

    //- Construct from the case's membraneProperties
    explicit sheetHeatState(const dictionary& properties)
    :
        sheetState(properties)
    {}

    virtual wordList keys() const
    {
        if (!properties_.found("heat"))
        {
            return wordList();
        }
        return wordList
        ({
            "heatPending", "heatLayerT", "heatTheta", "heatTplus",
            "heatTminus"
        });
    }

    virtual void map(dictionary& state, const sheetStateMap& m) const
    {
        if (!properties_.found("heat"))
        {
            return;
        }
        for
        (
            const word key
          : {"heatLayerT", "heatTheta", "heatTplus", "heatTminus"}
        )
        {
            mapFaceEntry<scalar>(state, key, m);
        }
    }
};

defineTypeNameAndDebug(sheetHeatState, 0);
addToRunTimeSelectionTable(sheetState, sheetHeatState, dictionary);

} // End namespace Foam


// ************************************************************************* //
