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
#include "hyperelasticLaw.H"
#include "viscosityLaw.H"
#include "equationOfState.H"
#include "solidStateModel.H"
#include "coefficients.H"
#include "keywordCheck.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(membraneSheet, 0);
}

const Foam::Enum<Foam::membraneSheet::sheetModelType>
Foam::membraneSheet::sheetModelNames
({
    { sheetModelType::hyperelastic, "hyperelastic" },
    { sheetModelType::viscous, "viscous" },
    { sheetModelType::blend, "blend" },
});

const Foam::Enum<Foam::membraneSheet::thicknessModelType>
Foam::membraneSheet::thicknessModelNames
({
    { thicknessModelType::incompressible, "incompressible" },
    { thicknessModelType::equationOfState, "equationOfState" },
});

const Foam::Enum<Foam::membraneSheet::solidLawType>
Foam::membraneSheet::solidLawNames
({
    { solidLawType::hyperelastic, "hyperelastic" },
    { solidLawType::solidState, "solidState" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Principal stretches l1 >= l2 of a 2D right Cauchy-Green tensor
inline void principalStretches
(
    const Foam::symmTensor2D& C,
    Foam::scalar& l1,
    Foam::scalar& l2
)
{
    using namespace Foam;
    const scalar m = 0.5*(C.xx() + C.yy());
    const scalar r = Foam::sqrt(sqr(0.5*(C.xx() - C.yy())) + sqr(C.xy()));
    l1 = Foam::sqrt(m + r);
    l2 = Foam::sqrt(max(m - r, VSMALL));
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::membraneSheet::findOppositePoints()
{
    const labelList& meshPoints = aMesh_.patch().meshPoints();
    const labelListList& pointPoints = mesh_.pointPoints();

    boolList onSheet(mesh_.nPoints(), false);
    for (const label pointi : meshPoints)
    {
        onSheet[pointi] = true;
    }

    oppositePoint_.setSize(meshPoints.size(), -1);

    forAll(meshPoints, i)
    {
        label nOpposite = 0;
        for (const label pointj : pointPoints[meshPoints[i]])
        {
            if (!onSheet[pointj])
            {
                oppositePoint_[i] = pointj;
                ++nOpposite;
            }
        }

        if (nOpposite != 1)
        {
            FatalErrorInFunction
                << "The volume mesh of the sheet must be one cell thick: "
                << "point " << meshPoints[i] << " of the faMesh patch has "
                << nOpposite << " edges leaving the patch (1 expected)"
                << exit(FatalError);
        }
    }
}


void Foam::membraneSheet::findClamped()
{
    const labelList& meshPoints = aMesh_.patch().meshPoints();
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();

    boolList clampedMeshPoint(mesh_.nPoints(), false);

    const wordList patchNames
    (
        dict_.lookupOrDefault<wordList>("clampedPatches", wordList())
    );

    for (const word& name : patchNames)
    {
        const label patchi = pbm.findPatchID(name);
        if (patchi < 0)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry clampedPatches: no patch " << name
                << " in the volume mesh; patches are " << pbm.names()
                << exit(FatalIOError);
        }
        for (const label pointi : pbm[patchi].meshPoints())
        {
            clampedMeshPoint[pointi] = true;
        }
    }

    const wordList zoneNames
    (
        dict_.lookupOrDefault<wordList>("clampedPointZones", wordList())
    );

    for (const word& name : zoneNames)
    {
        const label zonei = mesh_.pointZones().findZoneID(name);
        if (zonei < 0)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry clampedPointZones: no point zone " << name
                << "; point zones are " << mesh_.pointZones().names()
                << exit(FatalIOError);
        }
        for (const label pointi : mesh_.pointZones()[zonei])
        {
            clampedMeshPoint[pointi] = true;
        }
    }

    clamped_.setSize(meshPoints.size(), false);
    label nClamped = 0;
    forAll(meshPoints, i)
    {
        if (clampedMeshPoint[meshPoints[i]])
        {
            clamped_[i] = true;
            ++nClamped;
        }
    }

    Info<< "Clamped nodes: " << nClamped << " of " << meshPoints.size()
        << endl;

    // An unclamped sheet rests on or hangs from the tools (checked in the
    // constructor, once the tools are read)
    hasClamp_ = (nClamped > 0);
}


void Foam::membraneSheet::makeTriangles(const scalarField& h0)
{
    const faceList& faces = aMesh_.patch().localFaces();
    const vectorField& faceNormals = aMesh_.patch().faceNormals();

    DynamicList<FixedList<label, 3>> tris(4*faces.size());
    DynamicList<label> triFace(4*faces.size());
    DynamicList<scalar> weights(4*faces.size());

    auto addTri =
        [&](const label facei, const label a, const label b, const label c,
            const scalar w)
        {
            FixedList<label, 3> t;
            t[0] = a;
            t[1] = b;
            t[2] = c;
            tris.append(t);
            triFace.append(facei);
            weights.append(w);
        };

    forAll(faces, facei)
    {
        const face& f = faces[facei];
        if (f.size() == 4)
        {
            addTri(facei, f[0], f[1], f[2], 0.5);
            addTri(facei, f[0], f[2], f[3], 0.5);
            addTri(facei, f[0], f[1], f[3], 0.5);
            addTri(facei, f[1], f[2], f[3], 0.5);
        }
        else
        {
            for (label k = 1; k < f.size() - 1; ++k)
            {
                addTri(facei, f[0], f[k], f[k + 1], 1);
            }
        }
    }

    triPoints_.transfer(tris);
    triFace_.transfer(triFace);
    triWeight_.transfer(weights);

    const label nTri = triPoints_.size();
    triA0_.setSize(nTri);
    triH0_.setSize(nTri);
    triGrad_.setSize(nTri);
    triC_.setSize(nTri, symmTensor2D(1, 0, 1));
    triS_.setSize(nTri, symmTensor2D(Zero));
    triEta_.setSize(nTri, 0);

    faceE1_.setSize(faces.size());
    faceE2_.setSize(faces.size());
    faceN_.setSize(faces.size());
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        const vector N = faceNormals[facei];
        vector E1 = X0_[f[1]] - X0_[f[0]];
        E1 -= (E1 & N)*N;
        E1 /= mag(E1);
        faceE1_[facei] = E1;
        faceE2_[facei] = N ^ E1;
        faceN_[facei] = N;
    }

    forAll(triPoints_, t)
    {
        const FixedList<label, 3>& tp = triPoints_[t];
        const label facei = triFace_[t];
        const point& X1 = X0_[tp[0]];

        vector nT = (X0_[tp[1]] - X1) ^ (X0_[tp[2]] - X1);
        const scalar twoA = mag(nT);
        if (twoA < VSMALL)
        {
            FatalErrorInFunction
                << "Degenerate triangle in face " << facei
                << " of the faMesh" << exit(FatalError);
        }
        nT /= twoA;

        // The face-wide in-plane basis, so that all the triangles of a
        // face share the axes of C
        const face& f = faces[facei];
        vector e1 = X0_[f[1]] - X0_[f[0]];
        e1 -= (e1 & nT)*nT;
        e1 /= mag(e1);
        const vector e2 = nT ^ e1;

        if ((nT & faceNormals[facei]) < 0)
        {
            FatalErrorInFunction
                << "Triangle of face " << facei << " is folded"
                << exit(FatalError);
        }

        FixedList<vector2D, 3> y;
        forAll(tp, a)
        {
            const vector d = X0_[tp[a]] - X1;
            y[a] = vector2D(d & e1, d & e2);
        }

        const scalar det =
            (y[1].x() - y[0].x())*(y[2].y() - y[0].y())
          - (y[2].x() - y[0].x())*(y[1].y() - y[0].y());

        FixedList<vector2D, 3>& G = triGrad_[t];
        G[0] = vector2D(y[1].y() - y[2].y(), y[2].x() - y[1].x())/det;
        G[1] = vector2D(y[2].y() - y[0].y(), y[0].x() - y[2].x())/det;
        G[2] = vector2D(y[0].y() - y[1].y(), y[1].x() - y[0].x())/det;

        triA0_[t] = 0.5*twoA;
        triH0_[t] = h0[facei];
    }

    Info<< "Membrane elements: " << faces.size() << " faces, " << nTri
        << " constant-strain triangles" << endl;
}


void Foam::membraneSheet::makeMasses()
{
    triRho_.setSize(triPoints_.size(), rho_);

    const dictionary* msDictPtr = dict_.findDict("massScaling");
    if (msDictPtr)
    {
        // An unknown entry (a typo: deltaTT) is an error
        formFlow::keywordCheck::check(*msDictPtr, {"deltaT"});

        const scalar target =
            formFlow::readPositiveCoeff(*msDictPtr, "deltaT");

        scalar m0 = 0;
        scalar added = 0;
        label nScaled = 0;
        scalar dtMin = GREAT;

        forAll(triPoints_, t)
        {
            const FixedList<label, 3>& tp = triPoints_[t];
            const point& x1 = X0_[tp[0]];
            const point& x2 = X0_[tp[1]];
            const point& x3 = X0_[tp[2]];
            const scalar Lmax =
                max(mag(x2 - x1), max(mag(x3 - x2), mag(x1 - x3)));
            const scalar L = 2*triA0_[t]/Lmax;
            // The melt's zero-shear viscosity at the initial temperature
            // (the sheet is molten at the start: X = 0, J = 1)
            if (viscosity_)
            {
                triEta_[t] =
                    viscosity_->eta(faceT_[triFace_[t]], 0, pRef_);
            }
            const scalar dte = alpha_*elementDeltaT(t, L, 1, 1, rho_);
            const scalar mt = rho_*triWeight_[t]*triA0_[t]*triH0_[t];
            m0 += mt;
            dtMin = min(dtMin, dte);

            if (dte < target)
            {
                if (viscosity_)
                {
                    // The density of the target step: dt_e rises with
                    // rho (as rho in the viscous limit, as sqrt(rho) in
                    // the elastic one), bisection in log(rho)
                    scalar lo = rho_;
                    scalar hi = rho_*sqr(target/dte);
                    while (alpha_*elementDeltaT(t, L, 1, 1, hi) < target)
                    {
                        hi *= 2;
                    }
                    for (label iter = 0; iter < 100; ++iter)
                    {
                        const scalar mid = Foam::sqrt(lo*hi);
                        if (alpha_*elementDeltaT(t, L, 1, 1, mid) < target)
                        {
                            lo = mid;
                        }
                        else
                        {
                            hi = mid;
                        }
                    }
                    triRho_[t] = hi;
                }
                else
                {
                    triRho_[t] = rho_*sqr(target/dte);
                }
                added += (triRho_[t] - rho_)*mt/rho_;
                ++nScaled;
            }
            triEta_[t] = 0;
        }

        Info<< "Mass scaling to deltaT " << target << " s (smallest "
            << "element step " << dtMin << " s): " << nScaled << " of "
            << triPoints_.size()
            << " triangles scaled, added mass " << added << " kg ("
            << 100*added/max(m0, VSMALL) << "% of " << m0 << " kg)"
            << endl;
    }

    m_.setSize(X0_.size(), 0);
    mPhys_.setSize(X0_.size(), 0);
    forAll(triPoints_, t)
    {
        const scalar V = triWeight_[t]*triA0_[t]*triH0_[t];
        for (const label a : triPoints_[t])
        {
            m_[a] += triRho_[t]*V/3;
            mPhys_[a] += rho_*V/3;
        }
    }
}


void Foam::membraneSheet::stress
(
    const symmTensor2D& C,
    const label facei,
    symmTensor2D& S,
    scalar& W
) const
{
    // Principal values c1 >= c2 of C and the angle of the first direction
    const scalar m = 0.5*(C.xx() + C.yy());
    const scalar hd = 0.5*(C.xx() - C.yy());
    const scalar r = Foam::sqrt(sqr(hd) + sqr(C.xy()));
    const scalar c1 = m + r;
    const scalar c2 = m - r;

    if (!(c2 > minStretchSqr_))
    {
        FatalErrorInFunction
            << "Element of face " << facei << " collapsed at time "
            << mesh_.time().timeName() << ": principal stretches "
            << Foam::sqrt(max(c1, 0)) << ", " << Foam::sqrt(max(c2, 0))
            << " (in-plane compression with wrinkling off, or a step too "
            << "large: see entries wrinkling and deltaTFactor of "
            << dict_.name() << ")" << exit(FatalError);
    }

    const scalar l1 = Foam::sqrt(c1);
    scalar l2 = Foam::sqrt(c2);

    scalar s1 = 0;
    scalar s2 = 0;
    law_->principalCauchy(l1, l2, s1, s2);

    const scalar theta = 0.5*Foam::atan2(C.xy(), hd);
    const scalar c = Foam::cos(theta);
    const scalar sn = Foam::sin(theta);

    if (wrinkling_ && s2 < 0)
    {
        // The full (compressive) state, kept with the weight
        // wrinklingResidual so that a wrinkled triangle cannot collapse
        const scalar beta = wrinklingResidual_;
        const scalar Wfull = law_->W(l1, l2);
        const scalar S1f = s1/c1;
        const scalar S2f = s2/c2;

        if (l1 <= 1)
        {
            // Slack: no stress but the residual
            W = beta*Wfull;
            S = beta*symmTensor2D
            (
                S1f*c*c + S2f*sn*sn,
                (S1f - S2f)*c*sn,
                S1f*sn*sn + S2f*c*c
            );
            return;
        }

        // Wrinkled: uniaxial tension at the natural width l2*, where
        // sigma2(l1, l2*) = 0, between l2 (sigma2 < 0) and l1 (the
        // equibiaxial state, sigma2 > 0 for l1 > 1)
        scalar lo = l2;
        scalar hi = l1;
        for (label iter = 0; iter < 60; ++iter)
        {
            const scalar mid = 0.5*(lo + hi);
            scalar t1, t2;
            law_->principalCauchy(l1, mid, t1, t2);
            if (t2 < 0)
            {
                lo = mid;
            }
            else
            {
                hi = mid;
            }
        }
        const scalar l2n = 0.5*(lo + hi);
        scalar s1n, s2n;
        law_->principalCauchy(l1, l2n, s1n, s2n);

        // Relaxed: uniaxial tension s1n along the first direction
        W = (1 - beta)*law_->W(l1, l2n) + beta*Wfull;
        const scalar S1 = (1 - beta)*s1n/c1 + beta*S1f;
        const scalar S2 = beta*S2f;
        S = symmTensor2D
        (
            S1*c*c + S2*sn*sn,
            (S1 - S2)*c*sn,
            S1*sn*sn + S2*c*c
        );
        return;
    }

    W = law_->W(l1, l2);

    const scalar S1 = s1/c1;
    const scalar S2 = s2/c2;

    S = symmTensor2D
    (
        S1*c*c + S2*sn*sn,
        (S1 - S2)*c*sn,
        S1*sn*sn + S2*c*c
    );
}


void Foam::membraneSheet::solidStateStress
(
    const symmTensor2D& C,
    const label facei,
    symmTensor2D& S,
    scalar& W
) const
{
    S = symmTensor2D(Zero);
    W = 0;

    // Molten until the onset of crystallisation: no solid strain
    if (!faceFrozen_[facei])
    {
        return;
    }

    if (!solid_)
    {
        FatalErrorInFunction
            << "solidLaw solidState: no solidState model given to the "
            << "sheet" << exit(FatalError);
    }

    // The face's reference basis (E1, E2, N) and Cm = Fm^T Fm in it
    const vector& E1 = faceE1_[facei];
    const vector& E2 = faceE2_[facei];
    const vector& N = faceN_[facei];
    const tensor& Fm = faceFmolten_[facei];
    const vector m1(Fm & E1);
    const vector m2(Fm & E2);

    // In-plane solid strain, E13 = E23 = 0
    const scalar e11 = 0.5*(C.xx() - (m1 & m1));
    const scalar e12 = 0.5*(C.xy() - (m1 & m2));
    const scalar e22 = 0.5*(C.yy() - (m2 & m2));

    // E in global axes for a given E33
    auto globalE = [&](const scalar e33)
    {
        return symmTensor
        (
            symm
            (
                e11*(E1*E1) + e12*(E1*E2 + E2*E1) + e22*(E2*E2)
              + e33*(N*N)
            )
        );
    };

    // Plane stress: E33 from S33 = 0 (S linear in E33 for St. Venant-
    // Kirchhoff: one secant step from E33 = 0 to 1)
    const scalar S330 = N & (solid_->S(globalE(0)) & N);
    const scalar S331 = N & (solid_->S(globalE(1)) & N);
    const scalar dS = S331 - S330;
    const scalar e33 = mag(dS) > VSMALL ? -S330/dS : 0;

    const symmTensor Sg(solid_->S(globalE(e33)));
    S = symmTensor2D
    (
        E1 & (Sg & E1),
        E1 & (Sg & E2),
        E2 & (Sg & E2)
    );

    W = 0.5*(S.xx()*e11 + 2*S.xy()*e12 + S.yy()*e22);
}


void Foam::membraneSheet::viscousStress
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const scalar T,
    symmTensor2D& S,
    scalar& eta
) const
{
    // In the reference basis: d = F^-T Edot F^-1 (the in-plane rate of
    // deformation), so with A = C^-1 Edot: tr d = tr A, d:d = tr(A A),
    // and the Cauchy stress 2 eta (d + tr(d) I) (plane stress,
    // incompressible: d33 = -tr d) pulls back to
    // S = F^-1 sigma F^-T = 2 eta (C^-1 Edot C^-1 + tr(d) C^-1)
    const scalar detC = C.xx()*C.yy() - sqr(C.xy());
    const symmTensor2D Ci(C.yy()/detC, -C.xy()/detC, C.xx()/detC);

    const scalar A11 = Ci.xx()*Edot.xx() + Ci.xy()*Edot.xy();
    const scalar A12 = Ci.xx()*Edot.xy() + Ci.xy()*Edot.yy();
    const scalar A21 = Ci.xy()*Edot.xx() + Ci.yy()*Edot.xy();
    const scalar A22 = Ci.xy()*Edot.xy() + Ci.yy()*Edot.yy();

    const scalar trd = A11 + A22;
    const scalar dd = sqr(A11) + 2*A12*A21 + sqr(A22);

    // Shear rate sqrt(2 D:D) of the 3D rate of deformation
    const scalar shearRate = Foam::sqrt(max(2*(dd + sqr(trd)), 0));
    eta = viscosity_->eta(T, shearRate, pRef_);

    S = symmTensor2D
    (
        2*eta*(A11*Ci.xx() + A12*Ci.xy() + trd*Ci.xx()),
        2*eta*(A11*Ci.xy() + A12*Ci.yy() + trd*Ci.xy()),
        2*eta*(A21*Ci.xy() + A22*Ci.yy() + trd*Ci.yy())
    );
}


