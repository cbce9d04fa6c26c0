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
    Foam::contactLaws::perfectStick

Description
    Perfect stick: a node that touches the tool stays on it and moves with
    it (Dong et al. eqs. 17-18); no entry.

SourceFiles
    perfectStick.C

\*---------------------------------------------------------------------------*/

#ifndef contactLawsPerfectStick_H
#define contactLawsPerfectStick_H

#include "contactLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

/*---------------------------------------------------------------------------*\
                        Class perfectStick Declaration
\*---------------------------------------------------------------------------*/

class perfectStick
:
    public contactLaw
{
public:

    //- Runtime type information
    TypeName("perfectStick");


    // Constructors

        //- Construct from the tool's dictionary
        explicit perfectStick(const dictionary& dict);


    //- Destructor
    virtual ~perfectStick() = default;


    // Member Functions

        //- True: the node moves with the tool
        virtual scalar frictionCoeff() const
        {
            return -1;
        }

        virtual bool stick() const
        {
            return true;
        }

        //- The surface's velocity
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
