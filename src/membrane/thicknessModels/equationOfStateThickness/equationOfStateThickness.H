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
    Foam::thicknessModels::equationOfStateThickness

Description
    J = rho0/rho(pRef, T): the card's equation of state at the face
    temperature, rho0 the density at the entry temperature.

SourceFiles
    equationOfStateThickness.C

\*---------------------------------------------------------------------------*/

#ifndef thicknessModels_equationOfStateThickness_H
#define thicknessModels_equationOfStateThickness_H

#include "thicknessModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class equationOfState;

namespace thicknessModels
{

/*---------------------------------------------------------------------------*\
                       Class equationOfStateThickness Declaration
\*---------------------------------------------------------------------------*/

class equationOfStateThickness
:
    public thicknessModel
{
    // Private Data

        //- The card's equation of state
        const Foam::equationOfState& eos_;

        //- Density of the reference state [kg/m^3]
        const scalar rho0_;

        //- Pressure of the equation of state [Pa]
        const scalar pRef_;


public:

    //- Runtime type information
    TypeName("equationOfState");


    // Constructors

        //- Construct from membraneProperties and the material card
        equationOfStateThickness
        (
            const dictionary& dict,
            const polymerMaterial& material,
            const scalar rho0,
            const scalar pRef,
            const label nFaces
        );


    //- Destructor
    virtual ~equationOfStateThickness() = default;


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
