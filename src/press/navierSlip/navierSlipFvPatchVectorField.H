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
    Foam::navierSlipFvPatchVectorField

Description
    Navier slip at a (possibly moving) tool wall: the tangential wall
    velocity is proportional to the wall shear rate,
    u_t = slipLength du_t/dn, and the normal velocity is that of the wall
    (the mesh motion), so that no melt crosses a closing tool.

    Discretely u_t = u_t,c slipLength/(slipLength + delta) with delta the
    wall distance of the cell centre: slipLength 0 is no slip, a slip
    length far above the gap is full slip.

    Moving contact line (optional contactLineAlpha, the name of the melt
    volume fraction): the no-slip share is multiplied by
    w = min(max(2 alpha - 0.5, 0), 1) of the wall cell, so the wall holds
    the melt (alpha >= 0.75) with the Navier condition but lets air cells
    (alpha <= 0.25) slip freely.  Without it a melt front advancing along a
    no-slip wall pins its contact line and traps air wedges along the
    tools (the classical moving-contact-line singularity of VoF).

    \verbatim
    upperWall
    {
        type            navierSlip;
        slipLength      1e-4;       // [m], >= 0
        contactLineAlpha alpha.melt; // optional
        value           uniform (0 0 0);
    }
    \endverbatim

SourceFiles
    navierSlipFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef navierSlipFvPatchVectorField_H
#define navierSlipFvPatchVectorField_H

#include "partialSlipFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                 Class navierSlipFvPatchVectorField Declaration
\*---------------------------------------------------------------------------*/

class navierSlipFvPatchVectorField
:
    public partialSlipFvPatchVectorField
{
    // Private Data

        //- Navier slip length [m]
        scalar slipLength_;

        //- Name of the melt volume fraction of the contact-line slip;
        //  empty: none
        word alphaName_;


    // Private Member Functions

        //- Normal velocity of the wall from the mesh motion [m/s]
        tmp<scalarField> wallNormalVelocity() const;

        //- Set the no-slip fraction delta/(slipLength + delta) [-]
        void setValueFraction();


public:

    //- Runtime type information
    TypeName("navierSlip");


    // Constructors

        //- Construct from patch and internal field
        navierSlipFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        navierSlipFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        navierSlipFvPatchVectorField
        (
            const navierSlipFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Copy construct
        navierSlipFvPatchVectorField(const navierSlipFvPatchVectorField&);

        //- Construct and return a clone
        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new navierSlipFvPatchVectorField(*this)
            );
        }

        //- Copy construct setting internal field reference
        navierSlipFvPatchVectorField
        (
            const navierSlipFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new navierSlipFvPatchVectorField(*this, iF)
            );
        }


    // Member Functions

        //- Slip length [m]
        scalar slipLength() const
        {
            return slipLength_;
        }

        //- Surface-normal gradient [1/s]
        virtual tmp<vectorField> snGrad() const;

        //- Evaluate the patch field
        virtual void evaluate
        (
            const Pstream::commsTypes commsType = Pstream::commsTypes::blocking
        );

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
