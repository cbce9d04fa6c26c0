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

#include "coefficients.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

void echo
(
    const Foam::word& key,
    const Foam::scalar value,
    const bool isDefault
)
{
    Foam::Info<< "        " << key.c_str() << ' ';
    for (Foam::label i = key.size(); i < 14; ++i)
    {
        Foam::Info<< ' ';
    }
    Foam::Info<< value;
    if (isDefault)
    {
        Foam::Info<< " (default)";
    }
    Foam::Info<< Foam::endl;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

const Foam::dictionary& Foam::formFlow::modelCoeffs
(
    const dictionary& dict,
    const word& modelType
)
{
    return dict.optionalSubDict(modelType + "Coeffs");
}


void Foam::formFlow::badCoeff
(
    const dictionary& dict,
    const word& key,
    const string& reason
)
{
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' in dictionary " << dict.name()
        << ": " << reason.c_str() << nl
        << exit(FatalIOError);
}


Foam::scalar Foam::formFlow::readCoeff
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = dict.get<scalar>(key);
    echo(key, value, false);
    return value;
}


Foam::scalar Foam::formFlow::readCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
)
{
    const bool found = dict.found(key);
    const scalar value = found ? dict.get<scalar>(key) : deflt;
    echo(key, value, !found);
    return value;
}


Foam::scalar Foam::formFlow::readPositiveCoeff
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = readCoeff(dict, key);
    if (!(value > 0))
    {
        badCoeff(dict, key, "must be > 0, found " + Foam::name(value));
    }
    return value;
}


Foam::scalar Foam::formFlow::readPositiveCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
)
{
    const scalar value = readCoeff(dict, key, deflt);
    if (!(value > 0))
    {
        badCoeff(dict, key, "must be > 0, found " + Foam::name(value));
    }
    return value;
}


Foam::scalar Foam::formFlow::readNonNegativeCoeff
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = readCoeff(dict, key);
    if (!(value >= 0))
    {
        badCoeff(dict, key, "must be >= 0, found " + Foam::name(value));
    }
    return value;
}


Foam::scalar Foam::formFlow::readNonNegativeCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
)
{
    const scalar value = readCoeff(dict, key, deflt);
    if (!(value >= 0))
    {
        badCoeff(dict, key, "must be >= 0, found " + Foam::name(value));
    }
    return value;
}


Foam::scalar Foam::formFlow::readBoundedCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar minValue,
    const scalar maxValue
)
{
    const scalar value = readCoeff(dict, key);
    if (!(value >= minValue && value <= maxValue))
    {
        badCoeff
        (
            dict,
            key,
            "must lie in [" + Foam::name(minValue) + ", "
          + Foam::name(maxValue) + "], found " + Foam::name(value)
        );
    }
    return value;
}


Foam::scalar Foam::formFlow::readBoundedCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar minValue,
    const scalar maxValue,
    const scalar deflt
)
{
    const scalar value = readCoeff(dict, key, deflt);
    if (!(value >= minValue && value <= maxValue))
    {
        badCoeff
        (
            dict,
            key,
            "must lie in [" + Foam::name(minValue) + ", "
          + Foam::name(maxValue) + "], found " + Foam::name(value)
        );
    }
    return value;
}


// ************************************************************************* //
