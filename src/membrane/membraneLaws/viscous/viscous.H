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
    Foam::membraneLaws::viscous

Description
    The card's generalised Newtonian melt (family viscosity) as a
    membrane: plane-stress incompressible sigma = 2 eta (d + tr(d) I),
    eta = eta(T, sqrt(2 D:D), pRef), pulled back to S = F^-1 sigma F^-T.
    The melt's stress acts on the current volume J h0 A0: S carries the
    face's volume ratio J.  No strain energy; the stress power is
    dissipated.

SourceFiles
    viscous.C

\*---------------------------------------------------------------------------*/

#ifndef membraneLaws_viscous_H
#define membraneLaws_viscous_H

#include "membraneLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class viscosityLaw;

namespace membraneLaws
{

/*---------------------------------------------------------------------------*\
                          Class viscous Declaration
\*---------------------------------------------------------------------------*/

class viscous
:
    public membraneLaw
{
    // Private Data

        //- The card's melt viscosity
        const viscosityLaw& viscosity_;

        //- Pressure of the viscosity law [Pa]
        const scalar pRef_;


public:

    //- Runtime type information
    TypeName("viscous");


    // Constructors

        //- Construct from membraneProperties and the material card
        viscous
        (
            const dictionary& dict,
            const polymerMaterial& material,
            const scalar pRef,
            const label nFaces
        );


    //- Destructor
    virtual ~viscous() = default;


    // Member Functions

        //- Viscous stress S [Pa] and viscosity eta [Pa s] at C, the rate
        //  Edot and the temperature T [K] (per current volume)
        void viscousStress
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const scalar T,
            symmTensor2D& S,
            scalar& eta
        ) const;

        //- Analytic tangents of viscousStress at C, Edot and T: DC =
        //  dS/dC [Pa], DE = dS/dEdot [Pa s], with the viscosity's
        //  dependence on the shear rate (per current volume)
        void viscousTangents
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const scalar T,
            tensor& DC,
            tensor& DE
        ) const;

        //- Zero-shear viscosity at T [K] [Pa s]
        scalar eta0(const scalar T) const;

        virtual void stress
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const facePoint& f,
            const scalar V0,
            response& r
        ) const;

        //- Analytic dS/dC and dS/dEdot
        virtual void tangents
        (
            const symmTensor2D& C,
            const symmTensor2D& Edot,
            const facePoint& f,
            tensor& DC,
            tensor& DE
        ) const;

        //- The melt's tangents are analytic
        virtual bool analyticTangents(const facePoint& f) const
        {
            return true;
        }

        //- No elastic wave: 0
        virtual scalar waveModulus
        (
            const facePoint& f,
            const scalar l1,
            const scalar l2
        ) const
        {
            return 0;
        }

        virtual scalar restViscosity(const facePoint& f) const
        {
            return eta0(f.T);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace membraneLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
