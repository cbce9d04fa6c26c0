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

#include "fillFraction.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(fillFraction, 0);
    addToRunTimeSelectionTable(functionObject, fillFraction, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::fillFraction::sample
(
    scalarList& values,
    const scalar
)
{
    const volScalarField& alpha = lookupRequired<volScalarField>
    (
        alphaName_,
        "the melt volume fraction of squeezeFlowFoam (entry alpha)"
    );

    const scalarField& V = mesh_.V().field();
    const scalar cavityVolume = gSum(V);
    const scalar meltVolume = gSum(alpha.primitiveField()*V);

    values[0] = meltVolume/cavityVolume;
    values[1] = meltVolume;
    values[2] = cavityVolume;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::fillFraction::fillFraction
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
        {"fillFraction", "meltVolume", "cavityVolume"}
    ),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha.melt"))
{
    // Stop at the start, not at the first write, when the field is missing
    lookupRequired<volScalarField>
    (
        alphaName_,
        "the melt volume fraction of squeezeFlowFoam (entry alpha)"
    );
}


// ************************************************************************* //
