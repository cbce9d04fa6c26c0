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
    Foam::functionObjects::energyBalance

Group
    grpFormFlowFunctionObjects

Description
    The energy balance of squeezeFlowFoam with thermal on: columns
    enthalpy [J] (sum of (alpha rho1 Cp1 + (1 - alpha) rho2 Cp2) T V),
    heatFromTools [J] (conduction through the lower and upper tools, into
    the charge positive), sourceHeat [J] (the latent and viscous heat, the
    registered field heatSource [W/m3] of the energy equation) and
    ventEnthalpyOutflow [J] (rho Cp phi T out through the vents).  The three
    sums are integrated at every execution over the time since the last one
    (every step by default) and kept in the state of the functionObject for
    a restart; a case written by an older squeezeFlowFoam continues from its
    uniform/squeezeFlowState.

Usage
    \verbatim
    energy
    {
        type    energyBalance;
        libs    ("libformFlowFunctionObjects.so");
        press   pressProperties;    // the press (tools, vents), default
    }
    \endverbatim

    Fields looked up: alpha.melt, rho.melt, Cp.melt, rho.air, Cp.air, T,
    kappa, phi, heatSource (all registered by squeezeFlowFoam when thermal
    is on).

SourceFiles
    energyBalance.C

\*---------------------------------------------------------------------------*/

#ifndef energyBalance_H
#define energyBalance_H

#include "formFlowMonitor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class press;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                    Class energyBalance Declaration
\*---------------------------------------------------------------------------*/

class energyBalance
:
    public formFlowMonitor
{
    // Private Data

        //- Name of the press
        word pressName_;

        //- Heat from the tools, source heat, enthalpy out through the
        //  vents [J]
        scalar heatFromTools_;
        scalar sourceHeat_;
        scalar ventEnthalpyOutflow_;


    // Private Member Functions

        //- The columns at the current time; advances the sums and
        //  keeps them in the state for a restart
        virtual void sample(scalarList& values, const scalar dt);


public:

    //- Runtime type information
    TypeName("energyBalance");


    // Constructors

        //- Construct from the name, the time and the dictionary
        energyBalance
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~energyBalance() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
