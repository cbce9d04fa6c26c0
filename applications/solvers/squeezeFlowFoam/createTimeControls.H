// Time-step controls of system/controlDict, re-read every step
bool adjustTimeStep = false;
scalar maxCo = 0.5;
scalar maxAlphaCo = 0.5;
scalar maxDeltaT = GREAT;
scalar maxGapFraction = 0.01;
