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
    Foam::orientationClosures::linear

Description
    Hand's linear closure (Hand, J. Fluid Mech. 13 (1962) 33-46), exact for
    isotropic orientation A = I/3:
    \f[
        A4 = -\frac{3}{35} S(I I) + \frac{6}{7} S(I A)
    \f]
    i.e. A4_ijkl = -(d_ij d_kl + d_ik d_jl + d_il d_jk)/35
    + (a_ij d_kl + a_ik d_jl + a_il d_jk + a_kl d_ij + a_jl d_ik
    + a_jk d_il)/7.  Poor for aligned states (A4_1111 = 27/35 for
    A = e1e1 instead of 1); it can drive A out of the realisable set in
    strong flows, which fibreOrientationModel::realise repairs.

    \verbatim
    closure     linear;
    \endverbatim

    No coefficients.

SourceFiles
    linear.C

\*---------------------------------------------------------------------------*/

#ifndef orientationClosures_linear_H
#define orientationClosures_linear_H

#include "orientationClosure.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace orientationClosures
{

/*---------------------------------------------------------------------------*\
                           Class linear Declaration
\*---------------------------------------------------------------------------*/

class linear
:
    public orientationClosure
{
public:

    //- Runtime type information
    TypeName("linear");


    // Constructors

        //- Construct from the dictionary of the orientation model
        explicit linear(const dictionary& dict);


    //- Destructor
    virtual ~linear() = default;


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
