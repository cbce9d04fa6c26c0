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

#include "powerLaw.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityLaws
{
    defineTypeNameAndDebug(powerLaw, 0);
    addToRunTimeSelectionTable(viscosityLaw, powerLaw, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityLaws::powerLaw::powerLaw(const dictionary& dict)
:
    viscosityLaw(dict)
{
    const dictionary& coeffs = formFlow::modelCoeffs(dict, typeName);

    K_ = formFlow::readPositiveCoeff(coeffs, "K");
    n_ = formFlow::readPositiveCoeff(coeffs, "n");
    etaMin_ = formFlow::readNonNegativeCoeff(coeffs, "etaMin", 0);
    etaMax_ = formFlow::readPositiveCoeff(coeffs, "etaMax", 1e12);

    if (!(etaMax_ > etaMin_))
    {
        formFlow::badCoeff
        (
            coeffs,
            "etaMax",
            "must be > etaMin = " + Foam::name(etaMin_)
          + ", found " + Foam::name(etaMax_)
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::viscosityLaws::powerLaw::eta
(
    const scalar,
    const scalar shearRate,
    const scalar
) const
{
    return min
    (
        etaMax_,
        max(etaMin_, K_*pow(max(shearRate, ROOTVSMALL), n_ - 1))
    );
}


Foam::scalar Foam::viscosityLaws::powerLaw::eta0
(
    const scalar,
    const scalar
) const
{
    if (n_ < 1)
    {
        return etaMax_;
    }
    else if (n_ > 1)
    {
        return etaMin_;
    }

    return min(etaMax_, max(etaMin_, K_));
}


Foam::scalar Foam::viscosityLaws::powerLaw::etaAndSlope
(
    const scalar T,
    const scalar shearRate,
    const scalar p,
    scalar& dEtaDShearRate
) const
{
    // eta = K g^(n - 1) between the clips: deta/dg = (n - 1) eta/g; 0
    // where eta is clipped to etaMin or etaMax (and at rest)
    const scalar e = eta(T, shearRate, p);
    const scalar etaLaw = K_*pow(max(shearRate, ROOTVSMALL), n_ - 1);
    dEtaDShearRate =
        (etaLaw > etaMin_ && etaLaw < etaMax_ && shearRate > VSMALL)
      ? (n_ - 1)*e/shearRate
      : 0;
    return e;
}


// ************************************************************************* //
