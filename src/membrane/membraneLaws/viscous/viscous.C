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
