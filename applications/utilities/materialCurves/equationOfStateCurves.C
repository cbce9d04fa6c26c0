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
    materialCurves section of the equation of state.

    system/materialCurvesDict, sub-dictionary equationOfState (all
    optional):
    \verbatim
    pressures   (1e5 50e6 100e6 150e6);  // absolute pressures [Pa]
    Tmin        300;                     // [K]
    Tmax        600;                     // [K]
    points      121;                     // temperatures, >= 2
    \endverbatim

    Writes
    - density.csv: p,T,rho,psi,bulkModulus for every pressure and
      temperature;
    - moltenForm.csv (models with a molten form): T,p,J,pMolten on the melt
      branch, for p = 0 and every pressure, with J = rho(0, T)/rho(p, T)
      = v(p, T)/v0(T).  pMolten(J, T) = p checks the inverse.

\*---------------------------------------------------------------------------*/

#include "materialCurves.H"
#include "equationOfState.H"
#include "coefficients.H"
#include "OFstream.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::materialCurves::writeEquationOfState
(
    const equationOfState& model,
    const dictionary& dict,
    const fileName& outputDir
)
{
    Info<< "equationOfState curves (" << model.type() << ")" << endl;

    const scalarList pressures
    (
        formFlow::readScalarList
        (
            dict,
            "pressures",
            scalarList({1e5, 50e6, 100e6, 150e6})
        )
    );
    const scalar Tmin = formFlow::readPositiveCoeff(dict, "Tmin", 300);
    const scalar Tmax = formFlow::readPositiveCoeff(dict, "Tmax", 600);
    const label nT = formFlow::readCount(dict, "points", 121, 2);

    formFlow::checkAbove(dict, "Tmax", Tmax, "Tmin", Tmin);

    // Density, compressibility and bulk modulus
    {
        const fileName file(outputDir/"density.csv");
        OFstream os(file);
        os.precision(15);

        os  << "p,T,rho,psi,bulkModulus" << nl;

        for (const scalar p : pressures)
        {
            for (label i = 0; i < nT; ++i)
            {
                const scalar T = gridValue(Tmin, Tmax, nT, i);

                os  << p << ',' << T << ','
                    << model.rho(p, T) << ','
                    << model.psi(p, T) << ','
                    << model.bulkModulus(p, T) << nl;
            }
        }

        Info<< "    Wrote " << file << endl;
    }

    // Molten form: the inverse of the melt branch
    if (model.hasMoltenForm())
    {
        const fileName file(outputDir/"moltenForm.csv");
        OFstream os(file);
        os.precision(15);

        os  << "T,p,J,pMolten" << nl;

        scalarList moltenPressures(1, Zero);
        for (const scalar p : pressures)
        {
            if (p != 0)
            {
                moltenPressures.append(p);
            }
        }

        label nRows = 0;

        for (const scalar p : moltenPressures)
        {
            for (label i = 0; i < nT; ++i)
            {
                const scalar T = gridValue(Tmin, Tmax, nT, i);

                // Both states on the melt branch, so that J = v/v0(T)
                if (model.isMelt(p, T) && model.isMelt(0, T))
                {
                    const scalar J = model.rho(0, T)/model.rho(p, T);

                    os  << T << ',' << p << ',' << J << ','
                        << model.pMolten(J, T) << nl;

                    ++nRows;
                }
            }
        }

        Info<< "    Wrote " << file << " (" << nRows
            << " states on the melt branch)" << endl;
    }
}


// ************************************************************************* //
