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
    Foam::tractionFreePressureFvPatchScalarField

Description
    Traction-free vent for p: the total normal stress of the fluid on the
    vent face equals the ambient pressure,

        -p + n.tau.n = -pAmbient,   p = pAmbient + n.tau.n,

    with tau the viscous stress as squeezeFlowFoam's momentum equation
    applies it on a face:

        Sf.tau = mu (|Sf| snGrad(U) + Sf.dev2(grad(U)^T))

    (the implicit Laplacian and the explicit transpose part), so

        n.tau.n = mu (n.snGrad(U) + n.grad(U)^T.n - 2/3 tr(grad(U)))

    with mu, snGrad(U) and grad(U) the values on the vent face.  For exact
    face gradients this is the physical 2 mu dUn/dn - 2/3 mu div(U).  With
    the zero-gradient outflow of pressureInletOutletVelocity the normal
    derivative is zero on the face, in snGrad(U) and in the face value of
    grad(U) (Gauss gradient, boundary-corrected), and the discrete
    momentum equation carries only -2/3 mu tr(grad(U)): the condition
    takes the stress the discrete equation applies, so that the boundary
    cell feels exactly -pAmbient n.  A fixed p = pAmbient instead leaves
    that viscous stress unbalanced: a full-slip film between vented
    discs (uniform biaxial extension, n.tau.n = mu V/h inside) then
    carries 8/9 of the lubricated force 3 pi mu R^2 V/h.

    The viscosity (mu, default "mu") and the velocity gradient (gradU,
    default "grad(U)", the field the solver's momentum equation uses) are
    looked up in the registry; while mu is not registered (start-up) the
    value is pAmbient; without a registered gradU it is computed from U.
    The new value is blended with the old by relaxation (default 1: none).

    \verbatim
    vent
    {
        type            tractionFreePressure;
        pAmbient        1e5;        // [Pa]
        U               U;          // optional
        mu              mu;         // optional
        gradU           grad(U);    // optional
        relaxation      1;          // optional, in (0, 1]
        value           uniform 1e5;
    }
    \endverbatim

    The condition fixes the value (fixesValue() is true), so a vent with it
    passes press::checkVents.

SourceFiles
    tractionFreePressureFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef tractionFreePressureFvPatchScalarField_H
#define tractionFreePressureFvPatchScalarField_H

#include "fixedValueFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
          Class tractionFreePressureFvPatchScalarField Declaration
\*---------------------------------------------------------------------------*/

class tractionFreePressureFvPatchScalarField
:
    public fixedValueFvPatchScalarField
{
    // Private Data

        //- Ambient pressure [Pa]
        scalar pAmbient_;

        //- Name of the velocity field
        word UName_;

        //- Name of the dynamic viscosity field
        word muName_;

        //- Name of the velocity gradient field
        word gradUName_;

        //- Blend of the new value with the old, in (0, 1]
        scalar relaxation_;


public:

    //- Runtime type information
    TypeName("tractionFreePressure");


    // Constructors

        //- Construct from patch and internal field
        tractionFreePressureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        tractionFreePressureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        tractionFreePressureFvPatchScalarField
        (
            const tractionFreePressureFvPatchScalarField&,
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        tractionFreePressureFvPatchScalarField
        (
            const tractionFreePressureFvPatchScalarField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchScalarField> clone() const
        {
            return tmp<fvPatchScalarField>
            (
                new tractionFreePressureFvPatchScalarField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        tractionFreePressureFvPatchScalarField
        (
            const tractionFreePressureFvPatchScalarField&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchScalarField> clone
        (
            const DimensionedField<scalar, volMesh>& iF
        ) const
        {
            return tmp<fvPatchScalarField>
            (
                new tractionFreePressureFvPatchScalarField(*this, iF)
            );
        }


    // Member Functions

        //- The normal viscous stress n.tau.n on the faces [Pa]
        tmp<scalarField> normalViscousStress() const;

        //- Update the coefficients
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
