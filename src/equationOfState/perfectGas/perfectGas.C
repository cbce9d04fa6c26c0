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

#include "perfectGas.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{
    defineTypeNameAndDebug(perfectGas, 0);
    addToRunTimeSelectionTable(equationOfState, perfectGas, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::equationsOfState::perfectGas::perfectGas(const dictionary& dict)
:
    equationOfState(dict),
    R_
    (
        formFlow::readPositiveCoeff
        (
            formFlow::modelCoeffs(dict, typeName),
            "R",
            287.0
        )
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::equationsOfState::perfectGas::rho
(
    const scalar p,
    const scalar T
) const
{
    return p/(R_*T);
}


Foam::scalar Foam::equationsOfState::perfectGas::psi
(
    const scalar,
    const scalar T
) const
{
    return 1/(R_*T);
}


Foam::scalar Foam::equationsOfState::perfectGas::bulkModulus
(
    const scalar p,
    const scalar
) const
{
    return p;
}


// ************************************************************************* //
