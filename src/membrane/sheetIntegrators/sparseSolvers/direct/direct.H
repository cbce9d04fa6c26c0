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
    Foam::sparseSolvers::direct

Description
    The default linear solver: a direct factorisation chosen per tangent,
    LDLT where the tangent is symmetric to 1e-10 of its (Frobenius) norm,
    LU otherwise (a follower pressure, the viscous rate terms, friction).
    used() names the factorisation of the last solve.

    \verbatim
        linearSolver    direct;
    \endverbatim

SourceFiles
    direct.C

\*---------------------------------------------------------------------------*/

#ifndef sparseSolvers_direct_H
#define sparseSolvers_direct_H

#include "LDLT.H"
#include "LU.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sparseSolvers
{

/*---------------------------------------------------------------------------*\
                           Class direct Declaration
\*---------------------------------------------------------------------------*/

class direct
:
    public sparseSolver
{
    // Private Data

        //- The factorisations
        LDLT ldlt_;
        LU lu_;

        //- The factorisation of the last solve
        sparseSolver* used_;


    // Private Member Functions

        //- Choose the factorisation of K (sets used_)
        void select(const matrix& K);


public:

    //- Runtime type information
    TypeName("direct");


    // Constructors

        //- Construct from the scheme's coefficients
        explicit direct(const dictionary& dict);


    //- Destructor
    virtual ~direct() = default;


    // Member Functions

        //- Solve K x = b with LDLT or LU; false on failure
        virtual bool solve(const matrix& K, const column& b, column& x);

        //- Solve K X = B with one factorisation
        virtual bool solveColumns
        (
            const matrix& K,
            const columns& B,
            columns& X
        );

        //- The factorisation of the last solve (direct before any)
        virtual const word& used() const
        {
            return used_ ? used_->type() : type();
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sparseSolvers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
