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

#include "Jeffery.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fibreOrientationModels
{
    defineTypeNameAndDebug(Jeffery, 0);

    addToRunTimeSelectionTable
    (
        fibreOrientationModel,
        Jeffery,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::fibreOrientationModels::Jeffery::readLambda
(
    const dictionary& coeffs
)
{
    if (!coeffs.found("aspectRatio"))
    {
        return formFlow::readBoundedCoeff(coeffs, "lambda", -1, 1, 1);
    }

    if (coeffs.found("lambda"))
    {
        formFlow::badCoeff
        (
            coeffs,
            "aspectRatio",
            "give either 'lambda' or 'aspectRatio', not both"
        );
    }

    const scalar r = formFlow::readPositiveCoeff(coeffs, "aspectRatio");
    const scalar lambda = (sqr(r) - 1)/(sqr(r) + 1);

    Info<< "        lambda         " << lambda << " (from aspectRatio)"
        << endl;

    return lambda;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fibreOrientationModels::Jeffery::Jeffery(const dictionary& dict)
:
    fibreOrientationModel(dict),
    lambda_(readLambda(formFlow::modelCoeffs(dict, typeName))),
    CI_
    (
        formFlow::readNonNegativeCoeff
        (
            formFlow::modelCoeffs(dict, typeName),
            "CI",
            0
        )
    ),
    closure_(orientationClosure::New(formFlow::modelCoeffs(dict, typeName)))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::symmTensor Foam::fibreOrientationModels::Jeffery::DADt
(
    const symmTensor& A,
    const tensor& L
) const
{
    const symmTensor D(symm(L));
    const tensor W(skew(L));

    // W.A - A.W = W.A + (W.A)^T since W^T = -W
    symmTensor rate
    (
        twoSymm(W & A)
      + lambda_*(twoSymm(D & A) - 2*closure_->contract(A, D))
    );

    if (CI_ > 0)
    {
        const scalar gammaDot = Foam::sqrt(2*magSqr(D));
        rate += (2*CI_*gammaDot)*(symmTensor::I - 3*A);
    }

    return rate;
}


const Foam::orientationClosure&
Foam::fibreOrientationModels::Jeffery::closure() const
{
    return *closure_;
}


Foam::scalar Foam::fibreOrientationModels::Jeffery::lambda() const
{
    return lambda_;
}


Foam::scalar Foam::fibreOrientationModels::Jeffery::CI() const
{
    return CI_;
}


// ************************************************************************* //
