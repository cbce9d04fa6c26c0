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

// ... and refactorise at a later outer iteration when the last one reduced
// the convergence measure by less than a factor reuseFactorsMaxRate
// (default 0.3): the stale factors' stationary iteration then converges
// at the rate of the change of the matrix.  Factors from a state at rest
// (the first step: no flux, so none of the flux linearisation of the
// compressibilities) converged nonIsothermal's step 1 at 0.65 an
// iteration to the cap, and the matrix change from the cooled vent air in
// step 2 diverged
const scalar reuseFactorsMaxRate
(
    pimpleDict.getOrDefault<scalar>("reuseFactorsMaxRate", 0.3)
);
if (coupling == "coupled" && reuseFactors)
{
    Info<< "coupled: LU factors reused within a step while each outer"
        << " iteration reduces the residual by reuseFactorsMaxRate "
        << reuseFactorsMaxRate << nl << endl;
}

// The convergence measure of the outer iteration before the last
// (coupled, reuseFactorsMaxRate)
scalar pResidualBefore = GREAT;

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

// coupled: the relative flux of the last energy equation (T is solved
// after the outer iterations), on which the air's thermal density change
// is convected (meltAirMixture::airCompressibility)
surfaceScalarField phiT("phiT", phi);
