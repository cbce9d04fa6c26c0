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
#include "sheetState.H"
#include "keywordCheck.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::toolContact::toolVelocity
(
    const label k,
    const scalar t,
    const scalar dt
) const
{
    const rigidTool& tool = tools_[k];
    return (tool.displacement(t) - tool.displacement(t - dt))/dt;
}


bool Foam::toolContact::nearTool
(
    const label i,
    const label k,
    const point& x,
    const scalar t,
    const vector& dk,
    const scalar o,
    const scalar tol,
    point& xs,
    vector& n
)
{
    const vector r = x - dk;
    scalar& D = toolDistance_[k][i];
    if (D >= 0 && D - mag(r - toolRelative_[k][i]) > o + tol)
    {
        return false;
    }
    toolRelative_[k][i] = r;
    return tools_[k].nearest(x, t, xs, n, D);
}


void Foam::toolContact::touch
(
    const label i,
    const label k,
    const vector& n,
    const vector& vNew,
    const label k0,
    const step& s
)
{
    const rigidTool& tool = tools_[k];
    vector& v = s.v[i];

    if (tool.law().stick())
    {
        stickPosition_[i] = s.x[i] - tool.displacement(s.t);
    }

    // Work of the contact force m (vNew - v)/dt_n over the corrected
    // displacement (zero for a normal impulse on a node sliding on a
    // fixed tool); a node shared by processors counts once
    if (counted_[i])
    {
        work_ += (s.m[i]/s.dtn)*((vNew - v) & (s.x[i] - s.xOld[i]));
    }

    // A node arriving on the tool: the perfectly plastic impact
    // dissipates m |dv|^2/2 (a node already in contact does not: its
    // predicted velocity into the tool is the discrete form of the
    // contact force, whose work is counted above)
    if (k0 < 0 && counted_[i])
    {
        s.dissipated += 0.5*s.m[i]*magSqr(vNew - v);
    }
    v = vNew;
    nodeTool_[i] = k;
    nodeContactNormal_[i] = n;

    if (nodeContactTime_[i] < 0)
    {
        nodeContactTime_[i] = s.t;
    }
}


void Foam::toolContact::contact
(
    const label i,
    const label k,
    const point& xs,
    const vector& n,
    const scalar o,
    const label k0,
    const step& s
)
{
    const rigidTool& tool = tools_[k];
    const vector& v = s.v[i];

    // In contact: the velocity corrected by the contact law, then the
    // position made consistent with it (x = x_old + dt v), on or outside
    // the tool's tangent plane moved out by the offset o
    const vector vTool = toolVelocity(k, s.t, s.dt);
    const scalar vn = (v - vTool) & n;
    const vector vNew = tool.law().contact(v, vTool, n);

    // With an offset, a node pressing on the tool (vn < 0) within the
    // tolerance is put on the offset surface, so that it does not hover
    // at the edge of the tolerance as the thickness changes
    point xNew = s.xOld[i] + s.dt*vNew;
    const scalar dNew = ((xNew - xs) & n) - o;
    if (dNew < 0 || (o > 0 && vn < 0))
    {
        xNew -= dNew*n;
    }
    s.x[i] = xNew;

    touch(i, k, n, vNew, k0, s);
}


