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

#include "equationOfState.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(equationOfState, 0);
    defineRunTimeSelectionTable(equationOfState, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::equationOfState::equationOfState(const dictionary&)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::equationOfState::bulkModulus
(
    const scalar p,
    const scalar T
) const
{
    return rho(p, T)/psi(p, T);
}


bool Foam::equationOfState::incompressible() const
{
    return false;
}


bool Foam::equationOfState::hasMoltenForm() const
{
    return false;
}


bool Foam::equationOfState::isMelt(const scalar, const scalar) const
{
    return false;
}


Foam::scalar Foam::equationOfState::pMolten
(
    const scalar,
    const scalar
) const
{
    FatalErrorInFunction
        << "The " << type() << " equation of state has no molten form"
        << " p(J, T)." << nl
        << "    Select an equation of state with a molten form (Tait)"
        << exit(FatalError);

    return 0;
}


// ************************************************************************* //
