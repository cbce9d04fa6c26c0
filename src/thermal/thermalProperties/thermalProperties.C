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

#include "thermalProperties.H"
#include "coefficients.H"
#include "OStringStream.H"
#include <cctype>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(thermalProperties, 0);
}

const Foam::scalar Foam::thermalProperties::TcheckMin = 200;

const Foam::scalar Foam::thermalProperties::TcheckMax = 800;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::autoPtr<Foam::Function1<Foam::scalar>>
Foam::thermalProperties::readPositiveFunction
(
    const dictionary& dict,
    const word& key
)
{
    autoPtr<Function1<scalar>> f(Function1<scalar>::New(key, dict));

    // Echo the entry as read, on one line
    {
        OStringStream os;
        f->writeData(os);
        const std::string text(os.str());

        std::string line;
        for (const char c : text)
        {
            const bool space = std::isspace(c);
            if (space && (line.empty() || line.back() == ' '))
            {
                continue;
            }
            if ((c == ')' || c == ';') && !line.empty() && line.back() == ' ')
            {
                line.back() = c;
                continue;
            }
            if (space && line.back() == '(')
            {
                continue;
            }
            line += (space ? ' ' : c);
        }
        if (!line.empty() && line.back() == ' ')
        {
            line.pop_back();
        }

        Info<< "        " << line.c_str() << endl;
    }

    // Sample every 10 K over [TcheckMin, TcheckMax]
    const label nSamples = 61;
    for (label i = 0; i < nSamples; ++i)
    {
        const scalar T =
            TcheckMin + (TcheckMax - TcheckMin)*i/(nSamples - 1);
        const scalar value = f->value(T);

        if (!(value > 0))
        {
            formFlow::badCoeff
            (
                dict,
                key,
                "must be > 0 for T in [" + Foam::name(TcheckMin) + ", "
              + Foam::name(TcheckMax) + "] K, found " + key + "("
              + Foam::name(T) + " K) = " + Foam::name(value)
            );
        }
    }

    return f;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::thermalProperties::thermalProperties(const dictionary& dict)
:
    Cp_(),
    kappa_(),
    kappaThickness_(),
    emissivity_(0)
{
    Info<< "Thermal properties" << endl;

    Cp_ = readPositiveFunction(dict, "Cp");
    kappa_ = readPositiveFunction(dict, "kappa");

    if (dict.found("kappaThickness"))
    {
        kappaThickness_ = readPositiveFunction(dict, "kappaThickness");
    }
    else
    {
        Info<< "        kappaThickness = kappa (default)" << endl;
    }

    emissivity_ = formFlow::readBoundedCoeff(dict, "emissivity", 0, 1, 0.9);
}


// ************************************************************************* //
