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

#include "basicShellTriangle.H"
#include "edgeHashes.H"
#include "DynamicList.H"
#include "Map.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sheetBendings
{
    defineTypeNameAndDebug(basicShellTriangle, 0);
    addToRunTimeSelectionTable(sheetBending, basicShellTriangle, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::sheetBendings::basicShellTriangle::hingeAngle
(
    const label h,
    const pointField& x,
    FixedList<vector, 4>& g
) const
{
    const label t = hTri_[h];
    const label i = hEdge_[h];
    const FixedList<label, 3>& tp = triPoints()[t];

    // The edge in the triangle's own (counter-clockwise) order: the
    // triangle is on its left, the neighbour on its right
    const point& xa = x[tp[(i + 1) % 3]];
    const point& xb = x[tp[(i + 2) % 3]];
    const point& xc = x[tp[i]];

    const vector e = xb - xa;
    const scalar le2 = max(magSqr(e), VSMALL);
    const scalar le = Foam::sqrt(le2);
    const vector eHat = e/le;

    const vector N1 = e ^ (xc - xa);
    const scalar A1 = max(mag(N1), VSMALL);
    const vector n1 = N1/A1;
    const scalar alphaC = ((xc - xa) & e)/le2;

    // Rotation of the normal about the edge: n1/h1 per unit motion of
    // the opposite node along n1 (h1 = A1/le its distance to the edge)
    g[2] = (le/A1)*n1;

    const label d = hOpp_[h];
    if (d < 0)
    {
        // Clamped edge: the ghost mirrored about the reference plane
        vector n2 = N0_[t] - (N0_[t] & eHat)*eHat;
        n2 /= max(mag(n2), VSMALL);
        g[2] *= 2;
        g[3] = Zero;
        g[0] = -(1 - alphaC)*g[2];
        g[1] = -alphaC*g[2];
        return 2*Foam::atan2(-((n1 ^ n2) & eHat), n1 & n2);
    }

    const point& xd = x[d];
    const vector N2 = (xa - xb) ^ (xd - xb);
    const scalar A2 = max(mag(N2), VSMALL);
    const vector n2 = N2/A2;
    const scalar alphaD = ((xd - xa) & e)/le2;

    g[3] = (le/A2)*n2;
    g[0] = -(1 - alphaC)*g[2] - (1 - alphaD)*g[3];
    g[1] = -alphaC*g[2] - alphaD*g[3];

    return Foam::atan2(-((n1 ^ n2) & eHat), n1 & n2);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetBendings::basicShellTriangle::basicShellTriangle
(
    const dictionary& dict,
    const membraneSheet& sheet
)
:
    faceBending(dict, sheet),
    clampedRotation_(!simplySupported(dict, typeName))
{
    const List<FixedList<label, 3>>& tris = triPoints();
    const List<FixedList<vector2D, 3>>& G = triGrad();
    const pointField& X = X0();
    const label nTri = tris.size();

    B_.setSize(3*nTri);
    N0_.setSize(nTri);

    // The triangles of every edge
    EdgeMap<DynamicList<label>> edgeTris(3*nTri);
    forAll(tris, t)
    {
        const FixedList<label, 3>& tp = tris[t];
        const vector N = (X[tp[1]] - X[tp[0]]) ^ (X[tp[2]] - X[tp[0]]);
        N0_[t] = N/mag(N);
        for (label i = 0; i < 3; ++i)
        {
            const edge ei(tp[(i + 1) % 3], tp[(i + 2) % 3]);
            edgeTris(ei).append(3*t + i);

            const scalar l = mag(X[ei.second()] - X[ei.first()]);
            const vector2D& g = G[t][i];
            B_[3*t + i] =
                (2*triA0()[t]/l)
               *symmTensor2D(g.x()*g.x(), g.x()*g.y(), g.y()*g.y());
        }
    }

    DynamicList<label> hTri(6*nTri);
    DynamicList<label> hEdge(6*nTri);
    DynamicList<label> hOpp(6*nTri);
    DynamicList<scalar> hWeight(6*nTri);
    label nGhost = 0;
    label nFree = 0;

    forAll(tris, t)
    {
        const FixedList<label, 3>& tp = tris[t];
        for (label i = 0; i < 3; ++i)
        {
            const label a = tp[(i + 1) % 3];
            const label b = tp[(i + 2) % 3];
            const vector eHat = (X[b] - X[a])/mag(X[b] - X[a]);
            const vector nuOut = eHat ^ N0_[t];

            // Neighbours: the triangles of the edge on its other side
            // (a quad's triangles on the same side overlap this one)
            const label start = hTri.size();
            scalar wSum = 0;
            for (const label k : edgeTris[edge(a, b)])
            {
                const label s = k/3;
                const label d = tris[s][k % 3];
                if (s != t && ((X[d] - X[a]) & nuOut) > 0)
                {
                    hTri.append(t);
                    hEdge.append(i);
                    hOpp.append(d);
                    hWeight.append(triWeight()[s]);
                    wSum += triWeight()[s];
                }
            }

            if (hTri.size() > start)
            {
                for (label h = start; h < hTri.size(); ++h)
                {
                    hWeight[h] /= wSum;
                }
            }
            else if (clampedRotation_ && clamped()[a] && clamped()[b])
            {
                hTri.append(t);
                hEdge.append(i);
                hOpp.append(-1);
                hWeight.append(1);
                ++nGhost;
            }
            else
            {
                ++nFree;
            }
        }
    }

    hTri_.transfer(hTri);
    hEdge_.transfer(hEdge);
    hOpp_.transfer(hOpp);
    hWeight_.transfer(hWeight);

    hGrad_.setSize(hTri_.size());
    hTheta0_.setSize(hTri_.size(), 0);
    forAll(hTri_, h)
    {
        hTheta0_[h] = hingeAngle(h, X, hGrad_[h]);
    }
    Theta_.setSize(3*nTri, 0);
    ThetaDot_.setSize(3*nTri, 0);
    M_.setSize(3*nTri, 0);

    const label nFaces = max(triFace()) + 1;
    fA_.setSize(nFaces, 0);
    forAll(tris, t)
    {
        fA_[triFace()[t]] += triWeight()[t]*triA0()[t];
    }
    fOwn_.setSize(nFaces, false);
    forAll(hOpp_, h)
    {
        if (hOpp_[h] < 0)
        {
            fOwn_[triFace()[hTri_[h]]] = true;
        }
    }

    // The bending element of every face: its triangles, their hinges and
    // the nodes of both
    {
        List<DynamicList<label>> fTris(nFaces);
        forAll(tris, t)
        {
            fTris[triFace()[t]].append(t);
        }
        List<DynamicList<label>> fHinges(nFaces);
        forAll(hTri_, h)
        {
            fHinges[triFace()[hTri_[h]]].append(h);
        }
        fTris_.setSize(nFaces);
        fHinges_.setSize(nFaces);
        fNodes_.setSize(nFaces);
        hLocal_.setSize(hTri_.size());
        forAll(fTris, f)
        {
            fTris_[f].transfer(fTris[f]);
            fHinges_[f].transfer(fHinges[f]);

            Map<label> local;
            DynamicList<label> nodes;
            auto localLabel = [&](const label p) -> label
            {
                if (p < 0) return -1;
                const auto iter = local.cfind(p);
                if (iter.found()) return *iter;
                local.insert(p, nodes.size());
                nodes.append(p);
                return nodes.size() - 1;
            };
            for (const label t : fTris_[f])
            {
                for (const label p : tris[t])
                {
                    localLabel(p);
                }
            }
            for (const label h : fHinges_[f])
            {
                const FixedList<label, 3>& tp = tris[hTri_[h]];
                const label i = hEdge_[h];
                hLocal_[h][0] = localLabel(tp[(i + 1) % 3]);
                hLocal_[h][1] = localLabel(tp[(i + 2) % 3]);
                hLocal_[h][2] = localLabel(tp[i]);
                hLocal_[h][3] = localLabel(hOpp_[h]);
            }
            fNodes_[f].transfer(nodes);
        }
    }

    tKappa_.setSize(nTri);
    fKappa_.setSize(nFaces, Zero);
    tKappaDot_.setSize(nTri);
    tC_.setSize(nTri);
    tEdot_.setSize(nTri);
    tI_.setSize(nTri, 0);
    tM_.setSize(nTri, Zero);

    const dictionary coeffs(dict.subOrEmptyDict(typeName + "Coeffs"));
    Info<< "    " << typeName << "Coeffs { clampedEdges "
        << (clampedRotation_ ? "clamped" : "simplySupported")
        << (coeffs.found("clampedEdges") ? "" : " (default)")
        << "; }" << nl
        << "    bending hinges: " << hTri_.size() - nGhost << " interior, "
        << nGhost << " clamped edges (ghost), " << nFree
        << " free or simply supported edges" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sheetBendings::basicShellTriangle::faceForces
(
    const label f,
    const pointField& x,
    const vectorField& v,
    List<vector>& fe,
    scalar& W,
    scalar& P
) const
{
    const List<FixedList<label, 3>>& tris = triPoints();
    const labelList& ft = fTris_[f];
    const labelList& fh = fHinges_[f];

    // Rotations across the edges and their rates
    for (const label t : ft)
    {
        for (label i = 0; i < 3; ++i)
        {
            Theta_[3*t + i] = 0;
            ThetaDot_[3*t + i] = 0;
        }
    }
    for (const label h : fh)
    {
        FixedList<vector, 4>& g = hGrad_[h];
        const scalar theta = hingeAngle(h, x, g);
        const FixedList<label, 3>& tp = tris[hTri_[h]];
        const label i = hEdge_[h];
        scalar thetaDot =
            (g[0] & v[tp[(i + 1) % 3]])
          + (g[1] & v[tp[(i + 2) % 3]])
          + (g[2] & v[tp[i]]);
        if (hOpp_[h] >= 0)
        {
            thetaDot += g[3] & v[hOpp_[h]];
        }
        const label k = 3*hTri_[h] + i;
        Theta_[k] += hWeight_[h]*(theta - hTheta0_[h]);
        ThetaDot_[k] += hWeight_[h]*thetaDot;
    }

    // Curvature of every triangle; the face's: their area-weighted mean
    // (a quad's four triangles: the mean passes the constant-curvature
    // patch test, twist included, which each triangle alone does not)
    symmTensor2D fKappa(Zero);
    symmTensor2D fKappaDot(Zero);
    symmTensor2D fC(Zero);
    symmTensor2D fEdot(Zero);
    scalar fI = 0;
    for (const label t : ft)
    {
        symmTensor2D kappa(Zero);
        symmTensor2D kappaDot(Zero);
        for (label i = 0; i < 3; ++i)
        {
            kappa += Theta_[3*t + i]*B_[3*t + i];
            kappaDot += ThetaDot_[3*t + i]*B_[3*t + i];
        }

        const FixedList<label, 3>& tp = tris[t];
        vector g1, g2;
        symmTensor2D C, Edot;
        triangleStrain
        (
            t, x[tp[0]], x[tp[1]], x[tp[2]], v[tp[0]], v[tp[1]], v[tp[2]],
            g1, g2, C, Edot
        );

        tKappa_[t] = kappa;
        tKappaDot_[t] = kappaDot;
        tC_[t] = C;
        tEdot_[t] = Edot;
        tI_[t] = thicknessCube(t, C)/12;
        const scalar wA = triWeight()[t]*triA0()[t]/fA_[f];
        fKappa += wA*kappa;
        fKappaDot += wA*kappaDot;
        fC += wA*C;
        fEdot += wA*Edot;
        fI += wA*tI_[t];
    }

    fKappa_[f] = fKappa;

    if (!fOwn_[f])
    {
        symmTensor2D me, mv;
        moments
        (
            f, fC, fEdot, fI, Foam::cbrt(12*fI), fKappa, fKappaDot, me, mv
        );
        W += 0.5*fA_[f]*ddot(me, fKappa);
        P += fA_[f]*ddot(mv, fKappaDot);
        for (const label t : ft)
        {
            tM_[t] = me + mv;
        }
    }
    else
    {
        // A face on a clamped edge: its triangles' own moments
        for (const label t : ft)
        {
            symmTensor2D me, mv;
            moments
            (
                f, tC_[t], tEdot_[t], tI_[t], Foam::cbrt(12*tI_[t]),
                tKappa_[t], tKappaDot_[t], me, mv
            );
            const scalar wA = triWeight()[t]*triA0()[t];
            W += 0.5*wA*ddot(me, tKappa_[t]);
            P += wA*ddot(mv, tKappaDot_[t]);
            tM_[t] = me + mv;
        }
    }

    // Edge moments: d W/d Theta_i = w A m:(2 A/l_i) G_i G_i
    for (const label t : ft)
    {
        const scalar wA = triWeight()[t]*triA0()[t];
        for (label i = 0; i < 3; ++i)
        {
            M_[3*t + i] = wA*ddot(tM_[t], B_[3*t + i]);
        }
    }

    // Forces M dtheta/dx on the nodes of every hinge
    fe.setSize(fNodes_[f].size());
    fe = Zero;
    for (const label h : fh)
    {
        const FixedList<vector, 4>& g = hGrad_[h];
        const FixedList<label, 4>& hl = hLocal_[h];
        const scalar Mh = hWeight_[h]*M_[3*hTri_[h] + hEdge_[h]];
        fe[hl[0]] += Mh*g[0];
        fe[hl[1]] += Mh*g[1];
        fe[hl[2]] += Mh*g[2];
        if (hl[3] >= 0)
        {
            fe[hl[3]] += Mh*g[3];
        }
    }
}


// ************************************************************************* //
