// Stop a run that goes unbounded: restore the last good time step, write
// it, and name the field that failed.  Included at the end of a step and,
// with checkStage "outer iteration", after every pressure correction, so
// that pressure-velocity iterations that diverge within a step (an
// extreme melt/air viscosity contrast) stop with this message before the
// pressure solver overflows
{
    word failedField;
    string reason;

    const auto finite = [](const scalar v)
    {
        return std::isfinite(v);
    };

    const scalar alphaMin = gMin(alpha1.primitiveField());
    const scalar alphaMax = gMax(alpha1.primitiveField());
    const scalar pMinNow = gMin(p.primitiveField());
    const scalar pMaxNow = gMax(p.primitiveField());
    const scalar UMaxNow = gMax(mag(U.primitiveField())());
    const scalar TMinNow = gMin(T.primitiveField());
    const scalar TMaxNow = gMax(T.primitiveField());

    if
    (
        !finite(alphaMin) || !finite(alphaMax)
     || alphaMin < -alphaTolerance || alphaMax > 1 + alphaTolerance
    )
    {
        failedField = alpha1.name();
        reason = "outside [0, 1] by more than alphaTolerance";
    }
    else if
    (
        !finite(pMinNow) || !finite(pMaxNow)
     || (checkStage != "outer iteration" && pMaxNow <= 0)
    )
    {
        failedField = p.name();
        reason = "not finite";
    }
    else if (!finite(UMaxNow) || UMaxNow > UmaxAccept)
    {
        failedField = U.name();
        reason = "not finite or above Umax";
    }
    else if
    (
        !finite(TMinNow) || !finite(TMaxNow)
     || TMinNow < TminAccept || TMaxNow > TmaxAccept
    )
    {
        failedField = T.name();
        reason = "not finite or outside [Tmin, Tmax]";
    }
    else if (crystallisation && !finite(gMax(thetaPtr().primitiveField())))
    {
        failedField = thetaPtr().name();
        reason = "not finite";
    }

    if (!failedField.empty())
    {
        // Back to the last good state
        alpha1 == alpha1.oldTime();
        p == p.oldTime();
        U == U.oldTime();
        if (thermal)
        {
            T == T.oldTime();
        }
        if (crystallisation)
        {
            thetaPtr() == thetaPtr().oldTime();
        }
        if (fibreOrientation)
        {
            APtr() == APtr().oldTime();
        }

        const scalar tFailed = runTime.value();
        runTime.setTime
        (
            runTime.value() - runTime.deltaTValue(),
            runTime.timeIndex() - 1
        );
        mesh.movePoints(pointsOld);
        thePress.revert();
        // Never into the start time (the user's input): a stop in the
        // first step writes <startTime>.failedStart
        const fileName lastGoodDir(formFlow::keptNames::writeLastGood(runTime));
        #include "writeSolverState.H"

        // Every rank stops here (the bounds are global), but the first to
        // reach FatalError aborts the others: wait until all have written
        // the last good time (the fine hat flow's processor0 was cut off in
        // the middle of p, without alpha.melt and T)
        returnReduce(true, andOp<bool>());

        FatalErrorInFunction
            << "Field " << failedField << " went unbounded at t = "
            << tFailed << " s (" << reason.c_str() << "; alpha.melt in ["
            << alphaMin << ", " << alphaMax << "], p in [" << pMinNow
            << ", " << pMaxNow << "] Pa, max |U| " << UMaxNow
            << " m/s, T in [" << TMinNow << ", " << TMaxNow << "] K)."
            << nl << "The last good time " << runTime.value()
            << " s has been written to " << lastGoodDir << nl;

        if (checkStage == "outer iteration")
        {
            // The likely cause: the melt/air contrast only where there is
            // air; else the viscosity contrast within the melt (a
            // shear-thinning law with a high etaMax, the solid blend)
            const scalar airMax = gMax(alpha2.primitiveField());
            const scalarField& muNow = mixture.mu().primitiveField();
            const scalarField& a1 = alpha1.primitiveField();
            scalar muMeltMin = GREAT, muMeltMax = 0;
            forAll(muNow, celli)
            {
                if (a1[celli] > 0.5)
                {
                    muMeltMin = min(muMeltMin, muNow[celli]);
                    muMeltMax = max(muMeltMax, muNow[celli]);
                }
            }
            reduce(muMeltMin, minOp<scalar>());
            reduce(muMeltMax, maxOp<scalar>());

            FatalError
                << "The pressure-velocity (outer) iterations ("
                << coupling << " coupling) diverged within the time step"
                << " (melt viscosity " << muMeltMin << " to " << muMeltMax
                << " Pa s, largest air fraction " << airMax << "): ";
            // The lowest air pressure of the last good state (p is back
            // to it) against the largest fixed (vent) pressure
            scalar pAirMin = GREAT;
            forAll(a1, celli)
            {
                if (a1[celli] < 0.5)
                {
                    pAirMin = min(pAirMin, p[celli]);
                }
            }
            reduce(pAirMin, minOp<scalar>());
            scalar pVent = -GREAT;
            forAll(p.boundaryField(), patchi)
            {
                if (p.boundaryField()[patchi].fixesValue())
                {
                    pVent = max(pVent, gMax(p.boundaryField()[patchi]));
                }
            }
            reduce(pVent, maxOp<scalar>());

            const bool airSucked = (pVent > 0 && pAirMin < 0.8*pVent);
            if (airMax > 0.01 && coupling == "coupled" && airSucked)
            {
                // The block solve takes the melt/air contrast; the air
                // floor makes the air far more viscous than air, so that
                // where the air between cold tools contracts (energy
                // equation) or is displaced, its flow through the vent
                // needs a suction beyond the ambient pressure
                // (nonIsothermal: floors 1e-4 and 1e-3 diverge, 1e-5 and
                // 1e-6 converge)
                const scalar floor = mixture.air().viscosityRatioMin();
                FatalError
                    << "the air viscosity floor (viscosityRatioMin "
                    << floor << " of the melt's"
                    << " zero-shear viscosity, entry of the air dictionary"
                    << " in " << squeezeFlowProperties.objectPath() << ")"
                    << " makes the air too viscous to flow through the vent"
                    << " as fast as it contracts or is displaced"
                    << " (the air was sucked to " << pAirMin
                    << " Pa against " << pVent << " Pa at the vent);"
                    << " lower viscosityRatioMin (e.g. " << 0.01*floor
                    << ": the coupled solve does not need a high floor)";
            }
            else if (airMax > 0.01 && coupling == "coupled")
            {
                // No suction at the vent: not the air floor.  The block
                // matrix lags the non-orthogonal corrections, which a
                // strongly non-orthogonal mesh cannot converge
                // checkMesh's measure, processor faces included
                const scalar nonOrthMax = radToDeg
                (
                    Foam::acos
                    (
                        min
                        (
                            gMin
                            (
                                polyMeshTools::faceOrthogonality
                                (
                                    mesh, mesh.faceAreas(), mesh.cellCentres()
                                )()
                            ),
                            scalar(1)
                        )
                    )
                );
                FatalError
                    << "the air was not sucked below the vent pressure"
                    << " (lowest air pressure " << pAirMin << " Pa, vent "
                    << pVent << " Pa), so the air viscosity floor is not the"
                    << " likely cause; the block solve lags the mesh's"
                    << " non-orthogonal corrections (largest"
                    << " non-orthogonality " << nonOrthMax << " deg) and"
                    << " the time step: set coupling segregated"
                    << " (system/fvSolution PIMPLE)";
            }
            else if (airMax > 0.01)
            {
                FatalError
                    << "the melt/air viscosity contrast is too large for"
                    << " this coupling at this melt viscosity; raise the air"
                    << " viscosity floor (entry viscosityRatioMin of the air"
                    << " dictionary in " << squeezeFlowProperties.objectPath()
                    << ", now " << mixture.air().viscosityRatioMin() << ")";
            }
            else if (muMeltMax > 10*muMeltMin)
            {
                FatalError
                    << "there is no air, so the likely cause is the viscosity"
                    << " contrast within the melt (a shear-thinning law with"
                    << " a high etaMax, or etaSolid) or a time step too large"
                    << " for the outer iterations; lower etaMax of the card"
                    << " or the time step (maxCo, maxGapFraction)";
            }
            else
            {
                FatalError
                    << "there is no air and the melt viscosity is nearly"
                    << " uniform, so the likely cause is the relaxation of"
                    << " the outer iterations (relaxationFactors in"
                    << " system/fvSolution: p "
                    << (
                           mesh.relaxField(p.name())
                         ? mesh.fieldRelaxationFactor(p.name()) : 1
                       )
                    << ", U "
                    << (
                           mesh.relaxEquation(U.name())
                         ? mesh.equationRelaxationFactor(U.name()) : 1
                       )
                    << "; the tutorials use 0.3 and 0.7) or the time step"
                    << " (maxCo, maxGapFraction)";
            }
            if (coupling == "segregated")
            {
                FatalError
                    << ", or set coupling coupled (system/fvSolution PIMPLE,"
                    << " serial)";
            }
            else
            {
                FatalError << ", or lower maxCo";
            }
            FatalError << "." << nl;
        }

        FatalError << exit(FatalError);
    }
}
