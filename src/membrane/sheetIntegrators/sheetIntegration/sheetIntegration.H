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
    Foam::sheetIntegration

Description
    The integration schedule of the membrane sheet (entry integration of
    constant/membraneProperties): one scheme, or a table of (start time
    scheme) to switch at given times, e.g. a quasi-static drape, then an
    implicit press:

    \verbatim
        integration     implicit;       // explicit (default) | implicit
                                        // | quasiStatic
        integration     ((0 quasiStatic) (6 implicit));
    \endverbatim

    The scheme at time t is that of the last row starting at or before t
    (the first row's before its start).  The schemes keep no state of
    their own between steps (the implicit one takes the acceleration from
    the equation of motion at the start of each step), so that a switch
    continues from the sheet's state alone, except the adaptive step of
    the implicit schemes: the restart state holds it (entry
    integrationDeltaT, one step per row of the schedule, 0 for explicit;
    owner sheetIntegrationState), so that a restarted run continues with
    the step of the uninterrupted one.  A state without it (written
    before) or with another number of rows restarts at the first deltaT.

SourceFiles
    sheetIntegration.C
    sheetIntegrationState.C

\*---------------------------------------------------------------------------*/

#ifndef sheetIntegration_H
#define sheetIntegration_H

#include "sheetIntegrator.H"
#include "PtrList.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*                      Class sheetIntegration Declaration
\*---------------------------------------------------------------------------*/

class sheetIntegration
{
    // Private Data

        //- Start time of each scheme [s]
        scalarList times_;

        //- The schemes
        PtrList<sheetIntegrator> schemes_;

        //- The scheme of the last step (-1: none yet)
        mutable label current_;


public:

    // Constructors

        //- Construct from membraneProperties
        explicit sheetIntegration(const dictionary& dict);


    // Member Functions

        //- The scheme at time t (the switch is logged)
        sheetIntegrator& at(const scalar t);

        //- Number of schemes
        label size() const
        {
            return schemes_.size();
        }


    // Restart

        //- Write the carried steps of the schemes (integrationDeltaT)
        void writeState(Ostream& os) const;

        //- Continue with the steps of a restart state
        void readState(const dictionary& state);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
