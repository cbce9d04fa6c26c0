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
#include "error.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Type Foam::sheetState::get(const dictionary& state, const word& key)
{
    if (!state.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(state)
            << "Entry " << key << " missing from the sheet state "
            << state.name() << ": not a complete restart state of this "
            << "case (written by another version or another set-up?)"
            << exit(FatalIOError);
    }
    return state.get<Type>(key, keyType::LITERAL);
}


template<class Type>
void Foam::sheetState::mapNodeEntry
(
    dictionary& state,
    const word& key,
    const sheetStateMap& m
)
{
    state.set(key, m.mapNodes(get<List<Type>>(state, key)));
}


template<class Type>
void Foam::sheetState::mapFaceEntry
(
    dictionary& state,
    const word& key,
    const sheetStateMap& m
)
{
    state.set(key, m.mapFaces(get<List<Type>>(state, key)));
}


// ************************************************************************* //
