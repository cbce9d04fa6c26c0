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

#include "thicknessModel.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::thicknessModel> Foam::thicknessModel::New
(
    const dictionary& dict,
    const polymerMaterial& material,
    const scalar rho0,
    const scalar pRef,
    const label nFaces,
    const word& defaultType
)
{
    const word modelType(dict.getOrDefault<word>("thickness", defaultType));

    Info<< "    thickness " << modelType
        << (dict.found("thickness") ? "" : " (default)") << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown thickness " << modelType << " in " << dict.name()
            << nl << nl << "Valid thickness models :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict, material, rho0, pRef, nFaces);
}


// ************************************************************************* //
