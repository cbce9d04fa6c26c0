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

#include "blend.H"
#include "solidStateModel.H"
#include "polymerMaterial.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace membraneLaws
{
    defineTypeNameAndDebug(blend, 0);
    addToRunTimeSelectionTable(membraneLaw, blend, dictionary);
}
}

const Foam::Enum<Foam::membraneLaws::blend::solidLawType>
Foam::membraneLaws::blend::solidLawNames
({
    { solidLawType::hyperelastic, "hyperelastic" },
    { solidLawType::solidState, "solidState" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneLaws::blend::blend
(
    const dictionary& dict,
    const polymerMaterial& material,
    const scalar pRef,
    const label nFaces
)
:
    membraneLaw(dict, material, nFaces),
    solidLaw_
    (
        solidLawNames.getOrDefault
        (
            "solidLaw",
            dict,
            solidLawType::hyperelastic
        )
    ),
    elastic_(),
    solid_(nullptr),
    viscous_(dict, material, pRef, 0)
{
    if (solidLaw_ == solidLawType::solidState)
    {
        solid_ = &material.solidState();
    }
    else
    {
        elastic_.reset(new hyperelastic(dict, material, pRef, 0));
    }

    Info<< "    solidLaw " << solidLawNames[solidLaw_]
        << (dict.found("solidLaw") ? "" : " (default)") << nl
        << "    solidOnsetX " << solidOnsetX_ << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::membraneLaws::blend::solidStateStress
(
    const symmTensor2D& C,
    const facePoint& f,
    symmTensor2D& S,
    scalar& W
) const
{
    S = symmTensor2D(Zero);
    W = 0;

    // Molten until the onset of crystallisation: no solid strain
    if (!faceFrozen_[f.facei])
    {
        return;
    }

    // The face's reference basis (E1, E2, N) and Cm = Fm^T Fm in it
    const vector& E1 = f.E1;
    const vector& E2 = f.E2;
    const vector& N = f.N;
    const tensor& Fm = faceFmolten_[f.facei];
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::membraneLaws::blend::stress
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    const scalar V0,
    response& r
) const
{
    blendStress(C, Edot, f, V0, r, false);
}


void Foam::membraneLaws::blend::bendingStress
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    response& r
) const
{
    blendStress(C, Edot, f, 1, r, true);
}


void Foam::membraneLaws::blend::blendStress
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    const scalar V0,
    response& r,
    const bool bending
) const
{
    // Weight of the solid part: the face's crystallinity
    const scalar Xs = f.X;

    r.S = symmTensor2D(Zero);
    r.W = 0;
    if (Xs > 0)
    {
        symmTensor2D Sh;
        scalar Wh;
        if (solid_)
        {
            solidStateStress(C, f, Sh, Wh);
        }
        else if (bending)
        {
            elastic_->elasticStress(C, f.facei, Sh, Wh, false);
        }
        else
        {
            elastic_->elasticStress(C, f.facei, Sh, Wh);
        }
        r.S += Xs*Sh;
        r.W = Xs*Wh;
    }

    r.eta = 0;
    r.power = 0;
    if (Xs < 1)
    {
        symmTensor2D Sv;
        scalar eta;
        viscous_.viscousStress(C, Edot, f.T, Sv, eta);

        // The melt's Cauchy stress acts on the current volume J h0 A0
        const scalar Jv = f.J;
        r.S += ((1 - Xs)*Jv)*Sv;
        r.eta = (1 - Xs)*Jv*eta;
        r.power =
            V0*(1 - Xs)*Jv
           *(
                Sv.xx()*Edot.xx() + 2*Sv.xy()*Edot.xy()
              + Sv.yy()*Edot.yy()
            );
    }
}


void Foam::membraneLaws::blend::tangents
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    tensor& DC,
    tensor& DE
) const
{
    const scalar Xs = f.X;

    DC = Zero;
    DE = Zero;
    if (Xs > 0)
    {
        // The solid part (elastic: no rate), the step of differenceTangent
        auto solidS = [&](const symmTensor2D& Cs)
        {
            symmTensor2D Sh;
            scalar Wh;
            if (solid_)
            {
                solidStateStress(Cs, f, Sh, Wh);
            }
            else
            {
                elastic_->elasticStress(Cs, f.facei, Sh, Wh);
            }
            return Sh;
        };
        const scalar h = 1e-6*max(0.5*(mag(C.xx()) + mag(C.yy())), SMALL);
        DC += Xs*centralDifference(solidS, C, h);
    }
    if (Xs < 1)
    {
        tensor DCv, DEv;
        viscous_.viscousTangents(C, Edot, f.T, DCv, DEv);
        const scalar w = (1 - Xs)*f.J;
        DC += w*DCv;
        DE += w*DEv;
    }
}


Foam::scalar Foam::membraneLaws::blend::waveModulus
(
    const facePoint& f,
    const scalar l1,
    const scalar l2
) const
{
    if (solid_)
    {
        // St. Venant-Kirchhoff stiffens with the stretch: the reference
        // tangent dP/dl = E (3 l^2 - lm^2)/2 <= 1.5 E l^2, and the step is
        // taken on the current height (l L0): M = 1.5 l^4 M0
        return
            f.X*solid_->maxWaveModulus()*max(scalar(1), 1.5*sqr(sqr(l1)));
    }
    return f.X*elastic_->elasticModulus(l1, l2);
}


// ************************************************************************* //
