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
    Foam::toolContactTemperatureFvPatchScalarField

Description
    Tool wall at the tool temperature through a contact heat-transfer
    coefficient h:  -kappa dT/dn = h (T - Ttool)  (n out of the melt).

    A mixed condition with refValue Ttool, zero reference gradient and the
    fraction h/(h + kappa/delta), kappa the conductivity field named by
    kappa (default "kappa", registered by the solver) and delta the wall
    distance of the cell centre.  h large recovers a fixed temperature,
    h = 0 an adiabatic wall.

    \verbatim
    upperWall
    {
        type            toolContactTemperature;
        Ttool           423.15;     // [K]
        h               1000;       // [W/(m^2 K)], >= 0
        kappa           kappa;      // name of the conductivity field
        value           uniform 563.15;
    }
    \endverbatim

SourceFiles
    toolContactTemperatureFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef toolContactTemperatureFvPatchScalarField_H
#define toolContactTemperatureFvPatchScalarField_H

#include "mixedFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
            Class toolContactTemperatureFvPatchScalarField Declaration
\*---------------------------------------------------------------------------*/

class toolContactTemperatureFvPatchScalarField
:
    public mixedFvPatchScalarField
{
    // Private Data

        //- Tool temperature [K]
        scalar Ttool_;

        //- Contact heat-transfer coefficient [W/(m^2 K)]
        scalar h_;

        //- Name of the conductivity field [W/(m K)]
        word kappaName_;


public:

    //- Runtime type information
    TypeName("toolContactTemperature");


    // Constructors

        //- Construct from patch and internal field
        toolContactTemperatureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        toolContactTemperatureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        toolContactTemperatureFvPatchScalarField
        (
            const toolContactTemperatureFvPatchScalarField&,
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Copy construct
        toolContactTemperatureFvPatchScalarField
        (
            const toolContactTemperatureFvPatchScalarField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchScalarField> clone() const
        {
            return tmp<fvPatchScalarField>
            (
                new toolContactTemperatureFvPatchScalarField(*this)
            );
        }

        //- Copy construct setting internal field reference
        toolContactTemperatureFvPatchScalarField
        (
            const toolContactTemperatureFvPatchScalarField&,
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
                new toolContactTemperatureFvPatchScalarField(*this, iF)
            );
        }


    // Member Functions

        //- Tool temperature [K]
        scalar Ttool() const
        {
            return Ttool_;
        }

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
