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
    Foam::sheetIntegrator

Description
    Time integration of the membrane sheet (entry integration of
    constant/membraneProperties, see sheetIntegration): run-time
    selectable.

    \verbatim
        explicit      central difference at the stable step (default)
        implicit      Newmark average acceleration, Newton-Raphson
        quasiStatic   the same without inertia and damping
    \endverbatim

    An integrator proposes the next step (deltaT) and advances the sheet
    (advance).  An implicit step that fails leaves the sheet at its old
    state and returns false; cutDeltaT gives the smaller step to retry
    with, or -1 below the smallest step (the entry minDeltaTEntry()).

SourceFiles
    sheetIntegrator.C
    sheetIntegratorNew.C

\*---------------------------------------------------------------------------*/

#ifndef sheetIntegrator_H
#define sheetIntegrator_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class membraneSheet;

/*---------------------------------------------------------------------------*                       Class sheetIntegrator Declaration
\*---------------------------------------------------------------------------*/

class sheetIntegrator
{
protected:

    // Protected Data

        //- The membraneProperties dictionary
        const dictionary& dict_;


public:

    //- Runtime type information
    TypeName("sheetIntegrator");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            sheetIntegrator,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from membraneProperties
        explicit sheetIntegrator(const dictionary& dict);

        //- No copy construct
        sheetIntegrator(const sheetIntegrator&) = delete;

        //- No copy assignment
        void operator=(const sheetIntegrator&) = delete;


    // Selectors

        //- The integrator of the scheme (a word of entry integration)
        static autoPtr<sheetIntegrator> New
        (
            const dictionary& dict,
            const word& scheme
        );


    //- Destructor
    virtual ~sheetIntegrator() = default;


    // Member Functions

        //- The step the integrator proposes [s]
        virtual scalar deltaT(const membraneSheet& sheet) const = 0;

        //- Advance the sheet from t to t + dt; false: not converged, the
        //  sheet is back at its state at t
        virtual bool advance
        (
            membraneSheet& sheet,
            const scalar t,
            const scalar dt
        ) = 0;

        //- The step to retry with after a failure at dt [s]; -1 below
        //  the smallest step
        virtual scalar cutDeltaT(const scalar dt)
        {
            return -1;
        }

        //- The entry of the smallest step (messages)
        virtual word minDeltaTEntry() const
        {
            return word::null;
        }

        //- The step the scheme carries from step to step, for the
        //  restart state [s]; 0: none (the step follows from the sheet)
        virtual scalar restartDeltaT() const
        {
            return 0;
        }

        //- Continue with the carried step of a restart state [s]
        virtual void setRestartDeltaT(const scalar dt)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