Foam::scalar Foam::membraneSheet::elementDeltaT
(
    const label ti,
    const scalar L,
    const scalar l1,
    const scalar l2,
    const scalar rho
) const
{
    // Elastic part: omega = 2 c/L with c = sqrt(M/rho)
    scalar M = 0;
    if (law_)
    {
        const scalar Xs =
            model_ == sheetModelType::blend
          ? faceX_[triFace_[ti]]
          : scalar(1);
        M = Xs*max(law_->tangentModulus(l1, l2), 4*law_->shearModulus());
    }
    if (solid_)
    {
        // St. Venant-Kirchhoff stiffens with the stretch: the reference
        // tangent dP/dl = E (3 l^2 - lm^2)/2 <= 1.5 E l^2, and the step is
        // taken on the current height (l L0): M = 1.5 l^4 M0
        M = faceX_[triFace_[ti]]*solid_->maxWaveModulus()
           *max(scalar(1), 1.5*sqr(sqr(l1)));
    }
    const scalar omega = 2*Foam::sqrt(M/rho)/L;

    // Viscous and mass damping: c_d = (4 eta/rho)(4/L^2) + c; the
    // central-difference limit of a damped mode is
    // (2/omega)(sqrt(1 + zeta^2) - zeta), zeta = c_d/(2 omega)
    const scalar cd = 16*triEta_[ti]/(rho*sqr(L)) + damping_;

    return 2/(Foam::sqrt(sqr(omega) + sqr(0.5*cd)) + 0.5*cd);
}


