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

#include "sheetFibres.H"
#include "sheetState.H"
#include "membraneSheet.H"
#include "membraneInputCheck.H"
#include "polymerMaterial.H"
#include "fibreOrientationModel.H"
#include "coefficients.H"
#include "keywordCheck.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetFibres::sheetFibres
(
    const dictionary& dict,
    const fvMesh& mesh,
    const faMesh& aMesh,
    const polymerMaterial& material,
    const membraneSheet& sheet,
    const dictionary* state
)
:
    model_(nullptr),
    deltaT_(0),
    APtr_(),
    FOld_(),
    pending_(0)
{
    // An unknown entry (a typo: deltT) is an error naming the nearest one
    formFlow::keywordCheck::check(dict, {"deltaT", "A0"});
    deltaT_ = formFlow::readNonNegativeCoeff(dict, "deltaT", 0);

    IOobject AHeader
    (
        "A",
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );

    if (AHeader.typeHeaderOk<areaSymmTensorField>(true))
    {
        APtr_.reset(new areaSymmTensorField(AHeader, aMesh));
    }
    else
    {
        const symmTensor A0
        (
            dict.lookupOrDefault<symmTensor>
            (
                "A0",
                symmTensor(1.0/3, 0, 0, 1.0/3, 0, 1.0/3)
            )
        );
        Info<< "    A0 " << A0 << (dict.found("A0") ? "" : " (default)")
            << endl;

        AHeader.readOpt() = IOobject::NO_READ;
        APtr_.reset
        (
            new areaSymmTensorField
            (
                AHeader,
                aMesh,
                dimensionedSymmTensor("A0", dimless, A0)
            )
        );
    }

    membraneInputCheck::checkOrientation
    (
        APtr_(),
        dict,
        AHeader.readOpt() == IOobject::MUST_READ
      ? "field file " + APtr_().objectPath()
      : "entry A0 of " + dict.name()
    );

    model_ = &material.fibreOrientation();
    FOld_ = sheet.faceDeformationGradients();

    if (state)
    {
        APtr_().primitiveFieldRef() =
            sheetState::get<symmTensorField>(*state, "A");
        APtr_().correctBoundaryConditions();
        membraneInputCheck::checkOrientation
        (
            APtr_(),
            dict,
            "entry A of the restart state"
        );
        FOld_ = sheetState::get<tensorField>(*state, "FOld");
        pending_ = sheetState::get<scalar>(*state, "fibrePending");
    }
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::sheetFibres> Foam::sheetFibres::New
(
    const dictionary& properties,
    const fvMesh& mesh,
    const faMesh& aMesh,
    const polymerMaterial& material,
    const membraneSheet& sheet,
    const dictionary* state
)
{
    if (!properties.found("fibreOrientation"))
    {
        return autoPtr<sheetFibres>();
    }
    return autoPtr<sheetFibres>
    (
        new sheetFibres
        (
            properties.subDict("fibreOrientation"),
            mesh,
            aMesh,
            material,
            sheet,
            state
        )
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sheetFibres::advance(const membraneSheet& sheet, const scalar dt)
{
    pending_ += dt;

    if (pending_ >= deltaT_*(1 - SMALL))
    {
        const tensorField F1(sheet.faceDeformationGradients());
        symmTensorField& Ai = APtr_().primitiveFieldRef();

        forAll(Ai, facei)
        {
            const tensor L =
                (
                    (F1[facei] - FOld_[facei])
                  & inv(0.5*(F1[facei] + FOld_[facei]))
                )/pending_;
            Ai[facei] = model_->advance(Ai[facei], L, pending_);
        }

        FOld_ = F1;
        pending_ = 0;
    }
}


void Foam::sheetFibres::writeState(Ostream& os) const
{
    os.writeEntry("A", APtr_().primitiveField());
    os.writeEntry("FOld", FOld_);
    os.writeEntry("fibrePending", pending_);
}


// ************************************************************************* //
