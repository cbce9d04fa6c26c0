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
    Foam::membraneSheetState

Description
    The owner (see sheetState) of the entries of the restart state that
    membraneSheet::writeState writes: the sheet's counters and energies,
    its nodes (reference and current positions, velocities, forces), its
    faces (reference thickness, temperature, crystallinity) and its
    triangles (C, S, viscosity).  The contact state is toolContact's, the
    frozen molten state membraneLaw's, the pressure sheetLoads'.

    A refinement event maps the nodes by the refinement weights, lets the
    children inherit their parent's face entries and drops the
    forces, nodal areas and triangle entries: the solver recomputes them
    from the positions ("refined" state).

    The node and face entries that refineSheet needs before the event
    (positions, reference thickness) are read through this owner, so that
    no caller names them.

SourceFiles
    membraneSheetState.C

\*---------------------------------------------------------------------------*/

#ifndef membraneSheetState_H
#define membraneSheetState_H

#include "sheetState.H"
#include "pointField.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class membraneSheetState Declaration
\*---------------------------------------------------------------------------*/

class membraneSheetState
:
    public sheetState
{
public:

    //- Runtime type information
    TypeName("membraneSheet");


    // Constructors

        //- Construct from the case's membraneProperties
        explicit membraneSheetState(const dictionary& properties);


    //- Destructor
    virtual ~membraneSheetState() = default;


    // Member Functions

        //- The entries membraneSheet writes
        virtual wordList keys() const;

        //- The entries a refined or an older state lacks
        virtual wordList optionalKeys() const;

        //- Map onto the refined sheet
        virtual void map(dictionary& state, const sheetStateMap& m) const;


    // Access to a state (refineSheet)

        //- Reference positions of the nodes [m]
        static pointField referencePoints(const dictionary& state);

        //- Current positions of the nodes [m]
        static pointField points(const dictionary& state);

        //- Reference thickness of the faces [m]
        static scalarField referenceThickness(const dictionary& state);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