void Foam::membraneSheet::calcForces(const scalar t)
{
    fInt_ = Zero;
    fExt_ = Zero;
    internalEnergy_ = 0;
    viscousPower_ = 0;
    scalar V = 0;

    // Pressure control: p(t); volume control: the last step's pressure
    // (corrected in evolve)
    if (!volume_.valid())
    {
        p_ = pressure_.valid() ? pressure_->value(t) : 0;
    }
    nodeArea_ = Zero;

    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        const FixedList<vector2D, 3>& G = triGrad_[ti];
        const point& x1 = x_[tp[0]];
        const point& x2 = x_[tp[1]];
        const point& x3 = x_[tp[2]];

        const vector g1 = x1*G[0].x() + x2*G[1].x() + x3*G[2].x();
        const vector g2 = x1*G[0].y() + x2*G[1].y() + x3*G[2].y();

        const symmTensor2D C(g1 & g1, g1 & g2, g2 & g2);
        triC_[ti] = C;

        // Weight of the solid (hyperelastic) part: 1, 0, or the face's
        // crystallinity X for the blend
        const label facei = triFace_[ti];
        const scalar Xs =
            model_ == sheetModelType::hyperelastic ? 1
          : model_ == sheetModelType::viscous ? 0
          : faceX_[facei];

        symmTensor2D S(Zero);
        scalar Wt = 0;
        if (Xs > 0)
        {
            symmTensor2D Sh;
            scalar Wh;
            if (solidLaw_ == solidLawType::solidState)
            {
                solidStateStress(C, facei, Sh, Wh);
            }
            else
            {
                stress(C, facei, Sh, Wh);
            }
            S += Xs*Sh;
            Wt = Xs*Wh;
        }

        triEta_[ti] = 0;
        if (Xs < 1)
        {
            const vector& v1 = v_[tp[0]];
            const vector& v2 = v_[tp[1]];
            const vector& v3 = v_[tp[2]];
            const vector gd1 = v1*G[0].x() + v2*G[1].x() + v3*G[2].x();
            const vector gd2 = v1*G[0].y() + v2*G[1].y() + v3*G[2].y();
            const symmTensor2D Edot
            (
                g1 & gd1,
                0.5*((g1 & gd2) + (gd1 & g2)),
                g2 & gd2
            );

            symmTensor2D Sv;
            scalar eta;
            viscousStress(C, Edot, faceT_[facei], Sv, eta);

            // The melt's Cauchy stress acts on the current volume
            // J h0 A0 (J the face's volume ratio)
            const scalar Jv = faceJ_[facei];
            S += ((1 - Xs)*Jv)*Sv;
            triEta_[ti] = (1 - Xs)*Jv*eta;

            viscousPower_ +=
                triWeight_[ti]*triA0_[ti]*triH0_[ti]*(1 - Xs)*Jv
               *(
                    Sv.xx()*Edot.xx() + 2*Sv.xy()*Edot.xy()
                  + Sv.yy()*Edot.yy()
                );
        }
        triS_[ti] = S;

        const scalar w = triWeight_[ti];
        const scalar V0 = w*triA0_[ti]*triH0_[ti];

        const vector P1 = g1*S.xx() + g2*S.xy();
        const vector P2 = g1*S.xy() + g2*S.yy();

        forAll(tp, a)
        {
            fInt_[tp[a]] += V0*(P1*G[a].x() + P2*G[a].y());
        }

        internalEnergy_ += V0*Wt;

        const vector A3 = (w/6)*((x2 - x1) ^ (x3 - x1));
        nodeArea_[tp[0]] += A3;
        nodeArea_[tp[1]] += A3;
        nodeArea_[tp[2]] += A3;

        V += (w/6)*(x1 & (x2 ^ x3));
    }

    fExt_ = p_*nodeArea_;
    if (mag(g_) > 0)
    {
        // The weight: the physical mass (mass scaling adds inertia only)
        fExt_ += mPhys_*g_;
    }

    // Plane strain: the constraint carries the forces along its direction
    if (planeStrain_)
    {
        const vector& e = planeStrainDir_;
        fInt_ -= (fInt_ & e)*e;
        fExt_ -= (fExt_ & e)*e;
    }

    // Volume swept from the reference position
    enclosedVolume_ = V - referenceVolume_;
}


