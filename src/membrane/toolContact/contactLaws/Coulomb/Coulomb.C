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

#include "Coulomb.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{
    defineTypeNameAndDebug(Coulomb, 0);
    addToRunTimeSelectionTable(contactLaw, Coulomb, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactLaws::Coulomb::Coulomb(const dictionary& dict)
:
    contactLaw(dict),
    mu_(formFlow::readNonNegativeCoeff(dict, "mu"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::contactLaws::Coulomb::slide
(
    const vector& vBase,
    const vector& vt,
    const scalar magVt,
    const scalar dvn
) const
{
    const scalar dvt = mu_*dvn;
    if (magVt <= dvt)
    {
        return vBase;
    }
    return vBase + vt*(1 - dvt/magVt);
}


// ************************************************************************* //
