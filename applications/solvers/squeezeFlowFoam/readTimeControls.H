// Time-step controls: Courant number, interface Courant number, largest
// step, and the largest fraction of the gap the press may close in a step.
// Checked on every reading (positive and finite, inputChecks.H)
squeezeFlowChecks::checkTimeControls(runTime.controlDict());

adjustTimeStep =
    runTime.controlDict().getOrDefault<Switch>("adjustTimeStep", false);
maxCo = runTime.controlDict().getOrDefault<scalar>("maxCo", 0.5);
maxAlphaCo = runTime.controlDict().getOrDefault<scalar>("maxAlphaCo", 0.5);
maxDeltaT = runTime.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT);
maxGapFraction =
    runTime.controlDict().getOrDefault<scalar>("maxGapFraction", 0.01);
