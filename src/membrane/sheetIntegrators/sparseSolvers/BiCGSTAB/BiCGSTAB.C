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

#include "BiCGSTAB.H"
#include "addToRunTimeSelectionTable.H"

#include <Eigen/IterativeLinearSolvers>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sparseSolvers
{
    defineTypeNameAndDebug(BiCGSTAB, 0);
    addToRunTimeSelectionTable(sparseSolver, BiCGSTAB, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sparseSolvers::BiCGSTAB::BiCGSTAB(const dictionary& dict)
:
    sparseSolver(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sparseSolvers::BiCGSTAB::solve
(
    const matrix& K,
    const column& b,
    column& x
)
{
    Eigen::BiCGSTAB<matrix, Eigen::IncompleteLUT<double>> it;
    it.setTolerance(1e-12);
    it.compute(K);
    if (it.info() != Eigen::Success) return false;
    x = it.solve(b);
    if (it.info() != Eigen::Success) return false;

    return x.allFinite();
}


// ************************************************************************* //
