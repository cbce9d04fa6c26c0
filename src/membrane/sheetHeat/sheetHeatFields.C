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

#include "sheetHeatFields.H"
#include "membraneSheet.H"
#include "membraneInputCheck.H"
#include "polymerMaterial.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetHeatFields::sheetHeatFields
(
    const dictionary& properties,
    const fvMesh& mesh,
    faMesh& aMesh,
    const polymerMaterial& material,
    const scalar rho,
    const Vector2D<scalar>& plausibleT,
    membraneSheet& sheet,
    const dictionary* state
)
:
    crystallises_(false)
{
    if (!properties.found("heat"))
    {
        return;
    }
    const dictionary& heatDict = properties.subDict("heat");
    const Time& runTime = mesh.time();

    TPtr_.reset
    (
        new areaScalarField
        (
            IOobject
            (
                "T",
                runTime.timeName(),
                mesh,
                IOobject::MUST_READ,
                IOobject::AUTO_WRITE
            ),
            aMesh
        )
    );
    membraneInputCheck::checkAreaField
    (
        TPtr_(),
        plausibleT.x(),
        plausibleT.y(),
        false,
        "kelvin expected; Celsius? (entry plausibleT of "
        "membraneProperties overrides the range)"
    );

    auto newField = [&](const word& name, const dimensionSet& dims)
    {
        return new areaScalarField
        (
            IOobject
            (
                name,
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            TPtr_()*dimensionedScalar("one", dims/dimTemperature, 1)
        );
    };
    TplusPtr_.reset(newField("Tplus", dimTemperature));
    TminusPtr_.reset(newField("Tminus", dimTemperature));
    XPtr_.reset(newField("X", dimless));
    XPtr_().primitiveFieldRef() = 0;
    XPtr_().correctBoundaryConditions();

    crystallises_ = heatDict.lookupOrDefault<bool>("crystallisation", false);

    heatPtr_.reset
    (
        new sheetHeat
        (
            heatDict,
            material.thermal(),
            crystallises_ ? &material.crystallisation() : nullptr,
            rho,
            TPtr_()
        )
    );
    if (state)
    {
        heatPtr_->readState(*state);
    }
    sheet.setFaceTemperature(heatPtr_->meanT());
    if (sheet.bendingActive())
    {
        sheet.setLayerState
        (
            heatPtr_->layerT(), heatPtr_->layerX(), heatPtr_->nLayers()
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sheetHeatFields::advance
(
    const scalar dt,
    membraneSheet& sheet,
    faMesh& aMesh
)
{
    heatPtr_->advance(dt, sheet, aMesh, TPtr_());
    sheet.setFaceTemperature(heatPtr_->meanT());
    if (crystallises_)
    {
        sheet.setFaceCrystallinity(heatPtr_->meanX());
    }
    if (sheet.bendingActive())
    {
        // The layers weight the bending stiffness through the thickness
        sheet.setLayerState
        (
            heatPtr_->layerT(), heatPtr_->layerX(), heatPtr_->nLayers()
        );
    }
}


Foam::string Foam::sheetHeatFields::checkState() const
{
    const scalarField Tm(heatPtr_->meanT());
    string bad;
    forAll(Tm, facei)
    {
        if (!std::isfinite(Tm[facei]) || !(Tm[facei] > 0))
        {
            bad =
                "face " + Foam::name(facei)
              + " has the temperature "
              + Foam::name(Tm[facei]) + " K";
            break;
        }
    }

    // The first violation of any processor stops all
    if (Pstream::parRun() && returnReduce(!bad.empty(), orOp<bool>()))
    {
        return
            bad.empty()
          ? string("a face of another processor has a bad temperature")
          : string("processor " + Foam::name(Pstream::myProcNo()) + ": " + bad);
    }
    return bad;
}


void Foam::sheetHeatFields::updateFields()
{
    heatPtr_->updateFields(TPtr_(), TplusPtr_(), TminusPtr_(), XPtr_());
}


void Foam::sheetHeatFields::writeState(Ostream& os) const
{
    heatPtr_->writeState(os);
}


// ************************************************************************* //
