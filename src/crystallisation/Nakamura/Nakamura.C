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

#include "Nakamura.H"
#include "coefficients.H"
#include "addToRunTimeSelectionTable.H"
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace crystallisationModels
{
    defineTypeNameAndDebug(Nakamura, 0);
    addToRunTimeSelectionTable(crystallisationModel, Nakamura, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::crystallisationModels::Nakamura::readCoolingRateTable
(
    const dictionary& coeffs
)
{
    const word key("coolingRateTable");
    const List<scalarList> rows(coeffs.get<List<scalarList>>(key));

    if (rows.empty())
    {
        formFlow::badCoeff(coeffs, key, "needs at least one row");
    }

    const label nRows = rows.size();
    logRate_.setSize(nRows);
    KmaxTable_.setSize(nRows);
    TmaxTable_.setSize(nRows);
    DTable_.setSize(nRows);

    Info<< "        " << key.c_str() << " (coolingRate Kmax Tmax D)" << nl;

    forAll(rows, i)
    {
        const scalarList& row = rows[i];
        const string at("row " + Foam::name(i) + ": ");

        if (row.size() != 4)
        {
            formFlow::badCoeff
            (
                coeffs,
                key,
                at + "expected (coolingRate Kmax Tmax D), found "
              + Foam::name(row.size()) + " values"
            );
        }

        Info<< "            (" << row[0] << ' ' << row[1] << ' ' << row[2]
            << ' ' << row[3] << ')' << nl;

        if (!(row[0] > 0))
        {
            formFlow::badCoeff
            (
                coeffs, key, at + "coolingRate must be > 0 [K/s], found "
              + Foam::name(row[0])
            );
        }
        if (!(row[1] > 0))
        {
            formFlow::badCoeff
            (
                coeffs, key, at + "Kmax must be > 0 [1/s], found "
              + Foam::name(row[1])
            );
        }
        if (!(row[2] > 0))
        {
            formFlow::badCoeff
            (
                coeffs, key, at + "Tmax must be > 0 [K], found "
              + Foam::name(row[2])
            );
        }
        if (!(row[3] > 0))
        {
            formFlow::badCoeff
            (
                coeffs, key, at + "D must be > 0 [K], found "
              + Foam::name(row[3])
            );
        }
        if (i > 0 && !(row[0] > rows[i-1][0]))
        {
            formFlow::badCoeff
            (
                coeffs, key, at + "cooling rates must increase strictly, "
                "found " + Foam::name(row[0]) + " after "
              + Foam::name(rows[i-1][0])
            );
        }

        logRate_[i] = std::log(row[0]);
        KmaxTable_[i] = row[1];
        TmaxTable_[i] = row[2];
        DTable_[i] = row[3];
    }

    Info<< endl;
}


void Foam::crystallisationModels::Nakamura::parameters
(
    const scalar coolingRate,
    scalar& peakK,
    scalar& peakT,
    scalar& width
) const
{
    const label nRows = logRate_.size();

    if (!nRows)
    {
        peakK = Kmax_;
        peakT = Tmax_;
        width = D_;
        return;
    }

    // Clamped to the first row for coolingRate <= 0 (isothermal, heating)
    // and below the table, to the last row above it
    label i = 0;
    scalar w = 0;

    if (coolingRate > 0 && nRows > 1)
    {
        const scalar x = std::log(coolingRate);

        if (x >= logRate_[nRows - 1])
        {
            i = nRows - 2;
            w = 1;
        }
        else if (x > logRate_[0])
        {
            while (x >= logRate_[i + 1])
            {
                ++i;
            }
            w = (x - logRate_[i])/(logRate_[i + 1] - logRate_[i]);
        }
    }

    if (w > 0)
    {
        peakK = (1 - w)*KmaxTable_[i] + w*KmaxTable_[i + 1];
        peakT = (1 - w)*TmaxTable_[i] + w*TmaxTable_[i + 1];
        width = (1 - w)*DTable_[i] + w*DTable_[i + 1];
    }
    else
    {
        peakK = KmaxTable_[i];
        peakT = TmaxTable_[i];
        width = DTable_[i];
    }
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::scalar Foam::crystallisationModels::Nakamura::temperatureWidth
(
    const scalar coolingRate
) const
{
    return D(coolingRate);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::crystallisationModels::Nakamura::Nakamura(const dictionary& dict)
:
    crystallisationModel(dict),
    n_(0),
    dH_(0),
    Kmax_(0),
    Tmax_(0),
    D_(0)
{
    const dictionary& coeffs = formFlow::modelCoeffs(dict, typeName);

    Info<< "    Nakamura kinetics, Ziabicki rate constant" << nl
        << "    K = Kmax exp(-4 ln2 (T - Tmax)^2/D^2), X = 1 - exp(-theta^n)"
        << endl;

    n_ = formFlow::readPositiveCoeff(coeffs, "n");
    dH_ = formFlow::readNonNegativeCoeff(coeffs, "dH");

    if (coeffs.found("coolingRateTable"))
    {
        if
        (
            coeffs.found("Kmax")
         || coeffs.found("Tmax")
         || coeffs.found("D")
        )
        {
            IOWarningInFunction(coeffs)
                << "Kmax, Tmax and D are ignored: coolingRateTable given"
                << endl;
        }

        readCoolingRateTable(coeffs);
    }
    else
    {
        Kmax_ = formFlow::readPositiveCoeff(coeffs, "Kmax");
        Tmax_ = formFlow::readPositiveCoeff(coeffs, "Tmax");
        D_ = formFlow::readPositiveCoeff(coeffs, "D");
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::crystallisationModels::Nakamura::Kmax
(
    const scalar coolingRate
) const
{
    scalar peakK, peakT, width;
    parameters(coolingRate, peakK, peakT, width);
    return peakK;
}


Foam::scalar Foam::crystallisationModels::Nakamura::Tmax
(
    const scalar coolingRate
) const
{
    scalar peakK, peakT, width;
    parameters(coolingRate, peakK, peakT, width);
    return peakT;
}


Foam::scalar Foam::crystallisationModels::Nakamura::D
(
    const scalar coolingRate
) const
{
    scalar peakK, peakT, width;
    parameters(coolingRate, peakK, peakT, width);
    return width;
}


Foam::scalar Foam::crystallisationModels::Nakamura::K
(
    const scalar T,
    const scalar coolingRate
) const
{
    // 4 ln 2
    static const scalar fourLn2 = 4*std::log(2.0);

    scalar peakK, peakT, width;
    parameters(coolingRate, peakK, peakT, width);

    const scalar dT = T - peakT;

    return peakK*std::exp(-fourLn2*dT*dT/(width*width));
}


// ************************************************************************* //
