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
    Foam::sheetHeatFields

Description
    The heat of the sheet as the solver holds it (sub-dictionary heat of
    membraneProperties): the layer model sheetHeat and the area fields it
    sets, the mean temperature T (read, checked against plausibleT), the
    surface temperatures Tplus, Tminus and the mean relative crystallinity
    X.  Each step hands the sheet its face temperatures and, with
    crystallisation, its crystallinity.  Empty without heat.

SourceFiles
    sheetHeatFields.C

\*---------------------------------------------------------------------------*/

#ifndef sheetHeatFields_H
#define sheetHeatFields_H

#include "sheetHeat.H"
#include "fvMesh.H"
#include "Vector2D.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polymerMaterial;

/*---------------------------------------------------------------------------*\
                       Class sheetHeatFields Declaration
\*---------------------------------------------------------------------------*/

class sheetHeatFields
{
    // Private Data

        //- Mean, surface temperatures [K], mean crystallinity [-]
        autoPtr<areaScalarField> TPtr_;
        autoPtr<areaScalarField> TplusPtr_;
        autoPtr<areaScalarField> TminusPtr_;
        autoPtr<areaScalarField> XPtr_;

        //- The layer model
        autoPtr<sheetHeat> heatPtr_;

        //- Does the crystallinity of the sheet evolve?
        bool crystallises_;


public:

    // Constructors

        //- Construct from membraneProperties, the card, the density
        //  [kg/m^3] and the plausible temperatures [K]; continue from a
        //  restart state when given and set the sheet's face temperatures
        sheetHeatFields
        (
            const dictionary& properties,
            const fvMesh& mesh,
            faMesh& aMesh,
            const polymerMaterial& material,
            const scalar rho,
            const Vector2D<scalar>& plausibleT,
            membraneSheet& sheet,
            const dictionary* state
        );

        //- No copy construct
        sheetHeatFields(const sheetHeatFields&) = delete;

        //- No copy assignment
        void operator=(const sheetHeatFields&) = delete;


    // Member Functions

        //- Is there heat?
        bool valid() const
        {
            return heatPtr_.valid();
        }

        //- Does the crystallinity of the sheet evolve?
        bool crystallises() const
        {
            return crystallises_;
        }

        //- The layer model
        const sheetHeat& heat() const
        {
            return heatPtr_();
        }

        //- Advance by dt [s] and hand the sheet its face temperatures
        //  (and crystallinity)
        void advance(const scalar dt, membraneSheet& sheet, faMesh& aMesh);

        //- A face of a temperature not finite or not positive (empty if
        //  none)
        string checkState() const;

        //- Set the fields from the layers (before a write)
        void updateFields();

        //- Write the state that a restart needs
        void writeState(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
