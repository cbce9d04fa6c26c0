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
Class
    Foam::sheetBendings::quadraticFit

Description
    Rotation-free bending of the faces from a least-squares quadratic fit
    of the mid-surface over each face's patch of nodes: exact curvature
    for any quadratic mid-surface on any (non-degenerate) mesh, so that
    the pure-bending patch test passes on a distorted mesh, which the
    hinge angles of basicShellTriangle do not (their face curvature has
    an O(1) error there).

    The patch of a face is its own nodes and those of the faces across its
    edges (a quad: its 4 and the 8 across).  In the reference
    configuration, in the face's reference basis (E1, E2) about its
    centroid, the weights W_k of the fit

    \verbatim
        f(X) ~ c0 + c1 X + c2 Y + c3 X^2/2 + c4 X Y + c5 Y^2/2
        sum_k W_k,ab f(X_k) = d2f/dX_a dX_b  for every quadratic f
    \endverbatim

    are those of the least-squares coefficients (c3, c4, c5).  The
    curvature of the face at positions x

    \verbatim
        kappa_ab = n . sum_k W_k,ab x_k - kappa0_ab
    \endverbatim

    with n the current unit normal of the face (the weighted sum of its
    triangles' area vectors) and kappa0 the same at the reference.  The
    moment m is the law's through the thickness at the face's mean
    membrane state (sheetBending::moments, as basicShellTriangle's); the
    energy W = sum A m_e:kappa/2, the viscous power sum A m_v:kappa_dot
    and the nodal forces A m:d kappa/d x_k with the exact derivative (W_k
    n and the variation of the normal).

    Edges: a boundary edge of two clamped nodes (clamped nodes stay at
    their reference positions: clampedStretch stops with a FatalIOError)
    has ghost nodes, the face's own nodes off
    the edge mirrored across it: clampedEdges clamped (default) mirrors
    them about the plane of the edge and the reference normal (the same
    deflection: zero slope across the edge), clampedEdges simplySupported
    rotates them by pi about the edge (the opposite deflection: zero
    curvature across the edge at the edge, no moment).  Other boundary
    edges are free: the fit has only the real nodes; a term the nodes do
    not determine (e.g. the curvature across a strip one face wide) is
    dropped (zero weights), found by Gram-Schmidt of the fit's columns in
    the order 1, X, Y, X^2, XY, Y^2 (a column within 1e-6 of the span of
    the earlier ones is dropped; one of the linear ones is fatal).

    Hourglass modes: the fit does not see every deformation of the
    patch (the zig-zag of a row of faces: every symmetric stencil of four
    nodes in a row is blind to it; without a remedy the large-deflection
    cantilever folds down at its clamp).  The fit's residual r_k = n.x_k
    - n.(Q Q^T x)_k (Q the orthonormal columns of the fit; zero for every
    quadratic mid-surface, so the curvature and the patch test are
    untouched; r0 of the reference subtracted) has the energy

    \verbatim
        W_s = stabilisation D_e/A sum_k r_k^2/2
        P_s = stabilisation D_v/A sum_k rDot_k^2
    \endverbatim

    D_e = M h0 h^2/12 (M the law's wave modulus), D_v = 4 eta0 h0 h^2/12
    (eta0 the rest viscosity), the layers' weights applied.  For smooth
    fields r = O(h^3): an O(h^2) stiffening, as the fit's own error.

    Stable step: the beam bound of basicShellTriangle
    (sheetBending::beamDeltaT).  Tangent: central differences of each
    face's forces (sheetBending::differenceTangents).  Layers: as
    basicShellTriangle (sheetBending::layerWeights).

Usage
    \verbatim
        bending     quadraticFit;
        quadraticFitCoeffs
        {
            clampedEdges    clamped;    // or simplySupported
            stabilisation   1;          // hourglass stiffness, >= 0
        }
    \endverbatim

SourceFiles
    quadraticFit.C

\*---------------------------------------------------------------------------*/

#ifndef sheetBendings_quadraticFit_H
#define sheetBendings_quadraticFit_H

#include "faceBending.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sheetBendings
{

/*---------------------------------------------------------------------------*\
                        Class quadraticFit Declaration
\*---------------------------------------------------------------------------*/

class quadraticFit
:
    public faceBending
{
    // Private Data

        //- Ghosts of the clamped edges with the opposite deflection?
        bool simplySupported_;

        //- Stiffness of the fit's residual over the bending rigidity
        //  (the hourglass modes, e.g. the zig-zag of a row of faces)
        scalar stabilisation_;

        //- The triangles of every face
        labelListList fTris_;

        //- The nodes of every triangle as local labels of its face's patch
        List<FixedList<label, 3>> tLocal_;

        // The fit of every face: per term, its node (local label), its
        // weights (W_xx, W_xy, W_yy) and its mirror (-1: the node itself)

            labelListList fTermNode_;
            List<List<symmTensor2D>> fTermW_;
            labelListList fTermMirror_;

        //- The mirrors: x_ghost = mM_ & x + mB_
            List<tensor> mM_;
            vectorField mB_;

        //- The orthonormal basis of every face's fit (per column, its
        //  value at the terms): the residual (I - Q Q^T) w
        List<List<scalarField>> fQ_;

        //- The normal residual of every face's terms at the reference
        List<scalarField> fR0_;

        //- Reference curvature of every face
        List<symmTensor2D> fKappa0_;


    // Private Member Functions

        //- Position of term k of face f at positions x
        inline vector termPoint
        (
            const label f,
            const label k,
            const UList<vector>& x
        ) const;

        //- Unit normal and the magnitude of the area vector of face f
        vector faceNormal(const label f, const pointField& x, scalar& N)
            const;

        //- The least-squares weights of face f's terms at their
        //  reference positions Xt
        void fit(const label f, const List<point>& Xt);

        //- The bending element of face f (faceBending): the forces fe on
        //  the nodes fNodes_[f] (the face's patch, its own first) at
        //  positions x and velocities v; adds its strain energy to W and
        //  its viscous power to P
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
    TypeName("quadraticFit");


    // Constructors

        //- Construct from membraneProperties and the sheet
        quadraticFit(const dictionary& dict, const membraneSheet& sheet);


    //- Destructor
    virtual ~quadraticFit() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sheetBendings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
