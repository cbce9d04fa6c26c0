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

#include "neoHookean.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace hyperelasticLaws
{
    defineTypeNameAndDebug(neoHookean, 0);
    addToRunTimeSelectionTable(hyperelasticLaw, neoHookean, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hyperelasticLaws::neoHookean::neoHookean(const dictionary& dict)
:
    hyperelasticLaw(),
    C10_
    (
        formFlow::readPositiveCoeff
        (
            formFlow::modelCoeffs(dict, typeName),
            "C10"
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::hyperelasticLaws::neoHookean::W
(
    const scalar l1,
    const scalar l2
) const
{
    const scalar l3 = 1/(l1*l2);

    return C10_*(sqr(l1) + sqr(l2) + sqr(l3) - 3);
}


void Foam::hyperelasticLaws::neoHookean::principalCauchy
(
    const scalar l1,
    const scalar l2,
    scalar& sigma1,
    scalar& sigma2
) const
{
    const scalar l3sqr = 1/sqr(l1*l2);

    sigma1 = 2*C10_*(sqr(l1) - l3sqr);
    sigma2 = 2*C10_*(sqr(l2) - l3sqr);
}


Foam::scalar Foam::hyperelasticLaws::neoHookean::shearModulus() const
{
    return 2*C10_;
}


// ************************************************************************* //
