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

    The remaining time comes from the recent history of the wall time w
    against the simulated time t, over the samples of the last half of the
    wall time so far (the start-up is forgotten with the first half):
    - a least-squares line, w = w0 + c1 (t - tNow): the recent rate c1
      (wall seconds per simulated second) times the remaining simulated
      time D;
    - where the rate grows (a parabola fitted to the same samples curves
      upwards, w = w0 + b1 x + b2 x^2, b2 > 0: an explicit run whose stable
      step shrinks, or whose steps grow dearer once contact sets in),
      b1 D + b2 D^2 W/(W + D), the growth damped by the window W of the fit
      against D: a curvature fitted over a short window is noise when
      carried over a long remaining time.
    Measured on the hat-section forming (a stable step shrinking from 7.6
    to 4.1 us, 358 s): at 15-20 % done the line alone read 212-222 s for
    331-345 s remaining, the damped parabola 275-333 s; from 40 % done
    both are within 15 %.  The samples are thinned (every other one
    dropped, the stride doubled) to keep at most maxSamples_ of them.  The
    wall time comes from a clock with sub-second resolution (Time's clock
    time has whole seconds).

SourceFiles
    progressEstimator.C

\*---------------------------------------------------------------------------*/

#ifndef progressEstimator_H
#define progressEstimator_H

#include "scalar.H"
#include "string.H"
#include "clockTime.H"
#include "DynamicList.H"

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

        //- Wall clock since construction
        clockTime clock_;

        //- Samples of simulated time and wall time [s]
        DynamicList<scalar> tSamples_;
        DynamicList<scalar> wallSamples_;

        //- Updates between samples (doubled at each thinning) and updates
        //  since the last sample
        label stride_;
        label sinceSample_;

        //- Simulated time and wall time of the last update [s]
        scalar t_;
        scalar wall_;


    // Private Member Functions

        //- Drop every other sample and double the stride
        void thin();


public:

    //- Most samples kept
    static const label maxSamples_ = 256;

public:

    // Constructors

        //- Construct for a run from tStart to tEnd
        progressEstimator(const scalar tStart, const scalar tEnd);


    // Member Functions

        //- Take the simulated time t reached now
        void update(const scalar t);

        //- Fraction of the run done [-]
        scalar fractionDone() const;

        //- Estimated remaining wall time [s]; negative before the first
        //  update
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
