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
    Foam::membraneInputCheck

Description
    Start-up validation of the input of membraneFormingFoam (issue 17), in
    one place: the time controls of system/controlDict, the numeric
    entries and the Function1 tables of constant/membraneProperties, the
    plausible temperatures (kelvin), the initial fields (h, T, A) and the
    restart state.  Every failure is a FatalIOError naming the file and
    the entry or field, and the first bad face.

SourceFiles
    membraneInputCheck.C

\*---------------------------------------------------------------------------*/

#ifndef membraneInputCheck_H
#define membraneInputCheck_H

#include "areaFields.H"
#include "Time.H"
#include "Vector2D.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneInputCheck
{

//- Default plausible temperatures of a polymer sheet or tool [K]: below
//  200 K is a value in degrees Celsius, above 1000 K no polymer process
extern const scalar TminDefault;
extern const scalar TmaxDefault;

//- Tolerance of the orientation tensor checks: |tr(A) - 1| and the most
//  negative eigenvalue (1e-6)
extern const scalar orientationTolerance;

//- deltaT, writeInterval, maxDeltaT (if given) of
//  caseDir/system/controlDict positive and finite, endTime > startTime;
//  before the Time is constructed
void checkTimeControls(const fileName& caseDir);

//- The keywords of membraneProperties: an unknown entry (a typo: dampnig)
//  is an error naming the nearest one.  The sub-dictionaries are their
//  readers': heat (sheetHeat), tools (membraneSheet, each tool
//  rigidTool), massScaling (membraneSheet), refinement (sheetRefinement),
//  fibreOrientation (sheetFibres)
void checkKeywords(const dictionary& membraneProperties);

//- The plausible temperature range: entry plausibleT (Tmin Tmax) of
//  membraneProperties, else (TminDefault TmaxDefault)
Vector2D<scalar> plausibleT(const dictionary& membraneProperties);

//- A temperature entry key of dict within the range
void checkTemperatureEntry
(
    const dictionary& dict,
    const word& key,
    const scalar T,
    const Vector2D<scalar>& range
);

//- The numeric entries of membraneProperties (and its tools, heat,
//  fibreOrientation, massScaling sub-dictionaries) in range, the
//  temperatures plausible, the Function1 tables finite over the run
void checkMembraneProperties
(
    const dictionary& membraneProperties,
    const Time& runTime
);

//- Every face of fld finite and in [minValue, maxValue] (strictly above
//  minValue when positive); what: the physical meaning for the message
void checkAreaField
(
    const areaScalarField& fld,
    const scalar minValue,
    const scalar maxValue,
    const bool positive,
    const string& hint
);

//- Orientation tensors: finite, unit trace, positive semi-definite;
//  source names the file or entry for the message
void checkOrientation
(
    const symmTensorField& A,
    const dictionary& dict,
    const string& source
);

//- The restart state: every number finite, theta >= 0, X in [0, 1],
//  thickness and positions sound
void checkRestartState(const dictionary& state, const fileName& file);

} // End namespace membraneInputCheck
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
