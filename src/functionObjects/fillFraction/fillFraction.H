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
    Foam::functionObjects::fillFraction

Group
    grpFormFlowFunctionObjects

Description
    The filling of the cavity by the melt (squeezeFlowFoam): columns
    fillFraction (melt volume over cavity volume), meltVolume [m3] and
    cavityVolume [m3], from the registered melt fraction field.

Usage
    \verbatim
    fillFraction
    {
        type    fillFraction;
        libs    ("libformFlowFunctionObjects.so");
        alpha   alpha.melt;     // melt volume fraction (default)
    }
    \endverbatim

SourceFiles
    fillFraction.C

\*---------------------------------------------------------------------------*/

#ifndef fillFraction_H
#define fillFraction_H

#include "formFlowMonitor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                    Class fillFraction Declaration
\*---------------------------------------------------------------------------*/

class fillFraction
:
    public formFlowMonitor
{
    // Private Data

        //- Name of the melt volume fraction field
        word alphaName_;


    // Private Member Functions

        //- The columns at the current time
        virtual void sample(scalarList& values, const scalar dt);

public:

    //- Runtime type information
    TypeName("fillFraction");


    // Constructors

        //- Construct from the name, the time and the dictionary
        fillFraction
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~fillFraction() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
