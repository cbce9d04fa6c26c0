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
    Foam::thicknessModels::incompressible

Description
    h = h0/(l1 l2): the volume of the sheet is constant, J = 1.

SourceFiles
    incompressible.C

\*---------------------------------------------------------------------------*/

#ifndef thicknessModels_incompressible_H
#define thicknessModels_incompressible_H

#include "thicknessModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class equationOfState;

namespace thicknessModels
{

/*---------------------------------------------------------------------------*\
                       Class incompressible Declaration
\*---------------------------------------------------------------------------*/

class incompressible
:
    public thicknessModel
{
public:

    //- Runtime type information
    TypeName("incompressible");


    // Constructors

        //- Construct from membraneProperties and the material card
        incompressible
        (
            const dictionary& dict,
            const polymerMaterial& material,
            const scalar rho0,
            const scalar pRef,
            const label nFaces
        );


    //- Destructor
    virtual ~incompressible() = default;


    // Member Functions

        //- Update J to the face temperatures T [K]
        virtual void correct(const scalarField& T);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace thicknessModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