void Foam::membraneSheet::applyTools
(
    const scalar t,
    const scalar dt,
    const scalar dtn,
    const pointField& xOld
)
{
    if (tools().empty())
    {
        return;
    }
    contact_->applyTools
    (
        t, dt, dtn, xOld, contact_->offset().offset(*this), m_, clamped_,
        x_, v_, dissipatedEnergy_
    );
}


void Foam::membraneSheet::applyPlaneStrain()
{
    if (!planeStrain_)
    {
        return;
    }

    const vector& e = planeStrainDir_;
    forAll(x_, i)
    {
        x_[i] -= ((x_[i] - X0_[i]) & e)*e;
        v_[i] -= (v_[i] & e)*e;
    }
}


Foam::tmp<Foam::scalarField> Foam::membraneSheet::nodeThickness() const
{
    const scalarField hFace(faceThickness());
    tmp<scalarField> thNode(new scalarField(x_.size(), 0));
    scalarField& hNode = thNode.ref();
    scalarField wNode(x_.size(), 0);
    forAll(triPoints_, ti)
    {
        const scalar wt =
            triWeight_[ti]*triA0_[ti]
           *Foam::sqrt(max(det(triC_[ti]), VSMALL));
        for (const label a : triPoints_[ti])
        {
            hNode[a] += wt*hFace[triFace_[ti]];
            wNode[a] += wt;
        }
    }
    hNode /= max(wNode, VSMALL);
    return thNode;
}


