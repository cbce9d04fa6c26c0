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

#include "direct.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sparseSolvers
{
    defineTypeNameAndDebug(direct, 0);
    addToRunTimeSelectionTable(sparseSolver, direct, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sparseSolvers::direct::direct(const dictionary& dict)
:
    sparseSolver(dict),
    ldlt_(dict),
    lu_(dict),
    used_(nullptr)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sparseSolvers::direct::select(const matrix& K)
{
    // The Cholesky factorisation is cheaper, but reads only one triangle:
    // only for a tangent symmetric to round-off
    const matrix A(K - matrix(K.transpose()));
    const double asym = A.norm();
    if (asym <= 1e-10*K.norm())
    {
        used_ = &ldlt_;
    }
    else
    {
        used_ = &lu_;
    }
}


bool Foam::sparseSolvers::direct::solve
(
    const matrix& K,
    const column& b,
    column& x
)
{
    select(K);
    return used_->solve(K, b, x);
}


bool Foam::sparseSolvers::direct::solveColumns
(
    const matrix& K,
    const columns& B,
    columns& X
)
{
    select(K);
    return used_->solveColumns(K, B, X);
}


// ************************************************************************* //
