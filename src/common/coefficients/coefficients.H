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

Namespace
    Foam::formFlow

Description
    Readers for model coefficients.  Every coefficient a model reads is
    echoed to the log, with "(default)" when it was not in the dictionary,
    so that a run's log documents the material card it actually used.
    Out-of-range values stop with a FatalIOError that names the dictionary
    (file, sub-dictionary path and line) and the entry.

SourceFiles
    coefficients.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowCoefficients_H
#define formFlowCoefficients_H

#include "dictionary.H"
#include "scalarList.H"
#include "FlatOutput.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

//- The coefficients of model modelType: the optional sub-dictionary
//  <modelType>Coeffs, else dict itself
const dictionary& modelCoeffs(const dictionary& dict, const word& modelType);

//- Echo an entry to the log: key padded to the coefficient column, then
//  value, then " (default)" when isDefault
template<class Type>
void echoEntry(const word& key, const Type& value, const bool isDefault);

//- Read an optional entry of any type and echo it
template<class Type>
Type readEntry(const dictionary& dict, const word& key, const Type& deflt);

//- Read a required scalar and echo it
scalar readCoeff(const dictionary& dict, const word& key);

//- Read an optional scalar and echo it
scalar readCoeff(const dictionary& dict, const word& key, const scalar deflt);

//- Read a required scalar that must be strictly positive
scalar readPositiveCoeff(const dictionary& dict, const word& key);

//- Read an optional scalar that must be strictly positive
scalar readPositiveCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
);

//- Read a required scalar that must be non-negative
scalar readNonNegativeCoeff(const dictionary& dict, const word& key);

//- Read an optional scalar that must be non-negative
scalar readNonNegativeCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar deflt
);

//- Read a required scalar bounded to [minValue, maxValue]
scalar readBoundedCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar minValue,
    const scalar maxValue
);

//- Read an optional scalar bounded to [minValue, maxValue]
scalar readBoundedCoeff
(
    const dictionary& dict,
    const word& key,
    const scalar minValue,
    const scalar maxValue,
    const scalar deflt
);

//- Read an optional label (a count of points or steps) that must be
//  >= minValue, and echo it
label readCount
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label minValue
);

//- Read an optional list of scalars that must not be empty, and echo it
scalarList readScalarList
(
    const dictionary& dict,
    const word& key,
    const scalarList& deflt
);

//- Read an optional list of scalars that must not be empty and whose
//  values must all be strictly positive, and echo it
scalarList readPositiveScalarList
(
    const dictionary& dict,
    const word& key,
    const scalarList& deflt
);

//- Stop with a FatalIOError naming dict and key unless value > lower,
//  the value of the entry lowerKey (a range maximum above its minimum)
void checkAbove
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const word& lowerKey,
    const scalar lower
);

//- Stop with a FatalIOError naming dict and key
void badCoeff
(
    const dictionary& dict,
    const word& key,
    const string& reason
);


} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * Template Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::formFlow::echoEntry
(
    const word& key,
    const Type& value,
    const bool isDefault
)
{
    Info<< "        " << key.c_str() << ' ';
    for (label i = key.size(); i < 14; ++i)
    {
        Info<< ' ';
    }
    Info<< value;
    if (isDefault)
    {
        Info<< " (default)";
    }
    Info<< endl;
}


template<class Type>
Type Foam::formFlow::readEntry
(
    const dictionary& dict,
    const word& key,
    const Type& deflt
)
{
    const bool found = dict.found(key);
    const Type value(found ? dict.get<Type>(key) : deflt);
    echoEntry(key, value, !found);
    return value;
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
