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

#include "implicitContact.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::implicitContact> Foam::implicitContact::New
(
    const dictionary& dict
)
{
    const word contactType
    (
        dict.getOrDefault<word>("contact", "kinematic")
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(contactType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "contact",
            contactType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    Info<< "        contact " << contactType << endl;

    return autoPtr<implicitContact>(cstrIter()(dict));
}


// ************************************************************************* //
