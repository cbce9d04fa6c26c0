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

#include "toolContactTemperatureFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "coefficients.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::toolContactTemperatureFvPatchScalarField::
toolContactTemperatureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF),
    Ttool_(0),
    h_(0),
    kappaName_("kappa")
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = 1;
}


Foam::toolContactTemperatureFvPatchScalarField::
toolContactTemperatureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF),
    Ttool_(formFlow::readPositiveCoeff(dict, "Ttool")),
    h_(formFlow::readNonNegativeCoeff(dict, "h")),
    kappaName_(dict.getOrDefault<word>("kappa", "kappa"))
{
    refValue() = Ttool_;
    refGrad() = Zero;
    valueFraction() = 1;

    if (dict.found("value"))
    {
        fvPatchScalarField::operator=
        (
            scalarField("value", dict, p.size())
        );
    }
    else
    {
        fvPatchScalarField::operator=(Ttool_);
    }
}


Foam::toolContactTemperatureFvPatchScalarField::
toolContactTemperatureFvPatchScalarField
(
    const toolContactTemperatureFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    Ttool_(ptf.Ttool_),
    h_(ptf.h_),
    kappaName_(ptf.kappaName_)
{}


Foam::toolContactTemperatureFvPatchScalarField::
toolContactTemperatureFvPatchScalarField
(
    const toolContactTemperatureFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    Ttool_(ptf.Ttool_),
    h_(ptf.h_),
    kappaName_(ptf.kappaName_)
{}


Foam::toolContactTemperatureFvPatchScalarField::
toolContactTemperatureFvPatchScalarField
(
    const toolContactTemperatureFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    Ttool_(ptf.Ttool_),
    h_(ptf.h_),
    kappaName_(ptf.kappaName_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::toolContactTemperatureFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const objectRegistry& db = this->db();

    if (!db.foundObject<volScalarField>(kappaName_))
    {
        FatalErrorInFunction
            << "Patch " << patch().name() << " of " << internalField().name()
            << ": no conductivity field " << kappaName_ << " registered"
            << exit(FatalError);
    }

    const scalarField& kappap =
        patch().lookupPatchField<volScalarField, scalar>(kappaName_);

    const scalarField kByDelta(kappap*patch().deltaCoeffs());

    refValue() = Ttool_;
    refGrad() = Zero;
    valueFraction() = h_/(h_ + kByDelta + VSMALL);

    mixedFvPatchScalarField::updateCoeffs();
}


void Foam::toolContactTemperatureFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    os.writeEntry("Ttool", Ttool_);
    os.writeEntry("h", h_);
    os.writeEntry("kappa", kappaName_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        toolContactTemperatureFvPatchScalarField
    );
}

// ************************************************************************* //
