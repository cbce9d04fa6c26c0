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
    Foam::sheetBendings::none

Description
    No bending stiffness: the pure membrane (the default).

SourceFiles
    none.C

\*---------------------------------------------------------------------------*/

#ifndef sheetBendings_none_H
#define sheetBendings_none_H

#include "sheetBending.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sheetBendings
{

/*---------------------------------------------------------------------------*\
                            Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public sheetBending
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from membraneProperties and the sheet
        none(const dictionary& dict, const membraneSheet& sheet);


    //- Destructor
    virtual ~none() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        virtual void addForces
        (
            const pointField&,
            const vectorField&,
            vectorField&,
            scalar&,
            scalar&
        ) const
        {}

        virtual scalar deltaT(const label, const scalar, const scalar) const
        {
            return GREAT;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sheetBendings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
