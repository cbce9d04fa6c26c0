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
    Foam::sheetBending

Description
    Bending stiffness of the sheet (entry bending of membraneProperties,
    default none: the pure membrane).  A bending model adds its nodal
    forces, its strain energy and its viscous power to those of the
    membrane triangles (membraneSheet::calcForces) and bounds the
    explicit stable step of every triangle (membraneSheet::stableDeltaT).
    The kinematics stay node-only (rotation-free): the curvature comes
    from the positions of a triangle and of its neighbours.

    A new model is a folder with a class deriving from this one,
    registered with addToRunTimeSelectionTable(sheetBending, <model>,
    dictionary), and its line in Make/files.

SourceFiles
    sheetBending.C
    sheetBendingNew.C

\*---------------------------------------------------------------------------*/

#ifndef sheetBending_H
#define sheetBending_H

#include "membraneSheet.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class sheetBending Declaration
\*---------------------------------------------------------------------------*/

class sheetBending
{
protected:

    // Protected Data

        //- The sheet (its triangles, law and state)
        const membraneSheet& sheet_;


    // Protected Member Functions: the sheet's triangles (friend access)

        const List<FixedList<label, 3>>& triPoints() const
        {
            return sheet_.triPoints_;
        }
        const labelList& triFace() const
        {
            return sheet_.triFace_;
        }
        const scalarField& triWeight() const
        {
            return sheet_.triWeight_;
        }
        const scalarField& triA0() const
        {
            return sheet_.triA0_;
        }
        const scalarField& triH0() const
        {
            return sheet_.triH0_;
        }
        const scalarField& triRho() const
        {
            return sheet_.triRho_;
        }
        const List<FixedList<vector2D, 3>>& triGrad() const
        {
            return sheet_.triGrad_;
        }
        const List<symmTensor2D>& triC() const
        {
            return sheet_.triC_;
        }
        const scalarField& triEta() const
        {
            return sheet_.triEta_;
        }
        const pointField& X0() const
        {
            return sheet_.X0_;
        }
        const boolList& clamped() const
        {
            return sheet_.clamped_;
        }
        membraneLaw::facePoint lawPoint(const label facei) const
        {
            return sheet_.lawPoint(facei);
        }
        void triangleStrain
        (
            const label ti,
            const point& x1,
            const point& x2,
            const point& x3,
            const vector& v1,
            const vector& v2,
            const vector& v3,
            vector& g1,
            vector& g2,
            symmTensor2D& C,
            symmTensor2D& Edot
        ) const
        {
            sheet_.triangleStrain(ti, x1, x2, x3, v1, v2, v3, g1, g2, C, Edot);
        }
        const faMesh& aMesh() const
        {
            return sheet_.aMesh_;
        }
        const vectorField& faceE1() const
        {
            return sheet_.faceE1_;
        }
        const vectorField& faceE2() const
        {
            return sheet_.faceE2_;
        }
        const vectorField& faceN() const
        {
            return sheet_.faceN_;
        }


    // Protected Data: the moment law shared by the models

        //- Relative step of the central differences of the law
        const scalar eps_;

        //- Through-thickness layers (sheetHeat): the elastic and the
        //  viscous moment of every face over those at its mean state
        scalarField fLayerE_;
        scalarField fLayerV_;


    // Protected Member Functions: the moment law shared by the models

        //- A:B of two in-plane symmetric tensors
        static scalar ddot(const symmTensor2D& A, const symmTensor2D& B)
        {
            return A.xx()*B.xx() + 2*A.xy()*B.xy() + A.yy()*B.yy();
        }

        //- The thickness moment h0 h^2 of triangle t [m^3] at its C
        scalar thicknessCube(const label t, const symmTensor2D& C) const;

        //- Bending moments (elastic, viscous) of face facei [N] at its
        //  membrane state C, Edot, thickness moment I = h0 h^2/12
        //  [m^3] and thickness h [m], curvature kappa and rate kappaDot:
        //  the law's stress through the thickness, linear in z
        //  (membraneLaw::bendingStress by central differences)
        void moments
        (
            const label facei,
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const scalar I,
            const scalar h,
            const symmTensor2D& kappa,
            const symmTensor2D& kappaDot,
            symmTensor2D& me,
            symmTensor2D& mv
        ) const;

