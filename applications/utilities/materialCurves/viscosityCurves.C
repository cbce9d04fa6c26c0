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
    materialCurves section of the viscosity.

    system/materialCurvesDict, sub-dictionary viscosity (all optional):
    \verbatim
    temperatures  (523.15 553.15 583.15);  // flow curves [K]
    pressure      1e5;                     // absolute pressure [Pa]
    shearRateMin  1e-3;                    // [1/s] > 0
    shearRateMax  1e6;                     // [1/s]
    points        91;                      // log-spaced shear rates
    Tmin          400;                     // zero-shear curve [K]
    Tmax          620;                     // [K]
    TPoints       221;                     // zero-shear temperatures
    \endverbatim

    Writes
    - viscosity.csv: T,p,shearRate,eta, the flow curves at each temperature;
    - zeroShearViscosity.csv: T,p,eta0 over Tmin..Tmax.

\*---------------------------------------------------------------------------*/

#include "materialCurves.H"
#include "viscosityLaw.H"
#include "coefficients.H"
#include "OFstream.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::materialCurves::writeViscosity
(
    const viscosityLaw& model,
    const dictionary& dict,
    const fileName& outputDir
)
{
    Info<< "viscosity curves (" << model.type() << ")" << endl;

    const scalarList temperatures
    (
        formFlow::readScalarList
        (
            dict,
            "temperatures",
            scalarList({523.15, 553.15, 583.15})
        )
    );
    const scalar p = formFlow::readCoeff(dict, "pressure", 1e5);
    const scalar gdMin =
        formFlow::readPositiveCoeff(dict, "shearRateMin", 1e-3);
    const scalar gdMax =
        formFlow::readPositiveCoeff(dict, "shearRateMax", 1e6);
    const label nGd = formFlow::readCount(dict, "points", 91, 2);
    const scalar Tmin = formFlow::readPositiveCoeff(dict, "Tmin", 400);
    const scalar Tmax = formFlow::readPositiveCoeff(dict, "Tmax", 620);
    const label nT = formFlow::readCount(dict, "TPoints", 221, 2);

    formFlow::checkAbove(dict, "shearRateMax", gdMax, "shearRateMin", gdMin);
    formFlow::checkAbove(dict, "Tmax", Tmax, "Tmin", Tmin);

    // Flow curves, log-spaced shear rates
    {
        const fileName file(outputDir/"viscosity.csv");
        OFstream os(file);
        os.precision(15);

        os  << "T,p,shearRate,eta" << nl;

        const scalar lnRatio = log(gdMax/gdMin);

        for (const scalar T : temperatures)
        {
            for (label i = 0; i < nGd; ++i)
            {
                const scalar gd =
                    (i == nGd - 1)
                  ? gdMax
                  : gdMin*exp(lnRatio*i/(nGd - 1));

                os  << T << ',' << p << ',' << gd << ','
                    << model.eta(T, gd, p) << nl;
            }
        }

        Info<< "    Wrote " << file << endl;
    }

    // Zero-shear viscosity against temperature
    {
        const fileName file(outputDir/"zeroShearViscosity.csv");
        OFstream os(file);
        os.precision(15);

        os  << "T,p,eta0" << nl;

        for (label i = 0; i < nT; ++i)
        {
            const scalar T =
                (i == nT - 1) ? Tmax : Tmin + (Tmax - Tmin)*i/(nT - 1);

            os  << T << ',' << p << ',' << model.eta0(T, p) << nl;
        }

        Info<< "    Wrote " << file << endl;
    }
}


// ************************************************************************* //
