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
    Foam::sparseSolver

Description
    The linear solver of the implicit membrane schemes (entry linearSolver
    of implicitCoeffs or quasiStaticCoeffs, see sheetIntegrators::newmark):
    run-time selectable, on Eigen's sparse matrices.

    \verbatim
        linearSolver    direct;     // default: LDLT if the tangent is
                                    // symmetric, else LU
                                    // | LDLT | LU | BiCGSTAB | CG
    \endverbatim

    solve(K, b, x) returns false where the factorisation or the iteration
    fails (the caller raises its diagonal shift); used() names the solver
    of the last solve (the log line of the step).  solveColumns(K, B, X)
    solves several right-hand sides (one factorisation for the direct
    solvers).

SourceFiles
    sparseSolver.C
    sparseSolverNew.C

\*---------------------------------------------------------------------------*/

#ifndef sparseSolver_H
#define sparseSolver_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

#include <Eigen/Sparse>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sparseSolver Declaration
\*---------------------------------------------------------------------------*/

class sparseSolver
{
public:

    // Public Typedefs

        typedef Eigen::SparseMatrix<double> matrix;
        typedef Eigen::VectorXd column;
        typedef Eigen::MatrixXd columns;


    //- Runtime type information
    TypeName("sparseSolver");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sparseSolver,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the scheme's coefficients
        explicit sparseSolver(const dictionary& dict);

        //- No copy construct
        sparseSolver(const sparseSolver&) = delete;

        //- No copy assignment
        void operator=(const sparseSolver&) = delete;


    // Selectors

        //- The solver of entry linearSolver of dict (default direct)
        static autoPtr<sparseSolver> New(const dictionary& dict);


    //- Destructor
    virtual ~sparseSolver() = default;


    // Member Functions

        //- Solve K x = b; false on failure (or a non-finite x)
        virtual bool solve(const matrix& K, const column& b, column& x) = 0;

        //- Solve K X = B for the columns of B (the bordered system of
        //  volume control); the direct solvers factorise K once, the
        //  default solves column by column; false on any failure
        virtual bool solveColumns
        (
            const matrix& K,
            const columns& B,
            columns& X
        );

        //- The solver of the last solve
        virtual const word& used() const
        {
            return type();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
