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

#include "tractionFreePressureFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "volFields.H"
#include "fvcGrad.H"
#include "coefficients.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tractionFreePressureFvPatchScalarField::
tractionFreePressureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    fixedValueFvPatchScalarField(p, iF),
    pAmbient_(0),
    UName_("U"),
    muName_("mu"),
    gradUName_("grad(U)"),
    relaxation_(1)
{}


Foam::tractionFreePressureFvPatchScalarField::
tractionFreePressureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    fixedValueFvPatchScalarField(p, iF),
    pAmbient_(formFlow::readPositiveCoeff(dict, "pAmbient")),
    UName_(dict.getOrDefault<word>("U", "U")),
    muName_(dict.getOrDefault<word>("mu", "mu")),
    gradUName_(dict.getOrDefault<word>("gradU", "grad(U)")),
    relaxation_(formFlow::readBoundedCoeff(dict, "relaxation", 0, 1, 1))
{
    if (!(relaxation_ > 0))
    {
        formFlow::badCoeff(dict, "relaxation", "must be in (0, 1], found 0");
    }

    if (dict.found("value"))
    {
        fvPatchScalarField::operator=
        (
            scalarField("value", dict, p.size())
        );
    }
    else
    {
        fvPatchScalarField::operator=(pAmbient_);
    }
}


Foam::tractionFreePressureFvPatchScalarField::
tractionFreePressureFvPatchScalarField
(
    const tractionFreePressureFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchScalarField(ptf, p, iF, mapper),
    pAmbient_(ptf.pAmbient_),
    UName_(ptf.UName_),
    muName_(ptf.muName_),
    gradUName_(ptf.gradUName_),
    relaxation_(ptf.relaxation_)
{}


Foam::tractionFreePressureFvPatchScalarField::
tractionFreePressureFvPatchScalarField
(
    const tractionFreePressureFvPatchScalarField& ptf
)
:
    fixedValueFvPatchScalarField(ptf),
    pAmbient_(ptf.pAmbient_),
    UName_(ptf.UName_),
    muName_(ptf.muName_),
    gradUName_(ptf.gradUName_),
    relaxation_(ptf.relaxation_)
{}


Foam::tractionFreePressureFvPatchScalarField::
tractionFreePressureFvPatchScalarField
(
    const tractionFreePressureFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    fixedValueFvPatchScalarField(ptf, iF),
    pAmbient_(ptf.pAmbient_),
    UName_(ptf.UName_),
    muName_(ptf.muName_),
    gradUName_(ptf.gradUName_),
    relaxation_(ptf.relaxation_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField>
Foam::tractionFreePressureFvPatchScalarField::normalViscousStress() const
{
    const objectRegistry& db = this->db();

    // Start-up: no viscosity yet, the ambient pressure
    if
    (
        !db.foundObject<volScalarField>(muName_)
     || !db.foundObject<volVectorField>(UName_)
    )
    {
        return tmp<scalarField>::New(size(), Zero);
    }

    const scalarField& mup =
        patch().lookupPatchField<volScalarField, scalar>(muName_);
    const fvPatchVectorField& Up =
        patch().lookupPatchField<volVectorField, vector>(UName_);

    const vectorField n(patch().nf());
    const vectorField snGradU(Up.snGrad());

    // The face value of grad(U) the momentum equation's explicit part uses
    tensorField gradUp;
    if (db.foundObject<volTensorField>(gradUName_))
    {
        gradUp = patch().lookupPatchField<volTensorField, tensor>(gradUName_);
    }
    else
    {
        const volVectorField& U = db.lookupObject<volVectorField>(UName_);
        gradUp = fvc::grad(U)().boundaryField()[patch().index()];
    }

    // n.grad(U)^T.n = n.grad(U).n
    return
        mup
       *(
            (n & snGradU)
          + (n & (gradUp & n))
          - (2.0/3.0)*tr(gradUp)
        );
}


void Foam::tractionFreePressureFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const scalarField pNew(pAmbient_ + normalViscousStress());

    operator==(relaxation_*pNew + (1 - relaxation_)*(*this));

    fixedValueFvPatchScalarField::updateCoeffs();
}


void Foam::tractionFreePressureFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    os.writeEntry("pAmbient", pAmbient_);
    os.writeEntryIfDifferent<word>("U", "U", UName_);
    os.writeEntryIfDifferent<word>("mu", "mu", muName_);
    os.writeEntryIfDifferent<word>("gradU", "grad(U)", gradUName_);
    os.writeEntryIfDifferent<scalar>("relaxation", 1, relaxation_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        tractionFreePressureFvPatchScalarField
    );
}

// ************************************************************************* //
