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
    Foam::functionObjects::meltMass

Group
    grpFormFlowFunctionObjects

Description
    The melt mass in squeezeFlowFoam: columns meltMass [kg] and meltMassOut
    [kg], the cumulative melt mass that has left through the vents of the
    press, from the bounded MULES melt flux alphaPhi.melt (meltMass +
    meltMassOut is conserved).  meltMassOut is integrated at every
    execution over the time since the last one (every step by default) and
    kept in the state of the functionObject for a restart; a case written
    by an older squeezeFlowFoam continues from its uniform/squeezeFlowState.

Usage
    \verbatim
    meltMass
    {
        type    meltMass;
        libs    ("libformFlowFunctionObjects.so");
        alpha   alpha.melt;         // default
        rho     rho.melt;           // default
        alphaPhi alphaPhi.melt;     // default
        press   pressProperties;    // the press (vent patches), default
    }
    \endverbatim

SourceFiles
    meltMass.C

\*---------------------------------------------------------------------------*/

#ifndef meltMass_H
#define meltMass_H

#include "formFlowMonitor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class press;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                      Class meltMass Declaration
\*---------------------------------------------------------------------------*/

class meltMass
:
    public formFlowMonitor
{
    // Private Data

        //- Names of the melt fraction, melt density, melt flux and press
        word alphaName_;
        word rhoName_;
        word alphaPhiName_;
        word pressName_;

        //- Melt mass out through the vents [kg]
        scalar meltMassOut_;


    // Private Member Functions

        //- The columns at the current time; advances the sums and
        //  keeps them in the state for a restart
        virtual void sample(scalarList& values, const scalar dt);


public:

    //- Runtime type information
    TypeName("meltMass");


    // Constructors

        //- Construct from the name, the time and the dictionary
        meltMass
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~meltMass() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
