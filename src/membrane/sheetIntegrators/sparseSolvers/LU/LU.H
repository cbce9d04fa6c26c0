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
    Foam::sparseSolvers::LU

Description
    Eigen's SparseLU: a direct sparse LU factorisation, for a tangent
    that is not symmetric (a follower pressure, the viscous rate terms).

    \verbatim
        linearSolver    LU;
    \endverbatim

SourceFiles
    LU.C

\*---------------------------------------------------------------------------*/

#ifndef sparseSolvers_LU_H
#define sparseSolvers_LU_H

#include "sparseSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sparseSolvers
{

/*---------------------------------------------------------------------------*\
                              Class LU Declaration
\*---------------------------------------------------------------------------*/

class LU
:
    public sparseSolver
{
public:

    //- Runtime type information
    TypeName("LU");


    // Constructors

        //- Construct from the scheme's coefficients
        explicit LU(const dictionary& dict);


    //- Destructor
    virtual ~LU() = default;


    // Member Functions

        //- Solve K x = b; false on failure
        virtual bool solve(const matrix& K, const column& b, column& x);

        //- Solve K X = B with one factorisation
        virtual bool solveColumns
        (
            const matrix& K,
            const columns& B,
            columns& X
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sparseSolvers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
