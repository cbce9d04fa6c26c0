/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | formFlowFoam: polymer forming and squeeze flow
   \\    /   O peration     |
    \\  /    A nd           | Built on OpenFOAM v1912
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of formFlowFoam.

    formFlowFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version.  See <http://www.gnu.org/licenses/>.

Application
    membraneFormingFoam

Group
    formFlowFoam solvers

Description
    Dynamic finite-area membrane solver for thermoforming: a
    hyperelastic sheet (constant/materialProperties, family hyperelastic)
    clamped at its edge, loaded by a differential pressure vs time and
    gravity, formed onto rigid tools (constant/triSurface) with perfect
    stick, Coulomb or frictionless contact.  Central-difference
    integration with a lumped mass and the stable step recomputed every
    step (see Foam::membraneSheet), or implicit (Newmark, Newton-Raphson)
    or quasi-static (entry integration, see Foam::sheetIntegration).
    Case dictionary constant/membraneProperties; monitoring by the functionObject
    membraneMonitor (libformFlowFunctionObjects) of system/controlDict,
    postProcessing/membrane/<startTime>/membrane.dat.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "numberScan.H"
#include "caseLock.H"
#include "keywordCheck.H"
#include <cmath>
#include "faCFD.H"
#include "OFstream.H"
#include "IFstream.H"
#include "pointIOField.H"
#include "polymerMaterial.H"
#include "equationOfState.H"
#include "hyperelasticLaw.H"
#include "solidStateModel.H"
#include "viscosityLaw.H"
#include "coefficients.H"
#include "membraneSheet.H"
#include "sheetIntegration.H"
#include "membraneInputCheck.H"
#include "sheetHeat.H"
#include "sheetHeatFields.H"
#include "sheetFibres.H"
#include "formingMonitors.H"
#include "sheetState.H"
#include "thermalProperties.H"
#include "crystallisationModel.H"
#include "fibreOrientationModel.H"
#include "formingSheet.H"
#include "sheetRefinement.H"
#include "labelIOList.H"
#include "progressEstimator.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Finite-area membrane solver for thermoforming (explicit, implicit or"
        " quasi-static integration, entry integration)"
    );
    argList::addBoolOption
    (
        "noRefinement",
        "ignore the sub-dictionary refinement of membraneProperties"
    );

    #include "setRootCase.H"

    // Numbers beyond a double in the case's files (a sigFpe in OpenFOAM's
    // reader), then the case's lock: no second run writes into it
    formFlow::numberScan::checkCase(args);
    // The time controls of system/controlDict, before Time reads them
    membraneInputCheck::checkTimeControls(args.path());
    formFlow::caseLock caseLock(args);
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFaMesh.H"
    #include "createFields.H"
    #include "createRefinement.H"

    Info<< "\nStarting time loop\n" << endl;

    const scalar tEnd = runTime.endTime().value();

    // Percentage done and remaining wall time of the progress lines, from
    // the recent rate (the stable step shrinks as the sheet thins)
    formFlow::progressEstimator progress(runTime.value(), tEnd);

    // The last time whose state is on disk and sound (issue 17): the start
    // time, then each checked write
    word lastGoodTime = runTime.timeName();
    const word startTimeName = runTime.timeName();
    auto lastGood = [&]()
    {
        return
            "the last good time is " + lastGoodTime
          + (lastGoodTime == startTimeName ? " (the start time)" : "");
    };

    while (runTime.run())
    {
        #include "refinementCheck.H"

        const scalar t = runTime.value();

        // The scheme of this time (entry integration) proposes the step:
        // the stable one (explicit) or the adaptive one (implicit)
        sheetIntegrator& integrator = integration.at(t);
        scalar dt = integrator.deltaT(sheet);
        if (t + dt > tEnd)
        {
            dt = max(tEnd - t, SMALL*dt);
        }
        runTime.setDeltaT(dt);
        dt = runTime.deltaTValue();

        // An implicit step that does not converge is cut and retried from
        // the state at t
        while (!integrator.advance(sheet, t, dt))
        {
            dt = integrator.cutDeltaT(dt);
            if (dt < 0)
            {
                FatalIOErrorInFunction(membraneProperties)
                    << "Entry " << integrator.minDeltaTEntry() << " of "
                    << membraneProperties.objectPath() << ": the "
                    << integrator.type() << " step from time "
                    << runTime.timeName() << " s did not converge down to "
                    << "the smallest step; " << lastGood().c_str()
                    << exit(FatalIOError);
            }
            runTime.setDeltaT(dt, false);
            dt = runTime.deltaTValue();
        }

        ++runTime;
        ++nSteps;

        if (!std::isfinite(sheet.kineticEnergy()))
        {
            FatalErrorInFunction
                << "The sheet diverged at time " << runTime.timeName()
                << " s (step " << nSteps << "), not written; "
                << lastGood().c_str() << ".  Reduce deltaTFactor in "
                << membraneProperties.objectPath()
                << exit(FatalError);
        }

        if (heat.valid())
        {
            heat.advance(dt, sheet, aMesh);
        }
        if (fibresPtr.valid())
        {
            fibresPtr->advance(sheet, dt);
        }

        monitors.check(sheet, runTime);

        // Every step: the estimator keeps a thinned history of its own
        progress.update(runTime.value());
        if (monitors.reportDue())
        {
            Info<< "Time = " << runTime.timeName()
                << "  deltaT = " << dt
                << "  steps = " << nSteps
                << "  pressure = " << sheet.pressure()
                << "  max displacement = " << sheet.maxDisplacement()
                // Over the external work, not the strain energy: a melt
                // (viscous) sheet stores none
                << "  E_kin/W_ext = "
                << sheet.kineticEnergy()/max(sheet.externalWork(), VSMALL)
                << "  " << progress.report().c_str()
                << endl;
        }

        if (runTime.writeTime())
        {
            // Never keep a diverged state: check it before the write
            string bad(sheet.checkState());
            if (bad.empty() && heat.valid())
            {
                bad = heat.checkState();
            }
            if (bad.size())
            {
                FatalErrorInFunction
                    << "The sheet diverged by time " << runTime.timeName()
                    << " s (step " << nSteps << "): " << bad.c_str() << nl
                    << "    Time " << runTime.timeName() << " is not "
                    << "written; " << lastGood().c_str() << ".  Reduce "
                    << "deltaTFactor or the load in "
                    << membraneProperties.objectPath() << exit(FatalError);
            }

            sheet.updateFields
            (
                h,
                lambda1,
                lambda2,
                sigma1,
                sigma2,
                direction1,
                contact,
                contactTime
            );
            if (heat.valid())
            {
                heat.updateFields();
            }
            if (fibresPtr.valid())
            {
                fibresPtr->correctBoundaryConditions();
            }
            Emolten.primitiveFieldRef() = sheet.faceMoltenStrain();
            Emolten.correctBoundaryConditions();
            sheet.moveMesh(aMesh);
            runTime.write();
            #include "writeState.H"
            #include "writeSheet.H"

            lastGoodTime = runTime.timeName();

            Info<< "Time = " << runTime.timeName() << ": written, "
                << nSteps << " steps, sheet volume "
                << gSum(h.primitiveField()*aMesh.S().field()) << " m3"
                << endl;
        }
    }

    // Not at a refinement event: the run continues after refineSheet
    monitors.end(refinementEvent);

    Info<< nl << nSteps << " steps, "
        << nSteps*returnReduce(sheet.nElements(), sumOp<label>())
          /max(runTime.elapsedCpuTime(), SMALL)
        << " element-steps per CPU second" << nl
        << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
        << "  ClockTime = " << runTime.elapsedClockTime() << " s"
        << nl << endl;

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
