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
    Foam::contactOffset

Description
    The distance kept by the tools from every node's mid-surface (entry
    contactOffset of membraneProperties, default none).

    With an offset, a node within a thousandth of its offset of the offset
    surface touches the tool (the offset changes every step), the tool the
    node is deepest in is applied first, and a node within the offset of
    two tools facing each other closer than twice the offset is squeezed
    between them (see toolContact).

    A new offset is a folder with a class deriving from this one,
    registered with addToRunTimeSelectionTable(contactOffset, <offset>,
    dictionary), and its line in Make/files.

SourceFiles
    contactOffset.C
    contactOffsetNew.C

\*---------------------------------------------------------------------------*/

#ifndef contactOffset_H
#define contactOffset_H

#include "dictionary.H"
#include "scalarField.H"
#include "tmp.H"
#include "typeInfo.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class membraneSheet;

/*---------------------------------------------------------------------------*\
                        Class contactOffset Declaration
\*---------------------------------------------------------------------------*/

class contactOffset
{
public:

    //- Runtime type information
    TypeName("contactOffset");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            contactOffset,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from membraneProperties
        explicit contactOffset(const dictionary&)
        {}

        //- No copy construct
        contactOffset(const contactOffset&) = delete;

        //- No copy assignment
        void operator=(const contactOffset&) = delete;


    // Selectors

        //- The offset named by entry contactOffset of membraneProperties
        //  (default none, printed)
        static autoPtr<contactOffset> New(const dictionary& dict);


    //- Destructor
    virtual ~contactOffset() = default;


    // Member Functions

        //- Does the offset keep the mid-surface off the tools?  (Else
        //  the first tool touched is applied, and no node is squeezed)
        virtual bool active() const = 0;

        //- Distance kept between every node's mid-surface and the tools
        //  [m]
        virtual tmp<scalarField> offset(const membraneSheet& sheet) const
            = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
