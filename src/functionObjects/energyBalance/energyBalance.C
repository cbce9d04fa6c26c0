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

#include "energyBalance.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "press.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(energyBalance, 0);
    addToRunTimeSelectionTable(functionObject, energyBalance, dictionary);
}
}

namespace
{
    //- What squeezeFlowFoam registers only with thermal on
    const char* const thermalOn =
        "squeezeFlowFoam registers it with thermal on"
        " (constant/squeezeFlowProperties)";
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::energyBalance::sample
(
    scalarList& values,
    const scalar dt
)
{
    const auto field = [&](const word& fieldName) -> const volScalarField&
    {
        return lookupRequired<volScalarField>(fieldName, thermalOn);
    };

    const volScalarField& alpha1 = field("alpha.melt");
    const volScalarField& rho1 = field("rho.melt");
    const volScalarField& Cp1 = field("Cp.melt");
    const volScalarField& rho2 = field("rho.air");
    const volScalarField& Cp2 = field("Cp.air");
    const volScalarField& T = field("T");
    const volScalarField& kappa = field("kappa");
    const surfaceScalarField& phi =
        lookupRequired<surfaceScalarField>("phi", thermalOn);
    const volScalarField::Internal& heatSource =
        lookupRequired<volScalarField::Internal>("heatSource", thermalOn);
    const press& thePress = lookupRequired<press>
    (
        pressName_, "the press of squeezeFlowFoam (entry press)"
    );

    const scalarField& V = mesh_.V().field();
    const scalarField& a1 = alpha1.primitiveField();

    // Tool conduction into the charge and enthalpy out through the vents
    // at the fields that end the step
    scalar toolPower = 0;
    for
    (
        const label patchi
      : {thePress.lowerPatch(), thePress.upperPatch()}
    )
    {
        toolPower += sum
        (
            kappa.boundaryField()[patchi]
           *T.boundaryField()[patchi].snGrad()
           *mesh_.magSf().boundaryField()[patchi]
        );
    }

    scalar ventPower = 0;
    for (const label patchi : thePress.ventPatches())
    {
        const scalarField& ap = alpha1.boundaryField()[patchi];
        const scalarField rhoCpp
        (
            ap*rho1.boundaryField()[patchi]*Cp1.boundaryField()[patchi]
          + (1 - ap)*rho2.boundaryField()[patchi]*Cp2.boundaryField()[patchi]
        );
        ventPower += sum
        (
            rhoCpp*phi.boundaryField()[patchi]*T.boundaryField()[patchi]
        );
    }

    reduce(toolPower, sumOp<scalar>());
    reduce(ventPower, sumOp<scalar>());

    heatFromTools_ += toolPower*dt;
    sourceHeat_ += gSum(heatSource.field()*V)*dt;
    ventEnthalpyOutflow_ += ventPower*dt;

    setProperty("heatFromTools", heatFromTools_);
    setProperty("sourceHeat", sourceHeat_);
    setProperty("ventEnthalpyOutflow", ventEnthalpyOutflow_);

    values[0] = gSum
    (
        (
            a1*rho1.primitiveField()*Cp1.primitiveField()
          + (1 - a1)*rho2.primitiveField()*Cp2.primitiveField()
        )*T.primitiveField()*V
    );
    values[1] = heatFromTools_;
    values[2] = sourceHeat_;
    values[3] = ventEnthalpyOutflow_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::energyBalance::energyBalance
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    formFlowMonitor
    (
        name,
        runTime,
        dict,
        {"enthalpy", "heatFromTools", "sourceHeat", "ventEnthalpyOutflow"}
    ),
    pressName_(dict.getOrDefault<word>("press", "pressProperties")),
    heatFromTools_(restartSum("heatFromTools")),
    sourceHeat_(restartSum("sourceHeat")),
    ventEnthalpyOutflow_(restartSum("ventEnthalpyOutflow"))
{
    // The field only the energy equation registers
    lookupRequired<volScalarField::Internal>("heatSource", thermalOn);
    lookupRequired<press>
    (
        pressName_, "the press of squeezeFlowFoam (entry press)"
    );
}


// ************************************************************************* //
