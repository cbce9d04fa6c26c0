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

#include "membraneLaw.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::membraneLaw> Foam::membraneLaw::New
(
    const dictionary& dict,
    const polymerMaterial& material,
    const scalar pRef,
    const label nFaces
)
{
    const word modelType
    (
        dict.getOrDefault<word>("sheetModel", "hyperelastic")
    );

    // The solid part is a choice of the blend only
    if (dict.found("solidLaw"))
    {
        const word solidLaw(dict.get<word>("solidLaw"));
        if (solidLaw != "hyperelastic" && solidLaw != "solidState")
        {
            FatalIOErrorInFunction(dict)
                << "Unknown solidLaw " << solidLaw << " in " << dict.name()
                << " (hyperelastic or solidState)" << exit(FatalIOError);
        }
        if (modelType != "blend" && solidLaw == "solidState")
        {
            FatalIOErrorInFunction(dict)
                << "solidLaw solidState is the solid part of sheetModel "
                << "blend (sheetModel is " << modelType << ")"
                << exit(FatalIOError);
        }
    }

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown sheetModel " << modelType << " in " << dict.name()
            << nl << nl << "Valid sheetModels :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict, material, pRef, nFaces);
}


// ************************************************************************* //
