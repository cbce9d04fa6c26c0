// The pressure-velocity coupling of the outer iterations, system/fvSolution
// PIMPLE coupling: segregated (default: the under-relaxed SIMPLE-type loop
// of UEqn.H and pEqn.H) or coupled (one block solve of U and p per outer
// iteration, coupledUpSolver; serial; the relaxation factors are not used)
// (solutionControl::dict() returns a copy: keep one)
const dictionary pimpleDict(pimple.dict());
const word coupling
(
    pimpleDict.getOrDefault<word>("coupling", "segregated")
);
if (coupling != "segregated" && coupling != "coupled")
{
    FatalIOErrorInFunction(pimpleDict)
        << "Unknown coupling " << coupling << " in " << pimpleDict.name()
        << "; valid: segregated, coupled" << exit(FatalIOError);
}
Info<< "Pressure-velocity coupling " << coupling << nl << endl;

autoPtr<coupledUpSolver> coupledUpPtr;
if (coupling == "coupled")
{
    coupledUpPtr.reset(new coupledUpSolver(mesh, pimpleDict));
}
const auto coupledUp = [&]() -> coupledUpSolver& { return coupledUpPtr(); };

// coupled: factorise the block matrix at the first outer iteration of a
// step only, the later ones preconditioned by those factors (PIMPLE
// reuseFactors, default yes)
const bool reuseFactors
(
    pimpleDict.getOrDefault<Switch>("reuseFactors", true)
);

// The tolerance of residualControl p (none: no convergence warning)
scalar pTolerance = -1;
if (pimpleDict.isDict("residualControl"))
{
    const dictionary& rc = pimpleDict.subDict("residualControl");
    if (rc.isDict(p.name()))
    {
        pTolerance = rc.subDict(p.name()).get<scalar>("tolerance");
    }
}

// The convergence measure of the last outer iteration
scalar pResidual = GREAT;
