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
    Foam::implicitContacts::kinematic

Description
    The default contact of the implicit schemes: the tools act after the
    converged step as in the explicit scheme (projection of the nodes on
    the offset surface, the contact law on the velocity, stuck nodes
    prescribed in the next step; membraneSheet::finishImplicitStep).
    Nothing in the Newton iteration.

    \verbatim
        contact     kinematic;
    \endverbatim

SourceFiles
    kinematic.C

\*---------------------------------------------------------------------------*/

#ifndef implicitContacts_kinematic_H
#define implicitContacts_kinematic_H

#include "implicitContact.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace implicitContacts
{

/*---------------------------------------------------------------------------*\
                          Class kinematic Declaration
\*---------------------------------------------------------------------------*/

class kinematic
:
    public implicitContact
{
public:

    //- Runtime type information
    TypeName("kinematic");


    // Constructors

        //- Construct from the scheme's coefficients
        explicit kinematic(const dictionary& dict);


    //- Destructor
    virtual ~kinematic() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace implicitContacts
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
