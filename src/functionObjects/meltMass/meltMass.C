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

#include "meltMass.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "press.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(meltMass, 0);
    addToRunTimeSelectionTable(functionObject, meltMass, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::meltMass::sample
(
    scalarList& values,
    const scalar dt
)
{
    const volScalarField& alpha = lookupRequired<volScalarField>
    (
        alphaName_, "the melt volume fraction (entry alpha)"
    );
    const volScalarField& rho = lookupRequired<volScalarField>
    (
        rhoName_, "the melt density of squeezeFlowFoam (entry rho)"
    );
    const surfaceScalarField& alphaPhi = lookupRequired<surfaceScalarField>
    (
        alphaPhiName_,
        "the melt flux of the alpha equation of squeezeFlowFoam"
        " (entry alphaPhi)"
    );
    const press& thePress = lookupRequired<press>
    (
        pressName_, "the press of squeezeFlowFoam (entry press)"
    );

    // Melt leaving through the vents since the last execution, at the
    // flux of the step that ends now
    scalar meltOutflow = 0;
    for (const label patchi : thePress.ventPatches())
    {
        meltOutflow += sum
        (
            alphaPhi.boundaryField()[patchi]*rho.boundaryField()[patchi]
        );
    }
    reduce(meltOutflow, sumOp<scalar>());
    meltMassOut_ += meltOutflow*dt;
    setProperty("meltMassOut", meltMassOut_);

    values[0] = gSum
    (
        alpha.primitiveField()*rho.primitiveField()*mesh_.V().field()
    );
    values[1] = meltMassOut_;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::meltMass::meltMass
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    formFlowMonitor(name, runTime, dict, {"meltMass", "meltMassOut"}),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha.melt")),
    rhoName_(dict.getOrDefault<word>("rho", "rho.melt")),
    alphaPhiName_(dict.getOrDefault<word>("alphaPhi", "alphaPhi.melt")),
    pressName_(dict.getOrDefault<word>("press", "pressProperties")),
    meltMassOut_(restartSum("meltMassOut"))
{
    // Stop at the start, not at the first execution, when one is missing
    lookupRequired<volScalarField>
    (
        alphaName_, "the melt volume fraction (entry alpha)"
    );
    lookupRequired<volScalarField>
    (
        rhoName_, "the melt density of squeezeFlowFoam (entry rho)"
    );
    lookupRequired<surfaceScalarField>
    (
        alphaPhiName_,
        "the melt flux of the alpha equation of squeezeFlowFoam"
        " (entry alphaPhi)"
    );
    lookupRequired<press>
    (
        pressName_, "the press of squeezeFlowFoam (entry press)"
    );
}


// ************************************************************************* //
