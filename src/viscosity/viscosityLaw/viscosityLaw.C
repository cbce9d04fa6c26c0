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

#include "viscosityLaw.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(viscosityLaw, 0);
    defineRunTimeSelectionTable(viscosityLaw, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityLaw::viscosityLaw(const dictionary&)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::viscosityLaw::etaAndSlope
(
    const scalar T,
    const scalar shearRate,
    const scalar p,
    scalar& dEtaDShearRate
) const
{
    const scalar g = max(shearRate, scalar(0));
    const scalar h = 1e-6*max(g, scalar(1e-3));
    const scalar lo = max(g - h, scalar(0));
    dEtaDShearRate = (eta(T, g + h, p) - eta(T, lo, p))/(g + h - lo);
    return eta(T, g, p);
}


// ************************************************************************* //
