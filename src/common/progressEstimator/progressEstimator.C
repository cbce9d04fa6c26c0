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

#include "progressEstimator.H"
#include <cmath>
#include <algorithm>
#include <cstdio>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::formFlow::progressEstimator::progressEstimator
(
    const scalar tStart,
    const scalar tEnd,
    const scalar averagingTime
)
:
    tStart_(tStart),
    tEnd_(tEnd),
    averagingTime_(averagingTime),
    clock_(),
    tLast_(tStart),
    wallLast_(0),
    rate_(-1),
    t_(tStart)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::formFlow::progressEstimator::update(const scalar t)
{
    t_ = t;

    const scalar wall = clock_.elapsedTime();
    const scalar dWall = wall - wallLast_;
    const scalar dt = t - tLast_;

    if (dt <= 0)
    {
        return;
    }

    const scalar rate = dWall/dt;
    if (rate_ < 0)
    {
        rate_ = rate;
    }
    else
    {
        // Over the last quarter of the run so far in a short run, so that
        // the start-up is forgotten there too
        const scalar tau =
            std::min(averagingTime_, std::max(0.25*wall, scalar(1e-3)));
        const scalar w = 1 - std::exp(-dWall/tau);
        rate_ += w*(rate - rate_);
    }

    tLast_ = t;
    wallLast_ = wall;
}


Foam::scalar Foam::formFlow::progressEstimator::fractionDone() const
{
    if (tEnd_ <= tStart_)
    {
        return 1;
    }
    return (t_ - tStart_)/(tEnd_ - tStart_);
}


Foam::scalar Foam::formFlow::progressEstimator::remaining() const
{
    if (rate_ < 0)
    {
        return -1;
    }
    return rate_*(tEnd_ - t_ > 0 ? tEnd_ - t_ : 0);
}


Foam::string Foam::formFlow::progressEstimator::report() const
{
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.1f %% done", 100*fractionDone());
    const scalar r = remaining();
    return
        string(buf) + ", remaining "
      + (r < 0 ? string("-:--:--") : hms(r));
}


Foam::string Foam::formFlow::progressEstimator::hms(const scalar seconds)
{
    const long s = std::lround(seconds > 0 ? seconds : 0);
    char buf[32];
    std::snprintf
    (
        buf, sizeof(buf), "%ld:%02ld:%02ld", s/3600, (s/60) % 60, s % 60
    );
    return string(buf);
}


// ************************************************************************* //
