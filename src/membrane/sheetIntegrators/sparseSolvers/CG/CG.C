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

#include "CG.H"
#include "addToRunTimeSelectionTable.H"

#include <Eigen/IterativeLinearSolvers>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sparseSolvers
{
    defineTypeNameAndDebug(CG, 0);
    addToRunTimeSelectionTable(sparseSolver, CG, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sparseSolvers::CG::CG(const dictionary& dict)
:
    sparseSolver(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sparseSolvers::CG::solve
(
    const matrix& K,
    const column& b,
    column& x
)
{
    Eigen::ConjugateGradient<matrix, Eigen::Lower|Eigen::Upper> it;
    it.setTolerance(1e-12);
    it.compute(K);
    x = it.solve(b);
    if (it.info() != Eigen::Success) return false;

    return x.allFinite();
}


// ************************************************************************* //
