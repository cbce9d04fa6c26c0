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

#include "MooneyRivlin.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace hyperelasticLaws
{
    defineTypeNameAndDebug(MooneyRivlin, 0);
    addToRunTimeSelectionTable(hyperelasticLaw, MooneyRivlin, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hyperelasticLaws::MooneyRivlin::MooneyRivlin(const dictionary& dict)
:
    hyperelasticLaw(),
    C10_(0),
    C01_(0)
{
    const dictionary& coeffs = formFlow::modelCoeffs(dict, typeName);

    C10_ = formFlow::readCoeff(coeffs, "C10");
    C01_ = formFlow::readCoeff(coeffs, "C01");

    if (!(shearModulus() > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entries C10 and C01 in dictionary " << coeffs.name()
            << ": the initial shear modulus 2 (C10 + C01) must be > 0,"
            << " found " << shearModulus() << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::hyperelasticLaws::MooneyRivlin::W
(
    const scalar l1,
    const scalar l2
) const
{
    const scalar a = sqr(l1);
    const scalar b = sqr(l2);
    const scalar c = 1/(a*b);

    return C10_*(a + b + c - 3) + C01_*(a*b + b*c + c*a - 3);
}


void Foam::hyperelasticLaws::MooneyRivlin::principalCauchy
(
    const scalar l1,
    const scalar l2,
    scalar& sigma1,
    scalar& sigma2
) const
{
    const scalar a = sqr(l1);
    const scalar b = sqr(l2);
    const scalar c = 1/(a*b);

    sigma1 = 2*(a - c)*(C10_ + C01_*b);
    sigma2 = 2*(b - c)*(C10_ + C01_*a);
}


Foam::scalar Foam::hyperelasticLaws::MooneyRivlin::shearModulus() const
{
    return 2*(C10_ + C01_);
}


// ************************************************************************* //
