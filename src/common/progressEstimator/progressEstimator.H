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
    Foam::formFlow::progressEstimator

Description
    Percentage done and remaining wall time of a run, for the progress
    lines of the solvers.

    The remaining time is the remaining simulated time times the recent
    rate (wall seconds per simulated second), an exponential average over
    the last intervals between updates with the weight 1 - exp(-dWall/tau)
    of each interval, tau = min(averagingTime, a quarter of the wall time so
    far): it follows the rate of the last minute (default) of wall time, so
    it does not under-read when the time step shrinks during a run (an
    average since the start would), and it forgets the start-up.  The wall time comes from a clock with
    sub-second resolution (Time's clock time has whole seconds).

SourceFiles
    progressEstimator.C

\*---------------------------------------------------------------------------*/

#ifndef progressEstimator_H
#define progressEstimator_H

#include "scalar.H"
#include "string.H"
#include "clockTime.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

/*---------------------------------------------------------------------------*\
                      Class progressEstimator Declaration
\*---------------------------------------------------------------------------*/

class progressEstimator
{
    // Private Data

        //- Start and end of the run [s, simulated]
        const scalar tStart_;
        const scalar tEnd_;

        //- Wall time the average remembers [s]
        const scalar averagingTime_;

        //- Wall clock since construction
        clockTime clock_;

        //- Simulated time and wall time of the last update [s]
        scalar tLast_;
        scalar wallLast_;

        //- Averaged rate [wall s per simulated s]; negative before the
        //  first interval
        scalar rate_;

        //- Simulated time of the last update [s]
        scalar t_;


public:

    // Constructors

        //- Construct for a run from tStart to tEnd, averaging the rate over
        //  the last averagingTime seconds of wall time
        progressEstimator
        (
            const scalar tStart,
            const scalar tEnd,
            const scalar averagingTime = 60
        );


    // Member Functions

        //- Take the simulated time t reached now
        void update(const scalar t);

        //- Fraction of the run done [-]
        scalar fractionDone() const;

        //- Estimated remaining wall time [s]; negative before the rate is
        //  known
        scalar remaining() const;

        //- "12.3 % done, remaining 0:01:23" (remaining "-:--:--" until the
        //  rate is known)
        string report() const;

        //- Seconds as h:mm:ss
        static string hms(const scalar seconds);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
