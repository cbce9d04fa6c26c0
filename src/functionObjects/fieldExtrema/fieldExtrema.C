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

#include "fieldExtrema.H"
#include "volFields.H"
#include "fibreOrientationModel.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(fieldExtrema, 0);
    addToRunTimeSelectionTable(functionObject, fieldExtrema, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::fieldExtrema::sample
(
    scalarList& values,
    const scalar
)
{
    const scalarField& a1 = lookupRequired<volScalarField>
    (
        alphaName_, "the melt volume fraction (entry alpha)"
    ).primitiveField();
    const scalarField& T = lookupRequired<volScalarField>
    (
        TName_, "the temperature (entry T)"
    ).primitiveField();
    const scalarField& X = lookupRequired<volScalarField>
    (
        XName_, "the crystallinity of squeezeFlowFoam (entry X)"
    ).primitiveField();

    // Melt-weighted extrema: only cells holding melt (alpha > 0.5)
    const scalarField inMelt(pos0(a1 - 0.5));
    values[0] = gMin(T + (1 - inMelt)*GREAT);
    values[1] = gMax(T - (1 - inMelt)*GREAT);
    values[2] = gMin(X + (1 - inMelt)*GREAT);
    values[3] = gMax(X - (1 - inMelt)*GREAT);

    // No field A: fibreOrientation off, the column stays 0
    scalar maxEigenA = 0;
    const volSymmTensorField* APtr =
        mesh_.findObject<volSymmTensorField>(AName_);
    if (APtr)
    {
        const volSymmTensorField& A = *APtr;
        forAll(A, celli)
        {
            if (inMelt[celli] > 0.5)
            {
                maxEigenA = max
                (
                    maxEigenA,
                    fibreOrientationModel::principalValues(A[celli]).z()
                );
            }
        }
    }
    values[4] = returnReduce(maxEigenA, maxOp<scalar>());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::fieldExtrema::fieldExtrema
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
        {"minT", "maxT", "minX", "maxX", "maxEigenvalueA"}
    ),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha.melt")),
    TName_(dict.getOrDefault<word>("T", "T")),
    XName_(dict.getOrDefault<word>("X", "X")),
    AName_(dict.getOrDefault<word>("A", "A"))
{
    // Stop at the start, not at the first execution, when one is missing
    lookupRequired<volScalarField>
    (
        alphaName_, "the melt volume fraction (entry alpha)"
    );
    lookupRequired<volScalarField>(TName_, "the temperature (entry T)");
    lookupRequired<volScalarField>
    (
        XName_, "the crystallinity of squeezeFlowFoam (entry X)"
    );
}


// ************************************************************************* //
