// Adjust the time step to the Courant number, the interface Courant number
// and the press (the upper tool closes at most maxGapFraction of the gap in
// one step); grow by at most 20 % a step
if (adjustTimeStep)
{
    const scalar maxDeltaTFact =
        min(maxCo/(CoNum + SMALL), maxAlphaCo/(alphaCoNum + SMALL));

    const scalar deltaTFact =
        min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

    runTime.setDeltaT
    (
        min
        (
            min(deltaTFact*runTime.deltaTValue(), maxDeltaT),
            thePress.maxDeltaT(maxGapFraction)
        )
    );

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
