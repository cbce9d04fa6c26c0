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

#include "membraneInputCheck.H"
#include "fibreOrientationModel.H"
#include "Function1.H"
#include "primitiveEntry.H"
#include "IFstream.H"
#include "keywordCheck.H"
#include <cmath>

// * * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * //

const Foam::scalar Foam::membraneInputCheck::TminDefault = 200;
const Foam::scalar Foam::membraneInputCheck::TmaxDefault = 1000;
const Foam::scalar Foam::membraneInputCheck::orientationTolerance = 1e-6;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Is the token a spelt-out non-finite number (nan, inf, infinity)?
bool nonFiniteWord(const token& t)
{
    if (!t.isWord())
    {
        return false;
    }
    word w(t.wordToken());
    for (char& c : w)
    {
        c = std::tolower(c);
    }
    return
        w == "nan" || w == "-nan" || w == "inf" || w == "-inf"
     || w == "infinity" || w == "-infinity";
}


//- The first non-finite number of a primitive entry: its text, or empty
bool firstNonFinite(const primitiveEntry& e, string& found)
{
    const tokenList& toks = e;
    forAll(toks, i)
    {
        const token& t = toks[i];
        if (t.isNumber() && !std::isfinite(t.number()))
        {
            found = Foam::name(t.number());
            return true;
        }
        if (nonFiniteWord(t))
        {
            found = t.wordToken();
            return true;
        }
    }
    return false;
}


//- Every number of dict (recursively) finite
void checkFiniteEntries(const dictionary& dict)
{
    for (const entry& e : dict)
    {
        if (e.isDict())
        {
            checkFiniteEntries(e.dict());
        }
        else if (e.isStream())
        {
            string found;
            if (firstNonFinite(dynamic_cast<const primitiveEntry&>(e), found))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry '" << e.keyword() << "' in dictionary "
                    << dict.name() << ": the value " << found.c_str()
                    << " is not a finite number" << exit(FatalIOError);
            }
        }
    }
}


//- Sample times of the run for the Function1 checks
scalarField sampleTimes(const Time& runTime)
{
    const scalar t0 = runTime.startTime().value();
    const scalar t1 = max(runTime.endTime().value(), t0);
    const label n = 2000;
    scalarField t(n + 1);
    forAll(t, i)
    {
        t[i] = t0 + (t1 - t0)*i/n;
    }
    return t;
}


//- A scalar Function1 entry finite (and positive) over the run
void checkScalarFunction
(
    const dictionary& dict,
    const word& key,
    const scalarField& times,
    const bool positive
)
{
    if (!dict.found(key))
    {
        return;
    }
    autoPtr<Function1<scalar>> f(Function1<scalar>::New(key, dict));
    for (const scalar t : times)
    {
        const scalar v = f->value(t);
        if (!std::isfinite(v) || (positive && !(v > 0)))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' in dictionary " << dict.name()
                << ": the value " << v << " at time " << t << " s is "
                << (std::isfinite(v) ? "not positive" : "not finite")
                << exit(FatalIOError);
        }
    }
}


