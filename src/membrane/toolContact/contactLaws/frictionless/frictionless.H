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
    Foam::contactLaws::frictionless

Description
    Frictionless contact: the normal velocity into the tool is removed,
    the tangential velocity relative to the tool kept; no entry.

SourceFiles
    frictionless.C

\*---------------------------------------------------------------------------*/

#ifndef contactLawsFrictionless_H
#define contactLawsFrictionless_H

#include "contactLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

/*---------------------------------------------------------------------------*\
                        Class frictionless Declaration
\*---------------------------------------------------------------------------*/

class frictionless
:
    public contactLaw
{
public:

    //- Runtime type information
    TypeName("frictionless");


    // Constructors

        //- Construct from the tool's dictionary
        explicit frictionless(const dictionary& dict);


    //- Destructor
    virtual ~frictionless() = default;


    // Member Functions

        //- The surface's velocity plus the tangential one
        virtual vector slide
        (
            const vector& vBase,
            const vector& vt,
            const scalar magVt,
            const scalar dvn
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
