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

#include "rhoConst.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(rhoConst, 0);
    addToRunTimeSelectionTable(equationOfState, rhoConst, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::equationsOfState::rhoConst::rhoConst(const dictionary& dict)
:
    equationOfState(dict),
    rho_
    (
        formFlow::readPositiveCoeff
        (
            formFlow::modelCoeffs(dict, typeName),
            "rho"
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::equationsOfState::rhoConst::rho
(
    const scalar,
    const scalar
) const
{
    return rho_;
}


Foam::scalar Foam::equationsOfState::rhoConst::psi
(
    const scalar,
    const scalar
) const
{
    return 0;
}


Foam::scalar Foam::equationsOfState::rhoConst::bulkModulus
(
    const scalar,
    const scalar
) const
{
    return GREAT;
}


bool Foam::equationsOfState::rhoConst::incompressible() const
{
    return true;
}


// ************************************************************************* //
