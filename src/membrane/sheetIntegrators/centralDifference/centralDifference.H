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
    Foam::sheetIntegrators::centralDifference

Description
    The explicit central-difference step of the sheet (membraneSheet::evolve)
    at its stable step (membraneSheet::stableDeltaT): integration explicit,
    the default.

SourceFiles
    centralDifference.C

\*---------------------------------------------------------------------------*/

#ifndef sheetIntegrators_centralDifference_H
#define sheetIntegrators_centralDifference_H

#include "sheetIntegrator.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sheetIntegrators
{

/*---------------------------------------------------------------------------*                      Class centralDifference Declaration
\*---------------------------------------------------------------------------*/

class centralDifference
:
    public sheetIntegrator
{
public:

    //- Runtime type information
    TypeName("explicit");


    // Constructors

        //- Construct from membraneProperties
        explicit centralDifference(const dictionary& dict);


    //- Destructor
    virtual ~centralDifference() = default;


    // Member Functions

        //- The stable step
        virtual scalar deltaT(const membraneSheet& sheet) const;

        //- One central-difference step (always succeeds)
        virtual bool advance
        (
            membraneSheet& sheet,
            const scalar t,
            const scalar dt
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sheetIntegrators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