        //- Set fLayerE_, fLayerV_ from the layers (setLayers of a model)
        void layerWeights
        (
            const scalarField& T,
            const scalarField& X,
            const label nLayers
        );

        //- The beam's central-difference bound of triangle ti [s]:
        //  lambda_max = 16 D/(rho h L^4) (deltaT of a model)
        scalar beamDeltaT(const label ti, const scalar L, const scalar c)
            const;

        //- Central differences of the element forces elementForces(e,
        //  x, v, fe) of every element e (nodes elementNodes[e], step
        //  1e-6 of size[e]) over its nodes' coordinates, the velocities
        //  moved with dvdx: the O(eps^2) tangent, passed to Kt
        void differenceTangents
        (
            const labelListList& elementNodes,
            const scalarField& size,
            const std::function
            <
                void
                (
                    const label,
                    const pointField&,
                    const vectorField&,
                    List<vector>&
                )
            >& elementForces,
            const pointField& x,
            const vectorField& v,
            const scalar dvdx,
            const std::function
            <
                void(const labelUList&, const scalarSquareMatrix&)
            >& Kt
        ) const;


public:

    //- The receiver of an element tangent: the element's nodes (point
    //  labels of the sheet) and its 3N x 3N block (rows and columns
    //  node-major, x y z), as membraneSheet::triangleTangents gives them
    typedef std::function<void(const labelUList&, const scalarSquareMatrix&)>
        tangentFunction;


    //- Runtime type information
    TypeName("sheetBending");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sheetBending,
            dictionary,
            (const dictionary& dict, const membraneSheet& sheet),
            (dict, sheet)
        );


    // Constructors

        //- Construct from membraneProperties and the sheet (its triangles
        //  made)
        sheetBending(const dictionary& dict, const membraneSheet& sheet);

        //- No copy construct
        sheetBending(const sheetBending&) = delete;

        //- No copy assignment
        void operator=(const sheetBending&) = delete;


    // Selectors

        //- The model named by entry bending of membraneProperties
        //  (default none, printed)
        static autoPtr<sheetBending> New
        (
            const dictionary& dict,
            const membraneSheet& sheet
        );


    //- Destructor
    virtual ~sheetBending() = default;


    // Member Functions

        //- Does the model add anything?  (none: no, the membrane as it
        //  was, bit for bit)
        virtual bool active() const = 0;

        //- Add the bending forces [N] at positions x and velocities v to
        //  fInt, the bending strain energy [J] to W and the viscous
        //  bending power [W] to P (the membrane's C of every triangle at
        //  x is set)
        virtual void addForces
        (
            const pointField& x,
            const vectorField& v,
            vectorField& fInt,
            scalar& W,
            scalar& P
        ) const = 0;

        //- The tangent of the bending forces at positions x and
        //  velocities v(x) of the implicit scheme, dv/dx = dvdx [1/s]:
        //  d f_bending/dx + dvdx d f_bending/dv of every bending element,
        //  passed to Kt (default: none)
        virtual void tangents
        (
            const pointField& x,
            const vectorField& v,
            const scalar dvdx,
            const tangentFunction& Kt
        ) const
        {}

        //- The curvature of every face [1/m] at positions x (the
        //  sheet's C of every triangle at x set), in the face's
        //  reference basis: the model's measure of the bending, for
        //  its checks (Test-sheetBendingPatch); default: zero
        virtual List<symmTensor2D> faceCurvature(const pointField& x) const
        {
            return List<symmTensor2D>(sheet_.aMesh_.nFaces(), Zero);
        }

        //- The temperature [K] and crystallinity [-] of nLayers layers
        //  through the thickness of every face (face-major; sheetHeat);
        //  default: ignored
        virtual void setLayers
        (
            const scalarField& T,
            const scalarField& X,
            const label nLayers
        )
        {}

        //- Stable step of the bending of triangle ti [s] (GREAT: none),
        //  L its smallest height [m], c the mass damping [1/s]
        virtual scalar deltaT
        (
            const label ti,
            const scalar L,
            const scalar c
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
