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

#include "solidStateModel.H"
#include "transform.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(solidStateModel, 0);
    defineRunTimeSelectionTable(solidStateModel, dictionary);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::symmTensor Foam::solidStateModel::sigma
(
    const tensor& F,
    const tensor& Fmolten
) const
{
    const symmTensor E
    (
        0.5*(symm(F.T() & F) - symm(Fmolten.T() & Fmolten))
    );

    return transform(F, S(E))/det(F);
}


Foam::symmTensor Foam::solidStateModel::blend
(
    const scalar X,
    const symmTensor& sigmaSolid,
    const symmTensor& sigmaMolten
)
{
    const scalar Xc = min(max(X, scalar(0)), scalar(1));

    return Xc*sigmaSolid + (1 - Xc)*sigmaMolten;
}


// ************************************************************************* //
