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

// The linearisation of the shear-rate dependent viscosity in the coupled
// solve, PIMPLE viscosityLinearisation: Picard (default: the viscosity of
// the last iterate, frozen in the block solve) or Newton (its derivative
// in the block matrix as well, coupledUpSolver; the converged answer is
// the same)
const word viscosityLinearisation
(
    pimpleDict.getOrDefault<word>("viscosityLinearisation", "Picard")
);
if
(
    viscosityLinearisation != "Picard" && viscosityLinearisation != "Newton"
)
{
    FatalIOErrorInFunction(pimpleDict)
        << "Unknown viscosityLinearisation " << viscosityLinearisation
        << " in " << pimpleDict.name() << "; valid: Picard, Newton"
        << exit(FatalIOError);
}
if (viscosityLinearisation == "Newton" && coupling != "coupled")
{
    FatalIOErrorInFunction(pimpleDict)
        << "viscosityLinearisation Newton in " << pimpleDict.name()
        << " needs coupling coupled (the segregated loop's momentum"
        << " diagonal is its pressure operator); found coupling "
        << coupling << exit(FatalIOError);
}
if (viscosityLinearisation == "Newton" && faceShearRate)
{
    FatalIOErrorInFunction(pimpleDict)
        << "viscosityLinearisation Newton in " << pimpleDict.name()
        << " linearises the cell viscosities (faceShearRate no); found"
        << " faceShearRate yes in " << squeezeFlowProperties.name()
        << exit(FatalIOError);
}
const bool viscosityNewton = viscosityLinearisation == "Newton";

// ... from the outer iteration after one whose convergence measure fell
// below viscosityNewtonResidual (PIMPLE, default 0.1); Picard before
const scalar viscosityNewtonResidual
(
    viscosityNewton
  ? formFlow::readPositiveCoeff(pimpleDict, "viscosityNewtonResidual", 0.1)
  : 0
);

// ... and back to Picard for the rest of a step after a Newton iteration
// that reduced the convergence measure by less than a factor
// viscosityNewtonMaxRate (PIMPLE, default 0.6; Picard's iterations reduce
// it by about 0.3): nonIsothermal's steps 4 to 6 (the cooling vent air)
// contracted by 0.5 to 0.8 an iteration with Newton to the cap
const scalar viscosityNewtonMaxRate
(
    viscosityNewton
  ? formFlow::readPositiveCoeff(pimpleDict, "viscosityNewtonMaxRate", 0.6)
  : 0
);

// Newton in the last outer iteration (a switch refactorises)
bool newtonLast = false;

// A Newton iteration of this step raised the convergence measure
bool newtonFailed = false;
if (coupling == "coupled")
{
    Info<< "coupled: viscosityLinearisation " << viscosityLinearisation
        << nl << endl;
}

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

// The start of a step's outer iterations, PIMPLE initialGuess: previous
// (default: the last step's solution) or extrapolated (U, p, phi linear
// in time from the last two steps, stepExtrapolation)
formFlow::stepExtrapolation initialGuess(pimpleDict);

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

// coupled: what is compared with residualControl p, PIMPLE
// convergenceMeasure: increment (default, pResidual itself) or
// errorEstimate (the error of the iterate that the decay of the last
// increments gives, formFlow::convergenceMeasure)
formFlow::convergenceMeasure convergence(pimpleDict);
if (convergence.name() != "increment" && coupling != "coupled")
{
    FatalIOErrorInFunction(pimpleDict)
        << "convergenceMeasure " << convergence.name() << " in "
        << pimpleDict.name() << " needs coupling coupled; found coupling "
        << coupling << exit(FatalIOError);
}

// ... its value in the last outer iteration
scalar pMeasure = GREAT;

// coupled: the relative flux of the last energy equation (T is solved
// after the outer iterations), on which the air's thermal density change
// is convected (meltAirMixture::airCompressibility)
surfaceScalarField phiT("phiT", phi);
