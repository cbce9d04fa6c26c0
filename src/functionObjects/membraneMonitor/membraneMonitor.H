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

Class
    Foam::functionObjects::membraneMonitor

Group
    grpFormFlowFunctionObjects

Description
    The monitor of membraneFormingFoam, membrane.dat: columns deltaT, minH,
    maxH, contactFraction, kineticEnergy, externalWork, internalEnergy,
    enclosedVolume (0 for an unclamped sheet), pressure, dissipatedEnergy,
    contactWork, maxDisplacement, schemeDissipation (the implicit scheme's
    own, membraneSheet::schemeDissipation), all from the registered
    membraneSheet.
    The energies and works are integrated by the sheet in its step (they
    need the nodal forces of the half steps) and restarted with its state;
    the functionObject only reads them.  A line for the start time (deltaT
    0) is written on construction.

Usage
    \verbatim
    membrane
    {
        type    membraneMonitor;
        libs    ("libformFlowFunctionObjects.so");
        writeControl  timeStep;
        writeInterval 10;           // steps between lines
    }
    \endverbatim

SourceFiles
    membraneMonitor.C

\*---------------------------------------------------------------------------*/

#ifndef membraneMonitor_H
#define membraneMonitor_H

#include "formFlowMonitor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                   Class membraneMonitor Declaration
\*---------------------------------------------------------------------------*/

class membraneMonitor
:
    public formFlowMonitor
{
    // Private Member Functions

        //- The columns at the current time
        virtual void sample(scalarList& values, const scalar dt);

public:

    //- Runtime type information
    TypeName("membraneMonitor");


    // Constructors

        //- Construct from the name, the time and the dictionary
        membraneMonitor
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~membraneMonitor() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
