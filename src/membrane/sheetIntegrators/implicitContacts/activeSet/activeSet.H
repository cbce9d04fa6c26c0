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
Class
    Foam::implicitContacts::activeSet

Description
    Contact as constraints in the Newton iteration of the implicit schemes
    (contact activeSet): a node that penetrates the offset surface of a
    tool by more than penetrationTolerance is held on it.  Its normal
    direction is eliminated from the Newton system (the node slides in the
    tangent plane, put back on the offset surface after every Newton
    update, so that it follows the facets and the rounded offset surface
    of their edges); the normal reaction f_n = r.n is the node's residual
    without contact along the normal.  The active set is updated at each
    converged Newton solve: a node the tool pulls (f_n < 0) is released,
    a new penetration held, and the Newton iteration continues with the
    new set (at most maxActiveSetPasses solves, else the step is cut).
    With updateTolerance > 0 the set is also updated once a solve before
    it converges, where |R| first falls below updateTolerance times the
    scheme's force scale: a release front moves on without the last
    Newton iterations of every intermediate set (the update at
    convergence still decides).
    A node is released at most once a step: one that penetrates again
    after its release is held to the end of the step whatever its
    reaction (else a node whose free motion penetrates and whose held
    state pulls flips between the two sets until the step is cut; the
    pull is released at the next step's first update).
    - Coulomb: the regularised friction -mu f_n vt/sqrt(|vt|^2 + eps^2)
      (eps = max(frictionVelocity, frictionSlip/dt), vt relative to the
      tool; a stuck node creeps at most at eps) in the residual
      with f_n of the same evaluation; its tangent: the velocity term
      and the coupling to f_n (rows w n^T K, w = mu vt/sqrt(...));
    - frictionless: mu = 0;
    - perfectStick: a node that touches is held in all directions at its
      point on the tool and moves with it (stuck in the following steps);
    - a node within the offset of two tools facing each other closer than
      twice the offset (squeezed) is held on the mid-plane between them,
      with the friction of the first tool on the magnitude of its normal
      reaction; it is never released while squeezed.
    Nodes within penetrationTolerance plus a thousandth of the largest
    thickness (as in the explicit scheme) of the offset surface are in
    contact (heat, the contact state); the contact work is the trapezoidal rule of
    the reactions on the displacements.

    \verbatim
        contact         activeSet;
        activeSetCoeffs
        {
            penetrationTolerance 1e-6;  // [m]
            frictionVelocity     1e-5;  // [m/s]
            frictionSlip         1e-8;  // [m]
            maxActiveSetPasses   10;
            updateTolerance      0;     // e.g. 1e-4; 0: at convergence
        }
    \endverbatim

SourceFiles
    activeSet.C

\*---------------------------------------------------------------------------*/

#ifndef implicitContacts_activeSet_H
#define implicitContacts_activeSet_H

#include "implicitContact.H"
#include "scalarField.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class toolContact;

namespace implicitContacts
{

/*---------------------------------------------------------------------------*\
                          Class activeSet Declaration
\*---------------------------------------------------------------------------*/

class activeSet
:
    public implicitContact
{
    // Private Data

        //- The coefficients (activeSetCoeffs)
        const dictionary coeffs_;

        //- Penetration of the offset surface beyond which a node is held,
        //  and the distance within which a node is in contact [m]
        const scalar penetrationTolerance_;

        //- Regularisation velocity of the Coulomb friction [m/s]
        const scalar frictionVelocity_;

        //- ... at least frictionSlip per step [m] (a tiny step would
        //  otherwise make the friction's tangent mu f_n/(eps dt) stall
        //  Newton)
        const scalar frictionSlip_;

        //- The regularisation velocity of the step [m/s]
        scalar epsV_;

        //- Number of active-set updates of a step before it is cut
        const label maxPasses_;

        //- The relative residual of the update before convergence (0:
        //  only at convergence)
        const scalar updateTolerance_;


    // State of the step

        //- The sheet (null: no tools, nothing acts)
        const membraneSheet* sheet_;

        //- The tools
        const toolContact* tools_;

        //- The step [s]
        scalar dt_;

        //- The plane-strain direction (zero: none)
        vector ePS_;

        //- The offsets at the start of the step [m]
        scalarField offsets_;

        //- The tool holding each node (-1: free), and the second tool
        //  of a squeezed node (-1: none)
        labelList toolA_;
        labelList toolB_;

        //- The constraint normal of every held node
        vectorField normal_;

        //- A stuck node's position relative to its tool [m]
        vectorField stick_;

        //- The friction force at the last evaluation [N], and its
        //  derivative -dft/d(n.rInt) [-]
        vectorField ft_;
        vectorField wt_;

        //- The contact force (the reaction) of every node at the last
        //  converged solve of the step [N]
        vectorField fc1_;

        //- ... and at the end of the last step (the contact work) [N]
        mutable vectorField fcLast_;

        //- Has the node been released in this step? (not again)
        boolList released_;

        //- Solves of the step with distinct sets (1 + the changes)
        label nPasses_;

        //- Counters of the run: held, released
        label nHeld_;
        label nReleased_;


    // Private Member Functions

        //- The velocity of tool k over the step ending at t1 [m/s]
        vector toolVelocity(const label k, const scalar t1) const;

        //- The friction coefficient of tool k (0: frictionless)
        scalar mu(const label k) const;

        //- Is node i held by a law that sticks?
        bool sticks(const label i) const;


public:

    //- Runtime type information
    TypeName("activeSet");


    // Constructors

        //- Construct from the scheme's coefficients
        explicit activeSet(const dictionary& dict);


    //- Destructor
    virtual ~activeSet() = default;


    // Member Functions

        virtual bool start(const membraneSheet& sheet, const scalar dt);

        virtual const vector& force
        (
            const label i,
            const point& x,
            const vector& v,
            const scalar t1,
            const vector& rInt
        );

        virtual bool tangent
        (
            const label i,
            const point& x,
            const vector& v,
            const scalar t1,
            const scalar dvdx,
            const FixedList<vector, 3>& basis,
            tensor& Kc
        ) const;

        virtual bool reactionCoupling
        (
            const label i,
            vector& n,
            vector& w
        ) const;

        virtual label freeDirections
        (
            const label i,
            const FixedList<vector, 3>& basis,
            const label nPerNode,
            FixedList<vector, 3>& nodeBasis
        ) const;

        virtual void constrainKinematics
        (
            const label i,
            const vector& v0,
            const scalar t1,
            vector& v1,
            vector& a1
        ) const;

        virtual bool project
        (
            pointField& x,
            const scalar t1,
            const bool activate
        );

        virtual scalar updateTolerance() const
        {
            return updateTolerance_;
        }

        virtual label update
        (
            pointField& x,
            const vectorField& rInt,
            const scalar t1
        );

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

} // End namespace implicitContacts
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
