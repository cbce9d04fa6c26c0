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

#include "LDLT.H"
#include "addToRunTimeSelectionTable.H"

#include <Eigen/SparseCholesky>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sparseSolvers
{
    defineTypeNameAndDebug(LDLT, 0);
    addToRunTimeSelectionTable(sparseSolver, LDLT, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sparseSolvers::LDLT::LDLT(const dictionary& dict)
:
    sparseSolver(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sparseSolvers::LDLT::solve
(
    const matrix& K,
    const column& b,
    column& x
)
{
    Eigen::SimplicialLDLT<matrix> ldlt(K);
    if (ldlt.info() != Eigen::Success) return false;
    x = ldlt.solve(b);

    return x.allFinite();
}


bool Foam::sparseSolvers::LDLT::solveColumns
(
    const matrix& K,
    const columns& B,
    columns& X
)
{
    Eigen::SimplicialLDLT<matrix> ldlt(K);
    if (ldlt.info() != Eigen::Success) return false;
    X = ldlt.solve(B);

    return X.allFinite();
}


// ************************************************************************* //
