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
    Eigen's BiCGSTAB with an incomplete-LU (IncompleteLUT) preconditioner,
    to a relative residual of 1e-12 (far below the Newton tolerance, so
    that Newton keeps its quadratic rate), for any tangent.

    \verbatim
        linearSolver    BiCGSTAB;
    \endverbatim

SourceFiles
    BiCGSTAB.C

\*---------------------------------------------------------------------------*/

#ifndef sparseSolvers_BiCGSTAB_H
#define sparseSolvers_BiCGSTAB_H

#include "sparseSolver.H"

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
public:

    //- Runtime type information
    TypeName("BiCGSTAB");


    // Constructors

        //- Construct from the scheme's coefficients
        explicit BiCGSTAB(const dictionary& dict);


    //- Destructor
    virtual ~BiCGSTAB() = default;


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
