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

Class
    Foam::sparseSolvers::BiCGSTAB

Description
    Eigen's BiCGSTAB with an incomplete-LU (IncompleteLUT) or a diagonal
    preconditioner, to a relative residual of 1e-12 by default (far below
    the Newton tolerance, so that Newton keeps its quadratic rate), for any
    tangent.

    The incomplete factorisation can be reused for reusePreconditioner
    solves (the Newton iterations and steps that follow: the tangent
    changes little between them, and the factorisation costs more than the
    iterations); it is computed again when the size or the pattern of the
    tangent changes (a change of the active set of the tools), and when a
    solve with a reused one fails or takes more than twice the iterations
    of the solve right after its computation.  A factorisation of a
    tangent with the pattern of the last one (the implicit schemes keep
    it while the dofs are the same, sheetTangentPattern) keeps the
    fill-reducing ordering (AMD on K + K^T) and is numeric only; the log
    at the end counts the orderings.

    \verbatim
        linearSolver    BiCGSTAB;
        BiCGSTABCoeffs              // optional, defaults printed
        {
            tolerance       1e-12;  // relative residual
            maxIterations   0;      // 0: Eigen's, twice the dofs
            preconditioner  ILUT;   // | diagonal
            fillFactor      10;     // ILUT: fill per row / nonzeros per row
            dropTolerance   1e-12;  // ILUT: relative drop tolerance
            reusePreconditioner 1;  // ILUT: solves per factorisation
        }
    \endverbatim

SourceFiles
    BiCGSTAB.C

\*---------------------------------------------------------------------------*/

#ifndef sparseSolvers_BiCGSTAB_H
#define sparseSolvers_BiCGSTAB_H

#include "sparseSolver.H"

#include <vector>

#include <Eigen/IterativeLinearSolvers>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sparseSolvers
{

/*---------------------------------------------------------------------------*\
                           Class BiCGSTAB Declaration
\*---------------------------------------------------------------------------*/

class BiCGSTAB
:
    public sparseSolver
{
    // Private Data

        //- Relative residual of the iteration
        scalar tolerance_;

        //- Maximum iterations (0: twice the dofs)
        label maxIterations_;

        //- Incomplete-LU (true) or diagonal preconditioner
        bool ilut_;

        //- Solves per incomplete factorisation
        label reuse_;

        //- The incomplete factorisation and its pattern
        Eigen::IncompleteLUT<double> ilu_;
        Eigen::DiagonalPreconditioner<double> diag_;
        Eigen::Index rows_;
        Eigen::Index nonZeros_;

        //- The pattern of the last fill-reducing ordering (reused by the
        //  factorisations of the same pattern)
        std::vector<int> analysedOuter_;
        std::vector<int> analysedInner_;

        //- Solves since the factorisation, iterations of its first solve
        label age_;
        label firstIterations_;

        //- Counters (the log at destruction)
        label nSolves_;
        label nFactorisations_;
        label nAnalyses_;
        label nIterationsTotal_;


    // Private Member Functions

        //- Whether the ordering of ilu_ is that of the pattern of K
        bool analysedPattern(const matrix& K) const;

        //- One BiCGSTAB iteration from x = 0 with the current
        //  preconditioner; the iterations in iters
        bool iterate
        (
            const matrix& K,
            const column& b,
            column& x,
            label& iters
        ) const;


public:

    //- Runtime type information
    TypeName("BiCGSTAB");


    // Constructors

        //- Construct from the scheme's coefficients
        explicit BiCGSTAB(const dictionary& dict);


    //- Destructor
    virtual ~BiCGSTAB();


    // Member Functions

        //- Solve K x = b
        virtual bool solve(const matrix& K, const column& b, column& x);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sparseSolvers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
