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

#include "massScaling.H"
#include "coefficients.H"
#include "keywordCheck.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::massScaling::massScaling(const dictionary& membraneProperties)
:
    target_(0)
{
    const dictionary* dictPtr = membraneProperties.findDict("massScaling");
    if (dictPtr)
    {
        // An unknown entry (a typo: deltaTT) is an error
        formFlow::keywordCheck::check(*dictPtr, {"deltaT"});
        target_ = formFlow::readPositiveCoeff(*dictPtr, "deltaT");
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField> Foam::massScaling::densities
(
    const membraneLaw& law,
    const UList<membraneLaw::facePoint>& f,
    const scalarField& L,
    const scalarField& m,
    const scalar rho,
    const scalar alpha,
    const scalar c
) const
{
    auto trho = tmp<scalarField>::New(L.size(), rho);
    scalarField& rhoT = trho.ref();
    if (!active())
    {
        return trho;
    }

    scalar m0 = 0;
    scalar added = 0;
    label nScaled = 0;
    scalar dtMin = GREAT;
    forAll(L, t)
    {
        // The law's viscosity at rest at the initial temperature (the
        // sheet is molten at the start: X = 0, J = 1)
        const scalar eta0 = law.restViscosity(f[t]);
        const scalar dte = alpha*law.deltaT(f[t], L[t], 1, 1, rho, eta0, c);
        m0 += m[t];
        dtMin = min(dtMin, dte);

        if (dte < target_)
        {
            rhoT[t] = law.scaledDensity
            (
                f[t], L[t], rho, eta0, c, alpha, target_, dte
            );
            added += (rhoT[t] - rho)*m[t]/rho;
            ++nScaled;
        }
    }

    // The whole sheet's (all processors)
    reduce(m0, sumOp<scalar>());
    reduce(added, sumOp<scalar>());
    reduce(nScaled, sumOp<label>());
    reduce(dtMin, minOp<scalar>());
    Info<< "Mass scaling to deltaT " << target_ << " s (smallest "
        << "element step " << dtMin << " s): " << nScaled << " of "
        << returnReduce(L.size(), sumOp<label>())
        << " triangles scaled, added mass " << added << " kg ("
        << 100*added/max(m0, VSMALL) << "% of " << m0 << " kg)" << endl;

    return trho;
}


// ************************************************************************* //
