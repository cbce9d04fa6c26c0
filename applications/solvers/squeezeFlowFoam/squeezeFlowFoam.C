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
    squeezeFlowFoam

Group
    grpFormFlowSolvers

Description
    Squeeze flow of a polymer melt (a glass-mat thermoplastic charge) in a
    closing press: two compressible phases, melt and air, with a VoF
    interface (alpha.melt, MULES with interface compression).

    - melt density from the material card's equationOfState (Tait,
      rhoConst, ...), air a perfect gas; the pressure equation carries the
      compressibility of both;
    - melt viscosity from the card's viscosity law eta(T, shear rate, p),
      blended with the crystallinity X towards a solid viscosity; momentum
      implicit in viscosity;
    - optional energy equation (conduction, latent heat, viscous heating),
      crystallisation (Nakamura integral theta, X = 1 - exp(-theta^n)) and
      fibre orientation A (Jeffery/Folgar-Tucker with the card's closure);
    - the press (constant/pressProperties, libformFlowPress) moves the
      upper tool and compresses the mesh, switching to force control at
      maxForce.

    Case dictionaries: constant/materialProperties (the card),
    constant/squeezeFlowProperties (physics switches), constant/
    pressProperties (the press).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "numberScan.H"
#include "caseLock.H"
#include "keptNames.H"
#include "keywordCheck.H"
#include "reconstructFlux.H"
#include "pimpleControl.H"
#include "MULES.H"
#include "upwind.H"
#include "gaussConvectionScheme.H"
#include "press.H"
#include "polymerMaterial.H"
#include "equationOfState.H"
#include "viscosityLaw.H"
#include "crystallisationModel.H"
#include "thermalProperties.H"
#include "fibreOrientationModel.H"
#include "meltAirMixture.H"
#include "coefficients.H"
#include "materialTransport.H"
#include "pressureIncrementMatrix.H"
#include "coupledUpSolver.H"
#include "outerControl.H"
#include "stepExtrapolation.H"
#include "convergenceMeasure.H"
#include "IFstream.H"
#include "polyMeshTools.H"
#include "progressEstimator.H"
#include "muteInfo.H"
#include "inputChecks.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Compressible two-phase (melt, air) VoF squeeze flow of a polymer"
        " melt in a closing press"
    );

    #include "postProcess.H"

    #include "setRootCaseLists.H"

    // Numbers beyond a double in the case's files (a sigFpe in OpenFOAM's
    // reader), then the case's lock: no second run writes into it
    formFlow::numberScan::checkCase(args);
    #include "checkControlDict.H"
    formFlow::caseLock caseLock(args);
    #include "incompleteTimes.H"
    #include "createTime.H"
    #include "createMesh.H"

    // PIMPLE with the choice of ending at the iteration that meets
    // residualControl (extraFinalIteration)
    formFlow::outerControl pimple(mesh);

    #include "createTimeControls.H"
    #include "readTimeControls.H"
    #include "createFields.H"
    #include "createCoupling.H"
    #include "CourantNo.H"
    #include "setInitialDeltaT.H"

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    // Percentage done and remaining wall time of the progress lines
    formFlow::progressEstimator progress
    (
        runTime.value(),
        runTime.endTime().value()
    );

    // Without verbose the solver lines of a step are silenced and the step
    // ends with one progress line
    const bool quiet = !verbose && !debugPressure;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        {
            const muteInfo mute(quiet);
            #include "CourantNo.H"
            #include "setDeltaT.H"
        }

        ++runTime;

        if (!quiet)
        {
            Info<< "Time = " << runTime.timeName() << nl << endl;
        }

        // Close the press: move the upper tool and compress the mesh
        pointField pointsOld(mesh.points());
        thePress.move();
        U.correctBoundaryConditions();

        if (!quiet)
        {
            Info<< "Press: gap = " << thePress.gap()
                << " m, velocity = " << thePress.velocity() << " m/s"
                << endl;
        }

        // The flux that carried T in the last energy equation (coupled:
        // the thermal part of the air's density change, compressibility.H)
        phiT = phi;

        // The start of the outer iterations (PIMPLE initialGuess; after
        // phiT, which stays the last energy equation's flux)
        initialGuess.start(U, p, phi);

        label nOuter = 0;
        {
            const muteInfo mute(quiet);

            while (pimple.loop())
            {
                ++nOuter;

                #include "updateProperties.H"
                #include "pressureScale.H"

                if (coupledUpPtr.valid())
                {
                    #include "UpEqn.H"
                }
                else
                {
                    #include "UEqn.H"

                    while (pimple.correct())
                    {
                        #include "pEqn.H"
                    }
                }
            }

            // Transport on the converged conservative flux of the step
            #include "alphaEqn.H"
            #include "TEqn.H"

            // Carried with the material, on the same flux
            {
                const tmp<volScalarField::Internal> tdilatation
                (
                    meshDilatationRate(mesh)
                );
                const volScalarField::Internal& dilatation = tdilatation();

                #include "crystallisationEqn.H"
                #include "fibreEqn.H"
            }
        }

        // A step that ends at the outer-iteration cap unconverged says so
        if
        (
            pTolerance > 0
         && (coupledUpPtr.valid() ? pMeasure : pResidual) > pTolerance
        )
        {
            // ... and, with convergenceMeasure errorEstimate, its value
            std::string measured;
            if (coupledUpPtr.valid() && convergence.name() != "increment")
            {
                measured =
                    " (" + convergence.name() + " " + Foam::name(pMeasure)
                  + ")";
            }
            WarningInFunction
                << "Step " << runTime.timeIndex() << " (t = "
                << runTime.timeName() << " s) not converged in " << nOuter
                << " outer iterations: max|dp|/max(range(p), pScale) = "
                << pResidual << measured.c_str()
                << " above residualControl p tolerance "
                << pTolerance << " (" << coupling << " coupling)" << endl;
        }

        thePress.updateForce(p, mixture.mu(), U);
        if (!quiet)
        {
            Info<< "Press: force = " << thePress.force() << " N" << endl;
        }

        {
            const word checkStage("end of step");
            #include "checkFields.H"
        }

        // The monitors of the fields (fill fraction, melt mass, extrema,
        // energy) are functionObjects of system/controlDict
        thePress.writeData();

        runTime.write();

        if (runTime.writeTime())
        {
            #include "writeSolverState.H"
        }

        progress.update(runTime.value());
        Info<< "Time = " << runTime.timeName()
            << "  step " << runTime.timeIndex()
            << "  outer " << nOuter
            << "  gap " << thePress.gap() << " m"
            << "  force " << thePress.force() << " N  "
            << progress.report().c_str() << endl;

        if (!quiet)
        {
            runTime.printExecutionTime(Info);
        }
    }

    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
