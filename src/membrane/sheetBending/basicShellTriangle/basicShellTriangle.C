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


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A:B of two in-plane symmetric tensors
inline Foam::scalar ddot
(
    const Foam::symmTensor2D& A,
    const Foam::symmTensor2D& B
)
{
    return A.xx()*B.xx() + 2*A.xy()*B.xy() + A.yy()*B.yy();
}

} // End anonymous namespace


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


Foam::scalar Foam::sheetBendings::basicShellTriangle::thicknessCube
(
    const label t,
    const symmTensor2D& C
) const
{
    const scalar detC = max(C.xx()*C.yy() - sqr(C.xy()), VSMALL);
    const scalar h0 = triH0()[t];
    const scalar J = lawPoint(triFace()[t]).J;

    // h0 h^2, h = J h0/sqrt(det C) the current thickness
    return h0*sqr(J*h0)/detC;
}


void Foam::sheetBendings::basicShellTriangle::moments
(
    const label facei,
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const scalar I,
    const scalar h,
    const symmTensor2D& kappa,
    const symmTensor2D& kappaDot,
    symmTensor2D& me,
    symmTensor2D& mv
) const
{
    me = Zero;
    mv = Zero;

    const membraneLaw& law = sheet_.law();
    const membraneLaw::facePoint fp = lawPoint(facei);
    membraneLaw::response rp, rm;

    // Elastic: S(E + z kappa) through the thickness, linearised
    const scalar k = Foam::sqrt(ddot(kappa, kappa));
    if (k > VSMALL && law.waveModulus(fp, 1, 1) > 0)
    {
        const symmTensor2D dC = (2*eps_/k)*kappa;
        law.bendingStress(C + dC, Edot, fp, rp);
        law.bendingStress(C - dC, Edot, fp, rm);
        me = (fLayerE_[facei]*I*k/(2*eps_))*(rp.S - rm.S);
    }

    // Viscous: S(Edot + z kappaDot), linearised about the membrane's
    // rate (or the bending rate h/2 |kappaDot| at the surfaces)
    const scalar kd = Foam::sqrt(ddot(kappaDot, kappaDot));
    if (kd > VSMALL && law.restViscosity(fp) > 0)
    {
        const scalar rate = max(Foam::sqrt(ddot(Edot, Edot)), 0.5*h*kd);
        const scalar de = eps_*max(rate, VSMALL);
        const symmTensor2D dE = (de/kd)*kappaDot;
        law.bendingStress(C, Edot + dE, fp, rp);
        law.bendingStress(C, Edot - dE, fp, rm);
        mv = (fLayerV_[facei]*I*kd/(2*de))*(rp.S - rm.S);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetBendings::basicShellTriangle::basicShellTriangle
(
    const dictionary& dict,
    const membraneSheet& sheet
)
:
    sheetBending(dict, sheet),
    clampedRotation_(true),
    eps_(1e-6)
{
    const dictionary coeffs(dict.subOrEmptyDict(typeName + "Coeffs"));
    const word clampedEdges
    (
        coeffs.getOrDefault<word>("clampedEdges", "clamped")
    );
    if (clampedEdges == "simplySupported")
    {
        clampedRotation_ = false;
    }
    else if (clampedEdges != "clamped")
    {
        FatalIOErrorInFunction(dict)
            << "Entry clampedEdges " << clampedEdges << " of "
            << typeName << "Coeffs in " << dict.name()
            << ": clamped or simplySupported expected"
            << exit(FatalIOError);
    }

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
    fLayerE_.setSize(nFaces, 1);
    fLayerV_.setSize(nFaces, 1);

    Info<< "    " << typeName << "Coeffs { clampedEdges "
        << clampedEdges << (coeffs.found("clampedEdges") ? "" : " (default)")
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


void Foam::sheetBendings::basicShellTriangle::addForces
(
    const pointField& x,
    const vectorField& v,
    vectorField& fInt,
    scalar& W,
    scalar& P
) const
{
    List<vector> fe;
    forAll(fNodes_, f)
    {
        faceForces(f, x, v, fe, W, P);
        const labelList& nodes = fNodes_[f];
        forAll(nodes, a)
        {
            fInt[nodes[a]] += fe[a];
        }
    }
}


Foam::List<Foam::symmTensor2D>
Foam::sheetBendings::basicShellTriangle::faceCurvature
(
    const pointField& x
) const
{
    vectorField f(x.size(), Zero);
    scalar W = 0, P = 0;
    addForces(x, vectorField(x.size(), Zero), f, W, P);
    return fKappa_;
}


void Foam::sheetBendings::basicShellTriangle::tangents
(
    const pointField& x,
    const vectorField& v,
    const scalar dvdx,
    const tangentFunction& Kt
) const
{
    // Central differences of the element force, as the membrane
    // triangles': O(eps^2), Newton quadratic down to about eps^2 relative
    const scalar eps = 1e-6;

    pointField xw(x);
    vectorField vw(v);
    List<vector> fp, fm;
    scalar W = 0, P = 0;

    forAll(fNodes_, f)
    {
        const labelList& nodes = fNodes_[f];
        const label n = nodes.size();
        scalarSquareMatrix Ke(3*n, Zero);
        const scalar h = eps*Foam::sqrt(fA_[f]);

        forAll(nodes, b)
        {
            const label pb = nodes[b];
            for (direction j = 0; j < 3; ++j)
            {
                const scalar x0 = xw[pb][j];
                const scalar v0 = vw[pb][j];

                xw[pb][j] = x0 + h;
                vw[pb][j] = v0 + dvdx*h;
                faceForces(f, xw, vw, fp, W, P);

                xw[pb][j] = x0 - h;
                vw[pb][j] = v0 - dvdx*h;
                faceForces(f, xw, vw, fm, W, P);

                xw[pb][j] = x0;
                vw[pb][j] = v0;

                for (label a = 0; a < n; ++a)
                {
                    for (direction i = 0; i < 3; ++i)
                    {
                        Ke(3*a + i, 3*b + j) = (fp[a][i] - fm[a][i])/(2*h);
                    }
                }
            }
        }

        Kt(nodes, Ke);
    }
}


void Foam::sheetBendings::basicShellTriangle::setLayers
(
    const scalarField& T,
    const scalarField& X,
    const label N
)
{
    if (N < 2)
    {
        return;
    }

    // Weights int z^2 dz/(h^3/12) of the layers, z/h from 1/2 (+n) down
    scalarField w(N);
    for (label j = 0; j < N; ++j)
    {
        const scalar zt = 0.5 - scalar(j)/N;
        const scalar zb = 0.5 - scalar(j + 1)/N;
        w[j] = 4*(pow3(zt) - pow3(zb));
    }

    const membraneLaw& law = sheet_.law();
    forAll(fLayerE_, f)
    {
        const membraneLaw::facePoint fp = lawPoint(f);
        const scalar Em = law.waveModulus(fp, 1, 1);
        const scalar etam = law.restViscosity(fp);
        scalar E = 0;
        scalar eta = 0;
        for (label j = 0; j < N; ++j)
        {
            membraneLaw::facePoint fj = fp;
            fj.T = T[f*N + j];
            fj.X = X[f*N + j];
            E += w[j]*law.waveModulus(fj, 1, 1);
            eta += w[j]*law.restViscosity(fj);
        }
        fLayerE_[f] = (Em > VSMALL ? E/Em : 1);
        fLayerV_[f] = (etam > VSMALL ? eta/etam : 1);
    }
}


Foam::scalar Foam::sheetBendings::basicShellTriangle::deltaT
(
    const label t,
    const scalar L,
    const scalar c
) const
{
    const membraneLaw& law = sheet_.law();
    const membraneLaw::facePoint fp = lawPoint(triFace()[t]);

    const symmTensor2D& C = triC()[t];
    const scalar m = 0.5*(C.xx() + C.yy());
    const scalar r = Foam::sqrt(sqr(0.5*(C.xx() - C.yy())) + sqr(C.xy()));
    const scalar l1 = Foam::sqrt(m + r);
    const scalar l2 = Foam::sqrt(max(m - r, VSMALL));

    const scalar I = thicknessCube(t, C)/12;
    const scalar rhoH = triRho()[t]*triH0()[t];
    const scalar L2 = sqr(L);

    // The beam's central-difference bound: lambda_max = 16 D/(rho h L^4)
    const label f = triFace()[t];
    const scalar omega =
        4*Foam::sqrt
        (
            max(fLayerE_[f]*law.waveModulus(fp, l1, l2), 0)*I/rhoH
        )/L2;
    const scalar cb = 16*4*fLayerV_[f]*triEta()[t]*I/(rhoH*sqr(L2));

    return 2/(Foam::sqrt(sqr(omega) + sqr(0.5*cb)) + 0.5*cb + VSMALL);
}


// ************************************************************************* //
