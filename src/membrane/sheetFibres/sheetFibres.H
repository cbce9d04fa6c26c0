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
    Foam::sheetFibres

Description
    The fibre orientation on the sheet (sub-dictionary fibreOrientation of
    membraneProperties): the orientation tensor A of every face evolves
    with the card's fibreOrientation model in the velocity gradient of the
    face, every deltaT (0: every step).  The velocity gradient comes from
    the face's deformation gradients F0 (last update) and F1 (now) by the
    Cayley (mid-point) form L = (F1 - F0) [(F1 + F0)/2]^-1/dt, exact for
    the increment F1 F0^-1 = (I + L dt/2)(I - L dt/2)^-1.

    \verbatim
        fibreOrientation
        {
            deltaT  1e-4;                    // [s], default 0
            A0      (0.5 0 0 0.5 0 0);       // without a field file A,
                                             // default isotropic
        }
    \endverbatim

    Its restart entries (A, FOld, fibrePending) have the owner
    sheetFibresState.

SourceFiles
    sheetFibres.C
    sheetFibresState.C

\*---------------------------------------------------------------------------*/

#ifndef sheetFibres_H
#define sheetFibres_H

#include "areaFields.H"
#include "fvMesh.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class membraneSheet;
class polymerMaterial;
class fibreOrientationModel;

/*---------------------------------------------------------------------------*\
                         Class sheetFibres Declaration
\*---------------------------------------------------------------------------*/

class sheetFibres
{
    // Private Data

        //- Fibre orientation model of the card
        const fibreOrientationModel* model_;

        //- Time between updates [s]
        scalar deltaT_;

        //- Orientation tensor of every face [-]
        autoPtr<areaSymmTensorField> APtr_;

        //- Deformation gradients of the faces at the last update [-]
        tensorField FOld_;

        //- Time since the last update [s]
        scalar pending_;


public:

    // Constructors

        //- Construct from the fibreOrientation dictionary, the card and the
        //  sheet, continuing from a restart state when given
        sheetFibres
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const faMesh& aMesh,
            const polymerMaterial& material,
            const membraneSheet& sheet,
            const dictionary* state
        );

        //- No copy construct
        sheetFibres(const sheetFibres&) = delete;

        //- No copy assignment
        void operator=(const sheetFibres&) = delete;


    // Selectors

        //- The fibres of membraneProperties (null without a
        //  fibreOrientation sub-dictionary)
        static autoPtr<sheetFibres> New
        (
            const dictionary& properties,
            const fvMesh& mesh,
            const faMesh& aMesh,
            const polymerMaterial& material,
            const membraneSheet& sheet,
            const dictionary* state
        );


    // Member Functions

        //- Advance by the step dt [s] (an update every deltaT)
        void advance(const membraneSheet& sheet, const scalar dt);

        //- Orientation tensor of every face [-]
        const areaSymmTensorField& A() const
        {
            return APtr_();
        }

        //- Boundary values of A from the faces (before a write)
        void correctBoundaryConditions()
        {
            APtr_().correctBoundaryConditions();
        }

        //- Write the state that a restart needs
        void writeState(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
