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

Namespace

Class
    Foam::orientationClosures::hybrid

Description
    Advani and Tucker's hybrid closure (J. Rheol. 34 (1990) 367-386):
    \f[
        A4 = (1 - f) A4_{linear} + f A4_{quadratic},
        \quad f = 1 - 27 \det(A)
    \f]
    so that f = 0 for A = I/3 (linear, exact) and f = 1 for any planar or
    aligned state with det(A) = 0 (quadratic, exact for a single fibre).

    \verbatim
    closure     hybrid;
    \endverbatim

    No coefficients.

SourceFiles
    hybrid.C

\*---------------------------------------------------------------------------*/

#ifndef orientationClosures_hybrid_H
#define orientationClosures_hybrid_H

#include "orientationClosure.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace orientationClosures
{

/*---------------------------------------------------------------------------*\
                           Class hybrid Declaration
\*---------------------------------------------------------------------------*/

class hybrid
:
    public orientationClosure
{
public:

    //- Runtime type information
    TypeName("hybrid");


    // Constructors

        //- Construct from the dictionary of the orientation model
        explicit hybrid(const dictionary& dict);


    //- Destructor
    virtual ~hybrid() = default;


    // Member Functions

        //- The closed contraction (A4 : D)_ij, unit of D
        virtual symmTensor contract
        (
            const symmTensor& A,
            const symmTensor& D
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace orientationClosures
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
