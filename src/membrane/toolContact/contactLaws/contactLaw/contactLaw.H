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
    Foam::contactLaw

Description
    The contact law of the sheet on a rigid tool (entry contactLaw of the
    tool's sub-dictionary): the velocity of a node in contact after the
    contact impulse.

    The velocity relative to the tool's surface is split into its normal
    part vn (along the tool's outward normal, negative into the tool) and
    its tangential part vt.  A node moving into the tool loses vn; the
    law gives its tangential velocity, the friction impulse bounded by
    the normal one |vn| (slide).  A law that sticks (stick()) holds the
    node on the tool once touched: it then moves with the tool.

    A new law is a folder with a class deriving from this one, registered
    with addToRunTimeSelectionTable(contactLaw, <law>, dictionary), and
    its line in Make/files.

SourceFiles
    contactLaw.C
    contactLawNew.C

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_H
#define contactLaw_H

#include "dictionary.H"
#include "vector.H"
#include "typeInfo.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class contactLaw Declaration
\*---------------------------------------------------------------------------*/

class contactLaw
{
public:

    //- Runtime type information
    TypeName("contactLaw");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            contactLaw,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the tool's dictionary
        explicit contactLaw(const dictionary&)
        {}

        //- No copy construct
        contactLaw(const contactLaw&) = delete;

        //- No copy assignment
        void operator=(const contactLaw&) = delete;


    // Selectors

        //- The law named by entry contactLaw of the tool's dictionary
        static autoPtr<contactLaw> New(const dictionary& dict);


    //- Destructor
    virtual ~contactLaw() = default;


    // Member Functions

        //- Does a node that touches the tool stay on it?
        virtual bool stick() const
        {
            return false;
        }

        //- Friction coefficient of the regularised Coulomb force of the
        //  penalty contact (implicit integration) [-]: 0 frictionless;
        //  negative: the law has no such form (perfect stick)
        virtual scalar frictionCoeff() const
        {
            return 0;
        }

        //- Velocity after the impulse: vBase the velocity of the surface
        //  [m/s], vt the tangential velocity relative to it and magVt its
        //  magnitude [m/s], dvn the magnitude of the normal velocity
        //  removed [m/s] (the normal impulse per mass)
        virtual vector slide
        (
            const vector& vBase,
            const vector& vt,
            const scalar magVt,
            const scalar dvn
        ) const = 0;

        //- Velocity of a node of velocity v on a tool moving with vTool
        //  whose outward normal is n [m/s]: a node moving into the tool
        //  loses its normal velocity and slides by the law; one moving
        //  away keeps its velocity unless the law sticks
        vector contact
        (
            const vector& v,
            const vector& vTool,
            const vector& n
        ) const;

        //- Velocity of a node squeezed between two tools of mean
        //  velocity vMean, nm the mean normal [m/s]: the normal velocity
        //  of the tools, the tangential one by the law
        vector squeeze
        (
            const vector& v,
            const vector& vMean,
            const vector& nm
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
