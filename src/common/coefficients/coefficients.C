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

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

scalar checkPositive(const dictionary& dict, const word& key, const scalar v)
{
    if (!(v > 0))
    {
        formFlow::badCoeff(dict, key, "must be > 0, found " + Foam::name(v));
    }
    return v;
}


scalar checkNonNegative
(
    const dictionary& dict,
    const word& key,
    const scalar v
)
{
    if (!(v >= 0))
    {
        formFlow::badCoeff(dict, key, "must be >= 0, found " + Foam::name(v));
    }
    return v;
}


scalar checkBounded
(
    const dictionary& dict,
    const word& key,
    const scalar v,
    const scalar minValue,
    const scalar maxValue
)
{
    if (!(v >= minValue && v <= maxValue))
    {
        formFlow::badCoeff
        (
            dict,
            key,
            "must lie in [" + Foam::name(minValue) + ", "
          + Foam::name(maxValue) + "], found " + Foam::name(v)
        );
    }
    return v;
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


void Foam::formFlow::checkAbove
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const word& lowerKey,
    const scalar lower
)
{
    if (!(value > lower))
    {
        badCoeff
        (
            dict,
            key,
            "must be > " + lowerKey + " = " + Foam::name(lower)
          + ", found " + Foam::name(value)
        );
    }
}


Foam::scalar Foam::formFlow::readCoeff
(
    const dictionary& dict,
    const word& key
)
{
    const scalar value = dict.get<scalar>(key);
    echoEntry(key, value, false);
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
    echoEntry(key, value, !found);
    return value;
}


Foam::scalar Foam::formFlow::readPositiveCoeff
(
    const dictionary& dict,
    const word& key
)
{
    return checkPositive(dict, key, readCoeff(dict, key));
}


Foam::scalar Foam::formFlow::readPositiveCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
)
{
    return checkPositive(dict, key, readCoeff(dict, key, deflt));
}


Foam::scalar Foam::formFlow::readNonNegativeCoeff
(
    const dictionary& dict,
    const word& key
)
{
    return checkNonNegative(dict, key, readCoeff(dict, key));
}


Foam::scalar Foam::formFlow::readNonNegativeCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
)
{
    return checkNonNegative(dict, key, readCoeff(dict, key, deflt));
}


Foam::scalar Foam::formFlow::readBoundedCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar minValue,
    const scalar maxValue
)
{
    return checkBounded(dict, key, readCoeff(dict, key), minValue, maxValue);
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
    return
        checkBounded
        (
            dict, key, readCoeff(dict, key, deflt), minValue, maxValue
        );
}


Foam::label Foam::formFlow::readCount
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label minValue
)
{
    const label value = readEntry<label>(dict, key, deflt);
    if (value < minValue)
    {
        badCoeff
        (
            dict,
            key,
            "must be >= " + Foam::name(minValue) + ", found "
          + Foam::name(value)
        );
    }
    return value;
}


Foam::scalarList Foam::formFlow::readScalarList
(
    const dictionary& dict,
    const word& key,
    const scalarList& deflt
)
{
    const bool found = dict.found(key);
    const scalarList values(found ? dict.get<scalarList>(key) : deflt);
    echoEntry(key, flatOutput(values), !found);

    if (values.empty())
    {
        badCoeff(dict, key, "needs at least one value");
    }
    return values;
}


Foam::scalarList Foam::formFlow::readPositiveScalarList
(
    const dictionary& dict,
    const word& key,
    const scalarList& deflt
)
{
    const scalarList values(readScalarList(dict, key, deflt));
    for (const scalar value : values)
    {
        if (!(value > 0))
        {
            badCoeff
            (
                dict, key, "values must be > 0, found " + Foam::name(value)
            );
        }
    }
    return values;
}


// ************************************************************************* //
