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

#include "orientationClosure.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::orientationClosure> Foam::orientationClosure::New
(
    const dictionary& dict
)
{
    const bool found = dict.found("closure");
    const word closureType
    (
        found ? dict.get<word>("closure") : word("IBOF")
    );

    Info<< "        closure        " << closureType;
    if (!found)
    {
        Info<< " (default)";
    }
    Info<< endl;

    Info<< "Selecting orientation closure " << closureType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(closureType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "orientation closure",
            closureType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<orientationClosure>(cstrIter()(dict));
}


// ************************************************************************* //
