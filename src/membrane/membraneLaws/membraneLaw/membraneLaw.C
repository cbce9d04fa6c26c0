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

#include "membraneLaw.H"
#include "polymerMaterial.H"
#include "Time.H"
#include "coefficients.H"
#include "sheetState.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(membraneLaw, 0);
    defineRunTimeSelectionTable(membraneLaw, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::membraneLaw::membraneLaw
(
    const dictionary& dict,
    const polymerMaterial& material,
    const label nFaces
)
:
    dict_(dict),
    time_(material.time()),
    solidOnsetX_
    (
        formFlow::readBoundedCoeff(dict, "solidOnsetX", 0, 1, 0.01)
    ),
    faceFrozen_(nFaces, false),
    faceFmolten_(nFaces, tensor::I)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tensor Foam::membraneLaw::differenceTangent
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    const scalar eps
) const
{
    // Step relative to the size of C (C ~ I at rest)
    const scalar h = eps*max(0.5*(mag(C.xx()) + mag(C.yy())), SMALL);

    tensor D(Zero);
    for (direction j = 0; j < 3; ++j)
    {
        symmTensor2D dC(Zero);
        dC[j] = h;

        response rp;
        response rm;
        stress(C + dC, Edot, f, 1, rp);
        stress(C - dC, Edot, f, 1, rm);

        for (direction i = 0; i < 3; ++i)
        {
            D[3*i + j] = (rp.S[i] - rm.S[i])/(2*h);
        }
    }
    return D;
}


Foam::tensor Foam::membraneLaw::tangent
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f
) const
{
    if (analyticTangents(f))
    {
        tensor DC, DE;
        tangents(C, Edot, f, DC, DE);
        return DC;
    }
    return differenceTangent(C, Edot, f, 1e-6);
}


Foam::tensor Foam::membraneLaw::differenceRateTangent
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    const scalar eps
) const
{
    // Step relative to the rate, at least eps [1/s] (a sheet at rest)
    const scalar h =
        eps*max(0.5*(mag(Edot.xx()) + mag(Edot.yy())) + mag(Edot.xy()), 1);

    tensor D(Zero);
    for (direction j = 0; j < 3; ++j)
    {
        symmTensor2D dE(Zero);
        dE[j] = h;

        response rp;
        response rm;
        stress(C, Edot + dE, f, 1, rp);
        stress(C, Edot - dE, f, 1, rm);

        for (direction i = 0; i < 3; ++i)
        {
            D[3*i + j] = (rp.S[i] - rm.S[i])/(2*h);
        }
    }
    return D;
}


void Foam::membraneLaw::tangents
(
    const symmTensor2D& C,
    const symmTensor2D& Edot,
    const facePoint& f,
    tensor& DC,
    tensor& DE
) const
{
    DC = tangent(C, Edot, f);
    DE = differenceRateTangent(C, Edot, f, 1e-6);
}


Foam::scalar Foam::membraneLaw::deltaT
(
    const facePoint& f,
    const scalar L,
    const scalar l1,
    const scalar l2,
    const scalar rho,
    const scalar eta,
    const scalar c
) const
{
    // Elastic part: omega = 2 c/L with c = sqrt(M/rho)
    const scalar M = waveModulus(f, l1, l2);
    const scalar omega = 2*Foam::sqrt(M/rho)/L;

    // Viscous and mass damping: c_d = (4 eta/rho)(4/L^2) + c; the
    // central-difference limit of a damped mode is
    // (2/omega)(sqrt(1 + zeta^2) - zeta), zeta = c_d/(2 omega)
    const scalar cd = 16*eta/(rho*sqr(L)) + c;

    return 2/(Foam::sqrt(sqr(omega) + sqr(0.5*cd)) + 0.5*cd);
}


Foam::scalar Foam::membraneLaw::scaledDensity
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
    scalar lo = rho;
    scalar hi = rho*sqr(target/dte);
    while (alpha*deltaT(f, L, 1, 1, hi, eta, c) < target)
    {
        hi *= 2;
    }
    for (label iter = 0; iter < 100; ++iter)
    {
        const scalar mid = Foam::sqrt(lo*hi);
        if (alpha*deltaT(f, L, 1, 1, mid, eta, c) < target)
        {
            lo = mid;
        }
        else
        {
            hi = mid;
        }
    }
    return hi;
}


bool Foam::membraneLaw::onset(const scalarField& X) const
{
    forAll(X, facei)
    {
        if (!faceFrozen_[facei] && X[facei] > solidOnsetX_)
        {
            return true;
        }
    }
    return false;
}


void Foam::membraneLaw::setCrystallinity
(
    const scalarField& X,
    const tensorField& F
)
{
    // Onset of crystallisation: freeze the molten-state deformation
    forAll(X, facei)
    {
        if (!faceFrozen_[facei] && X[facei] > solidOnsetX_)
        {
            faceFmolten_[facei] = F[facei];
            faceFrozen_[facei] = true;
        }
    }
}


void Foam::membraneLaw::moltenDeformationGradients(tensorField& F) const
{
    forAll(F, facei)
    {
        if (faceFrozen_[facei])
        {
            F[facei] = faceFmolten_[facei];
        }
    }
}


void Foam::membraneLaw::writeState(Ostream& os) const
{
    os.writeEntry("faceFrozen", faceFrozen_);
    os.writeEntry("faceFmolten", faceFmolten_);
}


void Foam::membraneLaw::readState(const dictionary& state)
{
    if (state.found("faceFrozen"))
    {
        faceFrozen_ = sheetState::get<boolList>(state, "faceFrozen");
        faceFmolten_ = sheetState::get<tensorField>(state, "faceFmolten");
    }
}


// ************************************************************************* //
