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

\*---------------------------------------------------------------------------*/

#include "navierSlipFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "coefficients.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::scalarField>
Foam::navierSlipFvPatchVectorField::wallNormalVelocity() const
{
    const fvMesh& mesh = patch().boundaryMesh().mesh();

    if (mesh.moving())
    {
        const fvsPatchField<scalar>& meshPhip =
            patch().patchField<surfaceScalarField, scalar>(mesh.phi());

        return meshPhip/patch().magSf();
    }

    return tmp<scalarField>::New(patch().size(), Zero);
}


void Foam::navierSlipFvPatchVectorField::setValueFraction()
{
    valueFraction() = 1.0/(1.0 + slipLength_*patch().deltaCoeffs());

    if
    (
        !alphaName_.empty()
     && db().foundObject<volScalarField>(alphaName_)
    )
    {
        const scalarField alphac
        (
            patch().lookupPatchField<volScalarField, scalar>(alphaName_)
           .patchInternalField()
        );

        valueFraction() *= min(max(2*alphac - 0.5, scalar(0)), scalar(1));
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(p, iF),
    slipLength_(0),
    alphaName_()
{}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    partialSlipFvPatchVectorField(p, iF),
    slipLength_(formFlow::readNonNegativeCoeff(dict, "slipLength")),
    alphaName_(dict.getOrDefault<word>("contactLineAlpha", word::null))
{
    setValueFraction();
    evaluate();
}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const navierSlipFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    partialSlipFvPatchVectorField(ptf, p, iF, mapper),
    slipLength_(ptf.slipLength_),
    alphaName_(ptf.alphaName_)
{}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const navierSlipFvPatchVectorField& ptf
)
:
    partialSlipFvPatchVectorField(ptf),
    slipLength_(ptf.slipLength_),
    alphaName_(ptf.alphaName_)
{}


Foam::navierSlipFvPatchVectorField::navierSlipFvPatchVectorField
(
    const navierSlipFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    partialSlipFvPatchVectorField(ptf, iF),
    slipLength_(ptf.slipLength_),
    alphaName_(ptf.alphaName_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField>
Foam::navierSlipFvPatchVectorField::snGrad() const
{
    return (*this - patchInternalField())*patch().deltaCoeffs();
}


void Foam::navierSlipFvPatchVectorField::evaluate
(
    const Pstream::commsTypes
)
{
    if (!updated())
    {
        updateCoeffs();
    }

    setValueFraction();

    const vectorField nHat(patch().nf());

    vectorField::operator=
    (
        (1.0 - valueFraction())
       *transform(I - sqr(nHat), patchInternalField())
      + nHat*wallNormalVelocity()
    );

    transformFvPatchField<vector>::evaluate();
}


void Foam::navierSlipFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    os.writeEntry("slipLength", slipLength_);
    if (!alphaName_.empty())
    {
        os.writeEntry("contactLineAlpha", alphaName_);
    }
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        navierSlipFvPatchVectorField
    );
}

// ************************************************************************* //
