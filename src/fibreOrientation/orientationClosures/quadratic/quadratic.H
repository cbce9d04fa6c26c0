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
    Foam::orientationClosures::quadratic

Description
    The quadratic closure A4_ijkl = a_ij a_kl (Doi, J. Polym. Sci. Polym.
    Phys. 19 (1981) 229-243), so that A4 : D = A (A : D).  Exact for a single
    fibre direction p (A = p p); too aligned for distributed states
    (A4_1111 = 1/9 for A = I/3 instead of 1/5).

    \verbatim
    closure     quadratic;
    \endverbatim

    No coefficients.

SourceFiles
    quadratic.C

\*---------------------------------------------------------------------------*/

#ifndef orientationClosures_quadratic_H
#define orientationClosures_quadratic_H

#include "orientationClosure.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace orientationClosures
{

/*---------------------------------------------------------------------------*\
                          Class quadratic Declaration
\*---------------------------------------------------------------------------*/

class quadratic
:
    public orientationClosure
{
public:

    //- Runtime type information
    TypeName("quadratic");


    // Constructors

        //- Construct from the dictionary of the orientation model
        explicit quadratic(const dictionary& dict);


    //- Destructor
    virtual ~quadratic() = default;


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
