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

#include "activeSet.H"
#include "membraneSheet.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace implicitContacts
{
    defineTypeNameAndDebug(activeSet, 0);
    addToRunTimeSelectionTable(implicitContact, activeSet, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::implicitContacts::activeSet::activeSet(const dictionary& dict)
:
    implicitContact(dict),
    coeffs_(dict.subOrEmptyDict("activeSetCoeffs")),
    penetrationTolerance_
    (
        formFlow::readPositiveCoeff(coeffs_, "penetrationTolerance", 1e-6)
    ),
    frictionVelocity_
    (
        formFlow::readPositiveCoeff(coeffs_, "frictionVelocity", 1e-5)
    ),
    frictionSlip_(formFlow::readPositiveCoeff(coeffs_, "frictionSlip", 1e-8)),
    epsV_(0),
    maxPasses_(formFlow::readCount(coeffs_, "maxActiveSetPasses", 10, 1)),
    updateTolerance_
    (
        formFlow::readBoundedCoeff(coeffs_, "updateTolerance", 0, 1, 0)
    ),
    sheet_(nullptr),
    tools_(nullptr),
    dt_(0),
    ePS_(Zero),
    nPasses_(0),
    nHeld_(0),
    nReleased_(0)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::implicitContacts::activeSet::toolVelocity
(
    const label k,
    const scalar t1
) const
{
    const rigidTool& tool = tools_->tools()[k];
    return (tool.displacement(t1) - tool.displacement(t1 - dt_))/dt_;
}


Foam::scalar Foam::implicitContacts::activeSet::mu(const label k) const
{
    return max(tools_->tools()[k].law().frictionCoeff(), scalar(0));
}


bool Foam::implicitContacts::activeSet::sticks(const label i) const
{
    return toolA_[i] >= 0 && tools_->tools()[toolA_[i]].law().stick();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::implicitContacts::activeSet::start
(
    const membraneSheet& sheet,
    const scalar dt
)
{
    sheet_ = &sheet;
    tools_ = (sheet.tools().size() ? &sheet.contact() : nullptr);
    if (!tools_)
    {
        return false;
    }

    const label n = sheet.points().size();
    dt_ = dt;
    epsV_ = max(frictionVelocity_, frictionSlip_/dt);
    ePS_ = sheet.planeStrain() ? sheet.planeStrainDirection() : vector::zero;
    offsets_ = sheet.contactOffsets();
    normal_.setSize(n);
    normal_ = Zero;
    stick_.setSize(n);
    stick_ = Zero;
    ft_.setSize(n);
    ft_ = Zero;
    wt_.setSize(n);
    wt_ = Zero;
    fc1_.setSize(n);
    fc1_ = Zero;
    if (fcLast_.size() != n)
    {
        fcLast_.setSize(n);
        fcLast_ = Zero;
    }
    nPasses_ = 1;
    released_.setSize(n);
    released_ = false;

    // The nodes on a tool at the start of the step stay held (their
    // constraint set by the first projection)
    toolA_.setSize(n);
    toolA_ = -1;
    toolB_.setSize(n);
    toolB_ = -1;
    const labelList& onTool = sheet.nodeTool();
    forAll(onTool, i)
    {
        if (onTool[i] >= 0 && !sheet.clamped()[i] && !sheet.nodeStuck(i))
        {
            toolA_[i] = onTool[i];
        }
    }

    return true;
}


const Foam::vector& Foam::implicitContacts::activeSet::force
(
    const label i,
    const point& x,
    const vector& v,
    const scalar t1,
    const vector& rInt
)
{
    ft_[i] = Zero;
    wt_[i] = Zero;
    const label k = toolA_[i];
    if (k < 0 || sticks(i) || mu(k) <= 0)
    {
        return ft_[i];
    }

    // The normal reaction of the same evaluation: compressive on one
    // tool, either sign between two
    const vector& n = normal_[i];
    const scalar rn = rInt & n;
    const scalar fn = (toolB_[i] >= 0 ? mag(rn) : max(rn, scalar(0)));

    vector vRef = toolVelocity(k, t1);
    if (toolB_[i] >= 0)
    {
        vRef = 0.5*(vRef + toolVelocity(toolB_[i], t1));
    }
    vector vt = v - vRef;
    vt -= (vt & n)*n;
    const vector w =
        (mu(k)/Foam::sqrt(magSqr(vt) + sqr(epsV_)))*vt;
    ft_[i] = -fn*w;
    if (toolB_[i] >= 0)
    {
        wt_[i] = sign(rn)*w;
    }
    else if (rn > 0)
    {
        wt_[i] = w;
    }
    return ft_[i];
}


bool Foam::implicitContacts::activeSet::tangent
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
    const label k = toolA_[i];
    if (k < 0 || sticks(i) || mu(k) <= 0)
    {
        return false;
    }

    // -dft/dx with f_n held: mu f_n dvdx (P - vt vt/s^2)/s, P = I - n n
    const scalar magFt = mag(ft_[i]);
    if (magFt <= 0)
    {
        return false;
    }
    const vector& n = normal_[i];
    vector vRef = toolVelocity(k, t1);
    if (toolB_[i] >= 0)
    {
        vRef = 0.5*(vRef + toolVelocity(toolB_[i], t1));
    }
    vector vt = v - vRef;
    vt -= (vt & n)*n;
    const scalar s2 = magSqr(vt) + sqr(epsV_);
    const scalar s = Foam::sqrt(s2);
    const scalar muFn = magFt*s/max(mag(vt), VSMALL);
    const tensor P(I - sqr(n));
    Kc = (muFn*dvdx/s)*(P - sqr(vt)/s2);
    // (|vt| = 0: mu f_n from the regularisation limit)
    if (mag(vt) < VSMALL)
    {
        Kc = Zero;
        return false;
    }
    return true;
}


bool Foam::implicitContacts::activeSet::reactionCoupling
(
    const label i,
    vector& n,
    vector& w
) const
{
    if (!tools_ || toolA_[i] < 0 || magSqr(wt_[i]) == 0)
    {
        return false;
    }
    n = normal_[i];
    w = wt_[i];
    return true;
}


Foam::label Foam::implicitContacts::activeSet::freeDirections
(
    const label i,
    const FixedList<vector, 3>& basis,
    const label nPerNode,
    FixedList<vector, 3>& nodeBasis
) const
{
    nodeBasis = basis;
    if (!tools_ || toolA_[i] < 0)
    {
        return nPerNode;
    }
    if (sticks(i))
    {
        return 0;
    }

    // The tangent plane within the scheme's directions
    const vector& n = normal_[i];
    if (nPerNode == 2)
    {
        // Plane strain: basis[0], basis[1] span the plane, n in it
        vector t = (basis[0] ^ basis[1]) ^ n;
        t /= max(mag(t), VSMALL);
        nodeBasis[0] = t;
        return 1;
    }
    vector a = (mag(n.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0));
    vector t1 = a - (a & n)*n;
    t1 /= mag(t1);
    nodeBasis[0] = t1;
    nodeBasis[1] = n ^ t1;
    return 2;
}


void Foam::implicitContacts::activeSet::constrainKinematics
(
    const label i,
    const vector& v0,
    const scalar t1,
    vector& v1,
    vector& a1
) const
{
    const label k = toolA_[i];
    if (!tools_ || k < 0)
    {
        return;
    }
    vector vRef = toolVelocity(k, t1);
    if (toolB_[i] >= 0)
    {
        vRef = 0.5*(vRef + toolVelocity(toolB_[i], t1));
    }
    if (sticks(i))
    {
        v1 = vRef;
        a1 = (v1 - v0)/dt_;
        return;
    }

    // The normal velocity of the tool; the normal acceleration the
    // impulse of the step (the reaction of a landing)
    const vector& n = normal_[i];
    v1 -= ((v1 - vRef) & n)*n;
    a1 += ((((v1 - v0)/dt_) - a1) & n)*n;
}


bool Foam::implicitContacts::activeSet::project
(
    pointField& x,
    const scalar t1,
    const bool activate
)
{
    if (!tools_)
    {
        return false;
    }

    const PtrList<rigidTool>& tools = tools_->tools();
    const scalar tol = penetrationTolerance_;
    bool changed = false;

    forAll(x, i)
    {
        if (sheet_->clamped()[i] || sheet_->nodeStuck(i))
        {
            continue;
        }
        if (toolA_[i] < 0 && !activate)
        {
            continue;
        }
        if (sticks(i))
        {
            x[i] = stick_[i] + tools[toolA_[i]].displacement(t1);
            continue;
        }

        // The gap to every tool; the holding tool A (or, for a new
        // contact, the deepest penetration) and a second one facing it
        const scalar o = offsets_[i];
        label kA = toolA_[i];
        scalar gA = GREAT;
        point xsA(Zero);
        vector nA(Zero);
        label kB = -1;
        point xsB(Zero);
        vector nB(Zero);
        List<point> xs(tools.size());
        List<vector> ns(tools.size());
        scalarList g(tools.size(), GREAT);
        forAll(tools, k)
        {
            if (tools[k].nearest(x[i], t1, xs[k], ns[k]))
            {
                if (ePS_ != vector::zero)
                {
                    ns[k] -= (ns[k] & ePS_)*ePS_;
                    ns[k] /= max(mag(ns[k]), VSMALL);
                }
                g[k] = ((x[i] - xs[k]) & ns[k]) - o;
            }
        }
        if (kA < 0)
        {
            forAll(tools, k)
            {
                if (g[k] < -tol && g[k] < gA)
                {
                    kA = k;
                    gA = g[k];
                }
            }
            if (kA < 0)
            {
                continue;
            }
            toolA_[i] = kA;
            ++nHeld_;
            changed = true;
        }
        else if (g[kA] > GREAT/2)
        {
            // Beside the tool (past its rim): free
            toolA_[i] = -1;
            toolB_[i] = -1;
            ++nReleased_;
            changed = true;
            continue;
        }
        gA = g[kA];
        xsA = xs[kA];
        nA = ns[kA];
        forAll(tools, k)
        {
            if
            (
                k != kA && g[k] < tol && (ns[k] & nA) < 0
             && ((xs[k] - xsA) & nA) < 2*o + tol
            )
            {
                kB = k;
                xsB = xs[k];
                nB = ns[k];
            }
        }

        if (kB >= 0)
        {
            // Squeezed: on the mid-plane
            vector nm = nA - nB;
            nm /= max(mag(nm), VSMALL);
            const point xm = 0.5*(xsA + xsB);
            x[i] -= ((x[i] - xm) & nm)*nm;
            normal_[i] = nm;
        }
        else
        {
            x[i] -= gA*nA;
            normal_[i] = nA;
        }
        changed = changed || (kB != toolB_[i]);
        toolB_[i] = kB;

        if (tools[kA].law().stick())
        {
            stick_[i] = x[i] - tools[kA].displacement(t1);
        }
    }

    return changed;
}


Foam::label Foam::implicitContacts::activeSet::update
(
    pointField& x,
    const vectorField& rInt,
    const scalar t1
)
{
    if (!tools_)
    {
        return 0;
    }

    // The reactions of the converged solve: normal and friction
    bool changed = false;
    forAll(x, i)
    {
        fc1_[i] = Zero;
        if (toolA_[i] < 0)
        {
            continue;
        }
        fc1_[i] = rInt[i];
        if (sticks(i) || toolB_[i] >= 0)
        {
            continue;
        }

        // Released where the tool pulls, once a step (no cycling)
        if ((rInt[i] & normal_[i]) < 0 && !released_[i])
        {
            toolA_[i] = -1;
            released_[i] = true;
            ++nReleased_;
            changed = true;
        }
    }

    if (project(x, t1, true))
    {
        changed = true;
    }

    // (an update that changes nothing, before or at convergence, is no
    // new solve)
    if (changed)
    {
        ++nPasses_;
    }
    if (changed && nPasses_ > maxPasses_)
    {
        Info<< type() << ": t = " << t1 << " the active set still changes "
            << "after " << maxPasses_ << " solves (maxActiveSetPasses)"
            << endl;
        return -1;
    }
    return changed ? 1 : 0;
}


void Foam::implicitContacts::activeSet::finish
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

    // Contact work: the trapezoidal rule of the reactions on the
    // displacements (the reaction of a stuck node: the sheet's)
    // (a node shared by processors counts once)
    scalar W = 0;
    forAll(x, i)
    {
        if (sheet.nodes().counted(i))
        {
            W += 0.5*((fcLast_[i] + fc1_[i]) & (x[i] - x0[i]));
        }
    }
    fcLast_ = fc1_;

    label nHeldNow = 0;
    forAll(toolA_, i)
    {
        if (toolA_[i] >= 0 && sheet.nodes().counted(i)) ++nHeldNow;
    }
    reduce(nHeldNow, sumOp<label>());
    if (nPasses_ > 1)
    {
        Info<< scheme << ": t = " << t + dt << " " << type() << " "
            << nHeldNow << " nodes held after " << nPasses_
            << " solves (run: " << nHeld_ << " held, " << nReleased_
            << " released)" << endl;
    }

    // In contact (heat, the contact state): within the tolerance of the
    // offset surface, as in the explicit scheme at least a thousandth of
    // the thickness (the offset surface moves with the thickness)
    sheet.finishImplicitStep
    (
        t, dt, x0, v0, fInt0, fExt0,
        penetrationTolerance_ + 2e-3*gMax(offsets_), W
    );
}


// ************************************************************************* //
