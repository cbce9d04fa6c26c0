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

Description
    The density, compressibility and viscosity of the card over the grids
    of the curves, checked before any file is written: a negative or
    non-finite value is a FatalIOError naming the card's family, the
    quantity, T and p (issue 17); the ranges of the curves and the initial
    orientation tensor A0 are checked here too, so that a bad input stops
    before any table is written.  The grids are those of
    equationOfStateCurves.C and viscosityCurves.C (same entries and
    defaults).

\*---------------------------------------------------------------------------*/

#include "materialCurves.H"
#include "equationOfState.H"
#include "viscosityLaw.H"
#include "fibreOrientationModel.H"
#include "coefficients.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Stop naming the family unless v is finite and positive (or zero if
//  zeroAllowed)
void checkValue
(
    const Foam::dictionary& cardDict,
    const Foam::word& family,
    const Foam::word& modelType,
    const char* quantity,
    const Foam::scalar v,
    const Foam::scalar T,
    const Foam::scalar p,
    const bool zeroAllowed
)
{
    using namespace Foam;

    if (!std::isfinite(v) || v < 0 || (!zeroAllowed && v == 0))
    {
        FatalIOErrorInFunction(cardDict)
            << "The card's " << family << " (" << modelType << ", entry "
            << family << " of " << cardDict.name() << ") gives "
            << quantity << " = " << v << " at T = " << T << " K, p = " << p
            << " Pa: " << (zeroAllowed ? "negative" : "not positive")
            << " or not finite; check the coefficients of " << family
            << ", or the temperature and pressure ranges of its curves in"
            << " system/materialCurvesDict" << nl << exit(FatalIOError);
    }
}


//- Stop naming dict and key unless v is positive and finite
void checkPositive
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::scalar v
)
{
    if (!std::isfinite(v) || v <= 0)
    {
        Foam::formFlow::badCoeff
        (
            dict,
            key,
            "must be positive and finite, found " + Foam::name(v)
        );
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::materialCurves::checkEquationOfState
(
    const equationOfState& model,
    const dictionary& cardDict,
    const dictionary& dict
)
{
    const scalarList pressures
    (
        dict.getOrDefault<scalarList>
        (
            "pressures",
            scalarList({1e5, 50e6, 100e6, 150e6})
        )
    );
    const scalar Tmin = dict.getOrDefault<scalar>("Tmin", 300);
    const scalar Tmax = dict.getOrDefault<scalar>("Tmax", 600);
    const label nT = max(dict.getOrDefault<label>("points", 121), 2);

    checkPositive(dict, "Tmin", Tmin);
    checkPositive(dict, "Tmax", Tmax);
    formFlow::checkAbove(dict, "Tmax", Tmax, "Tmin", Tmin);
    for (const scalar p : pressures)
    {
        if (!std::isfinite(p) || p < 0)
        {
            formFlow::badCoeff
            (
                dict,
                "pressures",
                "must be non-negative and finite, found " + Foam::name(p)
            );
        }
    }

    for (const scalar p : pressures)
    {
        for (label i = 0; i < nT; ++i)
        {
            const scalar T = gridValue(Tmin, Tmax, nT, i);
            // A gas has no density at p = 0: zero allowed there only
            checkValue
            (
                cardDict, "equationOfState", model.type(), "rho",
                model.rho(p, T), T, p, p == 0
            );
            checkValue
            (
                cardDict, "equationOfState", model.type(), "psi",
                model.psi(p, T), T, p, true
            );
        }
    }
}


void Foam::materialCurves::checkViscosity
(
    const viscosityLaw& model,
    const dictionary& cardDict,
    const dictionary& dict
)
{
    const scalarList temperatures
    (
        dict.getOrDefault<scalarList>
        (
            "temperatures",
            scalarList({523.15, 553.15, 583.15})
        )
    );
    const scalar p = dict.getOrDefault<scalar>("pressure", 1e5);
    const scalar gdMin = dict.getOrDefault<scalar>("shearRateMin", 1e-3);
    const scalar gdMax = dict.getOrDefault<scalar>("shearRateMax", 1e6);
    const label nGd = max(dict.getOrDefault<label>("points", 91), 2);
    const scalar Tmin = dict.getOrDefault<scalar>("Tmin", 400);
    const scalar Tmax = dict.getOrDefault<scalar>("Tmax", 620);
    const label nT = max(dict.getOrDefault<label>("TPoints", 221), 2);

    checkPositive(dict, "shearRateMin", gdMin);
    checkPositive(dict, "shearRateMax", gdMax);
    checkPositive(dict, "Tmin", Tmin);
    checkPositive(dict, "Tmax", Tmax);
    for (const scalar T : temperatures)
    {
        checkPositive(dict, "temperatures", T);
    }
    formFlow::checkAbove(dict, "shearRateMax", gdMax, "shearRateMin", gdMin);
    formFlow::checkAbove(dict, "Tmax", Tmax, "Tmin", Tmin);

    const scalar lnRatio = log(gdMax/gdMin);

    for (const scalar T : temperatures)
    {
        for (label i = 0; i < nGd; ++i)
        {
            const scalar gd =
                (i == nGd - 1) ? gdMax : gdMin*exp(lnRatio*i/(nGd - 1));
            checkValue
            (
                cardDict, "viscosity", model.type(), "eta",
                model.eta(T, gd, p), T, p, false
            );
        }
    }

    for (label i = 0; i < nT; ++i)
    {
        const scalar T = gridValue(Tmin, Tmax, nT, i);
        checkValue
        (
            cardDict, "viscosity", model.type(), "eta0",
            model.eta0(T, p), T, p, false
        );
    }
}


void Foam::materialCurves::checkFibreOrientation(const dictionary& dict)
{
    if (!dict.found("A0"))
    {
        return;
    }

    const symmTensor A0(dict.get<symmTensor>("A0"));
    const string defect(fibreOrientationModel::orientationDefect(A0));
    if (!defect.empty())
    {
        formFlow::badCoeff
        (
            dict,
            "A0",
            "not an orientation tensor (needs tr(A0) = 1 and no negative"
            " eigenvalue): " + defect
        );
    }
}


// ************************************************************************* //
