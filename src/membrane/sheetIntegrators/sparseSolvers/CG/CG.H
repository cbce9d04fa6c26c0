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
    Foam::sparseSolvers::CG

Description
    Eigen's ConjugateGradient with the diagonal preconditioner, to a
    relative residual of 1e-12 (far below the Newton tolerance), for a
    symmetric positive definite tangent (both triangles are used).

    \verbatim
        linearSolver    CG;
    \endverbatim

SourceFiles
    CG.C

\*---------------------------------------------------------------------------*/

#ifndef sparseSolvers_CG_H
#define sparseSolvers_CG_H

#include "sparseSolver.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sparseSolvers
{

/*---------------------------------------------------------------------------*\
                              Class CG Declaration
\*---------------------------------------------------------------------------*/

class CG
:
    public sparseSolver
{
public:

    //- Runtime type information
    TypeName("CG");


    // Constructors

        //- Construct from the scheme's coefficients
        explicit CG(const dictionary& dict);


    //- Destructor
    virtual ~CG() = default;


    // Member Functions

        //- Solve K x = b; false on failure
        virtual bool solve(const matrix& K, const column& b, column& x);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sparseSolvers
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
