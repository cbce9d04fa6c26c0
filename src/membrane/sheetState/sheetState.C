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
#include "HashTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sheetState, 0);
    defineRunTimeSelectionTable(sheetState, dictionary);
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::PtrList<Foam::sheetState> Foam::sheetState::owners
(
    const dictionary& properties
)
{
    const wordList names(dictionaryConstructorTablePtr_->sortedToc());
    PtrList<sheetState> result(names.size());
    forAll(names, i)
    {
        result.set
        (
            i,
            (*dictionaryConstructorTablePtr_->cfind(names[i]))(properties)
        );
    }
    return result;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sheetState::check
(
    const dictionary& state,
    const PtrList<sheetState>& owners
)
{
    const wordList names(dictionaryConstructorTablePtr_->sortedToc());
    HashTable<word> owner;
    forAll(owners, i)
    {
        for (const word& key : owners[i].keys())
        {
            if (!owner.insert(key, names[i]))
            {
                FatalErrorInFunction
                    << "Entry " << key << " of the sheet state is claimed by "
                    << owner[key] << " and " << names[i]
                    << exit(FatalError);
            }
            if (!state.found(key, keyType::LITERAL))
            {
                FatalIOErrorInFunction(state)
                    << "Entry " << key << " (written by " << names[i]
                    << ") missing from the sheet state " << state.name()
                    << exit(FatalIOError);
            }
        }
        for (const word& key : owners[i].optionalKeys())
        {
            owner.insert(key, names[i]);
        }
    }
    for (const word& key : state.toc())
    {
        if (!owner.found(key))
        {
            FatalIOErrorInFunction(state)
                << "Entry " << key << " of the sheet state " << state.name()
                << " belongs to no part of this case's sheet (owners: "
                << names << "): a state of another set-up?"
                << exit(FatalIOError);
        }
    }
}


void Foam::sheetState::mapAll
(
    dictionary& state,
    const PtrList<sheetState>& owners,
    const sheetStateMap& m
)
{
    check(state, owners);
    forAll(owners, i)
    {
        owners[i].map(state, m);
    }
}


// ************************************************************************* //
