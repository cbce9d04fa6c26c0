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

#include "LU.H"
#include "addToRunTimeSelectionTable.H"

#include <Eigen/SparseLU>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sparseSolvers
{
    defineTypeNameAndDebug(LU, 0);
    addToRunTimeSelectionTable(sparseSolver, LU, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sparseSolvers::LU::LU(const dictionary& dict)
:
    sparseSolver(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sparseSolvers::LU::solve
(
    const matrix& K,
    const column& b,
    column& x
)
{
    Eigen::SparseLU<matrix> lu;
    lu.analyzePattern(K);
    lu.factorize(K);
    if (lu.info() != Eigen::Success) return false;
    x = lu.solve(b);

    return x.allFinite();
}


bool Foam::sparseSolvers::LU::solveColumns
(
    const matrix& K,
    const columns& B,
    columns& X
)
{
    Eigen::SparseLU<matrix> lu;
    lu.analyzePattern(K);
    lu.factorize(K);
    if (lu.info() != Eigen::Success) return false;
    X = lu.solve(B);

    return X.allFinite();
}


// ************************************************************************* //
