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

#include "CrossWLF.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityLaws
{
    defineTypeNameAndDebug(CrossWLF, 0);
    addToRunTimeSelectionTable(viscosityLaw, CrossWLF, dictionary);
}
}

const Foam::Enum<Foam::viscosityLaws::CrossWLF::pressureShiftType>
Foam::viscosityLaws::CrossWLF::pressureShiftNames
({
    { pressureShiftType::Tstar, "Tstar" },
    { pressureShiftType::TstarAndA2, "TstarAndA2" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityLaws::CrossWLF::CrossWLF(const dictionary& dict)
:
    viscosityLaw(dict)
{
    const dictionary& coeffs = formFlow::modelCoeffs(dict, typeName);

    n_ = formFlow::readBoundedCoeff(coeffs, "n", 0, 1);
    tauStar_ = formFlow::readPositiveCoeff(coeffs, "tauStar");
    D1_ = formFlow::readPositiveCoeff(coeffs, "D1");
    D2_ = formFlow::readPositiveCoeff(coeffs, "D2");
    D3_ = formFlow::readNonNegativeCoeff(coeffs, "D3", 0);
    A1_ = formFlow::readPositiveCoeff(coeffs, "A1");
    A2_ = formFlow::readPositiveCoeff(coeffs, "A2");

    // Default: the form of the cards written before the option (A2
    // constant), so that an old card gives the old viscosity
    const bool shiftGiven = coeffs.found("pressureShift");
    pressureShift_ = pressureShiftNames.getOrDefault
    (
        "pressureShift",
        coeffs,
        pressureShiftType::Tstar
    );
    formFlow::echoEntry
    (
        "pressureShift",
        pressureShiftNames[pressureShift_],
        !shiftGiven
    );

    if (!shiftGiven && D3_ > 0)
    {
        WarningInFunction
            << "D3 = " << D3_ << " > 0 without pressureShift in "
            << coeffs.name() << ": read as pressureShift Tstar (A2 constant)."
            << nl << "    Cards from Moldflow's seven-coefficient form "
            << "(A2 = A2~ + D3 p) need pressureShift TstarAndA2." << endl;
    }
    etaInf_ = formFlow::readNonNegativeCoeff(coeffs, "etaInf", 0);
    etaMax_ = formFlow::readPositiveCoeff(coeffs, "etaMax", 1e12);

    if (!(etaMax_ > etaInf_))
    {
        formFlow::badCoeff
        (
            coeffs,
            "etaMax",
            "must be > etaInf = " + Foam::name(etaInf_)
          + ", found " + Foam::name(etaMax_)
        );
    }

    lnEtaMaxByD1_ = log(etaMax_/D1_);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::viscosityLaws::CrossWLF::eta0
(
    const scalar T,
    const scalar p
) const
{
    const scalar dT = T - Tstar(p);
    const scalar denom = A2(p) + dT;

    if (denom <= 0)
    {
        return etaMax_;
    }

    // Compare exponents: exp() of a large exponent would overflow
    const scalar x = -A1_*dT/denom;

    if (x >= lnEtaMaxByD1_)
    {
        return etaMax_;
    }

    return D1_*exp(x);
}


Foam::scalar Foam::viscosityLaws::CrossWLF::eta
(
    const scalar T,
    const scalar shearRate,
    const scalar p
) const
{
    const scalar eta0 = this->eta0(T, p);

    return
        etaInf_
      + (eta0 - etaInf_)
       /(1 + pow(eta0*max(shearRate, scalar(0))/tauStar_, 1 - n_));
}


Foam::scalar Foam::viscosityLaws::CrossWLF::etaAndSlope
(
    const scalar T,
    const scalar shearRate,
    const scalar p,
    scalar& dEtaDShearRate
) const
{
    const scalar eta0 = this->eta0(T, p);
    const scalar g = max(shearRate, scalar(0));

    // eta = etaInf + (eta0 - etaInf)/(1 + u), u = (eta0 g/tau*)^(1 - n):
    // deta/dg = -(eta0 - etaInf)(1 - n) u/(g (1 + u)^2), 0 at rest (the
    // membrane's stress ~ g eta makes the product vanish there)
    const scalar u = pow(eta0*g/tauStar_, 1 - n_);
    const scalar a = (eta0 - etaInf_)/(1 + u);
    dEtaDShearRate = g > VSMALL ? -a*(1 - n_)*u/(g*(1 + u)) : 0;
    return etaInf_ + a;
}


// ************************************************************************* //
