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

#include "none.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace crystallisationModels
{
    defineTypeNameAndDebug(none, 0);
    addToRunTimeSelectionTable(crystallisationModel, none, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::crystallisationModels::none::none(const dictionary& dict)
:
    crystallisationModel(dict)
{
    Info<< "    no crystallisation (X = 0, no latent heat)" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::crystallisationModels::none::active() const
{
    return false;
}


Foam::scalar Foam::crystallisationModels::none::K
(
    const scalar,
    const scalar
) const
{
    return 0;
}


Foam::scalar Foam::crystallisationModels::none::n() const
{
    return 1;
}


Foam::scalar Foam::crystallisationModels::none::dH() const
{
    return 0;
}


Foam::scalar Foam::crystallisationModels::none::X(const scalar) const
{
    return 0;
}


Foam::scalar Foam::crystallisationModels::none::dXdt
(
    const scalar,
    const scalar,
    const scalar
) const
{
    return 0;
}


Foam::scalar Foam::crystallisationModels::none::thetaIncrement
(
    const scalar,
    const scalar,
    const scalar,
    const scalar
) const
{
    return 0;
}


// ************************************************************************* //
