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

#include "Ogden.H"
#include "coefficients.H"
#include "FlatOutput.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace hyperelasticLaws
{
    defineTypeNameAndDebug(Ogden, 0);
    addToRunTimeSelectionTable(hyperelasticLaw, Ogden, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace
{

//- Read a required list of scalars and echo it like the scalar readers
scalarList readCoeffList(const dictionary& dict, const word& key)
{
    scalarList value(dict.get<scalarList>(key));

    Info<< "        " << key.c_str() << ' ';
    for (label i = key.size(); i < 14; ++i)
    {
        Info<< ' ';
    }
    Info<< flatOutput(value) << endl;

    return value;
}

} // End anonymous namespace
} // End namespace Foam


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::hyperelasticLaws::Ogden::Ogden(const dictionary& dict)
:
    hyperelasticLaw(),
    mu_(),
    alpha_()
{
    const dictionary& coeffs = formFlow::modelCoeffs(dict, typeName);

    mu_ = readCoeffList(coeffs, "mu");
    alpha_ = readCoeffList(coeffs, "alpha");

    if (mu_.empty())
    {
        formFlow::badCoeff(coeffs, "mu", "must have at least one term");
    }

    if (alpha_.size() != mu_.size())
    {
        formFlow::badCoeff
        (
            coeffs,
            "alpha",
            "must have as many terms as mu (" + Foam::name(mu_.size())
          + "), found " + Foam::name(alpha_.size())
        );
    }

    forAll(alpha_, p)
    {
        if (alpha_[p] == 0)
        {
            formFlow::badCoeff
            (
                coeffs,
                "alpha",
                "every exponent must be non-zero, term "
              + Foam::name(p) + " is 0"
            );
        }
    }

    if (!(shearModulus() > 0))
    {
        formFlow::badCoeff
        (
            coeffs,
            "mu",
            "the initial shear modulus sum mu_p alpha_p/2 must be > 0,"
            " found " + Foam::name(shearModulus())
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::hyperelasticLaws::Ogden::W
(
    const scalar l1,
    const scalar l2
) const
{
    const scalar l3 = 1/(l1*l2);

    scalar w = 0;
    forAll(mu_, p)
    {
        const scalar a = alpha_[p];
        w += mu_[p]/a*(pow(l1, a) + pow(l2, a) + pow(l3, a) - 3);
    }

    return w;
}


void Foam::hyperelasticLaws::Ogden::principalCauchy
(
    const scalar l1,
    const scalar l2,
    scalar& sigma1,
    scalar& sigma2
) const
{
    const scalar l3 = 1/(l1*l2);

    sigma1 = 0;
    sigma2 = 0;
    forAll(mu_, p)
    {
        const scalar a = alpha_[p];
        const scalar l3a = pow(l3, a);
        sigma1 += mu_[p]*(pow(l1, a) - l3a);
        sigma2 += mu_[p]*(pow(l2, a) - l3a);
    }
}


Foam::scalar Foam::hyperelasticLaws::Ogden::shearModulus() const
{
    scalar mu0 = 0;
    forAll(mu_, p)
    {
        mu0 += 0.5*mu_[p]*alpha_[p];
    }

    return mu0;
}


// ************************************************************************* //
