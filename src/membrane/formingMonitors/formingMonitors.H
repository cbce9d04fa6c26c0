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
    Foam::formingMonitors

Description
    The solver's monitors of a forming run (entries of membraneProperties):

    - the step counter and the progress lines (reportInterval, default
      1000 steps);
    - the quasi-static check (quasiStatic, default false): a warning when
      the kinetic energy exceeds kineticLimit (default 0.05) of the
      internal energy, once per excursion above the limit, and at the end
      of a run that ends above it;
    - the snap-through check under pressure control (snapThroughWindow,
      default 20 steps; issue 7): every window the apparent stiffness of
      the pressure-volume path dp/dV is compared with its largest value so
      far.  While loading (dp >= 0, dV > 0) a stiffness below 1% of that
      value with the kinetic energy above kineticLimit of the internal
      energy means that the volume runs away at (nearly) constant
      pressure: the equilibrium path has passed a pressure maximum.
      Armed (and the largest stiffness recorded) only while the loading
      is quasi-static.  Reported once, as a warning with the time.

    Their restart entries have the owner formingMonitorsState.

SourceFiles
    formingMonitors.C
    formingMonitorsState.C

\*---------------------------------------------------------------------------*/

#ifndef formingMonitors_H
#define formingMonitors_H

#include "IOdictionary.H"
#include "Time.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class membraneSheet;

/*---------------------------------------------------------------------------*\
                       Class formingMonitors Declaration
\*---------------------------------------------------------------------------*/

class formingMonitors
{
    // Private Data

        //- The case's membraneProperties (named in the warnings)
        const fileName propertiesPath_;

        //- Declared quasi-static: warn when E_kin > kineticLimit E_int
        const bool quasiStatic_;
        const scalar kineticLimit_;

        //- Steps between progress lines of the log (the lines of
        //  membrane.dat are the membrane functionObject's)
        const label reportInterval_;

        //- Volume control: no snap-through check
        const bool volumeControl_;

        //- Window of the snap-through check [steps]
        const label snapThroughWindow_;

        //- Steps of the run (continued across restarts)
        label nSteps_;

        //- Snap-through check: volume, pressure and time at the start of
        //  the window, largest stiffness, reported, armed
        scalar snapV0_;
        scalar snapP0_;
        scalar snapT0_;
        scalar snapKmax_;
        bool snapReported_;
        bool snapArmed_;

        //- Quasi-static check: above the limit at the last step.  A run
        //  from rest starts with E_int = 0, so the start-up transient
        //  counts as an excursion already under way: it is not reported,
        //  the next one is.
        bool overKineticLimit_;


    // Private Member Functions

        //- The quasi-static check of a step
        void quasiStaticCheck(const membraneSheet& sheet, const Time& runTime);

        //- The snap-through check of a step
        void snapThroughCheck(const membraneSheet& sheet, const Time& runTime);


public:

    // Constructors

        //- Construct from membraneProperties and the sheet at the start,
        //  continuing from a restart state when given
        formingMonitors
        (
            const IOdictionary& properties,
            const membraneSheet& sheet,
            const Time& runTime,
            const dictionary* state
        );


    // Member Functions

        //- Steps of the run
        label& steps()
        {
            return nSteps_;
        }

        //- Is a progress line due at this step?
        bool reportDue() const
        {
            return nSteps_ % reportInterval_ == 0;
        }

        //- The checks after a step
        void check(const membraneSheet& sheet, const Time& runTime);

        //- The end of the run (not at a refinement event: the run goes on)
        void end(const bool refinementEvent) const;

        //- Write the state that a restart needs
        void writeState(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