//- A vector Function1 entry finite over the run
void checkVectorFunction
(
    const dictionary& dict,
    const word& key,
    const scalarField& times
)
{
    if (!dict.found(key))
    {
        return;
    }
    autoPtr<Function1<vector>> f(Function1<vector>::New(key, dict));
    for (const scalar t : times)
    {
        const vector v = f->value(t);
        if
        (
            !std::isfinite(v.x()) || !std::isfinite(v.y())
         || !std::isfinite(v.z())
        )
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' in dictionary " << dict.name()
                << ": the value " << v << " at time " << t
                << " s is not finite" << exit(FatalIOError);
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::membraneInputCheck::checkTimeControls(const fileName& caseDir)
{
    // Read here, before Time: a zero writeInterval is a sigFpe in Time's
    // constructor
    const fileName file(caseDir/"system"/"controlDict");
    if (!isFile(file))
    {
        return;
    }
    IFstream is(file);
    const dictionary cd(is);
    checkFiniteEntries(cd);

    auto positive = [&](const word& key, const bool required)
    {
        if (!cd.found(key))
        {
            if (required)
            {
                FatalIOErrorInFunction(cd)
                    << "Entry '" << key << "' missing in dictionary "
                    << cd.name() << exit(FatalIOError);
            }
            return;
        }
        const scalar v = cd.get<scalar>(key);
        if (!std::isfinite(v) || !(v > 0))
        {
            FatalIOErrorInFunction(cd)
                << "Entry '" << key << "' in dictionary " << cd.name()
                << ": must be positive and finite, found " << v
                << exit(FatalIOError);
        }
    };
    positive("deltaT", true);
    positive("writeInterval", true);
    positive("maxDeltaT", false);

    const word stopAt(cd.getOrDefault<word>("stopAt", "endTime"));
    if (stopAt == "endTime" && cd.found("endTime"))
    {
        const scalar tEnd = cd.get<scalar>("endTime");
        const scalar tStart = cd.getOrDefault<scalar>("startTime", 0);
        if (!(tEnd > tStart))
        {
            FatalIOErrorInFunction(cd)
                << "Entry 'endTime' in dictionary " << cd.name()
                << ": must be after startTime = " << tStart << ", found "
                << tEnd << exit(FatalIOError);
        }
    }
}


Foam::Vector2D<Foam::scalar> Foam::membraneInputCheck::plausibleT
(
    const dictionary& membraneProperties
)
{
    Vector2D<scalar> range(TminDefault, TmaxDefault);
    if (membraneProperties.found("plausibleT"))
    {
        range = membraneProperties.get<Vector2D<scalar>>("plausibleT");
        if
        (
            !std::isfinite(range.x()) || !std::isfinite(range.y())
         || !(range.x() > 0) || !(range.y() > range.x())
        )
        {
            FatalIOErrorInFunction(membraneProperties)
                << "Entry 'plausibleT' in dictionary "
                << membraneProperties.name() << ": (Tmin Tmax) in kelvin"
                << " with 0 < Tmin < Tmax, found " << range
                << exit(FatalIOError);
        }
    }
    return range;
}


void Foam::membraneInputCheck::checkTemperatureEntry
(
    const dictionary& dict,
    const word& key,
    const scalar T,
    const Vector2D<scalar>& range
)
{
    if (!std::isfinite(T) || T < range.x() || T > range.y())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in dictionary " << dict.name()
            << ": T = " << T << " K lies outside the plausible range ["
            << range.x() << ", " << range.y() << "] K"
            << (T < range.x() ? ": kelvin expected; Celsius?" : "")
            << " (entry plausibleT of membraneProperties overrides the "
            << "range)" << exit(FatalIOError);
    }
}


void Foam::membraneInputCheck::checkKeywords
(
    const dictionary& membraneProperties
)
{
    wordList valid
    ({
        // The solver and its monitors (formingMonitors), the heat
        // (sheetHeatFields), fibres (sheetFibres), refinement
        // (sheetRefinement)
        "T", "pRef", "heat", "fibreOrientation", "quasiStatic",
        "kineticLimit", "reportInterval", "snapThroughWindow", "refinement",
        "plausibleT",
        // Ignored with a warning (the membraneMonitor functionObject)
        "monitorInterval",
        // The sheet (membraneSheet)
        "sheetModel", "thickness", "solidLaw", "solidOnsetX",
        "clampedPatches", "clampedPointZones", "contactOffset", "damping",
        "deltaTFactor", "maxDeltaT", "gravity", "massScaling", "minStretch",
        "wrinkling", "wrinklingResidual", "planeStrainDirection", "tools",
        // Its bending stiffness (sheetBending)
        "bending", "basicShellTriangleCoeffs", "quadraticFitCoeffs",
        // Its time integration (sheetIntegration)
        "integration", "implicitCoeffs", "quasiStaticCoeffs"
    });
    // The Function1s of the sheet (pressure table (...); or a type with
    // its pressureCoeffs)
    valid.append
    (
        formFlow::keywordCheck::function1s
        (
            {"pressure", "volume", "clampedStretch"}
        )
    );
    formFlow::keywordCheck::check(membraneProperties, valid);
}


void Foam::membraneInputCheck::checkMembraneProperties
(
    const dictionary& dict,
    const Time& runTime
)
{
    checkFiniteEntries(dict);

    const Vector2D<scalar> range(plausibleT(dict));
    checkTemperatureEntry(dict, "T", dict.get<scalar>("T"), range);

    const scalarField times(sampleTimes(runTime));
    checkScalarFunction(dict, "pressure", times, false);
    checkScalarFunction(dict, "volume", times, false);
    checkScalarFunction(dict, "clampedStretch", times, true);

    const dictionary* heatPtr = dict.findDict("heat");
    if (heatPtr && heatPtr->found("Tair"))
    {
        checkTemperatureEntry
        (
            *heatPtr,
            "Tair",
            heatPtr->get<scalar>("Tair"),
            range
        );
    }

    const dictionary* toolsPtr = dict.findDict("tools");
    if (toolsPtr)
    {
        for (const entry& e : *toolsPtr)
        {
            if (!e.isDict())
            {
                continue;
            }
            const dictionary& td = e.dict();
            if (td.found("T"))
            {
                checkTemperatureEntry(td, "T", td.get<scalar>("T"), range);
            }
            checkVectorFunction(td, "displacement", times);
        }
    }
}


void Foam::membraneInputCheck::checkAreaField
(
    const areaScalarField& fld,
    const scalar minValue,
    const scalar maxValue,
    const bool positive,
    const string& hint
)
{
    const scalarField& f = fld.primitiveField();
    forAll(f, facei)
    {
        const scalar v = f[facei];
        const bool low = positive ? !(v > minValue) : !(v >= minValue);
        if (!std::isfinite(v) || low || v > maxValue)
        {
            FatalIOError
            (
                FUNCTION_NAME,
                __FILE__,
                __LINE__,
                fld.objectPath()
            )   << "Field " << fld.name() << ": face " << facei
                << " has " << fld.name() << " = " << v << ", ";
            if (!std::isfinite(v))
            {
                FatalIOError << "not finite";
            }
            else
            {
                if (maxValue >= GREAT)
                {
                    FatalIOError
                        << "must be " << (positive ? "> " : ">= ")
                        << minValue;
                }
                else
                {
                    FatalIOError
                        << "outside " << (positive ? "(" : "[") << minValue
                        << ", " << maxValue << "]";
                }
                if (low && hint.size())
                {
                    FatalIOError << ": " << hint.c_str();
                }
            }
            FatalIOError << exit(FatalIOError);
        }
    }
    forAll(fld.boundaryField(), patchi)
    {
        const scalarField& pf = fld.boundaryField()[patchi];
        forAll(pf, i)
        {
            if (!std::isfinite(pf[i]))
            {
                FatalIOError
                (
                    FUNCTION_NAME,
                    __FILE__,
                    __LINE__,
                    fld.objectPath()
                )   << "Field " << fld.name() << ": boundary value " << i
                    << " of patch "
                    << fld.boundaryField()[patchi].patch().name()
                    << " = " << pf[i] << " is not finite"
                    << exit(FatalIOError);
            }
        }
    }
}


void Foam::membraneInputCheck::checkOrientation
(
    const symmTensorField& A,
    const dictionary& dict,
    const string& source
)
{
    const scalar tol = orientationTolerance;
    forAll(A, facei)
    {
        const symmTensor& a = A[facei];
        bool finite = true;
        for (direction c = 0; c < symmTensor::nComponents; ++c)
        {
            finite = finite && std::isfinite(a.component(c));
        }
        string reason;
        if (!finite)
        {
            reason = "is not finite";
        }
        else if (mag(tr(a) - 1) > tol)
        {
            reason = "must have unit trace, tr(A) = " + Foam::name(tr(a));
        }
        else
        {
            const scalar evMin =
                fibreOrientationModel::principalValues(a).x();
            if (evMin < -tol)
            {
                reason =
                    "is not positive semi-definite, smallest eigenvalue "
                  + Foam::name(evMin);
            }
        }
        if (reason.size())
        {
            FatalIOErrorInFunction(dict)
                << "The orientation tensor A (" << source.c_str()
                << "): face " << facei << " A = " << a << " "
                << reason.c_str() << exit(FatalIOError);
        }
    }
}


void Foam::membraneInputCheck::checkRestartState
(
    const dictionary& state,
    const fileName& file
)
{
    auto fail = [&](const word& key, const string& reason)
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, file)
            << "Restart state: entry '" << key << "' " << reason.c_str()
            << ": a diverged or damaged state; restart from an earlier "
            << "written time" << exit(FatalIOError);
    };

    for (const entry& e : state)
    {
        if (!e.isStream())
        {
            continue;
        }
        string found;
        if (firstNonFinite(dynamic_cast<const primitiveEntry&>(e), found))
        {
            fail(e.keyword(), "holds the non-finite value " + found);
        }
    }

    auto bounded = [&]
    (
        const word& key,
        const scalar lo,
        const scalar hi,
        const bool strict
    )
    {
        if (!state.found(key))
        {
            return;
        }
        const scalarField f(state.get<scalarField>(key));
        forAll(f, i)
        {
            if ((strict ? !(f[i] > lo) : !(f[i] >= lo)) || f[i] > hi)
            {
                fail
                (
                    key,
                    "value " + Foam::name(i) + " = " + Foam::name(f[i])
                  + " outside " + (strict ? "(" : "[") + Foam::name(lo)
                  + ", " + Foam::name(hi) + "]"
                );
            }
        }
    };
    bounded("h0", 0, GREAT, true);
    bounded("faceX", 0, 1, false);
    bounded("heatTheta", 0, GREAT, false);
    bounded("heatLayerT", 0, GREAT, true);
    bounded("faceT", 0, GREAT, true);
}


// ************************************************************************* //
