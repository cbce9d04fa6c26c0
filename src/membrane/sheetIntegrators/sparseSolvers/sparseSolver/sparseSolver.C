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

#include "sparseSolver.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sparseSolver, 0);
    defineRunTimeSelectionTable(sparseSolver, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sparseSolver::sparseSolver(const dictionary&)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sparseSolver::solveColumns
(
    const matrix& K,
    const columns& B,
    columns& X
)
{
    X.resize(B.rows(), B.cols());
    column x(B.rows());
    for (Eigen::Index j = 0; j < B.cols(); ++j)
    {
        if (!solve(K, B.col(j), x))
        {
            return false;
        }
        X.col(j) = x;
    }
    return true;
}


// ************************************************************************* //
