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

#include "quadraticFit.H"
#include "DynamicList.H"
#include "Map.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace sheetBendings
{
    defineTypeNameAndDebug(quadraticFit, 0);
    addToRunTimeSelectionTable(sheetBending, quadraticFit, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

inline Foam::vector Foam::sheetBendings::quadraticFit::termPoint
(
    const label f,
    const label k,
    const UList<vector>& x
) const
{
    const vector& xk = x[fNodes_[f][fTermNode_[f][k]]];
    const label m = fTermMirror_[f][k];
    return (m < 0 ? xk : (mM_[m] & xk) + mB_[m]);
}


Foam::vector Foam::sheetBendings::quadraticFit::faceNormal
(
    const label f,
    const pointField& x,
    scalar& N
) const
{
    vector Nv(Zero);
    for (const label t : fTris_[f])
    {
        const FixedList<label, 3>& tp = triPoints()[t];
        Nv += (0.5*triWeight()[t])
            *((x[tp[1]] - x[tp[0]]) ^ (x[tp[2]] - x[tp[0]]));
    }
    N = max(mag(Nv), VSMALL);
    return Nv/N;
}


void Foam::sheetBendings::quadraticFit::fit
(
    const label f,
    const List<point>& Xt
)
{
    const label n = Xt.size();
    // The centroid of the face's own nodes (the first terms)
    const label nOwn = aMesh().patch().localFaces()[f].size();
    point Xc(Zero);
    for (label k = 0; k < nOwn; ++k)
    {
        Xc += Xt[k]/nOwn;
    }
    const vector& E1 = faceE1()[f];
    const vector& E2 = faceE2()[f];
    const scalar hf = Foam::sqrt(fA_[f]);

    // The columns 1, X, Y, X^2/2, XY, Y^2/2 in units of the face size
    List<scalarField> P(6, scalarField(n));
    forAll(Xt, k)
    {
        const scalar a = ((Xt[k] - Xc) & E1)/hf;
        const scalar b = ((Xt[k] - Xc) & E2)/hf;
        P[0][k] = 1;
        P[1][k] = a;
        P[2][k] = b;
        P[3][k] = 0.5*a*a;
        P[4][k] = a*b;
        P[5][k] = 0.5*b*b;
    }

    // Modified Gram-Schmidt (twice) over the columns in order; a column
    // within 1e-6 of the span of the accepted ones is not determined
    List<scalarField> Q;
    labelList col;
    scalarSquareMatrix R(6, Zero);
    for (label j = 0; j < 6; ++j)
    {
        scalarField q(P[j]);
        const scalar q0 = Foam::sqrt(sum(sqr(q)));
        scalarField r(Q.size(), 0);
        for (label pass = 0; pass < 2; ++pass)
        {
            forAll(Q, i)
            {
                const scalar rij = sum(Q[i]*q);
                r[i] += rij;
                q -= rij*Q[i];
            }
        }
        const scalar qn = Foam::sqrt(sum(sqr(q)));
        if (qn > 1e-6*q0)
        {
            const label a = Q.size();
            forAll(r, i)
            {
                R(i, a) = r[i];
            }
            R(a, a) = qn;
            Q.append(scalarField(q/qn));
            col.append(j);
        }
        else if (j < 3)
        {
            FatalErrorInFunction
                << "The patch of face " << f << " (" << n << " nodes) does"
                << " not determine a plane: degenerate mesh"
                << exit(FatalError);
        }
    }

    // c = R^-1 Q^T f: the rows of R^-1 Q^T by back substitution
    const label m = Q.size();
    List<scalarField> Y(m, scalarField(n, 0));
    for (label a = m - 1; a >= 0; --a)
    {
        Y[a] = Q[a];
        for (label b = a + 1; b < m; ++b)
        {
            Y[a] -= R(a, b)*Y[b];
        }
        Y[a] /= R(a, a);
    }

    fQ_[f] = Q;

    List<symmTensor2D>& W = fTermW_[f];
    W.setSize(n, Zero);
    const scalar s = 1/sqr(hf);
    forAll(col, a)
    {
        forAll(W, k)
        {
            if (col[a] == 3) W[k].xx() = s*Y[a][k];
            if (col[a] == 4) W[k].xy() = s*Y[a][k];
            if (col[a] == 5) W[k].yy() = s*Y[a][k];
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetBendings::quadraticFit::quadraticFit
(
    const dictionary& dict,
    const membraneSheet& sheet
)
:
    faceBending(dict, sheet),
    simplySupported_(simplySupported(dict, typeName)),
    stabilisation_(1)
{
    // The ghosts of the clamped edges are mirrored about the edges'
    // reference planes: clamps that move would leave them behind
    if (dict.found("clampedStretch"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry clampedStretch of " << dict.name() << " moves the"
            << " clamped nodes; bending " << typeName << " mirrors its"
            << " clamped-edge ghosts about the edges' reference positions"
            << " (use bending basicShellTriangle, or no clampedStretch)"
            << exit(FatalIOError);
    }

    const dictionary coeffs(dict.subOrEmptyDict(typeName + "Coeffs"));
    stabilisation_ = coeffs.getOrDefault<scalar>("stabilisation", 1);
    if (!(stabilisation_ >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry stabilisation " << stabilisation_ << " of "
            << typeName << "Coeffs in " << dict.name()
            << ": a non-negative number expected" << exit(FatalIOError);
    }

    const List<FixedList<label, 3>>& tris = triPoints();
    const pointField& X = X0();
    const faceList& faces = aMesh().patch().localFaces();
    const labelListList& faceEdges = aMesh().patch().faceEdges();
    const labelListList& edgeFaces = aMesh().patch().edgeFaces();
    const edgeList& edges = aMesh().patch().edges();
    const label nFaces = faces.size();

    fA_.setSize(nFaces, 0);
    {
        List<DynamicList<label>> fTris(nFaces);
        forAll(tris, t)
        {
            fTris[triFace()[t]].append(t);
            fA_[triFace()[t]] += triWeight()[t]*triA0()[t];
        }
        fTris_.setSize(nFaces);
        forAll(fTris, f)
        {
            fTris_[f].transfer(fTris[f]);
        }
    }

    fNodes_.setSize(nFaces);
    fTermNode_.setSize(nFaces);
    fTermW_.setSize(nFaces);
    fTermMirror_.setSize(nFaces);
    fQ_.setSize(nFaces);
    fR0_.setSize(nFaces);
    fKappa0_.setSize(nFaces, Zero);
    fKappa_.setSize(nFaces, Zero);
    tLocal_.setSize(tris.size());

    DynamicList<tensor> mM;
    DynamicList<vector> mB;
    label nGhostEdges = 0;
    label nFreeEdges = 0;
    label nDropped = 0;

    forAll(faces, f)
    {
        const face& fp = faces[f];
        Map<label> local;
        DynamicList<label> nodes;
        DynamicList<label> termNode;
        DynamicList<label> termMirror;
        DynamicList<point> Xt;
        auto addNode = [&](const label p)
        {
            if (!local.found(p))
            {
                local.insert(p, nodes.size());
                termNode.append(nodes.size());
                termMirror.append(-1);
                Xt.append(X[p]);
                nodes.append(p);
            }
        };
        for (const label p : fp)
        {
            addNode(p);
        }

        for (const label e : faceEdges[f])
        {
            const labelList& ef = edgeFaces[e];
            const edge& ed = edges[e];
            if (ef.size() > 1)
            {
                for (const label g : ef)
                {
                    if (g != f)
                    {
                        for (const label p : faces[g])
                        {
                            addNode(p);
                        }
                    }
                }
            }
            else if (clamped()[ed.first()] && clamped()[ed.second()])
            {
                // Ghosts: the face's nodes off the edge, mirrored
                const point& Xa = X[ed.first()];
                const vector eHat =
                    (X[ed.second()] - Xa)/mag(X[ed.second()] - Xa);
                vector nu = faceN()[f] ^ eHat;
                nu -= (nu & eHat)*eHat;
                nu /= mag(nu);
                tensor M = tensor(I) - 2*(nu*nu);
                if (simplySupported_)
                {
                    const vector N = eHat ^ nu;
                    M -= 2*(N*N);
                }
                const label mi = mM.size();
                mM.append(M);
                mB.append(Xa - (M & Xa));
                for (const label p : fp)
                {
                    if (p != ed.first() && p != ed.second())
                    {
                        termNode.append(local[p]);
                        termMirror.append(mi);
                        Xt.append((M & X[p]) + mB[mi]);
                    }
                }
                ++nGhostEdges;
            }
            else
            {
                ++nFreeEdges;
            }
        }

        fNodes_[f].transfer(nodes);
        fTermNode_[f].transfer(termNode);
        fTermMirror_[f].transfer(termMirror);

        for (const label t : fTris_[f])
        {
            for (label i = 0; i < 3; ++i)
            {
                tLocal_[t][i] = local[tris[t][i]];
            }
        }

        fit(f, Xt);
        {
            bool xx = false, xy = false, yy = false;
            for (const symmTensor2D& W : fTermW_[f])
            {
                xx = xx || W.xx() != 0;
                xy = xy || W.xy() != 0;
                yy = yy || W.yy() != 0;
            }
            nDropped += label(!xx) + label(!xy) + label(!yy);
        }
    }

    mM_.transfer(mM);
    mB_.transfer(mB);

    // The reference curvature
    forAll(faces, f)
    {
        scalar N;
        const vector n = faceNormal(f, X, N);
        symmTensor2D k(Zero);
        forAll(fTermW_[f], k2)
        {
            k += (n & termPoint(f, k2, X))*fTermW_[f][k2];
        }
        fKappa0_[f] = k;

        const label nt = fTermW_[f].size();
        List<vector> Xt(nt);
        forAll(Xt, k2)
        {
            Xt[k2] = termPoint(f, k2, X);
        }
        fR0_[f].setSize(nt);
        forAll(Xt, k2)
        {
            vector rho = Xt[k2];
            for (const scalarField& q : fQ_[f])
            {
                vector qx(Zero);
                forAll(q, j)
                {
                    qx += q[j]*Xt[j];
                }
                rho -= q[k2]*qx;
            }
            fR0_[f][k2] = n & rho;
        }
    }

    Info<< "    " << typeName << "Coeffs { clampedEdges "
        << (simplySupported_ ? "simplySupported" : "clamped")
        << (coeffs.found("clampedEdges") ? "" : " (default)")
        << "; stabilisation " << stabilisation_
        << (coeffs.found("stabilisation") ? "" : " (default)")
        << "; }" << nl
        << "    bending fit: " << nGhostEdges << " clamped edges (ghosts), "
        << nFreeEdges << " free edges, " << nDropped
        << " curvature terms not determined (dropped)" << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sheetBendings::quadraticFit::faceForces
(
    const label f,
    const pointField& x,
    const vectorField& v,
    List<vector>& fe,
    scalar& W,
    scalar& P
) const
{
    const List<symmTensor2D>& Wt = fTermW_[f];
    const List<FixedList<label, 3>>& tris = triPoints();

    scalar Nm;
    const vector n = faceNormal(f, x, Nm);

    // s_ab = sum_k W_k,ab x_k and the rate of the fit's part n . W_k v_k
    vector sxx(Zero), sxy(Zero), syy(Zero);
    symmTensor2D kappaDot(Zero);
    forAll(Wt, k)
    {
        const vector xk = termPoint(f, k, x);
        sxx += Wt[k].xx()*xk;
        sxy += Wt[k].xy()*xk;
        syy += Wt[k].yy()*xk;
        const vector& vk = v[fNodes_[f][fTermNode_[f][k]]];
        const label m = fTermMirror_[f][k];
        kappaDot += (n & (m < 0 ? vk : (mM_[m] & vk)))*Wt[k];
    }
    const symmTensor2D kappa =
        symmTensor2D(n & sxx, n & sxy, n & syy) - fKappa0_[f];

    // The variation of the normal: d(n.s) = p . dN, p = (I - nn) s/|N|,
    // dN/dx_i . p = w/2 (x_i+1 - x_i-1) ^ p of every triangle
    const vector pxx = (sxx - (n & sxx)*n)/Nm;
    const vector pxy = (sxy - (n & sxy)*n)/Nm;
    const vector pyy = (syy - (n & syy)*n)/Nm;

    symmTensor2D C(Zero), Edot(Zero);
    scalar I = 0;
    for (const label t : fTris_[f])
    {
        const FixedList<label, 3>& tp = tris[t];
        const scalar w = 0.5*triWeight()[t];
        for (label i = 0; i < 3; ++i)
        {
            const vector d = w*(x[tp[(i + 1) % 3]] - x[tp[(i + 2) % 3]]);
            const vector& vi = v[tp[i]];
            kappaDot.xx() += vi & (d ^ pxx);
            kappaDot.xy() += vi & (d ^ pxy);
            kappaDot.yy() += vi & (d ^ pyy);
        }

        vector g1, g2;
        symmTensor2D Ct, Edott;
        triangleStrain
        (
            t, x[tp[0]], x[tp[1]], x[tp[2]], v[tp[0]], v[tp[1]], v[tp[2]],
            g1, g2, Ct, Edott
        );
        const scalar wA = triWeight()[t]*triA0()[t]/fA_[f];
        C += wA*Ct;
        Edot += wA*Edott;
        I += wA*thicknessCube(t, Ct)/12;
    }

    fKappa_[f] = kappa;

    symmTensor2D me, mv;
    moments(f, C, Edot, I, Foam::cbrt(12*I), kappa, kappaDot, me, mv);
    W += 0.5*fA_[f]*ddot(me, kappa);
    P += fA_[f]*ddot(mv, kappaDot);

    // The residual of the fit (zero for every quadratic mid-surface):
    // energy S_e/2 sum r_k^2, power S_v sum rDot_k^2, S = stabilisation
    // D/A with the rigidities of the moments (elastic: wave modulus,
    // viscous: 4 x rest viscosity, times h0 h^2/12)
    const label nt = Wt.size();
    scalarField gs(nt, 0);
    vector qs(Zero);
    if (stabilisation_ > 0)
    {
        const membraneLaw& law = sheet_.law();
        const membraneLaw::facePoint lp = lawPoint(f);
        const scalar Se =
            stabilisation_*fLayerE_[f]*max(law.waveModulus(lp, 1, 1), 0)
           *I/fA_[f];
        const scalar Sv =
            stabilisation_*fLayerV_[f]*4*law.restViscosity(lp)*I/fA_[f];

        List<vector> y(nt), u(nt);
        forAll(Wt, k)
        {
            y[k] = termPoint(f, k, x);
            const vector& vk = v[fNodes_[f][fTermNode_[f][k]]];
            const label m = fTermMirror_[f][k];
            u[k] = (m < 0 ? vk : (mM_[m] & vk));
        }
        List<vector> rho(y), rhoDot(u);
        for (const scalarField& q : fQ_[f])
        {
            vector qy(Zero), qu(Zero);
            forAll(q, j)
            {
                qy += q[j]*y[j];
                qu += q[j]*u[j];
            }
            forAll(rho, k)
            {
                rho[k] -= q[k]*qy;
                rhoDot[k] -= q[k]*qu;
            }
        }

        // The rate of the normal
        vector NDot(Zero);
        for (const label t : fTris_[f])
        {
            const FixedList<label, 3>& tp = tris[t];
            NDot += (0.5*triWeight()[t])
               *(
                    ((v[tp[1]] - v[tp[0]]) ^ (x[tp[2]] - x[tp[0]]))
                  + ((x[tp[1]] - x[tp[0]]) ^ (v[tp[2]] - v[tp[0]]))
                );
        }
        const vector nDot = (NDot - (n & NDot)*n)/Nm;

        forAll(rho, k)
        {
            const scalar r = (n & rho[k]) - fR0_[f][k];
            const scalar rDot = (n & rhoDot[k]) + (nDot & rho[k]);
            W += 0.5*Se*sqr(r);
            P += Sv*sqr(rDot);
            gs[k] = Se*r + Sv*rDot;
            qs += gs[k]*rho[k];
        }

        // (I - Q Q^T) gs: the residual's gradient is symmetric
        scalarField g0(gs);
        for (const scalarField& q : fQ_[f])
        {
            const scalar qg = sum(q*g0);
            gs -= qg*q;
        }
        qs = (qs - (n & qs)*n)/Nm;
    }

    // Forces A m:d kappa/dx: the fit's part and the normal's
    const symmTensor2D mu = fA_[f]*(me + mv);
    fe.setSize(fNodes_[f].size());
    fe = Zero;
    forAll(Wt, k)
    {
        const scalar g = ddot(mu, Wt[k]) + gs[k];
        const label m = fTermMirror_[f][k];
        fe[fTermNode_[f][k]] += g*(m < 0 ? n : (mM_[m].T() & n));
    }
    const vector q = mu.xx()*pxx + 2*mu.xy()*pxy + mu.yy()*pyy + qs;
    for (const label t : fTris_[f])
    {
        const FixedList<label, 3>& tp = tris[t];
        const scalar w = 0.5*triWeight()[t];
        for (label i = 0; i < 3; ++i)
        {
            const vector d = w*(x[tp[(i + 1) % 3]] - x[tp[(i + 2) % 3]]);
            fe[tLocal_[t][i]] += d ^ q;
        }
    }
}


// ************************************************************************* //
