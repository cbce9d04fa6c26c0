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
    const label t
) const
{
    const symmTensor2D& C = triC()[t];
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

    // The implicit schemes' tangent is the membrane triangles': without
    // the bending part their Newton iteration has no out-of-plane
    // stiffness on a flat sheet
    const entry* integration = dict.findEntry("integration");
    if
    (
        integration
     && !(
            integration->isStream()
         && integration->stream().size() == 1
         && integration->stream()[0].isWord()
         && integration->stream()[0].wordToken() == "explicit"
        )
    )
    {
        FatalIOErrorInFunction(dict)
            << "Entry bending " << typeName << " of " << dict.name()
            << " needs integration explicit: the implicit schemes do not "
            << "have the bending tangent yet" << exit(FatalIOError);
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
    fKappa_.setSize(nFaces);
    fKappaDot_.setSize(nFaces);
    fC_.setSize(nFaces);
    fEdot_.setSize(nFaces);
    fI_.setSize(nFaces);
    fM_.setSize(nFaces);
    fOwn_.setSize(nFaces, false);
    forAll(hOpp_, h)
    {
        if (hOpp_[h] < 0)
        {
            fOwn_[triFace()[hTri_[h]]] = true;
        }
    }
    tKappa_.setSize(nTri);
    tKappaDot_.setSize(nTri);
    tC_.setSize(nTri);
    tEdot_.setSize(nTri);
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

void Foam::sheetBendings::basicShellTriangle::addForces
(
    const pointField& x,
    const vectorField& v,
    vectorField& fInt,
    scalar& W,
    scalar& P
) const
{
    const List<FixedList<label, 3>>& tris = triPoints();

    // Rotations across the edges and their rates
    Theta_ = 0;
    ThetaDot_ = 0;
    forAll(hTri_, h)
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
    fKappa_ = Zero;
    fKappaDot_ = Zero;
    fC_ = Zero;
    fEdot_ = Zero;
    fI_ = 0;
    forAll(tris, t)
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

        const label f = triFace()[t];
        tKappa_[t] = kappa;
        tKappaDot_[t] = kappaDot;
        tC_[t] = C;
        tEdot_[t] = Edot;
        const scalar wA = triWeight()[t]*triA0()[t]/fA_[f];
        fKappa_[f] += wA*kappa;
        fKappaDot_[f] += wA*kappaDot;
        fC_[f] += wA*C;
        fEdot_[f] += wA*Edot;
        fI_[f] += wA*thicknessCube(t)/12;
    }

    forAll(fA_, f)
    {
        if (fOwn_[f])
        {
            continue;
        }
        symmTensor2D me, mv;
        moments
        (
            f, fC_[f], fEdot_[f], fI_[f], Foam::cbrt(12*fI_[f]),
            fKappa_[f], fKappaDot_[f], me, mv
        );
        W += 0.5*fA_[f]*ddot(me, fKappa_[f]);
        P += fA_[f]*ddot(mv, fKappaDot_[f]);
        fM_[f] = me + mv;
    }

    // The triangles of the faces on a clamped edge
    forAll(tris, t)
    {
        const label f = triFace()[t];
        if (!fOwn_[f])
        {
            continue;
        }
        const scalar I = thicknessCube(t)/12;
        symmTensor2D me, mv;
        moments
        (
            f, tC_[t], tEdot_[t], I, Foam::cbrt(12*I),
            tKappa_[t], tKappaDot_[t], me, mv
        );
        const scalar wA = triWeight()[t]*triA0()[t];
        W += 0.5*wA*ddot(me, tKappa_[t]);
        P += wA*ddot(mv, tKappaDot_[t]);
        tM_[t] = me + mv;
    }

    // Edge moments: d W/d Theta_i = w A m:(2 A/l_i) G_i G_i
    forAll(tris, t)
    {
        const scalar wA = triWeight()[t]*triA0()[t];
        const label f = triFace()[t];
        const symmTensor2D& m = fOwn_[f] ? tM_[t] : fM_[f];
        for (label i = 0; i < 3; ++i)
        {
            M_[3*t + i] = wA*ddot(m, B_[3*t + i]);
        }
    }

    // Forces M dtheta/dx on the nodes of every hinge
    forAll(hTri_, h)
    {
        const FixedList<vector, 4>& g = hGrad_[h];
        const FixedList<label, 3>& tp = tris[hTri_[h]];
        const label i = hEdge_[h];
        const scalar Mh = hWeight_[h]*M_[3*hTri_[h] + i];
        fInt[tp[(i + 1) % 3]] += Mh*g[0];
        fInt[tp[(i + 2) % 3]] += Mh*g[1];
        fInt[tp[i]] += Mh*g[2];
        if (hOpp_[h] >= 0)
        {
            fInt[hOpp_[h]] += Mh*g[3];
        }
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

    const scalar I = thicknessCube(t)/12;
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
