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

\*---------------------------------------------------------------------------*/

#include "convergenceMeasure.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::formFlow::convergenceMeasure::convergenceMeasure
(
    const dictionary& pimpleDict
)
:
    errorEstimate_(false),
    d1_(-1),
    d2_(-1)
{
    const word kind
    (
        pimpleDict.getOrDefault<word>("convergenceMeasure", "increment")
    );
    if (kind != "increment" && kind != "errorEstimate")
    {
        FatalIOErrorInFunction(pimpleDict)
            << "Unknown convergenceMeasure " << kind << " in "
            << pimpleDict.name() << "; valid: increment, errorEstimate"
            << exit(FatalIOError);
    }
    errorEstimate_ = kind == "errorEstimate";

    Info<< "Convergence measure of the outer iterations: " << kind
        << (errorEstimate_
            ? " (max|dp| r/(1 - r), r the larger of the last two contraction"
              " ratios; at most max|dp|)"
            : " (max|dp| of the last outer iteration)")
        << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::formFlow::convergenceMeasure::measure
(
    const scalar increment,
    const bool first
)
{
    if (first)
    {
        d1_ = -1;
        d2_ = -1;
    }

    scalar result = increment;
    if (errorEstimate_ && d1_ > 0 && d2_ > 0)
    {
        const scalar r = max(increment/d1_, d1_/d2_);
        if (r < 0.5)
        {
            result = increment*r/(1 - r);
        }
    }

    d2_ = d1_;
    d1_ = increment;

    return result;
}


// ************************************************************************* //
