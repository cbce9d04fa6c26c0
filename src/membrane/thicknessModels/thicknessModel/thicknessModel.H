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
    Foam::thicknessModel

Description
    Thickness of the membrane sheet (entry thickness of
    constant/membraneProperties; the default is the law's: incompressible
    for the hyperelastic sheet, equationOfState for the molten ones):
    h = J h0/sqrt(det C), with the volume ratio J [-] of every face that
    the model owns (1 for the incompressible thickness).  The mass per
    reference area rho0 h0 is constant.

SourceFiles
    thicknessModel.C
    thicknessModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef thicknessModel_H
#define thicknessModel_H

#include "dictionary.H"
#include "scalarField.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polymerMaterial;

/*---------------------------------------------------------------------------*\
                       Class thicknessModel Declaration
\*---------------------------------------------------------------------------*/

class thicknessModel
{
protected:

    // Protected Data

        //- Volume ratio J = V/V0 of every face [-]
        scalarField J_;


public:

    //- Runtime type information
    TypeName("thicknessModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            thicknessModel,
            dictionary,
            (
                const dictionary& dict,
                const polymerMaterial& material,
                const scalar rho0,
                const scalar pRef,
                const label nFaces
            ),
            (dict, material, rho0, pRef, nFaces)
        );


    // Constructors

        //- Construct for nFaces faces, J = 1
        explicit thicknessModel(const label nFaces);

        //- No copy construct
        thicknessModel(const thicknessModel&) = delete;

        //- No copy assignment
        void operator=(const thicknessModel&) = delete;


    // Selectors

        //- The model of entry thickness of dict (defaultType when
        //  absent), with the reference density rho0 [kg/m^3] and the
        //  pressure pRef [Pa]
        static autoPtr<thicknessModel> New
        (
            const dictionary& dict,
            const polymerMaterial& material,
            const scalar rho0,
            const scalar pRef,
            const label nFaces,
            const word& defaultType
        );


    //- Destructor
    virtual ~thicknessModel() = default;


    // Member Functions

        //- Volume ratio J of every face [-]
        const scalarField& J() const
        {
            return J_;
        }

        //- Update J to the face temperatures T [K]
        virtual void correct(const scalarField& T) = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