void Foam::toolContact::squeeze
(
    const label i,
    const label kA,
    const label kB,
    const point& xsA,
    const point& xsB,
    const vector& nA,
    const vector& nB,
    const label k0,
    const step& s
)
{
    const rigidTool& toolA = tools_[kA];
    const vector& v = s.v[i];

    // The mean normal, out of A towards B, and the mid-plane
    vector nm = nA - nB;
    nm /= max(mag(nm), VSMALL);
    const point xm = 0.5*(xsA + xsB);

    // Normal velocity: the mean of the tools'; tangential velocity
    // relative to the tools' mean by tool A's contact law, the normal
    // impulse being the change of the normal velocity
    const vector vMean =
        0.5*(toolVelocity(kA, s.t, s.dt) + toolVelocity(kB, s.t, s.dt));
    const vector vNew = toolA.law().squeeze(v, vMean, nm);

    // Position: the tangential motion of the step, normally on the
    // mid-plane
    point xNew = s.xOld[i] + s.dt*vNew;
    xNew -= ((xNew - xm) & nm)*nm;
    s.x[i] = xNew;

    touch(i, kA, nA, vNew, k0, s);
    nodeTool2_[i] = kB;
    nodeContactNormal2_[i] = nB;
    if (counted_[i])
    {
        ++nSqueezed_;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::toolContact::toolContact
(
    const faMesh& aMesh,
    const dictionary& dict,
    const Time& runTime,
    const pointField& x,
    const scalarField& A0,
    const bool restart,
    const boolList& counted
)
:
    aMesh_(aMesh),
    tools_(),
    offset_(contactOffset::New(dict)),
    contactTolerance_(0),
    counted_(counted),
    work_(0),
    nSqueezed_(0),
    nSqueezedReported_(0),
    nodeTool_(x.size(), -1),
    stickPosition_(x.size(), Zero),
    nodeContactTime_(x.size(), -1),
    nodeContactNormal_(x.size(), Zero),
    nodeTool2_(x.size(), -1),
    nodeContactNormal2_(x.size(), Zero)
{
    const dictionary* toolsDictPtr = dict.findDict("tools");
    if (toolsDictPtr)
    {
        // Each entry of tools is a tool's sub-dictionary, checked by
        // rigidTool; an entry that is not one is an error
        wordList toolNames;
        for (const entry& e : *toolsDictPtr)
        {
            if (e.isDict())
            {
                toolNames.append(e.keyword());
            }
        }
        formFlow::keywordCheck::check(*toolsDictPtr, toolNames);

        for (const entry& e : *toolsDictPtr)
        {
            if (e.isDict())
            {
                tools_.append(new rigidTool(e.keyword(), e.dict(), runTime));
            }
        }
    }

    toolDistance_.setSize(tools_.size());
    toolRelative_.setSize(tools_.size());
    forAll(tools_, k)
    {
        toolDistance_[k].setSize(x.size(), -1);
        toolRelative_[k].setSize(x.size(), Zero);
    }

    // Contact tolerance: a small fraction of the smallest element
    scalar Lmin = GREAT;
    forAll(A0, ti)
    {
        Lmin = min(Lmin, Foam::sqrt(A0[ti]));
    }
    contactTolerance_ = 1e-6*Lmin;
    reduce(contactTolerance_, minOp<scalar>());

    if (restart)
    {
        return;
    }
    const scalar t0 = runTime.value();
    forAll(tools_, k)
    {
        forAll(x, i)
        {
            if (tools_[k].inside(x[i], t0, contactTolerance_))
            {
                FatalIOErrorInFunction(toolsDictPtr->subDict(tools_[k].name()))
                    << "Tool " << tools_[k].name() << " starts inside the "
                    << "sheet: node " << i << " at " << x[i]
                    << " is inside its surface" << exit(FatalIOError);
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::toolContact::applyTools
(
    const scalar t,
    const scalar dt,
    const scalar dtn,
    const pointField& xOld,
    const scalarField& offset,
    const scalarField& m,
    const boolList& clamped,
    pointField& x,
    vectorField& v,
    scalar& dissipated
)
{
    if (tools_.empty())
    {
        return;
    }

    const step s{t, dt, dtn, xOld, m, x, v, dissipated};

    nodeTool2_ = -1;
    nSqueezed_ = 0;

    // The tools' displacements at t
    vectorField dTool(tools_.size());
    forAll(tools_, k)
    {
        dTool[k] = tools_[k].displacement(t);
    }

    forAll(x, i)
    {
        // With the offset, a node within a thousandth of its thickness
        // of the offset surface touches the tool: the thickness changes
        // (stretch, temperature) move the offset surface every step
        const scalar o = offset[i];
        const scalar tol = contactTolerance_ + 2e-3*o;

        // A clamped node does not move with a tool, but touches it
        if (clamped[i])
        {
            nodeTool_[i] = -1;
            forAll(tools_, k)
            {
                point xs;
                vector n;
                if
                (
                    nearTool(i, k, x[i], t, dTool[k], o, tol, xs, n)
                 && ((x[i] - xs) & n) - o <= tol
                )
                {
                    nodeTool_[i] = k;
                    nodeContactNormal_[i] = n;
                    if (nodeContactTime_[i] < 0)
                    {
                        nodeContactTime_[i] = t;
                    }
                    break;
                }
            }
            continue;
        }

        const label k0 = nodeTool_[i];

        // A stuck node follows its tool; with an offset, squeezed when
        // another tool facing it comes closer than the node's thickness
        if (stuck(i))
        {
            // (its work is that of the reaction, in membraneSheet::evolve)
            const rigidTool& tool = tools_[k0];
            x[i] = stickPosition_[i] + tool.displacement(t);
            v[i] = toolVelocity(k0, t, dt);

            if (o > 0)
            {
                forAll(tools_, k)
                {
                    point xs;
                    vector n;
                    point xsA;
                    vector nA;
                    if
                    (
                        k != k0
                     && nearTool(i, k, x[i], t, dTool[k], o, tol, xs, n)
                     && ((x[i] - xs) & n) - o <= tol
                     && tool.nearest(x[i], t, xsA, nA)
                     && (n & nA) < 0
                    )
                    {
                        squeeze(i, k0, k, xsA, xs, nA, n, k0, s);
                        break;
                    }
                }
            }
            continue;
        }

        nodeTool_[i] = -1;

        // The tools the node touches (within the offset), the deepest
        // first
        label kA = -1;
        label kB = -1;
        point xsA(Zero), xsB(Zero);
        vector nA(Zero), nB(Zero);
        scalar dA = GREAT;
        scalar dB = GREAT;

        forAll(tools_, k)
        {
            point xs;
            vector n;
            if (!nearTool(i, k, x[i], t, dTool[k], o, tol, xs, n))
            {
                continue;
            }

            const scalar dn = ((x[i] - xs) & n) - o;
            if (dn > tol)
            {
                continue;
            }

            // Without an offset: the first tool touched, as before
            if (!offset_->active())
            {
                kA = k;
                xsA = xs;
                nA = n;
                break;
            }

            if (dn < dA)
            {
                kB = kA;
                xsB = xsA;
                nB = nA;
                dB = dA;
                kA = k;
                xsA = xs;
                nA = n;
                dA = dn;
            }
            else if (dn < dB)
            {
                kB = k;
                xsB = xs;
                nB = n;
                dB = dn;
            }
        }

        if (kA < 0)
        {
            continue;
        }

        // Two tools facing each other closer than the node's thickness:
        // midway between them
        if
        (
            kB >= 0
         && o > 0
         && (nA & nB) < 0
         && ((xsB - xsA) & nA) < 2*o + tol
        )
        {
            squeeze(i, kA, kB, xsA, xsB, nA, nB, k0, s);
            continue;
        }

        contact(i, kA, xsA, nA, o, k0, s);

        // Still within the offset of the second tool
        if (kB >= 0 && !stuck(i))
        {
            point xs;
            vector n;
            if
            (
                nearTool(i, kB, x[i], t, dTool[kB], o, tol, xs, n)
             && ((x[i] - xs) & n) - o <= tol
            )
            {
                const vector nFirst = nodeContactNormal_[i];
                contact(i, kB, xs, n, o, kA, s);
                nodeTool_[i] = kA;
                nodeContactNormal_[i] = nFirst;
                nodeTool2_[i] = kB;
                nodeContactNormal2_[i] = n;
            }
        }
    }

    // Report the squeezed nodes: the first, then every new maximum of
    // the run (at most one line per node); all processors' nodes
    reduce(nSqueezed_, sumOp<label>());
    if (nSqueezed_ > nSqueezedReported_)
    {
        Info<< "Time " << t << " s: " << nSqueezed_ << " node"
            << (nSqueezed_ > 1 ? "s" : "") << " squeezed between two "
            << "tools closer than their thickness, placed midway" << endl;
        nSqueezedReported_ = nSqueezed_;
    }
}


Foam::tmp<Foam::scalarField> Foam::toolContact::faceContact() const
{
    const faceList& faces = aMesh_.patch().localFaces();
    tmp<scalarField> tc(new scalarField(faces.size(), 0));
    scalarField& c = tc.ref();

    forAll(faces, facei)
    {
        const face& f = faces[facei];
        label n = 0;
        for (const label a : f)
        {
            if (nodeTool_[a] >= 0)
            {
                ++n;
            }
        }
        c[facei] = scalar(n)/f.size();
    }

    return tc;
}


Foam::scalar Foam::toolContact::contactFraction(const scalarField& A) const
{
    if (tools_.empty())
    {
        return 0;
    }

    const scalarField c(faceContact());
    return gSum(c*A)/max(gSum(A), VSMALL);
}


void Foam::toolContact::faceContactHeat
(
    const pointField& x,
    scalarField& fPlus,
    scalarField& hPlus,
    scalarField& TPlus,
    scalarField& fMinus,
    scalarField& hMinus,
    scalarField& TMinus
) const
{
    const faceList& faces = aMesh_.patch().localFaces();
    fPlus.setSize(faces.size(), 0);
    fMinus.setSize(faces.size(), 0);
    hPlus.setSize(faces.size(), 0);
    TPlus.setSize(faces.size(), 0);
    hMinus.setSize(faces.size(), 0);
    TMinus.setSize(faces.size(), 0);

    if (tools_.empty())
    {
        return;
    }

    forAll(faces, facei)
    {
        const face& f = faces[facei];
        const vector nf = f.areaNormal(x);

        for (const label a : f)
        for (label second = 0; second < 2; ++second)
        {
            // The node's tool, and a second one (squeezed between two)
            const label k = second ? nodeTool2_[a] : nodeTool_[a];
            if (k < 0)
            {
                continue;
            }
            const vector& nc =
                second ? nodeContactNormal2_[a] : nodeContactNormal_[a];
            const scalar hc = tools_[k].heatTransferCoeff()/f.size();

            // The tool's outward normal faces the sheet: against the face
            // normal, the tool is on the +n side
            if ((nc & nf) < 0)
            {
                fPlus[facei] += 1.0/f.size();
                hPlus[facei] += hc;
                TPlus[facei] += hc*tools_[k].T();
            }
            else
            {
                fMinus[facei] += 1.0/f.size();
                hMinus[facei] += hc;
                TMinus[facei] += hc*tools_[k].T();
            }
        }

        if (hPlus[facei] > 0)
        {
            TPlus[facei] /= hPlus[facei];
        }
        if (hMinus[facei] > 0)
        {
            TMinus[facei] /= hMinus[facei];
        }
    }
}


void Foam::toolContact::writeState(Ostream& os) const
{
    os.writeEntry("contactWork", work_);
    os.writeEntry("nodeTool", nodeTool_);
    os.writeEntry("stickPosition", stickPosition_);
    os.writeEntry("nodeContactTime", nodeContactTime_);
    os.writeEntry("nodeContactNormal", nodeContactNormal_);
}


void Foam::toolContact::readState(const dictionary& state)
{
    work_ = sheetState::get<scalar>(state, "contactWork");
    nodeTool_ = sheetState::get<labelList>(state, "nodeTool");
    stickPosition_ = sheetState::get<vectorField>(state, "stickPosition");
    nodeContactTime_ = sheetState::get<scalarField>(state, "nodeContactTime");
    nodeContactNormal_ =
        sheetState::get<vectorField>(state, "nodeContactNormal");

    const label nNodes = nodeTool2_.size();
    if
    (
        nodeTool_.size() != nNodes || stickPosition_.size() != nNodes
     || nodeContactTime_.size() != nNodes
     || nodeContactNormal_.size() != nNodes
    )
    {
        FatalIOErrorInFunction(state)
            << "The contact entries of the restart state (nodeTool, "
            << "stickPosition, nodeContactTime, nodeContactNormal) do not "
            << "have one value for each of the " << nNodes << " nodes"
            << exit(FatalIOError);
    }
    forAll(nodeTool_, i)
    {
        if (nodeTool_[i] >= tools_.size())
        {
            FatalIOErrorInFunction(state)
                << "Entry nodeTool of the restart state names tool "
                << nodeTool_[i] << " at node " << i << ", but the case has "
                << tools_.size() << " tool(s)" << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
