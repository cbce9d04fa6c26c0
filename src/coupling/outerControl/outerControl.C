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

\*---------------------------------------------------------------------------*/

#include "outerControl.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::formFlow::outerControl::outerControl(fvMesh& mesh)
:
    pimpleControl(mesh),
    extraFinalIteration_(true)
{
    read();
    Info<< algorithmName_ << ": extraFinalIteration "
        << (extraFinalIteration_
            ? "yes (one iteration after residualControl is met)"
            : "no (a step ends at the iteration meeting residualControl)")
        << nl << endl;
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

bool Foam::formFlow::outerControl::read()
{
    if (!pimpleControl::read())
    {
        return false;
    }
    extraFinalIteration_ =
        dict().getOrDefault<Switch>("extraFinalIteration", true);
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::formFlow::outerControl::loop()
{
    read();

    if (!extraFinalIteration_ && corr_ >= 1 && !converged_)
    {
        // The check pimpleControl::loop makes at the start of the next
        // iteration (criteriaSatisfied skips corr_ 1 and the cap's last)
        ++corr_;
        const bool met = criteriaSatisfied();
        --corr_;

        if (met)
        {
            Info<< algorithmName_ << ": converged in " << corr_
                << " iterations" << endl;

            mesh_.data::remove("finalIteration");
            corr_ = 0;
            return false;
        }
    }

    return pimpleControl::loop();
}


// ************************************************************************* //
