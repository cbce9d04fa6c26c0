/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
Description
    The start-up checks of squeezeFlowFoam's input (issue 17): the time
    controls of system/controlDict and the first bad value of a field.
    Every defect stops with a FatalIOError naming the file and the entry or
    field (and the cell or boundary face).  Used by checkControlDict.H,
    readTimeControls.H and checkInitialFields.H.

\*---------------------------------------------------------------------------*/

#ifndef squeezeFlowInputChecks_H
#define squeezeFlowInputChecks_H

#include "dictionary.H"
#include "volFields.H"
#include "Switch.H"
#include "OStringStream.H"
#include "toolContactTemperatureFvPatchScalarField.H"

//- A FatalIOError reading the file of the field f
#define FieldIOErrorInFunction(f)                                             \
    ::Foam::FatalIOError                                                      \
    (                                                                         \
        FUNCTION_NAME, __FILE__, __LINE__, (f).objectPath(), -1, -1           \
    )

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace squeezeFlowChecks
{

//- Stop naming dict and key unless the entry, when present, is a positive
//  finite number (at most upper when upper > 0)
inline void checkPositiveEntry
(
    const dictionary& dict,
    const word& key,
    const scalar upper = -1
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return;
    }

    const scalar v = dict.get<scalar>(key, keyType::LITERAL);

    if (!std::isfinite(v) || v <= 0 || (upper > 0 && v > upper))
    {
        FatalIOErrorInFunction(dict)
            << "Entry " << key << " " << v << " in " << dict.name()
            << " must be positive and finite";
        if (upper > 0)
        {
            FatalIOError << " and at most " << upper;
        }
        FatalIOError << nl << exit(FatalIOError);
    }
}


//- The time controls of system/controlDict: steps, Courant limits, the
//  press's step limit, the write interval and the time span
inline void checkTimeControls(const dictionary& controlDict)
{
    checkPositiveEntry(controlDict, "deltaT");
    checkPositiveEntry(controlDict, "maxDeltaT");
    checkPositiveEntry(controlDict, "maxCo");
    checkPositiveEntry(controlDict, "maxAlphaCo");
    checkPositiveEntry(controlDict, "maxGapFraction", 1);
    checkPositiveEntry(controlDict, "writeInterval");

    const word startFrom
    (
        controlDict.getOrDefault<word>("startFrom", "startTime")
    );
    const word stopAt(controlDict.getOrDefault<word>("stopAt", "endTime"));

    if (stopAt == "endTime" && controlDict.found("endTime"))
    {
        const scalar endTime = controlDict.get<scalar>("endTime");
        const scalar startTime =
            controlDict.getOrDefault<scalar>("startTime", 0);

        if
        (
            !std::isfinite(endTime)
         || (startFrom == "startTime" && !(endTime > startTime))
        )
        {
            FatalIOErrorInFunction(controlDict)
                << "Entry endTime " << endTime << " in "
                << controlDict.name() << " must be finite and above"
                << " startTime " << startTime << nl << exit(FatalIOError);
        }
    }
}


//- Where the first value of f with bad(value) is ("cell i at (x y z)",
//  "face i of patch name"), its value in value; empty if none
template<class Type, class Predicate>
string firstBad
(
    const GeometricField<Type, fvPatchField, volMesh>& f,
    const Predicate& bad,
    Type& value
)
{
    const Field<Type>& fi = f.primitiveField();
    forAll(fi, celli)
    {
        if (bad(fi[celli]))
        {
            value = fi[celli];
            OStringStream os;
            os  << "cell " << celli << " at " << f.mesh().C()[celli];
            return os.str();
        }
    }

    forAll(f.boundaryField(), patchi)
    {
        const fvPatchField<Type>& pf = f.boundaryField()[patchi];
        forAll(pf, facei)
        {
            if (bad(pf[facei]))
            {
                value = pf[facei];
                OStringStream os;
                os  << "face " << facei << " of patch "
                    << pf.patch().name();
                return os.str();
            }
        }
    }

    return string::null;
}


//- Stop naming the field file of f and the first value with bad(value)
template<class Type, class Predicate>
void checkField
(
    const GeometricField<Type, fvPatchField, volMesh>& f,
    const Predicate& bad,
    const string& rule
)
{
    Type value = Zero;
    const string where(firstBad(f, bad, value));

    if (!where.empty())
    {
        FieldIOErrorInFunction(f)
            << "Field " << f.name() << " (file " << f.objectPath()
            << "): " << where.c_str() << " has " << f.name() << " = "
            << value << "; " << rule.c_str() << nl << exit(FatalIOError);
    }
}


//- Is every component of v finite?
template<class Type>
inline bool allFinite(const Type& v)
{
    for (direction i = 0; i < pTraits<Type>::nComponents; ++i)
    {
        if (!std::isfinite(component(v, i)))
        {
            return false;
        }
    }
    return true;
}


//- The smallest and largest value of f, internal and boundary
inline void fieldRange
(
    const volScalarField& f,
    scalar& fMin,
    scalar& fMax
)
{
    fMin = min(f.primitiveField());
    fMax = max(f.primitiveField());
    forAll(f.boundaryField(), patchi)
    {
        const scalarField& pf = f.boundaryField()[patchi];
        if (pf.size())
        {
            fMin = Foam::min(fMin, min(pf));
            fMax = Foam::max(fMax, max(pf));
        }
    }
    reduce(fMin, minOp<scalar>());
    reduce(fMax, maxOp<scalar>());
}

} // End namespace squeezeFlowChecks
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
