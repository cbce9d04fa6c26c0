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
        formFlow::readPositiveScalarList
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
        formFlow::echoEntry("isothermalDuration", "until X = 0.999", true);
    }
    const scalarList coolingRates
    (
        formFlow::readPositiveScalarList
        (
            dict,
            "coolingRates",
            scalarList({1, 10, 50})
        )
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
    const label steps = formFlow::readCount(dict, "steps", 2000, 1);
    const label points = formFlow::readCount(dict, "points", 211, 2);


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
