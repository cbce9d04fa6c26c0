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

InNamespace
    Foam::materialCurves

Description
    The thermal section of materialCurves: Cp(T), kappa(T) and
    kappaThickness(T).

    Entries of the thermal sub-dictionary of materialCurvesDict, all
    optional:
    \verbatim
    thermal
    {
        Tmin    300;    // [K]
        Tmax    600;    // [K], > Tmin
        points  61;     // number of temperatures
    }
    \endverbatim

    File written: thermal.csv with columns T,Cp,kappa,kappaThickness.

\*---------------------------------------------------------------------------*/

#include "materialCurves.H"
#include "thermalProperties.H"
#include "coefficients.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::materialCurves::writeThermal
(
    const thermalProperties& thermal,
    const dictionary& dict,
    const fileName& outputDir
)
{
    Info<< "Thermal curves" << endl;

    const scalar Tmin = formFlow::readPositiveCoeff(dict, "Tmin", 300);
    const scalar Tmax = formFlow::readPositiveCoeff(dict, "Tmax", 600);
    formFlow::checkAbove(dict, "Tmax", Tmax, "Tmin", Tmin);

    const label points = formFlow::readCount(dict, "points", 61, 2);

    OFstream os(outputDir/"thermal.csv");
    os.precision(15);
    os  << "T,Cp,kappa,kappaThickness" << nl;

    for (label i = 0; i < points; ++i)
    {
        const scalar T = Tmin + (Tmax - Tmin)*i/(points - 1);

        os  << T << ',' << thermal.Cp(T) << ',' << thermal.kappa(T) << ','
            << thermal.kappaThickness(T) << nl;
    }

    Info<< "    wrote " << os.name().name() << ": Cp, kappa, kappaThickness"
        << " at " << points << " temperatures (emissivity "
        << thermal.emissivity() << ')' << nl << endl;
}


// ************************************************************************* //
