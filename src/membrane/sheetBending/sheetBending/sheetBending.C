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

#include "sheetBending.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(sheetBending, 0);
    defineRunTimeSelectionTable(sheetBending, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sheetBending::sheetBending
(
    const dictionary&,
    const membraneSheet& sheet
)
:
    sheet_(sheet),
    eps_(1e-6),
    fLayerE_(sheet.aMesh_.nFaces(), 1),
    fLayerV_(sheet.aMesh_.nFaces(), 1)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::sheetBending::thicknessCube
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


void Foam::sheetBending::moments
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


void Foam::sheetBending::layerWeights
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


Foam::scalar Foam::sheetBending::beamDeltaT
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


void Foam::sheetBending::differenceTangents
(
    const labelListList& elementNodes,
    const scalarField& size,
    const std::function
    <
        void(const label, const pointField&, const vectorField&, List<vector>&)
    >& elementForces,
    const pointField& x,
    const vectorField& v,
    const scalar dvdx,
    const std::function
    <
        void(const labelUList&, const scalarSquareMatrix&)
    >& Kt
) const
{
    // Central differences of the element force, as the membrane
    // triangles': O(eps^2), Newton quadratic down to about eps^2 relative
    const scalar eps = 1e-6;

    pointField xw(x);
    vectorField vw(v);
    List<vector> fp, fm;

    forAll(elementNodes, e)
    {
        const labelList& nodes = elementNodes[e];
        const label n = nodes.size();
        scalarSquareMatrix Ke(3*n, Zero);
        const scalar h = eps*size[e];

        forAll(nodes, b)
        {
            const label pb = nodes[b];
            for (direction j = 0; j < 3; ++j)
            {
                const scalar x0 = xw[pb][j];
                const scalar v0 = vw[pb][j];

                xw[pb][j] = x0 + h;
                vw[pb][j] = v0 + dvdx*h;
                elementForces(e, xw, vw, fp);

                xw[pb][j] = x0 - h;
                vw[pb][j] = v0 - dvdx*h;
                elementForces(e, xw, vw, fm);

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


// ************************************************************************* //
