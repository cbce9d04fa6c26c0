/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

// In parallel (issue 16) the nodes on the processor boundaries are
// synchronised by the sheet (sheetNodes); what stays serial stops where it
// is read (bending, refinement)

Info<< "Reading constant/membraneProperties\n" << endl;
IOdictionary membraneProperties
(
    IOobject
    (
        "membraneProperties", runTime.constant(), mesh, IOobject::MUST_READ
    )
);

// Start-up validation (issue 17, src/membrane/inputCheck; the time controls
// before createTime): membraneProperties, then each field as it is read
membraneInputCheck::checkKeywords(membraneProperties);
membraneInputCheck::checkMembraneProperties(membraneProperties, runTime);
const Vector2D<scalar> plausibleT =
    membraneInputCheck::plausibleT(membraneProperties);

// The material card: the hyperelastic law and the density
polymerMaterial material(mesh);

//- Sheet temperature [K] and pressure [Pa] of the density
const scalar sheetT = formFlow::readPositiveCoeff(membraneProperties, "T");
const scalar sheetP =
    formFlow::readPositiveCoeff(membraneProperties, "pRef", 1e5);
const scalar sheetRho = material.eos().rho(sheetP, sheetT);

// The thickness h (read) and the results (membraneSheet::updateFields)
auto fieldIO = [&](const word& name, const IOobject::readOption r)
{
    return IOobject(name, runTime.timeName(), mesh, r, IOobject::AUTO_WRITE);
};
const IOobject::readOption NO_READ = IOobject::NO_READ;

Info<< "Reading field h\n" << endl;
areaScalarField h(fieldIO("h", IOobject::MUST_READ), aMesh);
membraneInputCheck::checkAreaField
    (h, 0, GREAT, true, "the thickness must be positive");

const dimensionedScalar one("one", dimless, 1);
const dimensionedScalar zeroStress("zero", dimPressure, Zero);
const dimensionedScalar zero("zero", dimless, Zero);
const dimensionedVector zeroVector("zero", dimless, Zero);
const dimensionedScalar never("never", dimTime, -1);
areaScalarField lambda1(fieldIO("lambda1", NO_READ), aMesh, one);
areaScalarField lambda2(fieldIO("lambda2", NO_READ), aMesh, one);
areaScalarField sigma1(fieldIO("sigma1", NO_READ), aMesh, zeroStress);
areaScalarField sigma2(fieldIO("sigma2", NO_READ), aMesh, zeroStress);
areaVectorField direction1(fieldIO("direction1", NO_READ), aMesh, zeroVector);
areaScalarField contact(fieldIO("contact", NO_READ), aMesh, zero);
areaScalarField contactTime(fieldIO("contactTime", NO_READ), aMesh, never);

// Restart (issue 7): a time written by this solver holds the state of
// the sheet in uniform/membraneState (written last, by a rename, so that
// its presence means a complete write).  The sheet is then built on the
// reference configuration (constant/polyMesh/points) and thickness, and
// continues from the state.
autoPtr<dictionary> restartStatePtr;
{
    const fileName stateFile(runTime.timePath()/"uniform"/"membraneState");

    if (isFile(stateFile))
    {
        IFstream is(stateFile);
        restartStatePtr.reset(new dictionary(is));
        membraneInputCheck::checkRestartState(restartStatePtr(), stateFile);

        // A sheet refined by refineSheet keeps its reference points as
        // points0 next to its topology
        const pointField referencePoints
        (
            sheetRefinement::readReferencePoints(mesh)
        );
        mesh.movePoints(referencePoints);
        aMesh.movePoints();

        Info<< "Restart at time " << runTime.timeName()
            << " from the sheet state " << stateFile << endl;
    }
    else if (isFile(runTime.timePath()/polyMesh::meshSubDir/"points"))
    {
        FatalErrorInFunction
            << "Time " << runTime.timeName() << " holds a moved mesh but "
            << "no sheet state " << stateFile << ": an incomplete write "
            << "(the run was killed while writing?).  Remove "
            << runTime.timePath() << " and restart from the previous "
            << "written time" << exit(FatalError);
    }
}

// Every entry of a restart state has an owner, every owner its entries
const dictionary* restartState = restartStatePtr.get();
if (restartState)
{
    sheetState::check(*restartState, sheetState::owners(membraneProperties));
}

areaScalarField h0Restart("h0", h);
h0Restart.writeOpt() = IOobject::NO_WRITE;
if (restartStatePtr.valid())
{
    h0Restart.primitiveFieldRef() =
        sheetState::get<scalarField>(restartStatePtr(), "h0");
}

// The sheet's law (entry sheetModel) and thickness model take the card's
// families they need
membraneSheet sheet
(
    mesh,
    aMesh,
    membraneProperties,
    material,
    sheetRho,
    sheetT,
    sheetP,
    restartStatePtr.valid() ? h0Restart : h,
    restartStatePtr.valid() ? &restartStatePtr() : nullptr
);

// Time integration of the sheet (entry integration, default explicit);
// a restart continues with the saved adaptive steps
sheetIntegration integration(membraneProperties);
if (restartState)
{
    integration.readState(*restartState);
}

// Molten-state Green-Lagrange strain (membraneSheet::faceMoltenStrain)
const dimensionedSymmTensor zeroStrain("zero", dimless, Zero);
areaSymmTensorField Emolten(fieldIO("Emolten", NO_READ), aMesh, zeroStrain);
Emolten.primitiveFieldRef() = sheet.faceMoltenStrain();
Emolten.correctBoundaryConditions();

// Heat on the sheet (optional sub-dictionary heat): T, Tplus, Tminus, X
sheetHeatFields heat
(
    membraneProperties, mesh, aMesh, material, sheetRho, plausibleT, sheet,
    restartState
);

// Fibre orientation on the sheet (optional sub-dictionary
// fibreOrientation): A evolves with the card's model
autoPtr<sheetFibres> fibresPtr = sheetFibres::New
(
    membraneProperties, mesh, aMesh, material, sheet, restartState
);

if (sheet.law().needsCrystallinity() && !heat.crystallises())
{
    FatalIOErrorInFunction(membraneProperties)
        << "sheetModel " << sheet.law().type()
        << " needs the crystallinity X of the sheet: "
        << "give a heat sub-dictionary with crystallisation true"
        << exit(FatalIOError);
}

// Step counter, progress lines, quasi-static and snap-through checks
formingMonitors monitors(membraneProperties, sheet, runTime, restartState);
label& nSteps = monitors.steps();
