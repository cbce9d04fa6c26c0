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
    Foam::membraneElement

Description
    The constant-strain membrane triangle of the implicit integrator: its
    nodal force at given node positions x and velocities v, and the
    tangent d(f)/dx of its 9 coordinates with the scheme's v(x), dv/dx =
    dvdx.  With the reference gradients G_a of the shape functions,
    g_alpha = sum_a G_a^alpha x_a, C = g.g, Edot = sym(g.gdot):

        f_a = V0 sum G_a^alpha S_alphabeta g_beta - p w/6 (x2-x1)^(x3-x1)

        K_ab = V0 (G_a.S.G_b) I                              (geometric)
             + V0 sum G_a^alpha g_beta (x) dS_alphabeta/dx_b  (material)
             - p w/6 [x_{b+2} - x_{b+1}]_x                   (pressure)

    with dS/dx_b = DC dC/dx_b + DE (dEdot/dx_b + dvdx dEdot/dv_b) from the
    law's tangents() (dS/dC, dS/dEdot), dC_alphabeta/dx_b = G_b^alpha
    g_beta + G_b^beta g_alpha, dEdot/dv_b = dC/dx_b/2 and dEdot_alphabeta/
    dx_b = (G_b^alpha gdot_beta + G_b^beta gdot_alpha)/2.

    differenceTangent is the central difference of force() (the element
    tangent of earlier versions: 18 law calls a triangle), kept as the
    reference the analytic tangent is checked against
    (membraneElementTangent).

SourceFiles
    membraneElement.C

\*---------------------------------------------------------------------------*/

#ifndef membraneElement_H
#define membraneElement_H

#include "membraneLaw.H"
#include "FixedList.H"
#include "vector2D.H"
#include "scalarMatrices.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class membraneElement Declaration
\*---------------------------------------------------------------------------*/

class membraneElement
{
    // Private Data

        //- The sheet's law
        const membraneLaw& law_;

        //- Reference gradients of the three shape functions [1/m]
        const FixedList<vector2D, 3>& G_;

        //- Reference volume (times the triangle's weight) [m^3]
        const scalar V0_;

        //- Follower pressure times the weight over 6 [Pa]
        const scalar pw6_;


public:

    // Constructors

        //- Construct from the law, the reference gradients, the weighted
        //  reference volume and p w/6
        membraneElement
        (
            const membraneLaw& law,
            const FixedList<vector2D, 3>& G,
            const scalar V0,
            const scalar pw6
        )
        :
            law_(law),
            G_(G),
            V0_(V0),
            pw6_(pw6)
        {}


    // Member Functions

        //- Deformed tangents g1, g2, C and Edot at x, v
        void strain
        (
            const FixedList<vector, 3>& x,
            const FixedList<vector, 3>& v,
            vector& g1,
            vector& g2,
            symmTensor2D& C,
            symmTensor2D& Edot
        ) const;

        //- Nodal forces f_int - f_pressure at x, v of face point fp
        void force
        (
            const membraneLaw::facePoint& fp,
            const FixedList<vector, 3>& x,
            const FixedList<vector, 3>& v,
            FixedList<vector, 3>& f
        ) const;

        //- The analytic tangent Ke (9x9, node-major x y z)
        void tangent
        (
            const membraneLaw::facePoint& fp,
            const FixedList<vector, 3>& x,
            const FixedList<vector, 3>& v,
            const scalar dvdx,
            scalarSquareMatrix& Ke
        ) const;

        //- Central difference of force() with step eps times the
        //  longest edge
        void differenceTangent
        (
            const membraneLaw::facePoint& fp,
            const FixedList<vector, 3>& x,
            const FixedList<vector, 3>& v,
            const scalar dvdx,
            const scalar eps,
            scalarSquareMatrix& Ke
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
