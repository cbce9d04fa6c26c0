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

#include "implicitContact.H"
#include "membraneSheet.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(implicitContact, 0);
    defineRunTimeSelectionTable(implicitContact, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::implicitContact::implicitContact(const dictionary&)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::vector& Foam::implicitContact::force
(
    const label,
    const point&,
    const vector&,
    const scalar,
    const vector&
)
{
    return vector::zero;
}


void Foam::implicitContact::finish
(
    membraneSheet& sheet,
    const word&,
    const scalar t,
    const scalar dt,
    const pointField& x0,
    const vectorField& v0,
    const vectorField& fInt0,
    const vectorField& fExt0,
    const pointField&
) const
{
    // The tools act kinematically on the converged step
    sheet.finishImplicitStep(t, dt, x0, v0, fInt0, fExt0);
}


// ************************************************************************* //
