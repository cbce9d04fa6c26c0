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
    Foam::formFlow::convergenceMeasure

Description
    The measure of an outer iteration that squeezeFlowFoam's coupled solve
    compares with residualControl p (PIMPLE convergenceMeasure):

        convergenceMeasure  increment;      // default
                            errorEstimate;

    increment: the change of p in the last outer iteration,
        d_k = max|p_k - p_{k-1}|/max(range(p), mu V/h);
    errorEstimate: the error of the iterate p_k that the geometric decay of
    the increments gives, d_k r/(1 - r) with r the larger of the last two
    ratios d_k/d_{k-1} and d_{k-1}/d_{k-2} (from the third iteration of a
    step; never above d_k: where r > 1/2, or in the first two iterations,
    it is d_k).  The increment is what the iterate still changes by; with
    the outer iterations contracting by r < 1/2 an iteration (Newton, the
    implicit non-orthogonal correction) the remaining error is a fraction
    r/(1 - r) of it, so the increment measure demands one iteration more
    than the tolerance asks of the answer.  The larger of two ratios keeps
    one fast ratio (a superlinear step) from ending a step early.

SourceFiles
    convergenceMeasure.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowConvergenceMeasure_H
#define formFlowConvergenceMeasure_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

/*---------------------------------------------------------------------------*\
                     Class convergenceMeasure Declaration
\*---------------------------------------------------------------------------*/

class convergenceMeasure
{
    // Private data

        //- PIMPLE convergenceMeasure errorEstimate
        bool errorEstimate_;

        //- The increments of the last two outer iterations of the step
        //  (negative: none yet)
        scalar d1_;
        scalar d2_;


public:

    // Constructors

        //- From the PIMPLE dictionary; FatalIOError on an unknown
        //  convergenceMeasure
        explicit convergenceMeasure(const dictionary& pimpleDict);


    // Member Functions

        //- The measure's name, for the log and the warning of a step
        //  that ends unconverged
        word name() const
        {
            return errorEstimate_ ? "errorEstimate" : "increment";
        }

        //- The measure of an outer iteration from its increment (first:
        //  the first iteration of a step, which forgets the last step's)
        scalar measure(const scalar increment, const bool first);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
