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

Description
    The restart entries of the membrane laws (membraneLaw::writeState):
    the frozen molten-state deformation of every face, faceFrozen and
    faceFmolten, written by every law; absent from older state files
    (the faces are then molten).  Face entries: the children of a refined
    face inherit them.

\*---------------------------------------------------------------------------*/

#include "sheetState.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class membraneLawState Declaration
\*---------------------------------------------------------------------------*/

class membraneLawState
:
    public sheetState
{
public:

    //- Runtime type information
    TypeName("membraneLaw");


    // Constructors

        //- Construct from the case's membraneProperties
        explicit membraneLawState(const dictionary& properties)
        :
            sheetState(properties)
        {}


    // Member Functions

        virtual wordList keys() const
        {
            return wordList();
        }

        virtual wordList optionalKeys() const
        {
            return wordList({"faceFrozen", "faceFmolten"});
        }

        virtual void map(dictionary& state, const sheetStateMap& m) const
        {
            if (state.found("faceFrozen", keyType::LITERAL))
            {
                mapFaceEntry<bool>(state, "faceFrozen", m);
                mapFaceEntry<tensor>(state, "faceFmolten", m);
            }
        }
};


defineTypeNameAndDebug(membraneLawState, 0);
addToRunTimeSelectionTable(sheetState, membraneLawState, dictionary);

} // End namespace Foam


// ************************************************************************* //
