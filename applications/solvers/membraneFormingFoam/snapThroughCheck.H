/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

// Snap-through under pressure control (issue 7): every snapThroughWindow
// steps the apparent stiffness of the pressure-volume path, dp/dV over the
// window, is compared with its largest value so far.  While loading
// (dp >= 0, dV > 0) a stiffness below 1% of that largest value with the
// kinetic energy above kineticLimit of the internal energy means that the
// volume runs away at (nearly) constant pressure: the equilibrium path has
// passed a pressure maximum.  Armed (and the largest stiffness recorded)
// only while the loading is quasi-static.  Reported once, as a warning
// with the time.
if
(
    !volumeControl && sheet.hasClamp()
 && nSteps % snapThroughWindow == 0
)
{
    const scalar V = sheet.enclosedVolume();
    const scalar p = sheet.pressure();
    const scalar dV = V - snapV0;
    const scalar dp = p - snapP0;
    const scalar dtWindow = runTime.value() - snapT0;
    const bool dynamic =
        sheet.kineticEnergy()
      > kineticLimit*max(sheet.internalEnergy(), VSMALL);

    if (dp > 0 && dV > 0)
    {
        const scalar k = dp/dV;

        if (!snapReported && snapArmed && dynamic && k < 0.01*snapKmax)
        {
            WarningInFunction
                << "Snap-through under pressure control at time "
                << runTime.timeName() << " s: the enclosed volume runs "
                << "away (" << dV/max(dtWindow, VSMALL) << " m3/s) at "
                << "pressure " << p << " Pa, stiffness dp/dV " << k
                << " Pa/m3 below 1% of its largest value " << snapKmax
                << "; the equilibrium path has passed a pressure maximum "
                << "(follow it with volume control: entry volume in "
                << membraneProperties.objectPath() << ")" << endl;
            snapReported = true;
        }
        if (snapArmed && !dynamic)
        {
            snapKmax = max(snapKmax, k);
        }
    }

    // Armed once the loading is quasi-static (not during the start-up
    // transient of a sheet loaded from rest)
    snapArmed = snapArmed || !dynamic;

    snapV0 = V;
    snapP0 = p;
    snapT0 = runTime.value();
}
