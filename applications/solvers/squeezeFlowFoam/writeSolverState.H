// The solver's own state at a write time, <time>/uniform/squeezeFlowState
// (the monitors keep their sums in uniform/functionObjects).  Written after
// every other object of the time, with writeComplete last: a time
// directory without it was not written to the end (a run killed while
// writing) and a restart from latestTime moves it aside (incompleteTimes.H)
{
    IOdictionary solverState
    (
        IOobject
        (
            "squeezeFlowState",
            runTime.timeName(),
            "uniform",
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );

    solverState.set("time", runTime.value());
    solverState.set("writeComplete", true);

    solverState.regIOobject::write();
}
