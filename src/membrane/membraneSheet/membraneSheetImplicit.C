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

#include "membraneSheet.H"
#include "sheetBending.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::membraneSheet::triangleForce
(
    const label ti,
    const FixedList<vector, 3>& x,
    const FixedList<vector, 3>& v,
    FixedList<vector, 3>& f
) const
{
    // The element part of calcForces, at given node states
    const scalar w = triWeight_[ti];
    const membraneElement element
    (
        *law_, triGrad_[ti], w*triA0_[ti]*triH0_[ti],
        loads_.pressure()*w/6
    );
    element.force(lawPoint(triFace_[ti]), x, v, f);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::point Foam::membraneSheet::prescribedPosition
(
    const label i,
    const scalar t
) const
{
    if (clamped_[i] && loads_.clampedStretch())
    {
        return loads_.clampedPosition(X0_[i], t);
    }
    if (!clamped_[i] && stuck(i))
    {
        // A node stuck to a moving tool moves with it
        return contact_->stuckPosition(i, t);
    }
    return x_[i];
}


void Foam::membraneSheet::bendingTangents
(
    const scalar dvdx,
    const std::function<void(const labelUList&, const scalarSquareMatrix&)>&
        Kt
) const
{
    if (bending_->active())
    {
        bending_->tangents(x_, v_, dvdx, Kt);
    }
}


void Foam::membraneSheet::setTrialState
(
    const pointField& x,
    const vectorField& v,
    const scalar t
)
{
    x_ = x;
    v_ = v;
    calcForces(t);
}


void Foam::membraneSheet::setTrialPressure(const scalar p)
{
    loads_.setPressure(p);
}


Foam::tmp<Foam::vectorField> Foam::membraneSheet::volumeGradient() const
{
    tmp<vectorField> tg(new vectorField(x_.size(), Zero));
    vectorField& g = tg.ref();
    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        const scalar w6 = triWeight_[ti]/6;
        const point& x1 = x_[tp[0]];
        const point& x2 = x_[tp[1]];
        const point& x3 = x_[tp[2]];
        g[tp[0]] += w6*(x2 ^ x3);
        g[tp[1]] += w6*(x3 ^ x1);
        g[tp[2]] += w6*(x1 ^ x2);
    }
    nodes_.sum(g);
    return tg;
}


void Foam::membraneSheet::finishImplicitStep
(
    const scalar t,
    const scalar dt,
    const pointField& xOld,
    const vectorField& vOld,
    const vectorField& fIntOld,
    const vectorField& fExtOld,
    const scalar penaltyTol,
    const scalar contactWork
)
{
    const scalar c = damping_;

    // Damping dissipation on the mid-step velocity (exact for the
    // trapezoidal rule of average acceleration), before the tools
    if (c > 0)
    {
        forAll(x_, i)
        {
            if (!clamped_[i] && !stuck(i) && nodes_.counted(i))
            {
                dissipatedEnergy_ +=
                    c*m_[i]*magSqr(0.5*(vOld[i] + v_[i]))*dt;
            }
        }
    }
    dissipationPending_ = 0;

    // The tools (kinematic contact, as the explicit step) on the converged
    // positions; the velocity step of the position update is dt
    applyPlaneStrain();
    if (penaltyTol >= 0)
    {
        if (tools().size())
        {
            maxPenetration_ = contact_->setPenaltyContact
            (
                t + dt, x_, contactOffsets(), clamped_, penaltyTol
            );
            contact_->addWork(contactWork);
        }
    }
    else
    {
        applyTools(t + dt, dt, dt, xOld);
        applyPlaneStrain();
    }

    calcForces(t + dt);
    dissipatedEnergy_ += viscousPower_*dt;

    // External work, trapezoidal rule on the displacements
    addExternalWork(xOld, fIntOld, fExtOld);

    kineticEnergy_ = 0;
    forAll(x_, i)
    {
        if (nodes_.counted(i))
        {
            kineticEnergy_ += 0.5*m_[i]*magSqr(v_[i]);
        }
    }

    dtOld_ = dt;
    ++nSteps_;
}


// ************************************************************************* //
