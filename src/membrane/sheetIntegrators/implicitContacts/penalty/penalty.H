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
    Foam::implicitContacts::penalty

Description
    Penalty contact in the Newton iteration of the implicit schemes
    (experimental): a normal force kappa g on the penetration g of the
    offset surface, kappa = penaltyFactor times the node's mean diagonal
    of the first tangent of the step, and the regularised Coulomb
    friction mu f_n vt/sqrt(|vt|^2 + eps^2), eps = frictionVelocity or
    at least penetrationTolerance/dt (so that its kink is no sharper in
    position than the normal penalty: a sharper one stalls Newton at
    small steps); its tangent by central differences.  A node within
    penetrationTolerance of the offset surface is in contact (heat),
    larger penetrations are logged.  Not for perfectStick.  Without tools
    nothing acts.

    \verbatim
        contact         penalty;
        penaltyFactor   1e3;    // [-]
        penetrationTolerance 1e-5; // [m]
        frictionVelocity 1e-4;  // [m/s]
    \endverbatim

SourceFiles
    penalty.C

\*---------------------------------------------------------------------------*/

#ifndef implicitContacts_penalty_H
#define implicitContacts_penalty_H

#include "implicitContact.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class toolContact;

namespace implicitContacts
{

/*---------------------------------------------------------------------------*\
                           Class penalty Declaration
\*---------------------------------------------------------------------------*/

class penalty
:
    public implicitContact
{
    // Private Data

        //- Penalty stiffness over the node's diagonal of the tangent [-]
        const scalar penaltyFactor_;

        //- Penetration reported against this tolerance, and the distance
        //  from the offset surface within which a node is in contact [m]
        const scalar penetrationTolerance_;

        //- Regularisation velocity of the Coulomb friction [m/s]
        const scalar frictionVelocity_;


    // State of the step

        //- The tools (null: no tools, nothing acts)
        const toolContact* tools_;

        //- The step [s]
        scalar dt_;

        //- The friction's regularisation velocity of the step [m/s]
        scalar epsV_;

        //- The offsets at the start of the step [m]
        scalarField offsets_;

        //- The stiffness of every node [N/m] (0: none)
        scalarField kappa_;

        //- The contact force of every node at its last evaluation [N]
        vectorField fc_;


public:

    //- Runtime type information
    TypeName("penalty");


    // Constructors

        //- Construct from the scheme's coefficients
        explicit penalty(const dictionary& dict);


    //- Destructor
    virtual ~penalty() = default;


    // Member Functions

        virtual bool start(const membraneSheet& sheet, const scalar dt);

        virtual void setStiffness
        (
            const labelList& dof0,
            const label nPerNode,
            const scalarField& diag
        );

        virtual bool stiffnessFromTangent() const
        {
            return true;
        }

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