Foam::tmp<Foam::vectorField> Foam::membraneSheet::nodeNormals() const
{
    tmp<vectorField> tn(new vectorField(x_.size(), Zero));
    vectorField& n = tn.ref();

    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        const vector A =
            triWeight_[ti]*((x_[tp[1]] - x_[tp[0]]) ^ (x_[tp[2]] - x_[tp[0]]));
        for (const label a : tp)
        {
            n[a] += A;
        }
    }

    n /= max(mag(n), VSMALL);
    return tn;
}


Foam::tmp<Foam::scalarField> Foam::membraneSheet::faceThickness() const
{
    const label nFaces = aMesh_.patch().size();
    scalarField V(nFaces, 0);
    scalarField A(nFaces, 0);

    forAll(triPoints_, ti)
    {
        const scalar w = triWeight_[ti];
        const scalar J = Foam::sqrt(max(det(triC_[ti]), VSMALL));
        V[triFace_[ti]] += w*triA0_[ti]*triH0_[ti]*faceJ_[triFace_[ti]];
        A[triFace_[ti]] += w*triA0_[ti]*J;
    }

    return tmp<scalarField>(new scalarField(V/A));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneSheet::membraneSheet
(
    fvMesh& mesh,
    const faMesh& aMesh,
    const dictionary& dict,
    const hyperelasticLaw* law,
    const viscosityLaw* viscosity,
    const scalar rho,
    const scalar T,
    const scalar pRef,
    const areaScalarField& h0,
    const dictionary* state
)
:
    regIOobject
    (
        IOobject
        (
            typeName,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    mesh_(mesh),
    aMesh_(aMesh),
    dict_(dict),
    model_(sheetModelNames.getOrDefault("sheetModel", dict,
        sheetModelType::hyperelastic)),
    law_(law),
    viscosity_(viscosity),
    thicknessModel_
    (
        thicknessModelNames.getOrDefault
        (
            "thickness",
            dict,
            model_ == sheetModelType::hyperelastic
          ? thicknessModelType::incompressible
          : thicknessModelType::equationOfState
        )
    ),
    eos_(nullptr),
    solidLaw_
    (
        solidLawNames.getOrDefault
        (
            "solidLaw",
            dict,
            solidLawType::hyperelastic
        )
    ),
    solid_(nullptr),
    rho_(rho),
    pRef_(pRef),
    alpha_(formFlow::readBoundedCoeff(dict, "deltaTFactor", SMALL, 10, 0.9)),
    maxDeltaT_(formFlow::readPositiveCoeff(dict, "maxDeltaT", GREAT)),
    damping_(formFlow::readNonNegativeCoeff(dict, "damping", 0)),
    wrinkling_(dict.lookupOrDefault<bool>("wrinkling", true)),
    wrinklingResidual_
    (
        formFlow::readBoundedCoeff(dict, "wrinklingResidual", 0, 1, 0.05)
    ),
    minStretchSqr_
    (
        sqr(formFlow::readBoundedCoeff(dict, "minStretch", 0, 1, 1e-3))
    ),
    g_(dict.lookupOrDefault<vector>("gravity", Zero)),
    pressure_(),
    volume_(),
    clampedStretch_(),
    clampedCentre_(Zero),
    contact_(),
    planeStrain_(false),
    planeStrainDir_(Zero),
    hasClamp_(false),
    X0_(aMesh.patch().localPoints()),
    x_(X0_),
    v_(X0_.size(), Zero),
    fInt_(X0_.size(), Zero),
    fExt_(X0_.size(), Zero),
    nodeArea_(X0_.size(), Zero),
    faceT_(aMesh.nFaces(), T),
    faceX_(aMesh.nFaces(), 0),
    faceJ_(aMesh.nFaces(), 1),
    solidOnsetX_
    (
        formFlow::readBoundedCoeff(dict, "solidOnsetX", 0, 1, 0.01)
    ),
    faceFrozen_(aMesh.nFaces(), false),
    faceFmolten_(aMesh.nFaces(), tensor::I),
    p_(0),
    externalWork_(0),
    internalEnergy_(0),
    kineticEnergy_(0),
    dissipatedEnergy_(0),
    dissipationPending_(0),
    viscousPower_(0),
    enclosedVolume_(0),
    referenceVolume_(0),
    dtOld_(0),
    nSteps_(-1)
{
    Info<< "Sheet: model " << sheetModelNames[model_] << ", density "
        << rho_ << " kg/m3, gravity " << g_ << ", wrinkling " << wrinkling_
        << nl << "    thickness " << thicknessModelNames[thicknessModel_]
        << (dict.found("thickness") ? "" : " (default)") << endl;

    if (model_ == sheetModelType::blend)
    {
        Info<< "    solidLaw " << solidLawNames[solidLaw_]
            << (dict.found("solidLaw") ? "" : " (default)") << nl
            << "    solidOnsetX " << solidOnsetX_ << endl;
    }
    else if (solidLaw_ == solidLawType::solidState)
    {
        FatalIOErrorInFunction(dict)
            << "solidLaw solidState is the solid part of sheetModel blend"
            << " (sheetModel is " << sheetModelNames[model_] << ")"
            << exit(FatalIOError);
    }

    if
    (
        model_ != sheetModelType::viscous
     && !(model_ == sheetModelType::blend
       && solidLaw_ == solidLawType::solidState)
     && !law_
    )
    {
        FatalIOErrorInFunction(dict)
            << "sheetModel " << sheetModelNames[model_]
            << " needs the hyperelastic family of the material card"
            << exit(FatalIOError);
    }
    if (model_ != sheetModelType::hyperelastic && !viscosity_)
    {
        FatalIOErrorInFunction(dict)
            << "sheetModel " << sheetModelNames[model_]
            << " needs the viscosity family of the material card"
            << exit(FatalIOError);
    }

    if (dict.found("volume"))
    {
        if (dict.found("pressure"))
        {
            FatalIOErrorInFunction(dict)
                << "Entries pressure and volume are exclusive: give the "
                << "pressure vs time (pressure control) or the enclosed "
                << "volume vs time (volume control)"
                << exit(FatalIOError);
        }
        volume_ = Function1<scalar>::New("volume", dict);
        Info<< "Volume control: the pressure follows the enclosed volume"
            << endl;
    }
    else if (dict.found("pressure"))
    {
        pressure_ = Function1<scalar>::New("pressure", dict);
    }

    // Thickness
    const scalarField& h0i = h0.primitiveField();
    forAll(h0i, facei)
    {
        if (!(h0i[facei] > 0))
        {
            FatalErrorInFunction
                << "Non-positive initial thickness h = " << h0i[facei]
                << " on face " << facei << " of field " << h0.name()
                << " (file " << h0.objectPath() << ")"
                << exit(FatalError);
        }
    }

    findOppositePoints();
    findClamped();

    if (dict.found("planeStrainDirection"))
    {
        const vector e(dict.get<vector>("planeStrainDirection"));
        if (!(mag(e) > VSMALL))
        {
            FatalIOErrorInFunction(dict)
                << "Entry planeStrainDirection " << e << " of "
                << dict.name() << " must be a non-zero vector (the "
                << "direction in which the nodes do not move)"
                << exit(FatalIOError);
        }
        planeStrain_ = true;
        planeStrainDir_ = e/mag(e);
    }
    Info<< "    planeStrainDirection "
        << (planeStrain_ ? "" : "none (default)");
    if (planeStrain_)
    {
        Info<< planeStrainDir_;
    }
    Info<< endl;

    if (!hasClamp_ && dict.found("clampedStretch"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry clampedStretch of " << dict.name() << " stretches the"
            << " clamped edge, but no node is clamped (entries "
            << "clampedPatches, clampedPointZones)" << exit(FatalIOError);
    }
    if (!hasClamp_ && volume_.valid())
    {
        FatalIOErrorInFunction(dict)
            << "Entry volume of " << dict.name() << " (volume control) "
            << "needs the enclosed volume, which is swept from the clamped"
            << " edge, but no node is clamped (entries clampedPatches, "
            << "clampedPointZones): use pressure control"
            << exit(FatalIOError);
    }

    if (dict.found("clampedStretch"))
    {
        clampedStretch_ = Function1<scalar>::New("clampedStretch", dict);
        label n = 0;
        forAll(X0_, i)
        {
            if (clamped_[i])
            {
                clampedCentre_ += X0_[i];
                ++n;
            }
        }
        clampedCentre_ /= n;
        Info<< "Clamped edge stretched about " << clampedCentre_ << endl;
    }
    makeTriangles(h0i);
    makeMasses();

    // Rigid tools, checked against the initial positions unless restarted
    contact_.reset
    (
        new toolContact
        (
            aMesh, dict, mesh.time(), x_, triA0_, state != nullptr
        )
    );

    if (!hasClamp_)
    {
        if (tools().empty())
        {
            WarningInFunction
                << "No node of the sheet is clamped and there is no tool "
                << "(entry tools of " << dict.name() << "): the sheet is "
                << "free and moves as a body under its loads" << endl;
        }
        else
        {
            Info<< "Unclamped sheet: it rests on or hangs from its "
                << tools().size() << " tool(s); no enclosed volume" << endl;
        }
    }

    const scalar t0 = mesh.time().value();

    // Reference volume, then the forces at the initial state
    calcForces(t0);
    referenceVolume_ = enclosedVolume_;
    nSteps_ = 0;
    calcForces(t0);

    if (state)
    {
        readState(*state);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::membraneSheet::stableDeltaT() const
{
    scalar dtMin = maxDeltaT_/alpha_;

    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        const point& x1 = x_[tp[0]];
        const point& x2 = x_[tp[1]];
        const point& x3 = x_[tp[2]];

        const scalar Lmax =
            max(mag(x2 - x1), max(mag(x3 - x2), mag(x1 - x3)));
        const scalar L = mag((x2 - x1) ^ (x3 - x1))/Lmax;

        scalar l1, l2;
        principalStretches(triC_[ti], l1, l2);

        dtMin = min(dtMin, elementDeltaT(ti, L, l1, l2, triRho_[ti]));
    }

    return alpha_*dtMin;
}


void Foam::membraneSheet::evolve(const scalar t, const scalar dt)
{
    // Step of the velocity update: half a step at the start
    const scalar dtn = (nSteps_ == 0 ? 0.5*dt : 0.5*(dtOld_ + dt));
    const scalar c = damping_;

    // Volume control: the pressure of this step that brings the
    // enclosed volume to its target at the end of the step, to first
    // order (dV = sum_i A_i . dx_i with A_i the nodal area vectors)
    if (volume_.valid())
    {
        const scalar Vtarget = volume_->value(t + dt);
        scalar num = Vtarget - enclosedVolume_;
        scalar den = 0;
        forAll(x_, i)
        {
            if (clamped_[i])
            {
                continue;
            }
            const vector fNoP = fExt_[i] - p_*nodeArea_[i];
            const vector vFree =
            (
                (1 - 0.5*c*dtn)*v_[i] + (dtn/m_[i])*(fNoP - fInt_[i])
            )/(1 + 0.5*c*dtn);
            num -= dt*(nodeArea_[i] & vFree);
            den += dt*dtn*magSqr(nodeArea_[i])/(m_[i]*(1 + 0.5*c*dtn));
        }
        const scalar pNew = num/max(den, VSMALL);
        fExt_ += (pNew - p_)*nodeArea_;
        p_ = pNew;
    }

    const pointField xOld(x_);
    const vectorField fExtOld(fExt_);
    const vectorField fIntOld(fInt_);
    const vectorField vHalfOld(v_);

    forAll(x_, i)
    {
        // Stuck nodes move with their tool (applyTools)
        if (stuck(i))
        {
            continue;
        }

        if (clamped_[i])
        {
            if (clampedStretch_.valid())
            {
                const point xNew =
                    clampedCentre_
                  + clampedStretch_->value(t + dt)*(X0_[i] - clampedCentre_);
                v_[i] = (xNew - x_[i])/dt;
                x_[i] = xNew;
            }
            else
            {
                v_[i] = Zero;
            }
            continue;
        }

        const vector vOld = v_[i];
        v_[i] =
        (
            (1 - 0.5*c*dtn)*vOld + (dtn/m_[i])*(fExt_[i] - fInt_[i])
        )/(1 + 0.5*c*dtn);


        x_[i] += dt*v_[i];
    }

    applyPlaneStrain();
    applyTools(t + dt, dt, dtn, xOld);
    applyPlaneStrain();

    // Damping dissipation with the velocities after the contact
    // corrections: c m |v^n|^2 dt_n, v^n = (v^(n-1/2) + v^(n+1/2))/2
    if (c > 0)
    {
        forAll(x_, i)
        {
            if (!clamped_[i] && !stuck(i))
            {
                dissipatedEnergy_ +=
                    c*m_[i]*magSqr(0.5*(vHalfOld[i] + v_[i]))*dtn;
            }
        }
    }

    calcForces(t + dt);

    // Viscous dissipation: the stress power at the end of the step, with
    // the half-step velocities of the step
    dissipatedEnergy_ += viscousPower_*dt;

    // External work, trapezoidal rule on the displacements: the loads on
    // the free nodes, the reactions fInt - fExt on the clamped ones
    forAll(x_, i)
    {
        if (clamped_[i])
        {
            externalWork_ +=
                0.5
               *((fIntOld[i] - fExtOld[i] + fInt_[i] - fExt_[i])
               & (x_[i] - xOld[i]));
        }
        else if (stuck(i))
        {
            // the loads on the node, and the tool's reaction
            externalWork_ +=
                0.5*((fExtOld[i] + fExt_[i]) & (x_[i] - xOld[i]));
            contact_->addWork
            (
                0.5
               *((fIntOld[i] - fExtOld[i] + fInt_[i] - fExt_[i])
               & (x_[i] - xOld[i]))
            );
        }
        else
        {
            externalWork_ +=
                0.5*((fExtOld[i] + fExt_[i]) & (x_[i] - xOld[i]));
        }
    }

    // Kinetic energy and dissipation at t + dt from the half-step state
    kineticEnergy_ = 0;
    dissipationPending_ = 0;
    forAll(x_, i)
    {
        if (clamped_[i] || stuck(i))
        {
            kineticEnergy_ += 0.5*m_[i]*magSqr(v_[i]);
            continue;
        }

        // Free nodes: the velocity at t + dt; nodes on a tool: the
        // half-step velocity (the tool removes the part into it)
        const vector vEnd =
            nodeTool()[i] >= 0
          ? v_[i]
          : v_[i] + (0.5*dt)*((fExt_[i] - fInt_[i])/m_[i] - c*v_[i]);
        kineticEnergy_ += 0.5*m_[i]*magSqr(vEnd);
        dissipationPending_ += 0.5*dt*c*m_[i]*magSqr(v_[i]);
    }

    dtOld_ = dt;
    ++nSteps_;
}


Foam::tmp<Foam::tensorField>
Foam::membraneSheet::faceDeformationGradients() const
{
    const label nFaces = faceN_.size();
    vectorField g1(nFaces, Zero);
    vectorField g2(nFaces, Zero);
    scalarField w(nFaces, 0);

    forAll(triPoints_, ti)
    {
        const FixedList<label, 3>& tp = triPoints_[ti];
        const FixedList<vector2D, 3>& G = triGrad_[ti];
        const label facei = triFace_[ti];
        const scalar wt = triWeight_[ti]*triA0_[ti];
        forAll(tp, a)
        {
            g1[facei] += wt*G[a].x()*x_[tp[a]];
            g2[facei] += wt*G[a].y()*x_[tp[a]];
        }
        w[facei] += wt;
    }

    tmp<tensorField> tF(new tensorField(nFaces));
    tensorField& F = tF.ref();
    forAll(F, facei)
    {
        const vector a1 = g1[facei]/w[facei];
        const vector a2 = g2[facei]/w[facei];
        const vector a3 = a1 ^ a2;
        const scalar Ja = mag(a3);
        const vector n = a3/Ja;
        F[facei] =
            (a1*faceE1_[facei])
          + (a2*faceE2_[facei])
          + ((n*(faceJ_[facei]/Ja))*faceN_[facei]);
    }

    return tF;
}


void Foam::membraneSheet::setSolidState(const solidStateModel& solid)
{
    if (solidLaw_ == solidLawType::solidState)
    {
        solid_ = &solid;
    }
}


void Foam::membraneSheet::setEquationOfState(const equationOfState& eos)
{
    eos_ = &eos;
    setFaceTemperature(scalarField(faceT_));
}


void Foam::membraneSheet::setFaceTemperature(const scalarField& T)
{
    faceT_ = T;

    if (thicknessModel_ == thicknessModelType::equationOfState)
    {
        if (!eos_)
        {
            FatalErrorInFunction
                << "thickness equationOfState: no equation of state given "
                << "to the sheet" << exit(FatalError);
        }
        forAll(faceJ_, facei)
        {
            faceJ_[facei] = rho_/eos_->rho(pRef_, faceT_[facei]);
        }
    }
}


void Foam::membraneSheet::setFaceCrystallinity(const scalarField& X)
{
    faceX_ = X;

    // Onset of crystallisation: freeze the molten-state deformation
    tmp<tensorField> tF;
    forAll(faceX_, facei)
    {
        if (!faceFrozen_[facei] && faceX_[facei] > solidOnsetX_)
        {
            if (!tF.valid())
            {
                tF = faceDeformationGradients();
            }
            faceFmolten_[facei] = tF()[facei];
            faceFrozen_[facei] = true;
        }
    }
}


Foam::tmp<Foam::tensorField>
Foam::membraneSheet::faceMoltenDeformationGradients() const
{
    tmp<tensorField> tF(faceDeformationGradients());
    tensorField& F = tF.ref();
    forAll(F, facei)
    {
        if (faceFrozen_[facei])
        {
            F[facei] = faceFmolten_[facei];
        }
    }
    return tF;
}


Foam::tmp<Foam::symmTensorField>
Foam::membraneSheet::faceMoltenStrain() const
{
    const tensorField F(faceMoltenDeformationGradients());
    tmp<symmTensorField> tE(new symmTensorField(F.size()));
    symmTensorField& E = tE.ref();
    forAll(F, facei)
    {
        E[facei] = 0.5*(symm(F[facei].T() & F[facei]) - symmTensor::I);
    }
    return tE;
}


Foam::scalar Foam::membraneSheet::enclosedVolume() const
{
    if (!hasClamp_)
    {
        FatalErrorInFunction
            << "The enclosed volume is that swept from the clamped edge: "
            << "no node of the sheet is clamped (entries clampedPatches, "
            << "clampedPointZones of " << dict_.name() << ")"
            << exit(FatalError);
    }
    return enclosedVolume_;
}


Foam::scalar Foam::membraneSheet::maxDisplacement() const
{
    return max(mag(x_ - X0_));
}


void Foam::membraneSheet::faceContactHeat
(
    scalarField& fPlus,
    scalarField& hPlus,
    scalarField& TPlus,
    scalarField& fMinus,
    scalarField& hMinus,
    scalarField& TMinus
) const
{
    contact_->faceContactHeat
    (
        x_, fPlus, hPlus, TPlus, fMinus, hMinus, TMinus
    );
}


Foam::scalar Foam::membraneSheet::contactFraction() const
{
    scalarField A(aMesh_.nFaces(), 0);
    forAll(triPoints_, ti)
    {
        A[triFace_[ti]] +=
            triWeight_[ti]*triA0_[ti]
           *Foam::sqrt(max(det(triC_[ti]), VSMALL));
    }

    return contact_->contactFraction(A);
}


Foam::string Foam::membraneSheet::checkState
(
    const scalar kineticBound
) const
{
    auto finiteVector = [](const vector& a)
    {
        return
            std::isfinite(a.x()) && std::isfinite(a.y())
         && std::isfinite(a.z());
    };

    forAll(x_, i)
    {
        if (!finiteVector(x_[i]))
        {
            return "node " + Foam::name(i) + " has a non-finite position";
        }
        if (!finiteVector(v_[i]))
        {
            return "node " + Foam::name(i) + " has a non-finite velocity";
        }
    }

    const scalarField h(faceThickness());
    forAll(h, facei)
    {
        if (!std::isfinite(h[facei]) || !(h[facei] > 0))
        {
            return
                "face " + Foam::name(facei) + " has the thickness h = "
              + Foam::name(h[facei]);
        }
    }

    // The kinetic energy of the half-step velocities: the one the counted
    // work has produced (kineticEnergy() adds the half step of the
    // current forces, whose work is counted in the next step)
    scalar K = 0;
    forAll(v_, i)
    {
        K += 0.5*m_[i]*magSqr(v_[i]);
    }
    const scalar W = mag(externalWork_) + mag(contactWork());
    if
    (
        !std::isfinite(K) || !std::isfinite(W)
     || !std::isfinite(internalEnergy_)
    )
    {
        return "the energies are not finite";
    }
    // Round-off floor: a millionth of the kinetic energy of the whole
    // sheet moving by its smallest element length every step (a sheet
    // at rest after one step holds about 1e-31 J of round-off)
    scalar M = 0;
    forAll(m_, i)
    {
        M += m_[i];
    }
    scalar A0min = GREAT;
    forAll(triA0_, ti)
    {
        A0min = min(A0min, triA0_[ti]);
    }
    const scalar floorK =
        dtOld_ > 0 ? 1e-6*M*A0min/sqr(dtOld_) : VSMALL;

    if (K > kineticBound*W + floorK)
    {
        return
            "the kinetic energy " + Foam::name(K) + " J exceeds "
          + Foam::name(kineticBound) + " times the work done on the sheet, "
          + Foam::name(W) + " J (energy from nothing: an unstable step)";
    }

    return string();
}


// ************************************************************************* //
