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
#include <cstdio>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::formFlow::progressEstimator::progressEstimator
(
    const scalar tStart,
    const scalar tEnd
)
:
    tStart_(tStart),
    tEnd_(tEnd),
    clock_(),
    tSamples_(),
    wallSamples_(),
    stride_(1),
    sinceSample_(0),
    t_(tStart),
    wall_(0)
{
    tSamples_.append(tStart);
    wallSamples_.append(0);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::formFlow::progressEstimator::thin()
{
    label n = 0;
    for (label i = 0; i < tSamples_.size(); i += 2)
    {
        tSamples_[n] = tSamples_[i];
        wallSamples_[n] = wallSamples_[i];
        ++n;
    }
    tSamples_.resize(n);
    wallSamples_.resize(n);
    stride_ *= 2;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::formFlow::progressEstimator::update(const scalar t)
{
    if (t <= t_)
    {
        return;
    }
    t_ = t;
    wall_ = clock_.elapsedTime();

    if (++sinceSample_ >= stride_)
    {
        sinceSample_ = 0;
        tSamples_.append(t_);
        wallSamples_.append(wall_);
        if (tSamples_.size() >= maxSamples_)
        {
            thin();
        }
    }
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
    const scalar D = tEnd_ - t_ > 0 ? tEnd_ - t_ : 0;

    // Sums of the normal equations of the fit over the last half of the
    // wall time, in x = t - tNow (the current point included)
    scalar s[5] = {0, 0, 0, 0, 0};
    scalar r[3] = {0, 0, 0};
    scalar xMin = 0;
    const auto add = [&](const scalar ti, const scalar wi)
    {
        const scalar x = ti - t_;
        xMin = min(xMin, x);
        scalar xk = 1;
        for (label k = 0; k < 5; ++k)
        {
            if (k < 3)
            {
                r[k] += xk*wi;
            }
            s[k] += xk;
            xk *= x;
        }
    };
    forAll(tSamples_, i)
    {
        if (wallSamples_[i] >= 0.5*wall_ && tSamples_[i] < t_)
        {
            add(tSamples_[i], wallSamples_[i]);
        }
    }
    if (s[0] < 1 && tSamples_.size())
    {
        // Early on: the latest sample before now
        add(tSamples_.last(), wallSamples_.last());
    }
    add(t_, wall_);

    if (s[0] < 2)
    {
        return -1;
    }

    // The straight line: the recent rate c1
    const scalar d2 = s[0]*s[2] - s[1]*s[1];
    const scalar c1 = mag(d2) > VSMALL ? (s[0]*r[1] - s[1]*r[0])/d2 : 0;
    if (s[0] < 3)
    {
        return max(c1, scalar(0))*D;
    }

    // The parabola: solve [s0 s1 s2; s1 s2 s3; s2 s3 s4] (w0 b1 b2) = r
    const scalar det =
        s[0]*(s[2]*s[4] - s[3]*s[3])
      - s[1]*(s[1]*s[4] - s[3]*s[2])
      + s[2]*(s[1]*s[3] - s[2]*s[2]);
    if (mag(det) <= VSMALL)
    {
        return max(c1, scalar(0))*D;
    }
    const scalar b1 =
    (
        s[0]*(r[1]*s[4] - s[3]*r[2])
      - r[0]*(s[1]*s[4] - s[3]*s[2])
      + s[2]*(s[1]*r[2] - r[1]*s[2])
    )/det;
    const scalar b2 =
    (
        s[0]*(s[2]*r[2] - r[1]*s[3])
      - s[1]*(s[1]*r[2] - r[1]*s[2])
      + r[0]*(s[1]*s[3] - s[2]*s[2])
    )/det;
    if (b2 <= 0)
    {
        // A rate that falls is not extrapolated
        return max(c1, scalar(0))*D;
    }

    // A rate that grows is extrapolated with its growth damped by
    // W/(W + D), W the window of the fit: a curvature fitted over a short
    // window is noise when carried over a long remaining time
    const scalar W = -xMin;
    return max(b1, scalar(0))*D + b2*D*D*W/(W + D);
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
