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
    Foam::membraneLaws::hyperelastic

Description
    The card's hyperelastic law (family hyperelastic) as a membrane:
    S = 2 dW/dC from the principal Cauchy stresses, per reference volume.
    With wrinkling (default true) the membrane carries no compression
    (tension-field theory): where the smaller principal stress would be
    negative the stress is the uniaxial tension at the natural width l2*
    (sigma2(l1, l2*) = 0, by bisection), zero when l1 <= 1 (slack); a
    fraction wrinklingResidual (default 0.05) of the full state is kept so
    that a wrinkled triangle cannot collapse.  A smallest principal
    stretch below minStretch (default 1e-3) is a collapsed triangle.

    Entries of membraneProperties: wrinkling, wrinklingResidual,
    minStretch.

SourceFiles
    hyperelastic.C

\*---------------------------------------------------------------------------*/

#ifndef membraneLaws_hyperelastic_H
#define membraneLaws_hyperelastic_H

#include "membraneLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class hyperelasticLaw;

namespace membraneLaws
{

/*---------------------------------------------------------------------------*\
                        Class hyperelastic Declaration
\*---------------------------------------------------------------------------*/

class hyperelastic
:
    public membraneLaw
{
    // Private Data

        //- The card's hyperelastic law
        const hyperelasticLaw& law_;

        //- Tension-field (wrinkling) membrane: no compressive stress
        const bool wrinkling_;

        //- Weight of the full (compressive) stress kept in a wrinkled or
        //  slack triangle [-]
        const scalar wrinklingResidual_;

        //- Square of the smallest principal stretch before a triangle is
        //  declared collapsed [-]
        const scalar minStretchSqr_;


public:

    //- Runtime type information
    TypeName("hyperelastic");


    // Constructors

        //- Construct from membraneProperties and the material card
        hyperelastic
        (
            const dictionary& dict,
            const polymerMaterial& material,
            const scalar pRef,
            const label nFaces
        );


    //- Destructor
    virtual ~hyperelastic() = default;


    // Member Functions

        //- Stress S [Pa] and energy W [J/m^3] at C of face facei (for
        //  messages), relaxed by the tension field with wrinkling
        void elasticStress
        (
            const symmTensor2D& C,
            const label facei,
            symmTensor2D& S,
            scalar& W
        ) const
        {
            elasticStress(C, facei, S, W, wrinkling_);
        }

        //- The same, relaxed if wrinkle
        void elasticStress
        (
            const symmTensor2D& C,
            const label facei,
            symmTensor2D& S,
            scalar& W,
            const bool wrinkle
        ) const;

        //- Wave modulus max(tangent, 4 G) [Pa], unweighted
        scalar elasticModulus(const scalar l1, const scalar l2) const;

        virtual void stress
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const facePoint& f,
            const scalar V0,
            response& r
        ) const;

        //- dS/dC by the central difference (the tension field's
        //  relaxation has no closed form), no rate dependence
        virtual void tangents
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const facePoint& f,
            tensor& DC,
            tensor& DE
        ) const;

        //- The stress without wrinkling
        virtual void bendingStress
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const facePoint& f,
            response& r
        ) const;

        virtual scalar waveModulus
        (
            const facePoint& f,
            const scalar l1,
            const scalar l2
        ) const;

        //- The elastic sheet keeps its volume
        virtual word thicknessDefault() const
        {
            return "incompressible";
        }

        //- Elastic step ~ sqrt(rho): the density (target/dte)^2 rho
        virtual scalar scaledDensity
        (
            const facePoint& f,
            const scalar L,
            const scalar rho,
            const scalar eta,
            const scalar c,
            const scalar alpha,
            const scalar target,
            const scalar dte
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace membraneLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
