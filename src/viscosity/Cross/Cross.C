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

#include "Cross.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityLaws
{
    defineTypeNameAndDebug(Cross, 0);
    addToRunTimeSelectionTable(viscosityLaw, Cross, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityLaws::Cross::Cross(const dictionary& dict)
:
    viscosityLaw(dict)
{
    const dictionary& coeffs = formFlow::modelCoeffs(dict, typeName);

    eta0_ = formFlow::readPositiveCoeff(coeffs, "eta0");
    tauStar_ = formFlow::readPositiveCoeff(coeffs, "tauStar");
    n_ = formFlow::readBoundedCoeff(coeffs, "n", 0, 1);
    etaInf_ = formFlow::readNonNegativeCoeff(coeffs, "etaInf", 0);

    if (!(etaInf_ < eta0_))
    {
        formFlow::badCoeff
        (
            coeffs,
            "etaInf",
            "must be < eta0 = " + Foam::name(eta0_)
          + ", found " + Foam::name(etaInf_)
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::viscosityLaws::Cross::eta
(
    const scalar,
    const scalar shearRate,
    const scalar
) const
{
    return
        etaInf_
      + (eta0_ - etaInf_)
       /(1 + pow(eta0_*max(shearRate, scalar(0))/tauStar_, 1 - n_));
}


Foam::scalar Foam::viscosityLaws::Cross::eta0
(
    const scalar,
    const scalar
) const
{
    return eta0_;
}


Foam::scalar Foam::viscosityLaws::Cross::etaAndSlope
(
    const scalar,
    const scalar shearRate,
    const scalar,
    scalar& dEtaDShearRate
) const
{
    // eta = etaInf + (eta0 - etaInf)/(1 + x), x = (eta0 g/tauStar)^(1 - n):
    // deta/dg = -(eta0 - etaInf)(1 - n) x/(g (1 + x)^2), 0 at rest
    const scalar g = max(shearRate, scalar(0));
    const scalar x = pow(eta0_*g/tauStar_, 1 - n_);
    const scalar a = (eta0_ - etaInf_)/(1 + x);
    dEtaDShearRate = g > VSMALL ? -a*(1 - n_)*x/(g*(1 + x)) : 0;
    return etaInf_ + a;
}


// ************************************************************************* //
