// Monitors written every step to postProcessing/<name>/<startTime>/
// <name>.dat, one commented header line naming the columns (master only)
autoPtr<OFstream> fillFractionFile;
autoPtr<OFstream> meltMassFile;
autoPtr<OFstream> fieldExtremaFile;
autoPtr<OFstream> energyFile;

// Energy bookkeeping [J]: heat from the tools, heat of the sources
// (latent, viscous), enthalpy leaving through the vents
scalar latentAndViscousPower = 0;
scalar heatFromTools = 0;
scalar sourceHeat = 0;
scalar ventEnthalpyOutflow = 0;

// Melt mass that has left through the vents [kg], cumulative, from the
// bounded MULES flux alphaPhi1: meltMass + meltMassOut is conserved
scalar meltMassOut = 0;

// A restart continues the sums of the time it starts from
{
    IOobject stateIO
    (
        "squeezeFlowState",
        runTime.timeName(),
        "uniform",
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );

    if (stateIO.typeHeaderOk<IOdictionary>(true))
    {
        const IOdictionary solverState(stateIO);
        Info<< "Restart: monitor sums from " << solverState.objectPath()
            << nl << endl;
        meltMassOut = solverState.get<scalar>("meltMassOut");
        heatFromTools = solverState.get<scalar>("heatFromTools");
        sourceHeat = solverState.get<scalar>("sourceHeat");
        ventEnthalpyOutflow = solverState.get<scalar>("ventEnthalpyOutflow");
    }
}

if (Pstream::master())
{
    const auto openMonitor =
        [&](autoPtr<OFstream>& file, const word& name, const string& header)
        {
            const fileName dir
            (
                runTime.globalPath()/"postProcessing"/name
               /runTime.timeName()
            );
            mkDir(dir);
            file.reset(new OFstream(dir/(name + ".dat")));
            file().precision(12);
            file() << "# " << header.c_str() << endl;
        };

    openMonitor
    (
        fillFractionFile,
        "fillFraction",
        "time fillFraction meltVolume cavityVolume"
    );
    openMonitor(meltMassFile, "meltMass", "time meltMass meltMassOut");
    openMonitor
    (
        fieldExtremaFile,
        "fieldExtrema",
        "time minT maxT minX maxX maxEigenvalueA"
    );
    if (thermal)
    {
        openMonitor
        (
            energyFile,
            "energy",
            "time enthalpy heatFromTools sourceHeat ventEnthalpyOutflow"
        );
    }
}
