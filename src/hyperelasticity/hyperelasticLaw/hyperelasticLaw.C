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

#include "hyperelasticLaw.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(hyperelasticLaw, 0);
    defineRunTimeSelectionTable(hyperelasticLaw, dictionary);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::symmTensor2D Foam::hyperelasticLaw::secondPK
(
    const symmTensor2D& C
) const
{
    // Eigenvalues c1 >= c2 of C and the angle theta of the first principal
    // direction n1 = (cos(theta), sin(theta)); equal eigenvalues give
    // theta = 0, any basis being principal then
    const scalar m = 0.5*(C.xx() + C.yy());
    const scalar hd = 0.5*(C.xx() - C.yy());
    const scalar r = Foam::sqrt(sqr(hd) + sqr(C.xy()));
    const scalar c1 = m + r;
    const scalar c2 = m - r;

    if (!(c2 > 0))
    {
        FatalErrorInFunction
            << "Right Cauchy-Green tensor " << C
            << " is not positive definite" << nl
            << exit(FatalError);
    }

    const scalar theta = 0.5*Foam::atan2(C.xy(), hd);
    const scalar c = Foam::cos(theta);
    const scalar s = Foam::sin(theta);

    scalar sigma1 = 0;
    scalar sigma2 = 0;
    principalCauchy(Foam::sqrt(c1), Foam::sqrt(c2), sigma1, sigma2);

    const scalar S1 = sigma1/c1;
    const scalar S2 = sigma2/c2;

    return symmTensor2D
    (
        S1*c*c + S2*s*s,
        (S1 - S2)*c*s,
        S1*s*s + S2*c*c
    );
}


Foam::scalar Foam::hyperelasticLaw::tangentModulus
(
    const scalar l1,
    const scalar l2
) const
{
    // Step in ln(l) near the optimum eps^(1/3): truncation error
    // (alpha h)^2/6 ~ 2e-11 alpha^2 relative for a term l^alpha, round-off
    // ~ eps/h ~ 1e-11 relative
    const scalar h = 1e-5;
    const scalar up = Foam::exp(h);
    const scalar down = Foam::exp(-h);

    scalar sp1 = 0, sp2 = 0, sm1 = 0, sm2 = 0;

    principalCauchy(l1*up, l2, sp1, sp2);
    principalCauchy(l1*down, l2, sm1, sm2);
    const scalar M1 = (sp1 - sm1)/(2*h);

    principalCauchy(l1, l2*up, sp1, sp2);
    principalCauchy(l1, l2*down, sm1, sm2);
    const scalar M2 = (sp2 - sm2)/(2*h);

    return max(M1, M2);
}


// ************************************************************************* //
