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
    Foam::sheetBendings::basicShellTriangle

Description
    Rotation-free bending of the membrane triangles: the basic shell
    triangle of Onate and Zarate (IJNME 47, 2000), with the exact dihedral
    angles of large rotations.

    The curvature of a triangle is constant,

    \verbatim
        kappa = sum_i Theta_i (2 A/l_i) G_i G_i
              = 1/(2 A) sum_i l_i Theta_i nu_i nu_i
    \endverbatim

    with A the reference area, l_i the reference length of the edge
    opposite node i, G_i the reference gradient of its shape function
    (G_i = -nu_i/h_i, nu_i the outward normal of the edge) and Theta_i the
    rotation across the edge: the jump of the slope between the triangle
    and its neighbour, theta - theta_0 of the dihedral angle (positive
    when the sheet turns towards its normal, theta_0 of the reference).
    This is Onate and Zarate's boundary integral of the mean slope of the
    two sides (their eq. for the constant curvature of the patch of four
    triangles).  A quad's triangles (both diagonals) see the two triangles
    of the neighbour face across an edge with weight 1/2 each.

    Edges: an edge of two clamped nodes on the boundary is clamped
    (clampedEdges clamped, default): a ghost triangle mirrored about the
    reference plane (the mean slope of the edge is the clamp's, Theta =
    2 x the rotation of the triangle about the edge); clampedEdges
    simplySupported gives those edges free rotation (no moment across
    them: the nodes clamped, the slope free).  Other boundary edges are
    free (no term).

    The moment is the law's through the thickness, linear in z about the
    membrane's state (C, Edot) of the triangle:

    \verbatim
        m = h0 h^2/12 [dS/dE : kappa + dS/dEdot : kappa_dot]
    \endverbatim

    by central differences of membraneLaw::bendingStress (the stress
    without the wrinkling relaxation: the compressed side of a bent sheet
    does not wrinkle), h0 h^2 = h0^3 lambda_3^2 the Lagrangian thickness
    moment of the thinned sheet.  Elastic laws give D = E t^3/(12(1 -
    nu^2)) with their own Poisson ratio (incompressible: 4 G t^3/12);
    the incompressible melt gives eta t^3/3 per unit rate of curvature;
    the blend weights both by X as its stress does.  Energy
    W = sum w A m_e:kappa/2, viscous power sum w A m_v:kappa_dot; the
    nodal forces are M_i dtheta/dx over the four nodes of every hinge,
    M_i = w A m:(2 A/l_i) G_i G_i.

    Stable step of a triangle of smallest height L (the beam's central
    difference bound, lambda_max = 16/L^4):

    \verbatim
        omega = 4 sqrt(D_e/(rho h0))/L^2,  c_b = 16 D_v/(rho h0 L^4)
        dt_b  = 2/(sqrt(omega^2 + (c_b/2)^2) + c_b/2)
    \endverbatim

    D_e = M h0 h^2/12 (M the law's wave modulus), D_v = 4 eta h0 h^2/12;
    membraneSheet takes 1/(1/dt_m + 1/dt_b) with the membrane's dt_m.

    Each face is a bending element: its triangles, their hinges and the
    nodes of those (a quad: its 4 nodes and the 8 across its edges); the
    forces of the sheet are the sum of the elements'.  The implicit
    schemes' tangent (tangents(), called by
    membraneSheet::triangleTangents) takes central differences of each
    element's forces over its nodes' coordinates with the velocities
    v(x) of the scheme, as the membrane triangles' tangent does: the
    derivatives of the moment law, of the thickness, of the hinge angles
    and of the viscous rate are all in it.

    Through-thickness layers (sheetHeat, nLayers > 1): the elastic and
    viscous moments of a face are scaled by sum_k w_k M(T_k, X_k)/M(T, X)
    at every heat step, w_k = int z^2 dz/(h^3/12) of layer k and M the
    law's wave modulus, respectively rest viscosity.

Usage
    \verbatim
        bending     basicShellTriangle;
        basicShellTriangleCoeffs
        {
            clampedEdges    clamped;    // or simplySupported
        }
    \endverbatim

SourceFiles
    basicShellTriangle.C

\*---------------------------------------------------------------------------*/

#ifndef sheetBendings_basicShellTriangle_H
#define sheetBendings_basicShellTriangle_H

#include "faceBending.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sheetBendings
{

/*---------------------------------------------------------------------------*\
                     Class basicShellTriangle Declaration
\*---------------------------------------------------------------------------*/

class basicShellTriangle
:
    public faceBending
{
    // Private Data

        //- Rotation of the clamped boundary edges fixed?
        bool clampedRotation_;

        //- (2 A/l_i) G_i G_i of edge i of triangle t, at 3 t + i
        List<symmTensor2D> B_;

        //- Reference unit normal of every triangle
        vectorField N0_;

        // Hinges: triangle, edge (opposite node), node across (-1: the
        // clamped ghost), weight, reference angle

            labelList hTri_;
            labelList hEdge_;
            labelList hOpp_;
            scalarField hWeight_;
            scalarField hTheta0_;

        // Work space

            mutable List<FixedList<vector, 4>> hGrad_;
            mutable scalarField Theta_;
            mutable scalarField ThetaDot_;
            mutable scalarField M_;

        // Faces (their weighted reference area fA_ and nodes fNodes_:
        // faceBending): the bending element of each (its triangles, their
        // hinges, its nodes: those of the hinges, and every hinge's nodes
        // as local labels of its face's element)

            labelListList fTris_;
            labelListList fHinges_;
            List<FixedList<label, 4>> hLocal_;

            //- Faces on a clamped edge: their triangles' own curvature
            //  (the face mean is soft there: the mean of the ghosts'
            //  rotations cancels for a mode alternating along the edge)
            boolList fOwn_;

        // Work space of the triangles: curvature, rate, C, Edot,
        // thickness moment h0 h^2/12 and the moment

            mutable List<symmTensor2D> tKappa_;
            mutable List<symmTensor2D> tKappaDot_;
            mutable List<symmTensor2D> tC_;
            mutable List<symmTensor2D> tEdot_;
            mutable scalarField tI_;
            mutable List<symmTensor2D> tM_;



    // Private Member Functions

        //- Dihedral angle of hinge h at positions x and its gradient
        //  with respect to the nodes (edge start, edge end, opposite,
        //  across)
        scalar hingeAngle
        (
            const label h,
            const pointField& x,
            FixedList<vector, 4>& g
        ) const;

        //- The bending element of face f (faceBending): the forces fe on
        //  the nodes fNodes_[f] at positions x and velocities v; adds its
        //  strain energy to W and its viscous power to P, sets fKappa_[f]
        //  (the area-weighted mean of its triangles' curvatures)
        virtual void faceForces
        (
            const label f,
            const pointField& x,
            const vectorField& v,
            List<vector>& fe,
            scalar& W,
            scalar& P
        ) const;


public:

    //- Runtime type information
    TypeName("basicShellTriangle");


    // Constructors

        //- Construct from membraneProperties and the sheet
        basicShellTriangle
        (
            const dictionary& dict,
            const membraneSheet& sheet
        );


    //- Destructor
    virtual ~basicShellTriangle() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sheetBendings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
