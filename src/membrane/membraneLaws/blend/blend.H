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
    Foam::membraneLaws::blend

Description
    The GMT form of the molten-to-solid sheet (Doerr et al.): S = X S_solid +
    (1 - X) J S_viscous with the face's relative crystallinity X.  The
    solid part (entry solidLaw) is the card's hyperelastic law (default;
    with its wrinkling, see membraneLaws::hyperelastic) or the card's
    solidState family (Doerr et al. eq. 9): E_solid = (C3 - Cm)/2 with Cm =
    Fm^T Fm of the face at the onset of crystallisation (X above
    solidOnsetX, default 0.01; E_solid = 0 before), S = S(E_solid) under
    plane stress (E33 from S33 = 0: exact for St. Venant-Kirchhoff, one
    secant step otherwise; E13 = E23 = 0), per reference volume, energy
    S:E/2.

    The frozen molten-state deformation is the base class's (membraneLaw)
    state.

SourceFiles
    blend.C

\*---------------------------------------------------------------------------*/

#ifndef membraneLaws_blend_H
#define membraneLaws_blend_H

#include "membraneLaw.H"
#include "hyperelastic.H"
#include "viscous.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class solidStateModel;

namespace membraneLaws
{

/*---------------------------------------------------------------------------*\
                           Class blend Declaration
\*---------------------------------------------------------------------------*/

class blend
:
    public membraneLaw
{
public:

    // Public Data Types

        //- Solid part of the blend
        enum class solidLawType
        {
            hyperelastic,   //!< the card's hyperelastic law
            solidState      //!< the card's solidState family (Doerr et al.)
        };

        //- Names of the solid laws (entry solidLaw)
        static const Enum<solidLawType> solidLawNames;


private:

    // Private Data

        //- Solid part
        const solidLawType solidLaw_;

        //- Hyperelastic solid part (solidLaw hyperelastic; its stress
        //  only, no face state)
        autoPtr<hyperelastic> elastic_;

        //- Solid-state model of the card (solidLaw solidState)
        const solidStateModel* solid_;

        //- The melt (its stress only, no face state)
        viscous viscous_;


    // Private Member Functions

        //- Solid-state stress S [Pa] and energy W [J/m^3] at C of face f
        void solidStateStress
        (
            const symmTensor2D& C,
            const facePoint& f,
            symmTensor2D& S,
            scalar& W
        ) const;

        //- The stress of stress(); bending: without wrinkling
        void blendStress
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const facePoint& f,
            const scalar V0,
            response& r,
            const bool bending
        ) const;


public:

    //- Runtime type information
    TypeName("blend");


    // Constructors

        //- Construct from membraneProperties and the material card
        blend
        (
            const dictionary& dict,
            const polymerMaterial& material,
            const scalar pRef,
            const label nFaces
        );


    //- Destructor
    virtual ~blend() = default;


    // Member Functions

        //- The blend weights its parts by X
        virtual bool needsCrystallinity() const
        {
            return true;
        }

        virtual void stress
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const facePoint& f,
            const scalar V0,
            response& r
        ) const;

        //- The stress without the solid part's wrinkling
        virtual void bendingStress
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const facePoint& f,
            response& r
        ) const;

        //- X times the solid part's central difference plus (1 - X) J
        //  times the melt's analytic tangents
        virtual void tangents
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const facePoint& f,
            tensor& DC,
            tensor& DE
        ) const;

        //- Analytic where the face is molten (X = 0) or the solid part
        //  is the smooth solidState law; the hyperelastic solid part's
        //  tension field keeps the element difference
        virtual bool analyticTangents(const facePoint& f) const
        {
            return f.X <= 0 || solid_;
        }

        virtual scalar waveModulus
        (
            const facePoint& f,
            const scalar l1,
            const scalar l2
        ) const;

        virtual scalar restViscosity(const facePoint& f) const
        {
            return viscous_.eta0(f.T);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace membraneLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
