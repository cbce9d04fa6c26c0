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
    Foam::functionObjects::fieldExtrema

Group
    grpFormFlowFunctionObjects

Description
    Extrema over the melt (cells with alpha.melt > 0.5) in squeezeFlowFoam:
    minT, maxT [K], minX, maxX (crystallinity [-]) and maxEigenvalueA (the
    largest eigenvalue of the fibre orientation tensor A; 0 when the case
    has no field A, i.e. fibreOrientation off).

Usage
    \verbatim
    fieldExtrema
    {
        type    fieldExtrema;
        libs    ("libformFlowFunctionObjects.so");
        alpha   alpha.melt;     // default
        T       T;              // default
        X       X;              // default
        A       A;              // default; optional field
    }
    \endverbatim

SourceFiles
    fieldExtrema.C

\*---------------------------------------------------------------------------*/

#ifndef fieldExtrema_H
#define fieldExtrema_H

#include "formFlowMonitor.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                    Class fieldExtrema Declaration
\*---------------------------------------------------------------------------*/

class fieldExtrema
:
    public formFlowMonitor
{
    // Private Data

        //- Names of the melt fraction, temperature, crystallinity and
        //  fibre orientation fields
        word alphaName_;
        word TName_;
        word XName_;
        word AName_;


    // Private Member Functions

        //- The columns at the current time
        virtual void sample(scalarList& values, const scalar dt);

public:

    //- Runtime type information
    TypeName("fieldExtrema");


    // Constructors

        //- Construct from the name, the time and the dictionary
        fieldExtrema
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~fieldExtrema() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
