// The material card --------------------------------------------------------

polymerMaterial material(mesh);

// The card builds (and echoes) a model when first asked for it: the melt's
// models first, as the log has always listed them (meltAirMixture uses them)
material.eos();
material.viscosity();
if (thermal)
{
    material.thermal();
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
