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

#include "formingMonitors.H"
#include "sheetState.H"
#include "membraneSheet.H"
#include "coefficients.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::formingMonitors::formingMonitors
(
    const IOdictionary& properties,
    const membraneSheet& sheet,
    const Time& runTime,
    const dictionary* state
)
:
    propertiesPath_(properties.objectPath()),
    quasiStatic_(properties.lookupOrDefault<bool>("quasiStatic", false)),
    kineticLimit_
    (
        formFlow::readPositiveCoeff(properties, "kineticLimit", 0.05)
    ),
    reportInterval_
    (
        properties.lookupOrDefault<label>("reportInterval", 1000)
    ),
    volumeControl_(properties.found("volume")),
    snapThroughWindow_
    (
        properties.lookupOrDefault<label>("snapThroughWindow", 20)
    ),
    nSteps_(0),
    snapV0_(sheet.hasClamp() ? sheet.enclosedVolume() : 0),
    snapP0_(sheet.pressure()),
    snapT0_(runTime.value()),
    snapKmax_(0),
    snapReported_(false),
    snapArmed_(false),
    overKineticLimit_(true)
{
    Info<< "    reportInterval " << reportInterval_ << nl
        << "    quasiStatic " << quasiStatic_ << endl;

    if (reportInterval_ < 1)
    {
        FatalIOErrorInFunction(properties)
            << "Entry reportInterval must be >= 1"
            << exit(FatalIOError);
    }

    if (properties.found("monitorInterval"))
    {
        WarningInFunction
            << "Entry monitorInterval of " << propertiesPath_
            << " is ignored: membrane.dat is written by the functionObject"
            << " membrane (type membraneMonitor) of system/controlDict, every"
            << " writeInterval steps with writeControl timeStep" << endl;
    }

    if (snapThroughWindow_ < 1)
    {
        FatalIOErrorInFunction(properties)
            << "Entry snapThroughWindow must be >= 1"
            << exit(FatalIOError);
    }

    if (state)
    {
        nSteps_ = sheetState::get<label>(*state, "steps");
        snapV0_ = sheetState::get<scalar>(*state, "snapV0");
        snapP0_ = sheetState::get<scalar>(*state, "snapP0");
        snapT0_ = sheetState::get<scalar>(*state, "snapT0");
        snapKmax_ = sheetState::get<scalar>(*state, "snapKmax");
        snapReported_ = sheetState::get<bool>(*state, "snapReported");
        snapArmed_ = sheetState::get<bool>(*state, "snapArmed");
        overKineticLimit_ = sheetState::get<bool>(*state, "overKineticLimit");
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::formingMonitors::quasiStaticCheck
(
    const membraneSheet& sheet,
    const Time& runTime
)
{
    if (quasiStatic_)
    {
        const scalar ratio =
            sheet.kineticEnergy()/max(sheet.internalEnergy(), VSMALL);

        if (ratio > kineticLimit_ && !overKineticLimit_)
        {
            WarningInFunction
                << "Run declared quasiStatic, but at time "
                << runTime.timeName()
                << " s the kinetic energy is " << ratio
                << " times the internal energy (limit " << kineticLimit_
                << ")" << endl;
        }
        overKineticLimit_ = (ratio > kineticLimit_);
    }
}


void Foam::formingMonitors::snapThroughCheck
(
    const membraneSheet& sheet,
    const Time& runTime
)
{
    if
    (
        !volumeControl_ && sheet.hasClamp()
     && nSteps_ % snapThroughWindow_ == 0
    )
    {
        const scalar V = sheet.enclosedVolume();
        const scalar p = sheet.pressure();
        const scalar dV = V - snapV0_;
        const scalar dp = p - snapP0_;
        const scalar dtWindow = runTime.value() - snapT0_;
        const bool dynamic =
            sheet.kineticEnergy()
          > kineticLimit_*max(sheet.internalEnergy(), VSMALL);

        if (dp > 0 && dV > 0)
        {
            const scalar k = dp/dV;

            if
            (
                !snapReported_ && snapArmed_ && dynamic
             && k < 0.01*snapKmax_
            )
            {
                WarningInFunction
                    << "Snap-through under pressure control at time "
                    << runTime.timeName() << " s: the enclosed volume runs "
                    << "away (" << dV/max(dtWindow, VSMALL) << " m3/s) at "
                    << "pressure " << p << " Pa, stiffness dp/dV " << k
                    << " Pa/m3 below 1% of its largest value " << snapKmax_
                    << "; the equilibrium path has passed a pressure "
                    << "maximum (follow it with volume control: entry "
                    << "volume in " << propertiesPath_ << ")" << endl;
                snapReported_ = true;
            }
            if (snapArmed_ && !dynamic)
            {
                snapKmax_ = max(snapKmax_, k);
            }
        }

        // Armed once the loading is quasi-static (not during the start-up
        // transient of a sheet loaded from rest)
        snapArmed_ = snapArmed_ || !dynamic;

        snapV0_ = V;
        snapP0_ = p;
        snapT0_ = runTime.value();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::formingMonitors::check
(
    const membraneSheet& sheet,
    const Time& runTime
)
{
    quasiStaticCheck(sheet, runTime);
    snapThroughCheck(sheet, runTime);
}


void Foam::formingMonitors::end(const bool refinementEvent) const
{
    if (quasiStatic_ && overKineticLimit_ && !refinementEvent)
    {
        WarningInFunction
            << "Run declared quasiStatic, but it ended with the kinetic"
            << " energy above " << kineticLimit_ << " of the internal energy"
            << endl;
    }
}


void Foam::formingMonitors::writeState(Ostream& os) const
{
    os.writeEntry("steps", nSteps_);
    os.writeEntry("snapV0", snapV0_);
    os.writeEntry("snapP0", snapP0_);
    os.writeEntry("snapT0", snapT0_);
    os.writeEntry("snapKmax", snapKmax_);
    os.writeEntry("snapReported", snapReported_);
    os.writeEntry("snapArmed", snapArmed_);
    os.writeEntry("overKineticLimit", overKineticLimit_);
}


// ************************************************************************* //
