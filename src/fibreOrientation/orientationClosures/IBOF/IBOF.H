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
    Foam::orientationClosures::IBOF

Description
    The invariant based optimal fitting closure of Chung and Kwon
    (J. Rheol. 46 (2002) 169-194):
    \f[
        A4 = b_1 S(I I) + b_2 S(I A) + b_3 S(A A) + b_4 S(I A^2)
           + b_5 S(A A^2) + b_6 S(A^2 A^2)
    \f]
    where S is the full symmetrisation, b3, b4, b6 are the fitted fifth
    order polynomials in the invariants II = ((tr A)^2 - tr(A^2))/2 and
    III = det(A) (coefficients of the paper's table, with the b4 II
    coefficient 0.234980797511405E+02) and b1, b2, b5 follow from the
    symmetry and normalisation conditions.  Exact to round-off for A = I/3
    (A4_1111 = 1/5, A4_1122 = 1/15); for A = diag(1/2, 1/2, 0) it gives
    3/8, 1/8 and for A = e1e1 A4_1111 = 1.0003 (fit error).

    No allocation: the polynomial and the six symmetrised products are
    evaluated on the stack.

    \verbatim
    closure     IBOF;
    \endverbatim

    No coefficients.

SourceFiles
    IBOF.C

\*---------------------------------------------------------------------------*/

#ifndef orientationClosures_IBOF_H
#define orientationClosures_IBOF_H

#include "orientationClosure.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace orientationClosures
{

/*---------------------------------------------------------------------------*\
                            Class IBOF Declaration
\*---------------------------------------------------------------------------*/

class IBOF
:
    public orientationClosure
{
public:

    //- Runtime type information
    TypeName("IBOF");


    // Constructors

        //- Construct from the dictionary of the orientation model
        explicit IBOF(const dictionary& dict);


    //- Destructor
    virtual ~IBOF() = default;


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
