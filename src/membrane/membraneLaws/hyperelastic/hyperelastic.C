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

#include "hyperelastic.H"
#include "hyperelasticLaw.H"
#include "polymerMaterial.H"
#include "coefficients.H"
#include "Time.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneLaws
{
    defineTypeNameAndDebug(hyperelastic, 0);
    addToRunTimeSelectionTable(membraneLaw, hyperelastic, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneLaws::hyperelastic::hyperelastic
(
    const dictionary& dict,
    const polymerMaterial& material,
    const scalar pRef,
    const label nFaces
)
:
    membraneLaw(dict, material, nFaces),
    law_(material.hyperelastic()),
    wrinkling_(dict.lookupOrDefault<bool>("wrinkling", true)),
    wrinklingResidual_
    (
        formFlow::readBoundedCoeff(dict, "wrinklingResidual", 0, 1, 0.05)
    ),
    minStretchSqr_
    (
        sqr(formFlow::readBoundedCoeff(dict, "minStretch", 0, 1, 1e-3))
    )
{
    Info<< "    wrinkling " << wrinkling_ << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::membraneLaws::hyperelastic::elasticStress
(
    const symmTensor2D& C,
    const label facei,
    symmTensor2D& S,
    scalar& W,
    const bool wrinkle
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
            << time_.timeName() << ": principal stretches "
            << Foam::sqrt(max(c1, 0)) << ", " << Foam::sqrt(max(c2, 0))
            << " (in-plane compression with wrinkling off, or a step too "
            << "large: see entries wrinkling and deltaTFactor of "
            << dict_.name() << ")" << exit(FatalError);
    }

    const scalar l1 = Foam::sqrt(c1);
    scalar l2 = Foam::sqrt(c2);

    scalar s1 = 0;
    scalar s2 = 0;
    law_.principalCauchy(l1, l2, s1, s2);

    const scalar theta = 0.5*Foam::atan2(C.xy(), hd);
    const scalar c = Foam::cos(theta);
    const scalar sn = Foam::sin(theta);

    if (wrinkle && s2 < 0)
    {
        // The full (compressive) state, kept with the weight
        // wrinklingResidual so that a wrinkled triangle cannot collapse
        const scalar beta = wrinklingResidual_;
        const scalar Wfull = law_.W(l1, l2);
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
            law_.principalCauchy(l1, mid, t1, t2);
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
        law_.principalCauchy(l1, l2n, s1n, s2n);

        // Relaxed: uniaxial tension s1n along the first direction
        W = (1 - beta)*law_.W(l1, l2n) + beta*Wfull;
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

    W = law_.W(l1, l2);

    const scalar S1 = s1/c1;
    const scalar S2 = s2/c2;

    S = symmTensor2D
    (
        S1*c*c + S2*sn*sn,
        (S1 - S2)*c*sn,
        S1*sn*sn + S2*c*c
    );
}


Foam::scalar Foam::membraneLaws::hyperelastic::elasticModulus
(
    const scalar l1,
    const scalar l2
) const
{
    return max(law_.tangentModulus(l1, l2), 4*law_.shearModulus());
}


void Foam::membraneLaws::hyperelastic::stress
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    const scalar V0,
    response& r
) const
{
    symmTensor2D Sh;
    scalar Wh;
    elasticStress(C, f.facei, Sh, Wh);

    r.S = symmTensor2D(Zero);
    r.S += Sh;
    r.W = Wh;
    r.eta = 0;
    r.power = 0;
}


void Foam::membraneLaws::hyperelastic::tangents
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    tensor& DC,
    tensor& DE
) const
{
    DC = tangent(C, Edot, f);
    DE = Zero;
}


void Foam::membraneLaws::hyperelastic::bendingStress
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    response& r
) const
{
    r.W = 0;
    elasticStress(C, f.facei, r.S, r.W, false);
    r.eta = 0;
    r.power = 0;
}


Foam::scalar Foam::membraneLaws::hyperelastic::waveModulus
(
    const facePoint& f,
    const scalar l1,
    const scalar l2
) const
{
    return elasticModulus(l1, l2);
}


Foam::scalar Foam::membraneLaws::hyperelastic::scaledDensity
(
    const facePoint& f,
    const scalar L,
    const scalar rho,
    const scalar eta,
    const scalar c,
    const scalar alpha,
    const scalar target,
    const scalar dte
) const
{
    return rho*sqr(target/dte);
}


// ************************************************************************* //
