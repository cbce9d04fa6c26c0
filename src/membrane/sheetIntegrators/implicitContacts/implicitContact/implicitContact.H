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

        //- The contact force on node i at x, v at time t1 [N]
        virtual const vector& force
        (
            const label i,
            const point& x,
            const vector& v,
            const scalar t1
        );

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
