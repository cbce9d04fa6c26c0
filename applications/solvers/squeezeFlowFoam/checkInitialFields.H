// Start-up checks of the fields read and of the material card over the
// case's temperature and pressure range, before anything is computed from
// them (issue 17).  Every defect stops with a FatalIOError naming the file
// and the field or entry, and the first bad cell or boundary face.
{
    using namespace squeezeFlowChecks;

    const Switch checkTemperatureRange
    (
        squeezeFlowProperties.getOrDefault<Switch>
        (
            "checkTemperatureRange",
            true
        )
    );

    // Tolerance of alpha.melt outside [0, 1] [-]: the running solver's
    // own bound (alphaTolerance), so that every time it writes, the last
    // good time of a stopped run included, can be restarted from
    const scalar alphaTol = alphaTolerance;

    checkField
    (
        p,
        [](const scalar v){ return !std::isfinite(v) || v <= 0; },
        "p is the absolute pressure [Pa] and must be positive and finite"
        " (the air is a perfect gas)"
    );
    checkField
    (
        U,
        [](const vector& v){ return !allFinite(v); },
        "U must be finite"
    );
    checkField
    (
        alpha1,
        [alphaTol](const scalar v)
        {
            return !std::isfinite(v) || v < -alphaTol || v > 1 + alphaTol;
        },
        "alpha.melt must be in [0, 1] (tolerance alphaTolerance = "
      + Foam::name(alphaTol) + " of " + squeezeFlowProperties.objectPath()
      + ")"
    );
    if (gMax(alpha1.primitiveField()) <= alphaTol)
    {
        FieldIOErrorInFunction(alpha1)
            << "Field " << alpha1.name() << " (file "
            << alpha1.objectPath() << "): no melt: alpha.melt is 0"
            << " everywhere" << nl << exit(FatalIOError);
    }

    checkField
    (
        T,
        [](const scalar v){ return !std::isfinite(v) || v <= 0; },
        "T is the temperature in kelvin and must be positive and finite"
    );
    checkField
    (
        T,
        [&](const scalar v){ return v < TminAccept || v > TmaxAccept; },
        "T must lie within the accepted bounds [Tmin, Tmax] = ["
      + Foam::name(TminAccept) + ", " + Foam::name(TmaxAccept)
      + "] K of " + squeezeFlowProperties.objectPath()
    );

    if (crystallisation)
    {
        checkField
        (
            thetaPtr(),
            [](const scalar v){ return !std::isfinite(v) || v < 0; },
            "theta (the Nakamura integral) must be finite and >= 0"
        );
    }

    if (fibreOrientation)
    {
        const string defect
        (
            fibreOrientationModel::orientationDefect(A0)
        );
        if (!defect.empty())
        {
            FatalIOErrorInFunction(squeezeFlowProperties)
                << "Entry A0 " << A0 << " in "
                << squeezeFlowProperties.objectPath()
                << " is not an orientation tensor: " << defect.c_str()
                << nl << exit(FatalIOError);
        }
        checkField
        (
            APtr(),
            [](const symmTensor& v)
            {
                return !fibreOrientationModel::orientationDefect(v).empty();
            },
            "A must be an orientation tensor: symmetric, finite, tr(A) = 1"
            " and positive semi-definite (tolerance 1e-6)"
        );
    }

    // The card over the case's range of T (cells and boundaries: the tool
    // temperatures) and p
    scalar TcaseMin, TcaseMax, pcaseMin, pcaseMax;
    fieldRange(T, TcaseMin, TcaseMax);
    fieldRange(p, pcaseMin, pcaseMax);

    // The tool temperatures of the contact conditions (entry Ttool)
    forAll(T.boundaryField(), patchi)
    {
        const fvPatchScalarField& Tp = T.boundaryField()[patchi];
        if (isA<toolContactTemperatureFvPatchScalarField>(Tp))
        {
            const scalar Ttool =
                refCast<const toolContactTemperatureFvPatchScalarField>
                (
                    Tp
                ).Ttool();

            if
            (
                !std::isfinite(Ttool) || Ttool < TminAccept
             || Ttool > TmaxAccept
            )
            {
                FieldIOErrorInFunction(T)
                    << "Field T (file " << T.objectPath() << "): entry"
                    << " Ttool " << Ttool << " of patch "
                    << Tp.patch().name() << " must lie within the accepted"
                    << " bounds [Tmin, Tmax] = [" << TminAccept << ", "
                    << TmaxAccept << "] K of "
                    << squeezeFlowProperties.objectPath() << nl
                    << exit(FatalIOError);
            }
            if (checkTemperatureRange && Ttool < 273.15)
            {
                FieldIOErrorInFunction(T)
                    << "Field T (file " << T.objectPath() << "): entry"
                    << " Ttool " << Ttool << " of patch "
                    << Tp.patch().name() << " is below 273.15 K: kelvin"
                    << " expected; Celsius?  (The check is switched off by"
                    << " checkTemperatureRange false; in "
                    << squeezeFlowProperties.objectPath() << ")" << nl
                    << exit(FatalIOError);
            }

            TcaseMin = Foam::min(TcaseMin, Ttool);
            TcaseMax = Foam::max(TcaseMax, Ttool);
        }
    }

    mixture.checkCard(TcaseMin, TcaseMax, pcaseMin, pcaseMax);

    // Plausible temperatures (checkTemperatureRange, default on): kelvin
    // (no value below 273.15 K), and a melt that flows at the start (not
    // on a restart): in the cells of alpha.melt > 0.5 the card's
    // zero-shear viscosity below etaSolid, where the card's viscosity
    // falls with temperature
    if (checkTemperatureRange)
    {
        const scalar Tfreeze = 273.15;

        checkField
        (
            T,
            [Tfreeze](const scalar v){ return v < Tfreeze; },
            "below 273.15 K: kelvin expected; Celsius?  (The check is"
            " switched off by checkTemperatureRange false; in "
          + squeezeFlowProperties.objectPath() + ")"
        );

        // Initial conditions only: a restart continues a melt that may have
        // cooled below the no-flow temperature during the run
        const bool restart =
            isFile(runTime.timePath()/"uniform"/"squeezeFlowState");

        if (!restart)
        {
            mixture.checkMeltFlows(TmaxAccept, pcaseMax);
        }
    }
}
