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

#include "contactOffset.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::contactOffset> Foam::contactOffset::New
(
    const dictionary& dict
)
{
    const word offsetType
    (
        dict.getOrDefault<word>("contactOffset", "none")
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(offsetType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "contactOffset",
            offsetType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    Info<< "    contactOffset " << offsetType
        << (dict.found("contactOffset") ? "" : " (default)") << endl;

    return autoPtr<contactOffset>(cstrIter()(dict));
}


// ************************************************************************* //
