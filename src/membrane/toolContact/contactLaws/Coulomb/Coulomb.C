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


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::contactLaws::Coulomb::readFrictionCoeff
(
    const dictionary& dict
)
{
    // mu is the former name of frictionCoeff: older cases keep working,
    // and mu stays the viscosity's name everywhere else
    const bool old = dict.found("mu", keyType::LITERAL);
    if (old && dict.found("frictionCoeff", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Tool dictionary " << dict.name() << " gives both "
            << "frictionCoeff and its former name mu: give frictionCoeff"
            << exit(FatalIOError);
    }
    if (!old && !dict.found("frictionCoeff", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Entry frictionCoeff (the Coulomb friction coefficient, "
            << "former name mu) missing from the tool dictionary "
            << dict.name() << exit(FatalIOError);
    }
    return formFlow::readNonNegativeCoeff(dict, old ? "mu" : "frictionCoeff");
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::contactLaws::Coulomb::Coulomb(const dictionary& dict)
:
    contactLaw(dict),
    mu_(readFrictionCoeff(dict))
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
