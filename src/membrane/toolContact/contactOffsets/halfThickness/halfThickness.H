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
    Foam::contactOffsets::halfThickness

Description
    Half the current thickness of every node (the area-weighted average of
    the adjacent faces): the tools touch the sheet's surfaces, on the side
    a node approaches from.

SourceFiles
    halfThickness.C

\*---------------------------------------------------------------------------*/

#ifndef contactOffsetsHalfThickness_H
#define contactOffsetsHalfThickness_H

#include "contactOffset.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactOffsets
{

/*---------------------------------------------------------------------------*\
                      Class halfThickness Declaration
\*---------------------------------------------------------------------------*/

class halfThickness
:
    public contactOffset
{
public:

    //- Runtime type information
    TypeName("halfThickness");


    // Constructors

        //- Construct from membraneProperties
        explicit halfThickness(const dictionary& dict);


    //- Destructor
    virtual ~halfThickness() = default;


    // Member Functions

        //- True
        virtual bool active() const
        {
            return true;
        }

        //- Half the node thickness [m]
        virtual tmp<scalarField> offset(const membraneSheet& sheet) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactOffsets
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
