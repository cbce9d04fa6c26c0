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
        "checkTemperatureRange", "faceShearRate"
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

// Interface compression coefficient [-]
const scalar cAlpha
(
    formFlow::readBoundedCoeff(squeezeFlowProperties, "cAlpha", 0, 4, 1)
);

// Floor of A - H1 as a fraction of A in the SIMPLEC pressure coupling [-]
const scalar pressureCouplingFloor
(
    formFlow::readBoundedCoeff
    (
        squeezeFlowProperties, "pressureCouplingFloor", 0, 1, 0.01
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

// Initial fibre orientation tensor A [-], tr(A) = 1 (fields without A)
const symmTensor A0
(
    squeezeFlowProperties.getOrDefault<symmTensor>
    (
        "A0",
        symmTensor(1.0/3.0, 0, 0, 1.0/3.0, 0, 1.0/3.0)
    )
);

// The viscous face coefficients: the law at the face shear rate (yes:
// second order in a shear-thinning wall layer) or the interpolated cell
// viscosities (no, the default: the scheme of older cases)
const Switch faceShearRate
(
    formFlow::readEntry<Switch>(squeezeFlowProperties, "faceShearRate", false)
);

Info<< "Physics: thermal " << thermal
    << ", viscousHeating " << viscousHeating
    << ", crystallisation " << crystallisation
    << ", fibreOrientation " << fibreOrientation << nl << endl;
