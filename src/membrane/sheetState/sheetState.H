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
    Foam::sheetState

Description
    One owner's part of the restart state of membraneFormingFoam
    (<time>/uniform/membraneState, a flat dictionary).

    Every class whose state a restart needs (the sheet, its contact, its
    law, the heat layers, the fibres, the solver's monitors) writes its
    entries with its own writeState(Ostream&) and reads them back with
    readState(const dictionary&), each entry through sheetState::get (a
    missing entry is a FatalIOError naming the file and the entry).  Next
    to it the class registers a sheetState in the run-time table
    "dictionary" of this class: that object knows, without the live class,

    - keys(): the entries the owner writes for the case's
      membraneProperties (none when its model is off, e.g. no heat);
    - optionalKeys(): entries that may be absent (older state files);
    - map(state, map): the owner's entries mapped onto a refined sheet
      (refineSheet).

    refineSheet and the restart check go through every registered owner
    (sheetState::owners): an entry no owner claims and a claimed entry
    that is missing are errors; no caller names another class's keys.

SourceFiles
    sheetState.C

\*---------------------------------------------------------------------------*/

#ifndef sheetState_H
#define sheetState_H

#include "dictionary.H"
#include "typeInfo.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "PtrList.H"
#include "sheetStateMap.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class sheetState Declaration
\*---------------------------------------------------------------------------*/

class sheetState
{
protected:

    // Protected Data

        //- The case's membraneProperties (which models are on)
        const dictionary& properties_;


public:

    //- Runtime type information
    TypeName("sheetState");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sheetState,
            dictionary,
            (const dictionary& properties),
            (properties)
        );


    // Constructors

        //- Construct from the case's membraneProperties
        explicit sheetState(const dictionary& properties)
        :
            properties_(properties)
        {}


    // Selectors

        //- Every registered owner, in the order of their names
        static PtrList<sheetState> owners(const dictionary& properties);


    //- Destructor
    virtual ~sheetState() = default;


    // Member Functions

        //- The entries this owner writes for the case (all required)
        virtual wordList keys() const = 0;

        //- Entries of this owner that may be absent (older files)
        virtual wordList optionalKeys() const
        {
            return wordList();
        }

        //- Map the owner's entries of state onto a refined sheet
        virtual void map(dictionary& state, const sheetStateMap& m) const = 0;


    // Helpers for the owners

        //- A required entry of a state: a missing or unreadable one is a
        //  FatalIOError naming the file and the entry
        template<class Type>
        static Type get(const dictionary& state, const word& key);

        //- Map a node entry by the refinement weights (the entry must be
        //  there)
        template<class Type>
        static void mapNodeEntry
        (
            dictionary& state,
            const word& key,
            const sheetStateMap& m
        );

        //- Map a face entry: children inherit (the entry must be there)
        template<class Type>
        static void mapFaceEntry
        (
            dictionary& state,
            const word& key,
            const sheetStateMap& m
        );


    // Checks of a whole state

        //- Every entry of state claimed by exactly one owner, every
        //  required entry there: else a FatalIOError naming the file
        //  and the entry
        static void check
        (
            const dictionary& state,
            const PtrList<sheetState>& owners
        );

        //- Check, then map every owner's entries onto the refined sheet
        static void mapAll
        (
            dictionary& state,
            const PtrList<sheetState>& owners,
            const sheetStateMap& m
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "sheetStateTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
