// The physics switches, numerics and bounds of constant/squeezeFlowProperties
#include "readSqueezeFlowProperties.H"

// The material card and its models
#include "createMaterial.H"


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

// Crystallinity [-], from theta (crystallisationEqn.H); 0 without
volScalarField X
(
    IOobject
    (
        "X", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar(dimless, Zero),
    calculatedFvPatchScalarField::typeName
);

// The melt/air mixture: phase and mixture properties (rho, mu, kappa,
// Cp, the compressibilities) and alpha.air
meltAirMixture mixture
(
    squeezeFlowProperties, material, p, T, alpha1, X, thermal
);
const volScalarField& alpha2 = mixture.alpha2();

// Start-up checks of the fields and of the card over their range
#include "checkInitialFields.H"

#include "createPhi.H"

mesh.setFluxRequired(p.name());

// Sources of alphaEqn.H from the pressure equation: alpha1/rho1 Drho1/Dt
// (the melt's own compression) and its sum with alpha2/rho2 Drho2/Dt
// (-div(U) of the converged pressure equation)
volScalarField meltDilatation
(
    IOobject("meltDilatation", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(inv(dimTime), Zero),
    calculatedFvPatchScalarField::typeName
);
volScalarField mixtureDilatation
(
    IOobject("mixtureDilatation", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(inv(dimTime), Zero),
    calculatedFvPatchScalarField::typeName
);

// The latent + viscous heat source of the energy equation [W/m3]
// (TEqn.H), registered with thermal on for the energy monitor
// (functionObject energyBalance)
autoPtr<volScalarField::Internal> heatSourcePtr;
if (thermal)
{
    heatSourcePtr.reset
    (
        new volScalarField::Internal
        (
            IOobject("heatSource", runTime.timeName(), mesh),
            mesh,
            dimensionedScalar(dimPower/dimVolume, Zero)
        )
    );
}

volTensorField gradU(fvc::grad(U));

// Melt and air properties at the initial state
mixture.correctThermo();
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
    fvc::interpolate(mixture.rho())*phi
);

// The press -----------------------------------------------------------------

press thePress(mesh);

// A vent must hold the ambient pressure: a closed cavity cannot be filled
thePress.checkVents(p);
