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

#include "membraneMonitor.H"
#include "membraneSheet.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(membraneMonitor, 0);
    addToRunTimeSelectionTable(functionObject, membraneMonitor, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::membraneMonitor::sample
(
    scalarList& values,
    const scalar dt
)
{
    const membraneSheet& sheet = lookupRequired<membraneSheet>
    (
        membraneSheet::typeName,
        "the sheet of membraneFormingFoam"
    );

    const scalarField h(sheet.faceThickness());

    // The step that ends now (0 at the start)
    values[0] = dt > 0 ? time_.deltaTValue() : 0;
    values[1] = min(h);
    values[2] = max(h);
    values[3] = sheet.contactFraction();
    values[4] = sheet.kineticEnergy();
    values[5] = sheet.externalWork();
    values[6] = sheet.internalEnergy();
    values[7] = sheet.hasClamp() ? sheet.enclosedVolume() : 0;
    values[8] = sheet.pressure();
    values[9] = sheet.dissipatedEnergy();
    values[10] = sheet.contactWork();
    values[11] = sheet.maxDisplacement();
    values[12] = sheet.schemeDissipation();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::membraneMonitor::membraneMonitor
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
        {
            "deltaT", "minH", "maxH", "contactFraction", "kineticEnergy",
            "externalWork", "internalEnergy", "enclosedVolume", "pressure",
            "dissipatedEnergy", "contactWork", "maxDisplacement",
            "schemeDissipation"
        },
        "time [s], deltaT [s], min h [m], max h [m], contact fraction [-],"
        " kinetic energy [J], external work [J], internal energy [J],"
        " enclosed volume [m3] (0 unclamped), pressure [Pa],"
        " dissipated energy [J], contact work [J], max displacement [m],"
        " scheme dissipation [J] (implicit)"
    )
{
    // The state the run starts from, as the first line
    update();
    writeLine();
}


// ************************************************************************* //
