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

#include "toolContact.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::toolContact::penaltyForce
(
    const point& x,
    const vector& v,
    const scalar t,
    const scalar dt,
    const scalar o,
    const scalar kappa,
    const scalar eps
) const
{
    vector f(Zero);
    forAll(tools_, k)
    {
        point xs;
        vector n;
        if (!tools_[k].nearest(x, t, xs, n))
        {
            continue;
        }
        const scalar g = ((x - xs) & n) - o;
        if (g >= 0)
        {
            continue;
        }
        const scalar fn = -kappa*g;
        f += fn*n;

        const scalar mu = tools_[k].law().frictionCoeff();
        if (mu < 0)
        {
            FatalErrorInFunction
                << "Tool " << tools_[k].name() << ": contact law "
                << tools_[k].law().type() << " has no penalty form "
                << "(implicit integration, contact penalty): frictionCoeff() < 0"
                << exit(FatalError);
        }
        if (mu > 0)
        {
            vector vt = v - toolVelocity(k, t, dt);
            vt -= (vt & n)*n;
            f -= (mu*fn/Foam::sqrt(magSqr(vt) + sqr(eps)))*vt;
        }
    }
    return f;
}


Foam::scalar Foam::toolContact::setPenaltyContact
(
    const scalar t,
    const pointField& x,
    const scalarField& o,
    const boolList& clamped,
    const scalar tol
)
{
    scalar maxPenetration = 0;
    nodeTool2_ = -1;
    nSqueezed_ = 0;

    forAll(x, i)
    {
        const label k0 = nodeTool_[i];
        nodeTool_[i] = -1;
        forAll(tools_, k)
        {
            point xs;
            vector n;
            if (!tools_[k].nearest(x[i], t, xs, n))
            {
                continue;
            }
            const scalar g = ((x[i] - xs) & n) - o[i];
            if (g > tol)
            {
                continue;
            }
            if (!clamped[i])
            {
                maxPenetration = max(maxPenetration, -g);
            }
            if (nodeTool_[i] < 0)
            {
                // A law that sticks holds the node where it touched
                if (k != k0 && tools_[k].law().stick())
                {
                    stickPosition_[i] = x[i] - tools_[k].displacement(t);
                }
                nodeTool_[i] = k;
                nodeContactNormal_[i] = n;
                if (nodeContactTime_[i] < 0)
                {
                    nodeContactTime_[i] = t;
                }
            }
            else if (nodeTool2_[i] < 0)
            {
                nodeTool2_[i] = k;
                nodeContactNormal2_[i] = n;
                if (counted_[i])
                {
                    ++nSqueezed_;
                }
            }
        }
    }

    reduce(nSqueezed_, sumOp<label>());
    if (nSqueezed_ > nSqueezedReported_)
    {
        Info<< "Time " << t << " s: " << nSqueezed_ << " node"
            << (nSqueezed_ > 1 ? "s" : "") << " in contact with two "
            << "tools (penalty)" << endl;
        nSqueezedReported_ = nSqueezed_;
    }

    return returnReduce(maxPenetration, maxOp<scalar>());
}


// ************************************************************************* //
