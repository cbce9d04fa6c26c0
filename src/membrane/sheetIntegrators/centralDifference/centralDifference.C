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

#include "centralDifference.H"
#include "membraneSheet.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sheetIntegrators
{
    defineTypeNameAndDebug(centralDifference, 0);
    addToRunTimeSelectionTable(sheetIntegrator, centralDifference, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetIntegrators::centralDifference::centralDifference
(
    const dictionary& dict
)
:
    sheetIntegrator(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::sheetIntegrators::centralDifference::deltaT
(
    const membraneSheet& sheet
) const
{
    return sheet.stableDeltaT();
}


bool Foam::sheetIntegrators::centralDifference::advance
(
    membraneSheet& sheet,
    const scalar t,
    const scalar dt
)
{
    sheet.evolve(t, dt);
    return true;
}


// ************************************************************************* //
