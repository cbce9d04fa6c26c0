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
    Foam::membraneLaw

Description
    Constitutive law of the membrane sheet (entry sheetModel of
    constant/membraneProperties, default hyperelastic): the second
    Piola-Kirchhoff stress S [Pa] of a constant-strain triangle at its
    in-plane right Cauchy-Green tensor C and rate Edot = dC/dt/2, in the
    triangle's reference basis, with its strain energy, its viscosity and
    its stress power; the tangent dS/dC for an implicit integrator; the
    wave modulus and the damping of the stable step; the density of a
    mass-scaled triangle.

    The tangent is the 3x3 map D_ij = dS_i/dC_j on the components
    (11, 12, 22) of S and C (C12 = C21 varied together).  The default is
    a central difference of stress(); a law may override it.  tangents()
    gives it with the rate tangent dS/dEdot for the implicit element
    (membraneElement); the default is again central differences.

    The card's families a law needs are taken from the polymerMaterial;
    a law's state (the blend's frozen molten deformation) is written and
    read by the law itself and mapped on refinement by its sheetState
    owner (membraneLawState).

SourceFiles
    membraneLaw.C
    membraneLawNew.C

\*---------------------------------------------------------------------------*/

#ifndef membraneLaw_H
#define membraneLaw_H

#include "dictionary.H"
#include "symmTensor2D.H"
#include "tensorField.H"
#include "boolList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polymerMaterial;
class Time;

/*---------------------------------------------------------------------------*\
                         Class membraneLaw Declaration
\*---------------------------------------------------------------------------*/

class membraneLaw
{
public:

    // Public Data Types

        //- What a law reads of the face of a triangle
        struct facePoint
        {
            //- Face label (messages, face state)
            label facei;

            //- Temperature [K]
            scalar T;

            //- Relative crystallinity [-]
            scalar X;

            //- Volume ratio J = rho0/rho [-] (the thickness model's)
            scalar J;

            //- Reference in-plane basis and normal of the face
            vector E1;
            vector E2;
            vector N;
        };

        //- What a law answers at a triangle
        struct response
        {
            //- Second Piola-Kirchhoff stress [Pa], per reference volume
            symmTensor2D S;

            //- Strain energy [J/m^3] of the reference volume
            scalar W;

            //- Viscosity acting on the triangle [Pa s] (0: elastic),
            //  weighted as the stress (the viscous damping of the step)
            scalar eta;

            //- Viscous stress power [W] of the reference volume V0
            scalar power;
        };


protected:

    // Protected Data

        //- The membraneProperties dictionary
        const dictionary& dict_;

        //- The time (messages)
        const Time& time_;

        //- Crystallinity above which a face is solid [-]: its
        //  molten-state deformation is frozen
        const scalar solidOnsetX_;

        //- Has the face's molten-state deformation been frozen?
        boolList faceFrozen_;

        //- Deformation gradient of every face at the onset of
        //  crystallisation [-] (global axes; I until then)
        tensorField faceFmolten_;


    // Protected Member Functions

        //- Central difference D_ij = dS_i/dX_j of a stress function
        //  S(X) with step h (the components 11, 12, 22; X12 = X21 varied
        //  together)
        template<class StressFunction>
        static tensor centralDifference
        (
            const StressFunction& S,
            const symmTensor2D& X,
            const scalar h
        )
        {
            tensor D(Zero);
            for (direction j = 0; j < 3; ++j)
            {
                symmTensor2D dX(Zero);
                dX[j] = h;
                const symmTensor2D Sp(S(X + dX));
                const symmTensor2D Sm(S(X - dX));
                for (direction i = 0; i < 3; ++i)
                {
                    D[3*i + j] = (Sp[i] - Sm[i])/(2*h);
                }
            }
            return D;
        }


public:

