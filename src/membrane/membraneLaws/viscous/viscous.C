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

#include "viscous.H"
#include "viscosityLaw.H"
#include "polymerMaterial.H"
#include "tensor2D.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneLaws
{
    defineTypeNameAndDebug(viscous, 0);
    addToRunTimeSelectionTable(membraneLaw, viscous, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneLaws::viscous::viscous
(
    const dictionary& dict,
    const polymerMaterial& material,
    const scalar pRef,
    const label nFaces
)
:
    membraneLaw(dict, material, nFaces),
    viscosity_(material.viscosity()),
    pRef_(pRef)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::membraneLaws::viscous::viscousStress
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
    eta = viscosity_.eta(T, shearRate, pRef_);

    S = symmTensor2D
    (
        2*eta*(A11*Ci.xx() + A12*Ci.xy() + trd*Ci.xx()),
        2*eta*(A11*Ci.xy() + A12*Ci.yy() + trd*Ci.xy()),
        2*eta*(A21*Ci.xy() + A22*Ci.yy() + trd*Ci.yy())
    );
}


void Foam::membraneLaws::viscous::viscousTangents
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const scalar T,
    tensor& DC,
    tensor& DE
) const
{
    // S = 2 eta S0, S0 = K + tr(d) Ci with Ci = C^-1, K = Ci Edot Ci,
    // tr d = Ci:Edot, and the shear rate g^2 = 2 phi, phi = K:Edot
    // + (tr d)^2.  Along a component B_j of C (dCi = -Ci B_j Ci):
    //   dK = -Ci B_j K - K B_j Ci,  d(tr d) = -K:B_j,
    //   dphi = -2 (K Edot Ci):B_j + 2 tr(d) d(tr d);
    // along a component B_j of Edot:
    //   dK = Ci B_j Ci,  d(tr d) = Ci:B_j,  dphi = 2 K:B_j + 2 tr(d) Ci:B_j;
    // and dS = 2 eta dS0 + 2 (deta/dg)/g dphi S0
    const scalar detC = C.xx()*C.yy() - sqr(C.xy());
    const tensor2D Ci
    (
        C.yy()/detC, -C.xy()/detC,
        -C.xy()/detC, C.xx()/detC
    );
    const tensor2D E(Edot.xx(), Edot.xy(), Edot.xy(), Edot.yy());
    const tensor2D K((Ci & E) & Ci);
    const tensor2D KECi((K & E) & Ci);
    const scalar trd = Ci && E;
    const scalar phi = (K && E) + sqr(trd);

    const scalar shearRate = Foam::sqrt(max(2*phi, 0));
    scalar detaDg = 0;
    const scalar eta =
        viscosity_.etaAndSlope(T, shearRate, pRef_, detaDg);
    const scalar detaDphi = shearRate > VSMALL ? detaDg/shearRate : 0;

    const tensor2D S0(K + trd*Ci);

    const tensor2D B[3] =
    {
        tensor2D(1, 0, 0, 0),
        tensor2D(0, 1, 1, 0),
        tensor2D(0, 0, 0, 1)
    };

    for (direction j = 0; j < 3; ++j)
    {
        const tensor2D CiB(Ci & B[j]);
        const tensor2D CiBCi(CiB & Ci);

        const scalar dtrdC = -(K && B[j]);
        const tensor2D dS0C
        (
            -(CiB & K) - ((K & B[j]) & Ci) + dtrdC*Ci - trd*CiBCi
        );
        const scalar dphiC = -2*(KECi && B[j]) + 2*trd*dtrdC;
        const tensor2D dSC(2*eta*dS0C + (2*detaDphi*dphiC)*S0);

        const scalar dtrdE = Ci && B[j];
        const tensor2D dS0E(CiBCi + dtrdE*Ci);
        const scalar dphiE = 2*(K && B[j]) + 2*trd*dtrdE;
        const tensor2D dSE(2*eta*dS0E + (2*detaDphi*dphiE)*S0);

        DC[j] = dSC.xx();
        DC[3 + j] = dSC.xy();
        DC[6 + j] = dSC.yy();
        DE[j] = dSE.xx();
        DE[3 + j] = dSE.xy();
        DE[6 + j] = dSE.yy();
    }
}


void Foam::membraneLaws::viscous::tangents
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    tensor& DC,
    tensor& DE
) const
{
    viscousTangents(C, Edot, f.T, DC, DE);

    // On the current volume, as stress()
    DC *= f.J;
    DE *= f.J;
}


Foam::scalar Foam::membraneLaws::viscous::eta0(const scalar T) const
{
    return viscosity_.eta(T, 0, pRef_);
}


void Foam::membraneLaws::viscous::stress
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    const scalar V0,
    response& r
) const
{
    symmTensor2D Sv;
    scalar eta;
    viscousStress(C, Edot, f.T, Sv, eta);

    // The melt's Cauchy stress acts on the current volume J h0 A0
    const scalar Jv = f.J;
    r.S = symmTensor2D(Zero);
    r.S += Jv*Sv;
    r.W = 0;
    r.eta = Jv*eta;
    r.power =
        V0*Jv
       *(
            Sv.xx()*Edot.xx() + 2*Sv.xy()*Edot.xy()
          + Sv.yy()*Edot.yy()
        );
}


// ************************************************************************* //
