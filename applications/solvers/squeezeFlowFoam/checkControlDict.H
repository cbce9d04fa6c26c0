// The time controls of system/controlDict, checked before the Time object
// reads them (a writeInterval 0 divides by zero there, a deltaT 0 in the
// first time step)
{
    const fileName controlDictPath
    (
        args.rootPath()/args.globalCaseName()/"system"/"controlDict"
    );
    IFstream controlDictStream(controlDictPath);

    if (controlDictStream.good())
    {
        const dictionary controlDict(controlDictStream);
        squeezeFlowChecks::checkTimeControls(controlDict);
    }
}
