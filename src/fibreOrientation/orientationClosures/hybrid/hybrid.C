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

#include "hybrid.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace orientationClosures
{
    defineTypeNameAndDebug(hybrid, 0);

    addToRunTimeSelectionTable
    (
        orientationClosure,
        hybrid,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::orientationClosures::hybrid::hybrid(const dictionary& dict)
:
    orientationClosure(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::symmTensor Foam::orientationClosures::hybrid::contract
(
    const symmTensor& A,
    const symmTensor& D
) const
{
    const scalar f = 1 - 27*det(A);

    const symmTensor linearAD
    (
        (6.0/7.0)*symmetrisedPQ(symmTensor::I, A, D)
      - (3.0/35.0)*symmetrisedII(D)
    );

    return (1 - f)*linearAD + f*(A && D)*A;
}


// ************************************************************************* //