    //- Runtime type information
    TypeName("membraneLaw");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            membraneLaw,
            dictionary,
            (
                const dictionary& dict,
                const polymerMaterial& material,
                const scalar pRef,
                const label nFaces
            ),
            (dict, material, pRef, nFaces)
        );


    // Constructors

        //- Construct from membraneProperties, the material card and the
        //  number of faces
        membraneLaw
        (
            const dictionary& dict,
            const polymerMaterial& material,
            const label nFaces
        );

        //- No copy construct
        membraneLaw(const membraneLaw&) = delete;

        //- No copy assignment
        void operator=(const membraneLaw&) = delete;


    // Selectors

        //- The law of entry sheetModel (default hyperelastic), with the
        //  pressure of the viscosity pRef [Pa] and the number of faces
        static autoPtr<membraneLaw> New
        (
            const dictionary& dict,
            const polymerMaterial& material,
            const scalar pRef,
            const label nFaces
        );


    //- Destructor
    virtual ~membraneLaw() = default;


    // Member Functions

        // Constitutive response

            //- Stress, energy, viscosity and stress power of the
            //  reference volume V0 [m^3] at C and Edot
            virtual void stress
            (
                const symmTensor2D& C,
                const symmTensor2D& Edot,
                const facePoint& f,
                const scalar V0,
                response& r
            ) const = 0;

            //- The stress through the thickness of a bent sheet
            //  (sheetBending): stress() without the membrane's wrinkling
            //  relaxation, the compressed side of a bent sheet carries
            //  its compression; the default is stress()
            virtual void bendingStress
            (
                const symmTensor2D& C,
                const symmTensor2D& Edot,
                const facePoint& f,
                response& r
            ) const
            {
                stress(C, Edot, f, 1, r);
            }

            //- Tangent dS/dC [Pa] at C and Edot (rows: S11, S12, S22;
            //  columns: C11, C12, C22): that of tangents() where the law's
            //  are analytic (analyticTangents), else a central difference
            virtual tensor tangent
            (
                const symmTensor2D& C,
                const symmTensor2D& Edot,
                const facePoint& f
            ) const;

            //- Central difference of stress() with relative step eps
            tensor differenceTangent
            (
                const symmTensor2D& C,
                const symmTensor2D& Edot,
                const facePoint& f,
                const scalar eps
            ) const;

            //- Both tangents of the implicit element at C and Edot: DC =
            //  dS/dC [Pa] and DE = dS/dEdot [Pa s] (rows S11, S12, S22;
            //  columns C11, C12, C22 or Edot11, Edot12, Edot22); default
            //  tangent() and differenceRateTangent (a law without an
            //  analytic tangent keeps the differences)
            virtual void tangents
            (
                const symmTensor2D& C,
                const symmTensor2D& Edot,
                const facePoint& f,
                tensor& DC,
                tensor& DE
            ) const;

            //- Are tangents() exact at face point f, so that the element
            //  tangent is assembled from them (membraneElement::tangent)?
            //  Default false: the element keeps the central difference of
            //  its force (a law whose stress has a switch, as the tension
            //  field at C = I, is differentiated the way Newton was
            //  verified with)
            virtual bool analyticTangents(const facePoint& f) const
            {
                return false;
            }

            //- Central difference of stress() in Edot with relative step
            //  eps (of the size of Edot, at least eps 1/s)
            tensor differenceRateTangent
            (
                const symmTensor2D& C,
                const symmTensor2D& Edot,
                const facePoint& f,
                const scalar eps
            ) const;


        // Thickness

            //- The thickness model of the law when membraneProperties
            //  names none: the melt's volume follows the equation of state
            virtual word thicknessDefault() const
            {
                return "equationOfState";
            }


        // Stable step and mass scaling

            //- In-plane wave modulus M [Pa] at the principal stretches
            //  l1 >= l2: the wave speed is sqrt(M/rho)
            virtual scalar waveModulus
            (
                const facePoint& f,
                const scalar l1,
                const scalar l2
            ) const = 0;

            //- The viscosity of the triangle at rest [Pa s] (mass
            //  scaling at the start; 0 for an elastic law)
            virtual scalar restViscosity(const facePoint& f) const
            {
                return 0;
            }

            //- Stable step [s] of a triangle of smallest height L [m] at
            //  l1, l2, density rho [kg/m^3], viscosity eta [Pa s] and
            //  mass damping c [1/s]: dt = 2/(sqrt(omega^2 + (cd/2)^2)
            //  + cd/2), omega = 2 sqrt(M/rho)/L, cd = 16 eta/(rho L^2) + c
            scalar deltaT
            (
                const facePoint& f,
                const scalar L,
                const scalar l1,
                const scalar l2,
                const scalar rho,
                const scalar eta,
                const scalar c
            ) const;

            //- Density [kg/m^3] that raises the step alpha deltaT of a
            //  triangle at rest (unstrained, viscosity eta) from dte to
            //  the target: by default a bisection in log(rho) (the step
            //  rises as rho in the viscous limit, as sqrt(rho) in the
            //  elastic one)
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


        // State: the molten-state deformation of every face, frozen at
        // the onset of crystallisation (the solid strain of the blend and
        // the molten strain the sheet reports, whatever the law)

            //- Crystallinity above which a face is solid [-]
            scalar solidOnsetX() const
            {
                return solidOnsetX_;
            }

            //- Has the molten-state deformation of each face been frozen?
            const boolList& faceFrozen() const
            {
                return faceFrozen_;
            }

            //- Does the stress depend on the crystallinity X (which the
            //  sheet then needs from its heat model)?
            virtual bool needsCrystallinity() const
            {
                return false;
            }

            //- Does a face pass the onset of crystallisation at the
            //  crystallinities X?  (the sheet then gives the current
            //  deformation gradients to setCrystallinity)
            bool onset(const scalarField& X) const;

            //- Freeze the deformation gradient F [-] of the faces whose
            //  crystallinity X passes the onset
            void setCrystallinity(const scalarField& X, const tensorField& F);

            //- Replace the deformation gradients of the frozen faces by
            //  their molten-state ones
            void moltenDeformationGradients(tensorField& F) const;

            //- Write the law's restart entries (faceFrozen, faceFmolten)
            virtual void writeState(Ostream& os) const;

            //- Read the law's restart entries (absent from older files:
            //  the faces stay molten)
            virtual void readState(const dictionary& state);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
