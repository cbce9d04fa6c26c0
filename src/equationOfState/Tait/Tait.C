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

#include "Tait.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(Tait, 0);
    addToRunTimeSelectionTable(equationOfState, Tait, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline void Foam::equationsOfState::Tait::volume
(
    const scalar p,
    const scalar T,
    scalar& v,
    scalar& dvdp
) const
{
    const scalar dT = T - b5_;

    if (T > Tt(p))
    {
        const scalar v0 = b1m_ + b2m_*dT;
        const scalar B = b3m_*std::exp(-b4m_*dT);

        v = v0*(1 - C_*std::log1p(p/B));
        dvdp = -v0*C_/(B + p);
    }
    else
    {
        const scalar v0 = b1s_ + b2s_*dT;
        const scalar B = b3s_*std::exp(-b4s_*dT);
        const scalar vt = b7_*std::exp(b8_*dT - b9_*p);

        v = v0*(1 - C_*std::log1p(p/B)) + vt;
        dvdp = -v0*C_/(B + p) - b9_*vt;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::equationsOfState::Tait::Tait(const dictionary& dict)
:
    equationOfState(dict)
{
    const dictionary& coeffs = formFlow::modelCoeffs(dict, typeName);

    b1m_ = formFlow::readPositiveCoeff(coeffs, "b1m");
    b2m_ = formFlow::readNonNegativeCoeff(coeffs, "b2m");
    b3m_ = formFlow::readPositiveCoeff(coeffs, "b3m");
    b4m_ = formFlow::readNonNegativeCoeff(coeffs, "b4m");
    b1s_ = formFlow::readPositiveCoeff(coeffs, "b1s");
    b2s_ = formFlow::readNonNegativeCoeff(coeffs, "b2s");
    b3s_ = formFlow::readPositiveCoeff(coeffs, "b3s");
    b4s_ = formFlow::readNonNegativeCoeff(coeffs, "b4s");
    b5_ = formFlow::readPositiveCoeff(coeffs, "b5");
    b6_ = formFlow::readNonNegativeCoeff(coeffs, "b6");
    b7_ = formFlow::readNonNegativeCoeff(coeffs, "b7");
    b8_ = formFlow::readCoeff(coeffs, "b8");
    b9_ = formFlow::readNonNegativeCoeff(coeffs, "b9");
    C_ = formFlow::readCoeff(coeffs, "C", 0.0894);

    if (!(C_ > 0 && C_ < 1))
    {
        formFlow::badCoeff
        (
            coeffs,
            "C",
            "must lie in (0, 1), found " + Foam::name(C_)
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::equationsOfState::Tait::v
(
    const scalar p,
    const scalar T
) const
{
    scalar v, dvdp;
    volume(p, T, v, dvdp);
    return v;
}


Foam::scalar Foam::equationsOfState::Tait::v0Melt(const scalar T) const
{
    return b1m_ + b2m_*(T - b5_);
}


Foam::scalar Foam::equationsOfState::Tait::BMelt(const scalar T) const
{
    return b3m_*std::exp(-b4m_*(T - b5_));
}


Foam::scalar Foam::equationsOfState::Tait::rho
(
    const scalar p,
    const scalar T
) const
{
    scalar v, dvdp;
    volume(p, T, v, dvdp);
    return 1/v;
}


Foam::scalar Foam::equationsOfState::Tait::psi
(
    const scalar p,
    const scalar T
) const
{
    scalar v, dvdp;
    volume(p, T, v, dvdp);
    return -dvdp/(v*v);
}


Foam::scalar Foam::equationsOfState::Tait::bulkModulus
(
    const scalar p,
    const scalar T
) const
{
    scalar v, dvdp;
    volume(p, T, v, dvdp);
    return -v/dvdp;
}


bool Foam::equationsOfState::Tait::hasMoltenForm() const
{
    return true;
}


bool Foam::equationsOfState::Tait::isMelt
(
    const scalar p,
    const scalar T
) const
{
    return T > Tt(p);
}


Foam::scalar Foam::equationsOfState::Tait::pMolten
(
    const scalar J,
    const scalar T
) const
{
    return BMelt(T)*std::expm1((1 - J)/C_);
}


// ************************************************************************* //
