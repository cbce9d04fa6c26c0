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
    Foam::implicitContact

Description
    The tools in the implicit membrane schemes (entry contact of
    implicitCoeffs or quasiStaticCoeffs, see sheetIntegrators::newmark):
    run-time selectable.

    \verbatim
        contact     kinematic;  // default: after the converged step, as
                                // in the explicit scheme
                                // | penalty: in the Newton iteration
                                // | activeSet: constraints in the
                                // Newton iteration
    \endverbatim

    The scheme calls, in every step: start (true: the model acts in the
    Newton iteration), then in the iteration setStiffness (once, from the
    diagonal of the first tangent), force (the residual) and tangent (the
    node's block), and finish on the converged positions (the tools, the
    sheet's energies and counters, membraneSheet::finishImplicitStep).

SourceFiles
    implicitContact.C
    implicitContactNew.C

\*---------------------------------------------------------------------------*/

#ifndef implicitContact_H
#define implicitContact_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "pointField.H"
#include "tensor.H"
#include "FixedList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class membraneSheet;

/*---------------------------------------------------------------------------*\
                       Class implicitContact Declaration
\*---------------------------------------------------------------------------*/

class implicitContact
{
public:

    //- Runtime type information
    TypeName("implicitContact");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            implicitContact,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the scheme's coefficients
        explicit implicitContact(const dictionary& dict);

        //- No copy construct
        implicitContact(const implicitContact&) = delete;

        //- No copy assignment
        void operator=(const implicitContact&) = delete;


    // Selectors

        //- The model of entry contact of dict (default kinematic)
        static autoPtr<implicitContact> New(const dictionary& dict);


    //- Destructor
    virtual ~implicitContact() = default;


    // Member Functions

        //- Start a step of dt: true if the model acts in the Newton
        //  iteration (then the calls below)
        virtual bool start(const membraneSheet& sheet, const scalar dt)
        {
            return false;
        }

        //- The contact stiffness from the diagonal of the first tangent
        //  on the dofs (dof0: the first dof of every node, -1: fixed)
        virtual void setStiffness
        (
            const labelList& dof0,
            const label nPerNode,
            const scalarField& diag
        )
        {}

        //- True if setStiffness needs the first tangent of every step
        //  (then no tangent of an earlier step is reused)
        virtual bool stiffnessFromTangent() const
        {
            return false;
        }

        //- The contact force on node i at x, v at time t1 [N]; rInt:
        //  the node's residual without contact (the force the tools
        //  must balance)
        virtual const vector& force
        (
            const label i,
            const point& x,
            const vector& v,
            const scalar t1,
            const vector& rInt
        );

        //- The contact force of node i (at its last force evaluation)
        //  depends on the node's reaction n.rInt (friction): w =
        //  -dfc/d(n.rInt); false: it does not
        virtual bool reactionCoupling
        (
            const label i,
            vector& n,
            vector& w
        ) const
        {
            return false;
        }

        //- The free directions of node i (not clamped or stuck): the
        //  scheme's nPerNode directions basis, or fewer (a node held on a
        //  tool: its tangent plane); returns their number, nodeBasis
        virtual label freeDirections
        (
            const label i,
            const FixedList<vector, 3>& basis,
            const label nPerNode,
            FixedList<vector, 3>& nodeBasis
        ) const
        {
            nodeBasis = basis;
            return nPerNode;
        }

        //- The scheme's velocity v1 and acceleration a1 at the end of
        //  the step dt of node i (start velocity v0) made consistent with
        //  its constraint: a node held on a tool moves normally with it
        //  (a perfectly plastic landing, no rebound)
        virtual void constrainKinematics
        (
            const label i,
            const vector& v0,
            const scalar t1,
            vector& v1,
            vector& a1
        ) const
        {}

        //- Put the nodes held on the tools back on their constraint after
        //  a Newton update of x (time t1); activate: also hold the nodes
        //  that penetrate a tool.  True if the held set changed
        virtual bool project(pointField& x, const scalar t1, const bool activate)
        {
            return false;
        }

        //- The relative residual (of the scheme's force scale) below
        //  which the Newton iteration updates the set once before it
        //  converges (0: only at convergence)
        virtual scalar updateTolerance() const
        {
            return 0;
        }

        //- At the converged positions x of the step (or at
        //  updateTolerance; rInt: the residual without contact of every
        //  node): release the nodes the tools
        //  pull and hold the new penetrations.  1: the held set changed
        //  (the scheme solves again), 0: it did not, -1: it still
        //  changes after the model's number of solves (cut the step)
        virtual label update
        (
            pointField& x,
            const vectorField& rInt,
            const scalar t1
        )
        {
            return 0;
        }

        //- The tangent block -df/dx of node i (dv/dx = dvdx); false
        //  where no tool acts on the node within the step
        virtual bool tangent
        (
            const label i,
            const point& x,
            const vector& v,
            const scalar t1,
            const scalar dvdx,
            const FixedList<vector, 3>& basis,
            tensor& Kc
        ) const
        {
            return false;
        }

        //- End the step on the converged sheet (its state at t1 = t + dt
        //  set); scheme: the name in the log
        virtual void finish
        (
            membraneSheet& sheet,
            const word& scheme,
            const scalar t,
            const scalar dt,
            const pointField& x0,
            const vectorField& v0,
            const vectorField& fInt0,
            const vectorField& fExt0,
            const pointField& x
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
