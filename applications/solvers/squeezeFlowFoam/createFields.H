// Physics switches of the case ---------------------------------------------

Info<< "Reading squeezeFlowProperties\n" << endl;

IOdictionary squeezeFlowProperties
(
    IOobject
    (
        "squeezeFlowProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    )
);

// An unknown entry (a typo: thermall) is an error naming the nearest one
formFlow::keywordCheck::check
(
    squeezeFlowProperties,
    {
        "thermal", "viscousHeating", "crystallisation", "fibreOrientation",
        "etaSolid", "cAlpha", "pMin", "pressureCouplingFloor",
        "airCompressibilityAlpha", "debugPressure", "verbose",
        "alphaTolerance", "Tmin", "Tmax", "Umax", "air", "A0", "plausibleT",
        "checkTemperatureRange"
    }
);
if (squeezeFlowProperties.isDict("air"))
{
    formFlow::keywordCheck::check
    (
        squeezeFlowProperties.subDict("air"),
        {"R", "mu", "Cp", "kappa", "viscosityRatioMin"}
    );
}

const Switch thermal
(
    squeezeFlowProperties.getOrDefault<Switch>("thermal", false)
);
const Switch viscousHeating
(
    thermal
 && squeezeFlowProperties.getOrDefault<Switch>("viscousHeating", false)
);
Switch crystallisation
(
    squeezeFlowProperties.getOrDefault<Switch>("crystallisation", false)
);
Switch fibreOrientation
(
    squeezeFlowProperties.getOrDefault<Switch>("fibreOrientation", false)
);

// Viscosity of fully crystallised material [Pa s]: the solid part of the
// charge is an Eulerian very viscous fluid, mu = (1 - X) eta + X etaSolid
const scalar etaSolid
(
    formFlow::readPositiveCoeff(squeezeFlowProperties, "etaSolid", 1e7)
);

// Interface compression coefficient [-]
const scalar cAlpha
(
    formFlow::readBoundedCoeff(squeezeFlowProperties, "cAlpha", 0, 4, 1)
);

// Lower bound of the absolute pressure in the air density [Pa]
const dimensionedScalar pMin
(
    "pMin",
    dimPressure,
    formFlow::readPositiveCoeff(squeezeFlowProperties, "pMin", 1e3)
);

// Floor of A - H1 as a fraction of A in the SIMPLEC pressure coupling [-]
const scalar pressureCouplingFloor
(
    formFlow::readBoundedCoeff
    (
        squeezeFlowProperties, "pressureCouplingFloor", 0, 1, 0.01
    )
);

// Largest melt fraction of a cell whose air is compressible [-]
const scalar airCompressibilityAlpha
(
    formFlow::readBoundedCoeff
    (
        squeezeFlowProperties, "airCompressibilityAlpha", 0, 1, 0.999
    )
);

// Print the pressure range after every pressure solution
const Switch debugPressure
(
    squeezeFlowProperties.getOrDefault<Switch>("debugPressure", false)
);

// The log of every outer iteration (solver residuals, PIMPLE, MULES, field
// ranges, Courant numbers, press); off: one progress line per step
const Switch verbose
(
    squeezeFlowProperties.getOrDefault<Switch>("verbose", false)
);

// Bounds a field must keep to be accepted (checkFields.H)
const scalar alphaTolerance
(
    formFlow::readPositiveCoeff
    (
        squeezeFlowProperties, "alphaTolerance", 0.01
    )
);
const scalar TminAccept
(
    formFlow::readPositiveCoeff(squeezeFlowProperties, "Tmin", 150)
);
const scalar TmaxAccept
(
    formFlow::readPositiveCoeff(squeezeFlowProperties, "Tmax", 1500)
);
const scalar UmaxAccept
(
    formFlow::readPositiveCoeff(squeezeFlowProperties, "Umax", 1e3)
);

// Air: perfect gas
const dictionary& airDict = squeezeFlowProperties.subDict("air");
const scalar Rair(formFlow::readPositiveCoeff(airDict, "R", 287.0));
const scalar muAir(formFlow::readPositiveCoeff(airDict, "mu", 1.8e-5));
const scalar CpAir(formFlow::readPositiveCoeff(airDict, "Cp", 1005.0));
const scalar kappaAir(formFlow::readPositiveCoeff(airDict, "kappa", 0.026));
const dimensionedScalar CpAirDim("CpAir", dimSpecificHeatCapacity, CpAir);

// Smallest ratio of the air viscosity to the melt's zero-shear viscosity
// [-]: the segregated pressure-velocity coupling does not converge for a
// viscosity ratio of 1e-9 (real air against a 1e4 Pa s melt); raising the
// air to 1e-4 of the melt leaves the air's share of the force (its flow to
// the vents) far below 0.1 % while the iterations converge
const scalar airViscosityRatioMin
(
    formFlow::readBoundedCoeff(airDict, "viscosityRatioMin", 0, 1, 1e-4)
);

Info<< "Physics: thermal " << thermal
    << ", viscousHeating " << viscousHeating
    << ", crystallisation " << crystallisation
    << ", fibreOrientation " << fibreOrientation << nl << endl;


// The material card --------------------------------------------------------

polymerMaterial material(mesh);

const equationOfState& meltEos = material.eos();
const viscosityLaw& meltViscosity = material.viscosity();
const bool meltIncompressible = meltEos.incompressible();

const thermalProperties* meltThermalPtr = nullptr;
if (thermal)
{
    meltThermalPtr = &material.thermal();
}

const crystallisationModel* crystPtr = nullptr;
if (crystallisation)
{
    crystPtr = &material.crystallisation();
    if (!crystPtr->active())
    {
        Info<< "The card's crystallisation model does not crystallise:"
            << " crystallisation off" << endl;
        crystPtr = nullptr;
        crystallisation = false;
    }
}

const fibreOrientationModel* fibrePtr = nullptr;
if (fibreOrientation)
{
    fibrePtr = &material.fibreOrientation();
    if (!fibrePtr->active())
    {
        Info<< "The card's fibre orientation model is inactive:"
            << " fibreOrientation off" << endl;
        fibrePtr = nullptr;
        fibreOrientation = false;
    }
}


// Fields -------------------------------------------------------------------

Info<< "Reading field p (absolute pressure)\n" << endl;
volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field alpha.melt\n" << endl;
volScalarField alpha1
(
    IOobject
    (
        "alpha.melt",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

volScalarField alpha2
(
    IOobject
    (
        "alpha.air",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    1.0 - alpha1
);

Info<< "Reading field T\n" << endl;
volScalarField T
(
    IOobject
    (
        "T",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

// Crystallisation: the Nakamura integral theta [-], X = 1 - exp(-theta^n)
autoPtr<volScalarField> thetaPtr;
if (crystallisation)
{
    thetaPtr.reset
    (
        new volScalarField
        (
            IOobject
            (
                "theta",
                runTime.timeName(),
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::AUTO_WRITE
            ),
            mesh,
            dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        )
    );
    thetaPtr().oldTime();
}

// Fibre orientation tensor A [-], tr(A) = 1
const symmTensor A0
(
    squeezeFlowProperties.getOrDefault<symmTensor>
    (
        "A0",
        symmTensor(1.0/3.0, 0, 0, 1.0/3.0, 0, 1.0/3.0)
    )
);

autoPtr<volSymmTensorField> APtr;
if (fibreOrientation)
{
    APtr.reset
    (
        new volSymmTensorField
        (
            IOobject
            (
                "A",
                runTime.timeName(),
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::AUTO_WRITE
            ),
            mesh,
            dimensionedSymmTensor("A0", dimless, A0),
            zeroGradientFvPatchSymmTensorField::typeName
        )
    );
    APtr().oldTime();
}

// Start-up checks of the fields and of the card over their range
#include "checkInitialFields.H"

#include "createPhi.H"

mesh.setFluxRequired(p.name());

// A field of the calculated type with the dimensions dims and value v
#define squeezeFlowField(name, dims, v, wr)                                   \
    volScalarField name                                                       \
    (                                                                         \
        IOobject                                                              \
        (                                                                     \
            #name,                                                            \
            runTime.timeName(),                                               \
            mesh,                                                             \
            IOobject::NO_READ,                                                \
            wr                                                                \
        ),                                                                    \
        mesh,                                                                 \
        dimensionedScalar(#name, dims, scalar(v)),                            \
        calculatedFvPatchScalarField::typeName                                \
    )

squeezeFlowField(rho1, dimDensity, 1, IOobject::NO_WRITE);
rho1.rename("rho.melt");
squeezeFlowField(psi1, dimDensity/dimPressure, 0, IOobject::NO_WRITE);
psi1.rename("psi.melt");
squeezeFlowField(rho2, dimDensity, 1, IOobject::NO_WRITE);
rho2.rename("rho.air");
squeezeFlowField(psi2, dimDensity/dimPressure, 0, IOobject::NO_WRITE);
psi2.rename("psi.air");
squeezeFlowField(rho, dimDensity, 1, IOobject::AUTO_WRITE);
squeezeFlowField(mu, dimDynamicViscosity, 0, IOobject::AUTO_WRITE);
squeezeFlowField(shearRate, inv(dimTime), 0, IOobject::NO_WRITE);
squeezeFlowField
(
    kappa, dimPower/dimLength/dimTemperature, 0, IOobject::NO_WRITE
);
squeezeFlowField(Cp1, dimSpecificHeatCapacity, 0, IOobject::NO_WRITE);
squeezeFlowField(X, dimless, 0, IOobject::AUTO_WRITE);
// Sources of alphaEqn.H from the pressure equation: alpha1/rho1 Drho1/Dt
// (the melt's own compression) and its sum with alpha2/rho2 Drho2/Dt
// (-div(U) of the converged pressure equation)
squeezeFlowField
(
    meltDilatation, inv(dimTime), 0, IOobject::NO_WRITE
);
squeezeFlowField
(
    mixtureDilatation, inv(dimTime), 0, IOobject::NO_WRITE
);

#undef squeezeFlowField

Cp1.rename("Cp.melt");

// Published for the energy monitor (functionObject energyBalance): the air's
// heat capacity as a field and the latent + viscous heat source of the
// energy equation [W/m3] (TEqn.H), registered with thermal on only
autoPtr<volScalarField> Cp2Ptr;
autoPtr<volScalarField::Internal> heatSourcePtr;
if (thermal)
{
    Cp2Ptr.reset
    (
        new volScalarField
        (
            IOobject
            (
                "Cp.air",
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            CpAirDim,
            calculatedFvPatchScalarField::typeName
        )
    );
    heatSourcePtr.reset
    (
        new volScalarField::Internal
        (
            IOobject
            (
                "heatSource",
                runTime.timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensionedScalar(dimPower/dimVolume, Zero)
        )
    );
}

volTensorField gradU(fvc::grad(U));

// Melt and air properties at the initial state
#include "updateThermo.H"

rho1.oldTime();
rho2.oldTime();
p.oldTime();

surfaceScalarField alphaPhi1
(
    IOobject
    (
        "alphaPhi.melt",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::AUTO_WRITE
    ),
    phi*fvc::interpolate(alpha1)
);

surfaceScalarField rhoPhi
(
    IOobject
    (
        "rhoPhi",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    fvc::interpolate(rho)*phi
);

// The press -----------------------------------------------------------------

press thePress(mesh);

// A vent must hold the ambient pressure: a closed cavity cannot be filled
for (const label patchi : thePress.ventPatches())
{
    if (!p.boundaryField()[patchi].fixesValue())
    {
        FatalIOErrorInFunction(thePress)
            << "Entry vents: patch " << mesh.boundary()[patchi].name()
            << " has a p condition of type "
            << p.boundaryField()[patchi].type()
            << " that does not fix the pressure; a vent needs a pressure"
            << " outlet (fixedValue, totalPressure) for the air to leave"
            << nl << exit(FatalIOError);
    }
}
