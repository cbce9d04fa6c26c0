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
    Foam::faceBending

Description
    The part of the sheet's bending models whose elements are its faces
    (basicShellTriangle, quadraticFit): each face a bending element of its
    own nodes and those of its neighbours, with a weighted reference area
    and a curvature.  Sums the elements' forces, their central-difference
    tangent (sheetBending::differenceTangents, step 1e-6 of the face's
    size) and the face curvatures; a model gives the element forces
    (faceForces) and fills fA_, fNodes_ in its constructor.

SourceFiles
    faceBending.C

\*---------------------------------------------------------------------------*/

#ifndef faceBending_H
#define faceBending_H

#include "sheetBending.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class faceBending Declaration
\*---------------------------------------------------------------------------*/

class faceBending
:
    public sheetBending
{
protected:

    // Protected Data: set by the model's constructor

        //- Weighted reference area of every face
        scalarField fA_;

        //- The nodes of every face's bending element (its own first)
        labelListList fNodes_;

        //- Work space: the curvature of every face at the last forces
        mutable List<symmTensor2D> fKappa_;


    // Protected Member Functions

        //- Entry clampedEdges of the model's Coeffs (clamped, the default,
        //  or simplySupported): true for simplySupported; FatalIOError
        //  naming the entry otherwise
        static bool simplySupported(const dictionary& dict, const word& model);

        //- The bending element of face f: the forces fe on the nodes
        //  fNodes_[f] at positions x and velocities v; adds its strain
        //  energy to W and its viscous power to P, sets fKappa_[f]
        virtual void faceForces
        (
            const label f,
            const pointField& x,
            const vectorField& v,
            List<vector>& fe,
            scalar& W,
            scalar& P
        ) const = 0;


public:

    // Constructors

        //- Construct from membraneProperties and the sheet
        faceBending(const dictionary& dict, const membraneSheet& sheet);


    //- Destructor
    virtual ~faceBending() = default;


    // Member Functions

        virtual bool active() const
        {
            return true;
        }

        virtual void addForces
        (
            const pointField& x,
            const vectorField& v,
            vectorField& fInt,
            scalar& W,
            scalar& P
        ) const;

        //- Central differences of the element forces of every face over
        //  its nodes' coordinates (the velocities moved with dvdx), step
        //  1e-6 of the face's size: the O(eps^2) tangent of the membrane
        //  triangles (membraneSheet::triangleTangents)
        virtual void tangents
        (
            const pointField& x,
            const vectorField& v,
            const scalar dvdx,
            const tangentFunction& Kt
        ) const;

        //- The face curvatures of addForces at x (no velocity)
        virtual List<symmTensor2D> faceCurvature(const pointField& x) const;

        //- The layers weight the moments (sheetBending::layerWeights)
        virtual void setLayers
        (
            const scalarField& T,
            const scalarField& X,
            const label nLayers
        )
        {
            layerWeights(T, X, nLayers);
        }

        //- The beam's bound of the explicit step (sheetBending::beamDeltaT)
        virtual scalar deltaT
        (
            const label ti,
            const scalar L,
            const scalar c
        ) const
        {
            return beamDeltaT(ti, L, c);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
