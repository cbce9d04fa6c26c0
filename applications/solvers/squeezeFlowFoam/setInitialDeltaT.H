// Reduce the first time step to the Courant and press limits
if (adjustTimeStep && runTime.timeIndex() == 0)
{
    scalar deltaT = min(runTime.deltaTValue(), maxDeltaT);

    if (CoNum > SMALL)
    {
        deltaT = min(deltaT, maxCo*runTime.deltaTValue()/CoNum);
    }

    deltaT = min(deltaT, thePress.maxDeltaT(maxGapFraction));

    runTime.setDeltaT(deltaT);
}
