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

#include "penalty.H"
#include "membraneSheet.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace implicitContacts
{
    defineTypeNameAndDebug(penalty, 0);
    addToRunTimeSelectionTable(implicitContact, penalty, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::implicitContacts::penalty::penalty(const dictionary& dict)
:
    implicitContact(dict),
    penaltyFactor_(formFlow::readPositiveCoeff(dict, "penaltyFactor", 1e3)),
    penetrationTolerance_
    (
        formFlow::readPositiveCoeff(dict, "penetrationTolerance", 1e-5)
    ),
    frictionVelocity_
    (
        formFlow::readPositiveCoeff(dict, "frictionVelocity", 1e-4)
    ),
    tools_(nullptr),
    dt_(0),
    epsV_(0),
    offsets_(),
    kappa_(),
    fc_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::implicitContacts::penalty::start
(
    const membraneSheet& sheet,
    const scalar dt
)
{
    tools_ = (sheet.tools().size() ? &sheet.contact() : nullptr);
    if (!tools_)
    {
        return false;
    }

    // The offsets at the start of the step, the stiffness of every node
    // (set at the first tangent)
    const label n = sheet.points().size();
    dt_ = dt;
    offsets_ = sheet.contactOffsets();
    kappa_.setSize(n);
    kappa_ = 0;
    fc_.setSize(n);
    fc_ = Zero;

    // The friction's regularisation velocity: at least the penetration
    // tolerance per step, so that its kink is no sharper in position than
    // the normal penalty (a sharper one stalls Newton at small steps)
    epsV_ = max(frictionVelocity_, penetrationTolerance_/dt);

    return true;
}


void Foam::implicitContacts::penalty::setStiffness
(
    const labelList& dof0,
    const label nPerNode,
    const scalarField& diag
)
{
    // penaltyFactor times the node's mean diagonal, fixed for the step
    forAll(dof0, i)
    {
        if (dof0[i] < 0) continue;
        scalar d = 0;
        for (label k = 0; k < nPerNode; ++k)
        {
            d += diag[dof0[i] + k];
        }
        kappa_[i] = penaltyFactor_*d/nPerNode;
    }
}


const Foam::vector& Foam::implicitContacts::penalty::force
(
    const label i,
    const point& x,
    const vector& v,
    const scalar t1,
    const vector&
)
{
    if (kappa_[i] > 0)
    {
        fc_[i] = tools_->penaltyForce
        (
            x, v, t1, dt_, offsets_[i], kappa_[i], epsV_
        );
    }
    return fc_[i];
}


bool Foam::implicitContacts::penalty::tangent
(
    const label i,
    const point& x,
    const vector& v,
    const scalar t1,
    const scalar dvdx,
    const FixedList<vector, 3>& basis,
    tensor& Kc
) const
{
    if (kappa_[i] <= 0)
    {
        return false;
    }

    // Central differences of the node force
    const scalar h = 1e-3*penetrationTolerance_;
    const toolContact& tools = *tools_;
    point xp(x);
    vector vp(v);
    const vector f0 = tools.penaltyForce
    (
        xp, vp, t1, dt_, offsets_[i], kappa_[i], epsV_
    );
    // Only where a tool is near enough to act within the step: within
    // the search distance the force is 0 outside
    if (magSqr(f0) == 0)
    {
        bool near = false;
        for (label k = 0; k < 3 && !near; ++k)
        {
            near = magSqr
            (
                tools.penaltyForce
                (
                    xp - (10*penetrationTolerance_)*basis[k],
                    vp, t1, dt_, offsets_[i], kappa_[i], epsV_
                )
            ) > 0;
        }
        if (!near)
        {
            return false;
        }
    }
    Kc = Zero;
    for (direction q = 0; q < 3; ++q)
    {
        point xq(xp);
        vector vq(vp);
        xq[q] += h;
        vq[q] += dvdx*h;
        const vector fp = tools.penaltyForce
        (
            xq, vq, t1, dt_, offsets_[i], kappa_[i], epsV_
        );
        xq[q] -= 2*h;
        vq[q] -= 2*dvdx*h;
        const vector fm = tools.penaltyForce
        (
            xq, vq, t1, dt_, offsets_[i], kappa_[i], epsV_
        );
        for (direction p = 0; p < 3; ++p)
        {
            Kc(p, q) = -(fp[p] - fm[p])/(2*h);
        }
    }
    return true;
}


void Foam::implicitContacts::penalty::finish
(
    membraneSheet& sheet,
    const word& scheme,
    const scalar t,
    const scalar dt,
    const pointField& x0,
    const vectorField& v0,
    const vectorField& fInt0,
    const vectorField& fExt0,
    const pointField& x
) const
{
    if (!tools_)
    {
        implicitContact::finish
        (
            sheet, scheme, t, dt, x0, v0, fInt0, fExt0, x
        );
        return;
    }

    // Contact work: the trapezoidal rule on the displacements, the force
    // at t from the same stiffness
    scalar W = 0;
    // (a node shared by processors counts once)
    forAll(x, i)
    {
        if (kappa_[i] <= 0 || !sheet.nodes().counted(i)) continue;
        const vector f0 = tools_->penaltyForce
        (
            x0[i], v0[i], t, dt, offsets_[i], kappa_[i], epsV_
        );
        W += 0.5*((f0 + fc_[i]) & (x[i] - x0[i]));
    }
    sheet.finishImplicitStep
    (
        t, dt, x0, v0, fInt0, fExt0, penetrationTolerance_, W
    );
    if (sheet.maxPenetration() > penetrationTolerance_)
    {
        Info<< scheme << ": t = " << t + dt << " penetration "
            << sheet.maxPenetration() << " m above penetrationTolerance "
            << penetrationTolerance_ << " (raise penaltyFactor)" << endl;
    }
}


// ************************************************************************* //
