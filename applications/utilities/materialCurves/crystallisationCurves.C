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
    The crystallisation section of materialCurves: K(T), and X(t) in
    isothermal holds and at constant cooling rates.

    X(t) is integrated step by step with the model's own thetaIncrement(),
    the path a solver takes, not with the closed form: comparing the tables
    with 1 - exp(-(K t)^n) (isothermal) or with an independent quadrature of
    theta (cooling) tests the solver path.

    Entries of the crystallisation sub-dictionary of materialCurvesDict, all
    optional:
    \verbatim
    crystallisation
    {
        isothermalTemperatures (460);   // [K]; default Tmax, else 450
        isothermalDuration  60;         // [s]; default: until X = 0.999
        coolingRates        (1 10 50);  // [K/s], > 0
        Tstart              560;        // [K] start of cooling
        Tend                350;        // [K] end of cooling, < Tstart
        steps               2000;       // time steps per curve
        points              211;        // temperatures of K(T)
    }
    \endverbatim

    Files written:
    - crystallisationRate.csv: T,coolingRate,K for T from Tend to Tstart
      at each cooling rate
    - crystallisationIsothermal.csv: T,t,theta,X for each isothermal
      temperature (coolingRate 0)
    - crystallisationCooling.csv: coolingRate,t,T,theta,X,dXdt from Tstart
      to Tend at each cooling rate

\*---------------------------------------------------------------------------*/

#include "materialCurves.H"
#include "crystallisationModel.H"
#include "Nakamura.H"
#include "coefficients.H"
#include "OFstream.H"
#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Echo key, padded like the coefficient readers
void echoKey(const Foam::word& key)
{
    Foam::Info<< "        " << key.c_str() << ' ';
    for (Foam::label i = key.size(); i < 14; ++i)
    {
        Foam::Info<< ' ';
    }
}


//- A label entry of dict, >= minValue, echoed
Foam::label readCount
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::label deflt,
    const Foam::label minValue
)
{
    using namespace Foam;

    const label value = dict.getOrDefault<label>(key, deflt);
    echoKey(key);
    Info<< value << (dict.found(key) ? "" : " (default)") << endl;

    if (value < minValue)
    {
        formFlow::badCoeff
        (
            dict,
            key,
            "must be >= " + Foam::name(minValue) + ", found "
          + Foam::name(value)
        );
    }
    return value;
}


//- A list of scalars of dict, each > 0, echoed
Foam::scalarList readPositiveList
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::scalarList& deflt
)
{
    using namespace Foam;

    const scalarList values(dict.getOrDefault<scalarList>(key, deflt));
    echoKey(key);
    Info<< '(';
    forAll(values, i)
    {
        Info<< (i ? " " : "") << values[i];
    }
    Info<< ')' << (dict.found(key) ? "" : " (default)") << endl;

    if (values.empty())
    {
        formFlow::badCoeff(dict, key, "needs at least one value");
    }
    for (const scalar value : values)
    {
        if (!(value > 0))
        {
            formFlow::badCoeff
            (
                dict, key, "values must be > 0, found " + Foam::name(value)
            );
        }
    }
    return values;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::materialCurves::writeCrystallisation
(
    const crystallisationModel& model,
    const dictionary& dict,
    const fileName& outputDir
)
{
    Info<< "Crystallisation curves (" << model.type() << ")" << endl;

    const crystallisationModels::Nakamura* nakamuraPtr =
        isA<crystallisationModels::Nakamura>(model);

    // Sampling
    const scalarList isothermalTemperatures
    (
        readPositiveList
        (
            dict,
            "isothermalTemperatures",
            scalarList(1, nakamuraPtr ? nakamuraPtr->Tmax(0) : 450)
        )
    );
    const bool fixedDuration = dict.found("isothermalDuration");
    const scalar isothermalDuration =
        fixedDuration
      ? formFlow::readPositiveCoeff(dict, "isothermalDuration")
      : 0;
    if (!fixedDuration)
    {
        echoKey("isothermalDuration");
        Info<< "until X = 0.999 (default)" << endl;
    }
    const scalarList coolingRates
    (
        readPositiveList(dict, "coolingRates", scalarList({1, 10, 50}))
    );
    const scalar Tstart = formFlow::readPositiveCoeff(dict, "Tstart", 560);
    const scalar Tend = formFlow::readPositiveCoeff(dict, "Tend", 350);
    if (!(Tend < Tstart))
    {
        formFlow::badCoeff
        (
            dict, "Tend", "must be < Tstart = " + Foam::name(Tstart)
        );
    }
    const label steps = readCount(dict, "steps", 2000, 1);
    const label points = readCount(dict, "points", 211, 2);


    // K(T) at each cooling rate
    {
        OFstream os(outputDir/"crystallisationRate.csv");
        os.precision(15);
        os  << "T,coolingRate,K" << nl;

        for (const scalar rate : coolingRates)
        {
            for (label i = 0; i < points; ++i)
            {
                const scalar T = Tend + (Tstart - Tend)*i/(points - 1);
                os  << T << ',' << rate << ',' << model.K(T, rate) << nl;
            }
        }

        Info<< "    wrote " << os.name().name() << ": K(T) at "
            << coolingRates.size() << " cooling rates" << endl;
    }


    // Isothermal holds, integrated step by step
    {
        OFstream os(outputDir/"crystallisationIsothermal.csv");
        os.precision(15);
        os  << "T,t,theta,X" << nl;

        for (const scalar T : isothermalTemperatures)
        {
            scalar duration = isothermalDuration;
            if (!fixedDuration)
            {
                // (K t)^n = ln(1000) gives X = 0.999
                const scalar K = model.K(T, 0);
                duration =
                    K > 0
                  ? std::pow(std::log(1000.0), 1/model.n())/K
                  : 1;
            }
            const scalar dt = duration/steps;

            scalar theta = 0;
            os  << T << ',' << 0 << ',' << theta << ',' << model.X(theta)
                << nl;

            for (label k = 1; k <= steps; ++k)
            {
                theta += model.thetaIncrement(T, T, dt, 0);
                os  << T << ',' << k*dt << ',' << theta << ','
                    << model.X(theta) << nl;
            }
        }

        Info<< "    wrote " << os.name().name() << ": X(t) at "
            << isothermalTemperatures.size() << " temperatures" << endl;
    }


    // Constant cooling rates, integrated step by step
    {
        OFstream os(outputDir/"crystallisationCooling.csv");
        os.precision(15);
        os  << "coolingRate,t,T,theta,X,dXdt" << nl;

        for (const scalar rate : coolingRates)
        {
            const scalar dt = (Tstart - Tend)/rate/steps;

            scalar theta = 0;
            scalar T = Tstart;

            for (label k = 0; k <= steps; ++k)
            {
                if (k)
                {
                    const scalar T1 = Tstart - rate*k*dt;
                    theta += model.thetaIncrement(T, T1, dt, rate);
                    T = T1;
                }

                os  << rate << ',' << k*dt << ',' << T << ',' << theta
                    << ',' << model.X(theta) << ','
                    << model.dXdt(theta, T, rate) << nl;
            }
        }

        Info<< "    wrote " << os.name().name() << ": X(t) at "
            << coolingRates.size() << " cooling rates" << endl;
    }

    Info<< endl;
}


// ************************************************************************* //
