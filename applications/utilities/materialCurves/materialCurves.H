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

Namespace
    Foam::materialCurves

Description
    One writer per material family.  Each gets the model built from its
    sub-dictionary of constant/materialProperties, its own sub-dictionary of
    system/materialCurvesDict (empty when absent: every entry has a default)
    and the output directory, and writes CSV tables there.

SourceFiles
    equationOfStateCurves.C
    viscosityCurves.C
    crystallisationCurves.C
    thermalCurves.C
    fibreOrientationCurves.C
    solidStateCurves.C
    hyperelasticCurves.C

\*---------------------------------------------------------------------------*/

#ifndef materialCurves_H
#define materialCurves_H

#include "dictionary.H"
#include "fileName.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class equationOfState;
class viscosityLaw;
class crystallisationModel;
class thermalProperties;
class fibreOrientationModel;
class solidStateModel;
class hyperelasticLaw;

namespace materialCurves
{

//- Point i of the uniform grid lo..hi of n points (hi exactly at the end)
inline scalar gridValue
(
    const scalar lo,
    const scalar hi,
    const label n,
    const label i
)
{
    return (i == n - 1) ? hi : lo + (hi - lo)*i/(n - 1);
}

//- Stop with a FatalIOError naming the card's family, T and p where the
//  density or compressibility is negative or not finite over the grid of
//  the curves (dict); before any file is written
void checkEquationOfState
(
    const equationOfState& model,
    const dictionary& cardDict,
    const dictionary& dict
);

//- The same for the viscosity (eta and eta0 positive and finite)
void checkViscosity
(
    const viscosityLaw& model,
    const dictionary& cardDict,
    const dictionary& dict
);

//- The initial orientation tensor A0 of the fibre curves (dict)
void checkFibreOrientation(const dictionary& dict);

void writeEquationOfState
(
    const equationOfState& model,
    const dictionary& dict,
    const fileName& outputDir
);

void writeViscosity
(
    const viscosityLaw& model,
    const dictionary& dict,
    const fileName& outputDir
);

void writeCrystallisation
(
    const crystallisationModel& model,
    const dictionary& dict,
    const fileName& outputDir
);

void writeThermal
(
    const thermalProperties& thermal,
    const dictionary& dict,
    const fileName& outputDir
);

void writeFibreOrientation
(
    const fibreOrientationModel& model,
    const dictionary& dict,
    const fileName& outputDir
);

void writeSolidState
(
    const solidStateModel& model,
    const dictionary& dict,
    const fileName& outputDir
);

void writeHyperelastic
(
    const hyperelasticLaw& model,
    const dictionary& dict,
    const fileName& outputDir
);

} // End namespace materialCurves
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
