/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
\*---------------------------------------------------------------------------*/

if (Pstream::parRun())
{
    FatalErrorInFunction
        << "membraneFormingFoam runs serial only: the nodes of the sheet "
        << "are not synchronised across processors" << exit(FatalError);
}

Info<< "Reading constant/membraneProperties\n" << endl;

IOdictionary membraneProperties
(
    IOobject
    (
        "membraneProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

// An unknown entry (a typo: dampnig) is an error naming the nearest one;
// the sub-dictionaries are their readers': heat (sheetHeat), tools
// (membraneSheet, each tool rigidTool), massScaling (membraneSheet),
// refinement (sheetRefinement), fibreOrientation (below)
{
    wordList valid
    ({
        // The solver
        "T", "pRef", "heat", "fibreOrientation", "quasiStatic",
        "kineticLimit", "reportInterval", "snapThroughWindow", "refinement",
        "plausibleT",
        // Ignored with a warning (the membraneMonitor functionObject)
        "monitorInterval",
        // The sheet (membraneSheet)
        "sheetModel", "thickness", "solidLaw", "solidOnsetX",
        "clampedPatches", "clampedPointZones", "contactOffset", "damping",
        "deltaTFactor", "maxDeltaT", "gravity", "massScaling", "minStretch",
        "wrinkling", "wrinklingResidual", "planeStrainDirection", "tools"
    });
    // The Function1s of the sheet (pressure table (...); or a type with
    // its pressureCoeffs)
    valid.append
    (
        formFlow::keywordCheck::function1s
        (
            {"pressure", "volume", "clampedStretch"}
        )
    );
    formFlow::keywordCheck::check(membraneProperties, valid);
}

// Start-up validation (issue 17, src/membrane/inputCheck; the time
// controls before createTime): the entries of membraneProperties, then
// each field as it is read
membraneInputCheck::checkMembraneProperties(membraneProperties, runTime);
const Vector2D<scalar> plausibleT
(
    membraneInputCheck::plausibleT(membraneProperties)
);

// The material card: the hyperelastic law and the density
polymerMaterial material(mesh);

//- Sheet temperature [K] and pressure [Pa] of the density
const scalar sheetT = formFlow::readPositiveCoeff(membraneProperties, "T");
const scalar sheetP =
    formFlow::readPositiveCoeff(membraneProperties, "pRef", 1e5);
const scalar sheetRho = material.eos().rho(sheetP, sheetT);

Info<< "Reading field h\n" << endl;

areaScalarField h
(
    IOobject
    (
        "h",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    aMesh
);
membraneInputCheck::checkAreaField
(
    h,
    0,
    GREAT,
    true,
    "the thickness must be positive"
);

areaScalarField lambda1
(
    IOobject
    (
        "lambda1",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    aMesh,
    dimensionedScalar("one", dimless, 1)
);

areaScalarField lambda2
(
    IOobject
    (
        "lambda2",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    aMesh,
    dimensionedScalar("one", dimless, 1)
);

areaScalarField sigma1
(
    IOobject
    (
        "sigma1",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    aMesh,
    dimensionedScalar("zero", dimPressure, Zero)
);

areaScalarField sigma2
(
    IOobject
    (
        "sigma2",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    aMesh,
    dimensionedScalar("zero", dimPressure, Zero)
);

areaVectorField direction1
(
    IOobject
    (
        "direction1",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    aMesh,
    dimensionedVector("zero", dimless, Zero)
);

areaScalarField contact
(
    IOobject
    (
        "contact",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    aMesh,
    dimensionedScalar("zero", dimless, Zero)
);

areaScalarField contactTime
(
    IOobject
    (
        "contactTime",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    aMesh,
    dimensionedScalar("never", dimTime, -1)
);

// The sheet model, for the checks of the solver
const membraneSheet::sheetModelType sheetModel =
    membraneSheet::sheetModelNames.getOrDefault
    (
        "sheetModel",
        membraneProperties,
        membraneSheet::sheetModelType::hyperelastic
    );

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

areaScalarField h0Restart("h0", h);
h0Restart.writeOpt() = IOobject::NO_WRITE;
if (restartStatePtr.valid())
{
    h0Restart.primitiveFieldRef() =
        restartStatePtr().get<scalarField>("h0");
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

// Molten-state Green-Lagrange strain of every face (frozen at the onset
// of crystallisation, see membraneSheet::faceMoltenStrain)
areaSymmTensorField Emolten
(
    IOobject
    (
        "Emolten",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    aMesh,
    dimensionedSymmTensor("zero", dimless, Zero)
);
Emolten.primitiveFieldRef() = sheet.faceMoltenStrain();
Emolten.correctBoundaryConditions();

//- Does the crystallinity of the sheet evolve (heat with crystallisation)?
bool sheetCrystallises = false;

// Heat on the sheet (optional sub-dictionary heat)
autoPtr<sheetHeat> heatPtr;
autoPtr<areaScalarField> TPtr, TplusPtr, TminusPtr, XPtr;

if (membraneProperties.found("heat"))
{
    const dictionary& heatDict = membraneProperties.subDict("heat");

    TPtr.reset
    (
        new areaScalarField
        (
            IOobject
            (
                "T",
                runTime.timeName(),
                mesh,
                IOobject::MUST_READ,
                IOobject::AUTO_WRITE
            ),
            aMesh
        )
    );
    membraneInputCheck::checkAreaField
    (
        TPtr(),
        plausibleT.x(),
        plausibleT.y(),
        false,
        "kelvin expected; Celsius? (entry plausibleT of "
        "membraneProperties overrides the range)"
    );

    auto newField = [&](const word& name, const dimensionSet& dims)
    {
        return new areaScalarField
        (
            IOobject
            (
                name,
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::AUTO_WRITE
            ),
            TPtr()*dimensionedScalar("one", dims/dimTemperature, 1)
        );
    };
    TplusPtr.reset(newField("Tplus", dimTemperature));
    TminusPtr.reset(newField("Tminus", dimTemperature));
    XPtr.reset(newField("X", dimless));
    XPtr().primitiveFieldRef() = 0;
    XPtr().correctBoundaryConditions();

    const bool crystallise =
        heatDict.lookupOrDefault<bool>("crystallisation", false);
    sheetCrystallises = crystallise;

    heatPtr.reset
    (
        new sheetHeat
        (
            heatDict,
            material.thermal(),
            crystallise ? &material.crystallisation() : nullptr,
            sheetRho,
            TPtr()
        )
    );
    if (restartStatePtr.valid())
    {
        heatPtr->readState(restartStatePtr());
    }
    sheet.setFaceTemperature(heatPtr->meanT());
}

// Fibre orientation on the sheet (optional sub-dictionary
// fibreOrientation): A evolves with the card's model in the velocity
// gradient of each face
autoPtr<areaSymmTensorField> APtr;
const fibreOrientationModel* fibresPtr = nullptr;
tensorField FOld;
scalar fibreDeltaT = 0;
scalar fibrePending = 0;

if (membraneProperties.found("fibreOrientation"))
{
    const dictionary& fibreDict =
        membraneProperties.subDict("fibreOrientation");
    // An unknown entry (a typo: deltT) is an error naming the nearest one
    formFlow::keywordCheck::check(fibreDict, {"deltaT", "A0"});
    fibreDeltaT = formFlow::readNonNegativeCoeff(fibreDict, "deltaT", 0);

    IOobject AHeader
    (
        "A",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    );

    if (AHeader.typeHeaderOk<areaSymmTensorField>(true))
    {
        APtr.reset(new areaSymmTensorField(AHeader, aMesh));
    }
    else
    {
        const symmTensor A0
        (
            fibreDict.lookupOrDefault<symmTensor>
            (
                "A0",
                symmTensor(1.0/3, 0, 0, 1.0/3, 0, 1.0/3)
            )
        );
        Info<< "    A0 " << A0 << (fibreDict.found("A0") ? "" : " (default)")
            << endl;

        AHeader.readOpt() = IOobject::NO_READ;
        APtr.reset
        (
            new areaSymmTensorField
            (
                AHeader,
                aMesh,
                dimensionedSymmTensor("A0", dimless, A0)
            )
        );
    }

    membraneInputCheck::checkOrientation
    (
        APtr(),
        fibreDict,
        AHeader.readOpt() == IOobject::MUST_READ
      ? "field file " + APtr().objectPath()
      : "entry A0 of " + fibreDict.name()
    );

    fibresPtr = &material.fibreOrientation();
    FOld = sheet.faceDeformationGradients();

    if (restartStatePtr.valid())
    {
        APtr().primitiveFieldRef() =
            restartStatePtr().get<symmTensorField>("A");
        APtr().correctBoundaryConditions();
        membraneInputCheck::checkOrientation
        (
            APtr(),
            fibreDict,
            "entry A of the restart state"
        );
        FOld = restartStatePtr().get<tensorField>("FOld");
        fibrePending = restartStatePtr().get<scalar>("fibrePending");
    }
}

if
(
    sheetModel == membraneSheet::sheetModelType::blend
 && !(heatPtr.valid() && membraneProperties.subDict("heat")
     .lookupOrDefault<bool>("crystallisation", false))
)
{
    FatalIOErrorInFunction(membraneProperties)
        << "sheetModel blend needs the crystallinity X of the sheet: "
        << "give a heat sub-dictionary with crystallisation true"
        << exit(FatalIOError);
}

//- Declared quasi-static: warn when E_kin > kineticLimit E_int
const bool quasiStatic =
    membraneProperties.lookupOrDefault<bool>("quasiStatic", false);
const scalar kineticLimit =
    formFlow::readPositiveCoeff(membraneProperties, "kineticLimit", 0.05);

//- Steps between progress lines of the log.  The lines of membrane.dat
//  are the membrane functionObject's (writeInterval in system/controlDict)
const label reportInterval =
    membraneProperties.lookupOrDefault<label>("reportInterval", 1000);
Info<< "    reportInterval " << reportInterval << nl
    << "    quasiStatic " << quasiStatic << endl;

if (reportInterval < 1)
{
    FatalIOErrorInFunction(membraneProperties)
        << "Entry reportInterval must be >= 1"
        << exit(FatalIOError);
}

if (membraneProperties.found("monitorInterval"))
{
    WarningInFunction
        << "Entry monitorInterval of " << membraneProperties.objectPath()
        << " is ignored: membrane.dat is written by the functionObject"
        << " membrane (type membraneMonitor) of system/controlDict, every"
        << " writeInterval steps with writeControl timeStep" << endl;
}

label nSteps = 0;

//- Snap-through detection under pressure control (snapThroughCheck.H):
//  window [steps] and state
const bool volumeControl = membraneProperties.found("volume");
const label snapThroughWindow =
    membraneProperties.lookupOrDefault<label>("snapThroughWindow", 20);
if (snapThroughWindow < 1)
{
    FatalIOErrorInFunction(membraneProperties)
        << "Entry snapThroughWindow must be >= 1"
        << exit(FatalIOError);
}
scalar snapV0 = sheet.hasClamp() ? sheet.enclosedVolume() : 0;
scalar snapP0 = sheet.pressure();
scalar snapT0 = runTime.value();
scalar snapKmax = 0;
bool snapReported = false;
bool snapArmed = false;

// The quasi-static check's state (quasiStaticCheck.H).  A run from rest
// starts with E_int = 0, so the start-up transient counts as an excursion
// already under way: it is not reported, the next one is.
bool overKineticLimit = true;

if (restartStatePtr.valid())
{
    const dictionary& state = restartStatePtr();
    nSteps = state.get<label>("steps");
    snapV0 = state.get<scalar>("snapV0");
    snapP0 = state.get<scalar>("snapP0");
    snapT0 = state.get<scalar>("snapT0");
    snapKmax = state.get<scalar>("snapKmax");
    snapReported = state.get<bool>("snapReported");
    snapArmed = state.get<bool>("snapArmed");
    overKineticLimit = state.get<bool>("overKineticLimit");
}
