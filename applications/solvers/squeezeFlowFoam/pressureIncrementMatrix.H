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

Class
    Foam::pressureIncrementMatrix

Description
    The pressure equation of squeezeFlowFoam solved for the increment of
    the pressure, M dp = b - M p, instead of M p = b.

    The linear solvers normalise the residual with the matrix times the
    mean of the solution: the compressible air rows then weigh with the
    mean absolute pressure, which the melt (1e7 to 1e9 Pa) sets, and the
    melt rows' continuity error is invisible in the normalised residual
    (at a melt viscosity of 1.8e5 Pa s between air the first pressure
    solve met the tolerance, p was never updated and the press force was
    ten times too large).  The increment starts from zero, so its solve
    always reduces the true residual by relTol (or to tolerance).

    The residual reported to the outer-iteration control (PIMPLE
    residualControl for p) is the largest increment relative to a
    pressure scale of the flow, max|dp|/max(max p - min p, pScale): the
    fraction of the pressure field the outer iteration would still
    change.  pScale (squeezeFlowFoam: the viscous stress of the squeeze,
    mu V/h) keeps the measure meaningful where the pressure is nearly
    uniform (full slip, a power law of small n), whose range alone
    (today's measure with pScale 0) is tiny and never lets the iterations
    converge.

SourceFiles
    pressureIncrementMatrix.H

\*---------------------------------------------------------------------------*/

#ifndef pressureIncrementMatrix_H
#define pressureIncrementMatrix_H

#include "fvMatrices.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class pressureIncrementMatrix Declaration
\*---------------------------------------------------------------------------*/

class pressureIncrementMatrix
:
    public fvScalarMatrix
{
public:

    // Constructors

        //- From the assembled pressure equation
        explicit pressureIncrementMatrix(const tmp<fvScalarMatrix>& tM)
        :
            fvScalarMatrix(tM)
        {}


    // Member Functions

        //- Solve for the increment, add it to p, and report
        //  max|dp|/max(max p - min p, pScale) as the initial residual of p
        solverPerformance solveIncrement
        (
            const dictionary& controls,
            const scalar pScale = 0
        )
        {
            volScalarField& p = const_cast<volScalarField&>(psi());

            // b - M p with every boundary contribution and the coupled
            // (processor) patches counted once, through the interfaces:
            // fvMatrix::residual adds their neighbour values a second
            // time as a boundary source, so that a decomposed run would
            // not solve the serial equations
            scalarField boundaryDiag(p.size(), Zero);
            addBoundaryDiag(boundaryDiag, 0);

            scalarField source(this->source());
            addBoundarySource(source, false);

            const scalarField r
            (
                lduMatrix::residual
                (
                    p.primitiveField(),
                    source - boundaryDiag*p.primitiveField(),
                    boundaryCoeffs(),
                    p.boundaryField().scalarInterfaces(),
                    0
                )
            );

            // The homogeneous system: the boundary diagonal, no boundary
            // source (the increment of a fixed value is zero); coupled
            // patches carry the increment itself
            scalarField saveDiag(diag());
            diag() += boundaryDiag;

            scalarField dp(p.size(), Zero);

            solverPerformance perf = lduMatrix::solver::New
            (
                p.name(),
                *this,
                boundaryCoeffs(),
                internalCoeffs(),
                p.boundaryField().scalarInterfaces(),
                controls
            )->solve(dp, r);

            diag() = saveDiag;

            p.primitiveFieldRef() += dp;
            p.correctBoundaryConditions();

            const scalar range =
                gMax(p.primitiveField()) - gMin(p.primitiveField());

            const scalar change =
                gMax(mag(dp)()) /max(max(range, pScale), VSMALL);

            Info<< perf.solverName() << ":  Solving for d" << p.name()
                << ", Initial residual = " << perf.initialResidual()
                << ", Final residual = " << perf.finalResidual()
                << ", No Iterations " << perf.nIterations()
                << "; max|dp|/max(range(p), pScale) = " << change << endl;

            solverPerformance report(perf);
            report.initialResidual() = change;
            report.finalResidual() = change*perf.finalResidual();
            p.mesh().setSolverPerformance(p.name(), report);

            return report;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
