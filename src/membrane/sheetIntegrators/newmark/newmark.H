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
    Foam::sheetIntegrators::newmark

Description
    Implicit integration of the membrane sheet (integration implicit):
    Newmark's scheme on the node positions, by default gamma = 0.6, beta =
    (gamma + 1/2)^2/4 (unconditionally stable, damping the highest
    frequencies; gamma = 1/2, beta = 1/4 is the average acceleration,
    without numerical dissipation for a linear system), solved by
    Newton-Raphson:

    \verbatim
        a1 = (x1 - x0 - dt v0)/(beta dt^2) - (1/(2 beta) - 1) a0
        v1 = v0 + dt ((1 - gamma) a0 + gamma a1)
        R(x1) = M (a1 + c v1) + f_int(x1, v1) - f_ext(x1) = 0
        K = (1/(beta dt^2) + c gamma/(beta dt)) M + df/dx|_(v1(x1))
    \endverbatim

    with a0 from the equation of motion at the start of the step (so that
    a restart or a switch of scheme needs no stored acceleration; 0 on the
    nodes on a tool).  The element tangents are central differences of the
    element force (membraneSheet::triangleTangents): they carry the rate
    dependence of the viscous law through v1(x1) and the follower
    pressure.  Clamped and stuck nodes are eliminated (prescribed
    positions), plane strain removes the component along its direction
    (two dofs per node).  Tools (coefficient contact, an implicitContact):
    - kinematic (default): after the converged step as in the explicit
      scheme (projection on the offset surface, the contact law on the
      velocity, stuck nodes prescribed in the next step);
    - penalty (experimental): in the Newton iteration, a normal force
      kappa g on the penetration g of the offset surface, kappa =
      penaltyFactor times the node's diagonal of the tangent, and the
      regularised Coulomb friction mu f_n vt/sqrt(|vt|^2 + eps^2), eps =
      frictionVelocity; its tangent by central differences; a node within
      penetrationTolerance of the offset surface is in contact (heat),
      larger penetrations are logged.  Not for perfectStick.  On the hat
      forming Newton stalls on the faceted tools (see the README);
    - activeSet: constraints in the Newton iteration: a node penetrating
      a tool is held on its offset surface, its normal direction
      eliminated from the system (each node has its own basis of free
      directions), the node projected back after every update; the set
      is updated at every converged solve and solved again while it
      changes (implicitContacts::activeSet).  A node held on a tool lands
      plastically (its normal velocity the tool's); the friction on the
      node's normal reaction is coupled in the tangent (its rows gain
      w n^T K).

    The scheme's own dissipation (membraneSheet::schemeDissipation, the
    column schemeDissipation of membrane.dat): on every step the work of
    the inertia and damping forces, 1/2 m (a0 + a1).(x1 - x0) with the last
    step's a1 as a0, less the change of kinetic energy and the damping loss
    the sheet counts.  Zero (to the Newton tolerance) for average
    acceleration without constraints, positive for gamma > 1/2 and where a
    node lands on a tool plastically (activeSet); not accumulated with the
    kinematic contact's tools (they act after the step).

    Volume control (entry volume of sheetLoads): the pressure p is an
    unknown of the step, with the constraint V(x1) = V(t1), a bordered
    system solved by block elimination with one factorisation of K:

    \verbatim
        [K    -f_p] [dx]     [R        ]     dx = -K^-1 R + dp K^-1 f_p
        [g^T   0  ] [dp] = - [V - V(t1)]     dp from the constraint row
    \endverbatim

    (f_p = df_ext/dp the nodal area vectors, g = dV/dx); the converged
    pressure is set in the loads (their restart state).

    The linear solve is Eigen's (coefficient linearSolver, a sparseSolver):
    direct (the default: SimplicialLDLT when the tangent is symmetric, to
    1e-10 of its norm, SparseLU otherwise, e.g. under a follower pressure),
    LDLT, LU, BiCGSTAB (incomplete-LU preconditioner) or CG (diagonal
    preconditioner).  A backtracking line search halves the Newton step until
    |R| decreases; where it cannot (or the factorisation fails) a diagonal
    shift (regularisation of the tangent only, not of the residual) is raised
    and the iteration repeated.

    The force scale of the convergence test, max(|f_int|, |f_ext|, |M a|),
    is over all nodes, the clamped and stuck ones too (their reactions: a
    sheet loaded by its clamps alone has no force on its free nodes at
    equilibrium).

    The tangent of a serial run is filled in place on a fixed sparsity
    pattern (sheetTangentPattern: the node graph of the elements, the
    dofs' blocks built again when the dof map changes), the same matrix
    as the triplets of a parallel run gathered on the master.

    The step adapts: it grows by growFactor after a step converged in at most
    growIterations iterations, and a step that does not converge in
    maxIterations is cut by cutFactor and retried from the last converged
    state; below minDeltaT the run stops (the solver keeps the last good
    time).  The proposed next step is restart state (restartDeltaT, see
    sheetIntegration).  Every step logs its Newton iterations, residual norms
    and the time of its linear solves.

    tangentReuse > 1 is a modified Newton: the tangent (an assembly of
    central differences, 18 law evaluations per triangle, the cost of an
    iteration with an iterative solve) is kept for up to tangentReuse
    iterations, also across steps, while the step, the dofs and the tools'
    active set are unchanged and each of its corrections lowers |R|
    tenfold; the convergence test is the same.  Penalty contact assembles
    the first tangent of every step (its stiffness).

    Coefficients (sub-dictionary implicitCoeffs, defaults printed):
    \verbatim
        deltaT          1e-3;   // first step [s]
        minDeltaT       1e-8;   // [s]
        maxDeltaT       0.1;    // [s]
        tolerance       1e-8;   // |R| <= tolerance max(|f_int|, |f_ext|, |M a|)
        displacementTolerance 1e-12; // [m] or a Newton correction below it
                                // with |R| <= sqrt(tolerance) max(...)
        maxIterations   15;
        growIterations  4;
        growFactor      1.5;
        cutFactor       0.5;
        gamma           0.6;    // 0.5: average acceleration (no
                                // numerical dissipation)
        beta            0.3025; // (gamma + 1/2)^2/4
        linearSolver    direct; // LDLT | LU | BiCGSTAB | CG
        tangentReuse    1;      // Newton iterations (and steps of the
                                // same dt and dofs) per tangent
        contact         kinematic; // penalty | activeSet
        penaltyFactor   1e3;    // penalty
        penetrationTolerance 1e-5; // [m] penalty
        frictionVelocity 1e-4;  // [m/s] penalty
    \endverbatim

SourceFiles
    newmark.C

\*---------------------------------------------------------------------------*/

#ifndef sheetIntegrators_newmark_H
#define sheetIntegrators_newmark_H

#include "sheetIntegrator.H"
#include "pointField.H"
#include "sparseSolver.H"
#include "implicitContact.H"
#include "sheetTangentPattern.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sheetIntegrators
{

/*---------------------------------------------------------------------------*                           Class newmark Declaration
\*---------------------------------------------------------------------------*/

class newmark
:
    public sheetIntegrator
{
protected:

    // Protected Data

        //- The name of the coefficients' sub-dictionary
        const word coeffsName_;

        //- Inertia and damping (false: quasi-static)
        const bool inertia_;

        //- The coefficients
        const dictionary coeffs_;

        scalar beta_;
        scalar gamma_;
        scalar tolerance_;
        scalar dxTolerance_;
        label maxIterations_;
        label growIterations_;
        scalar growFactor_;
        scalar cutFactor_;
        scalar minDeltaT_;
        scalar maxDeltaT_;

        //- Newton iterations per tangent (1: Newton-Raphson; more: the
        //  modified Newton of tangentReuse)
        label tangentReuse_;

        //- The linear solver of the Newton iterations (entry
        //  linearSolver, a sparseSolver)
        autoPtr<sparseSolver> linearSolver_;

        //- The tools in the step (entry contact, an implicitContact:
        //  kinematic after the step, penalty in the Newton iteration)
        autoPtr<implicitContact> contact_;

        //- The step proposed for the next step [s]
        scalar deltaT_;

        //- Number of steps and Newton iterations (summary)
        label nSteps_;
        label nIterations_;

        //- Number of tangents assembled (summary of tangentReuse)
        label nTangents_;

        //- The last tangent, its dofs, step, largest diagonal and the
        //  iterations it served (tangentReuse > 1)
        sparseSolver::matrix tangent_;
        labelList tangentDofs_;
        scalar tangentDeltaT_;
        scalar tangentDiagMax_;
        label tangentAge_;

        //- The tangent's fixed sparsity pattern, filled in place (serial)
        sheetTangentPattern pattern_;

        //- The acceleration of the last converged step and its time (the
        //  start of the scheme's dissipation of the next step; not
        //  restart state: a restart starts from the equation of motion)
        vectorField aLast_;
        scalar aLastTime_;


    // Protected Member Functions

        //- Construct with the coefficients' name and inertia
        newmark
        (
            const dictionary& dict,
            const word& coeffsName,
            const bool inertia
        );


public:

    //- Runtime type information
    TypeName("implicit");


    // Constructors

        //- Construct from membraneProperties
        explicit newmark(const dictionary& dict);


    //- Destructor
    virtual ~newmark() = default;


    // Member Functions

        //- The adaptive step
        virtual scalar deltaT(const membraneSheet& sheet) const;

        //- One implicit step
        virtual bool advance
        (
            membraneSheet& sheet,
            const scalar t,
            const scalar dt
        );

        //- The step after a failure
        virtual scalar cutDeltaT(const scalar dt);

        //- The entry of the smallest step
        virtual word minDeltaTEntry() const
        {
            return coeffsName_ + "/minDeltaT";
        }

        //- The proposed next step, for the restart state [s]
        virtual scalar restartDeltaT() const
        {
            return deltaT_;
        }

        //- Continue with the step of a restart state (within minDeltaT
        //  and maxDeltaT of this run's coefficients)
        virtual void setRestartDeltaT(const scalar dt);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sheetIntegrators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
