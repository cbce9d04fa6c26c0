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
    Foam::toolContact

Description
    The contact of the membrane sheet with its rigid tools: the tools
    (entry tools of membraneProperties, one sub-dictionary each, see
    rigidTool), the contact offset (entry contactOffset, see
    contactOffset), the contact state of every node and the work of the
    contact forces.

    After every position update (applyTools) a node that would end the
    step inside a tool is put back on its surface (moved out by the
    offset) and its velocity is corrected by the tool's contact law (see
    contactLaw); its position is then made consistent with the corrected
    velocity, x = x_old + dt v.  A node stuck to a tool (a law that
    sticks) moves with it.  A clamped node does not move with a tool,
    but touches it.

    With an offset, a node within the offset of two tools facing each
    other (opposed normals) whose gap is below twice the offset is placed
    midway between the two surfaces, with the mean normal velocity of the
    tools (no oscillation between them); the number of such squeezed
    nodes is reported in the log when it first rises above zero and at
    every new maximum.

    The restart state (entries nodeTool, stickPosition, nodeContactTime,
    nodeContactNormal, contactWork of <time>/uniform/membraneState) is
    written and read here and mapped onto a refined sheet by the
    sheetState owner "toolContact" (toolContactState.C).

SourceFiles
    toolContact.C
    toolContactState.C

\*---------------------------------------------------------------------------*/

#ifndef toolContact_H
#define toolContact_H

#include "faMesh.H"
#include "rigidTool.H"
#include "contactOffset.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class membraneSheet;

/*---------------------------------------------------------------------------*\
                         Class toolContact Declaration
\*---------------------------------------------------------------------------*/

class toolContact
{
    // Private Data

        //- The finite-area mesh of the mid-surface (the faces of the
        //  nodes)
        const faMesh& aMesh_;

        //- Rigid tools
        PtrList<rigidTool> tools_;

        //- Distance of the mid-surface from the tools
        autoPtr<contactOffset> offset_;

        //- Distance below which a node touches a tool [m]
        scalar contactTolerance_;

        //- Is each node the counted copy (sheetNodes: a node on a
        //  processor boundary counts on one processor only)?
        const boolList& counted_;

        //- Work done on the sheet by the tools' contact [J] (the counted
        //  nodes of this processor; work() sums the processors)
        scalar work_;

        //- Nodes squeezed between two tools in the last step
        label nSqueezed_;

        //- Largest number of squeezed nodes reported so far
        label nSqueezedReported_;


        // Nodes (local points of the faMesh patch)

            //- Tool in contact with each node (-1: none)
            labelList nodeTool_;

            //- Node position relative to its tool while stuck [m]
            vectorField stickPosition_;

            //- Time of first contact of each node (-1: never) [s]
            scalarField nodeContactTime_;

            //- Outward tool normal at the contact point of each node
            vectorField nodeContactNormal_;

            //- Second tool in contact with each node (-1: none), e.g.
            //  a node squeezed between two tools, and its normal
            labelList nodeTool2_;
            vectorField nodeContactNormal2_;

            //- Per tool and node: a lower bound of the node's distance
            //  outside the tool at its last search (-1: search) [m] and
            //  the node's position relative to the tool then, so that
            //  the search is skipped while the node cannot have reached
            //  the tool (the distance is 1-Lipschitz)
            List<scalarField> toolDistance_;
            List<vectorField> toolRelative_;


    // Private Data Types

        //- The sheet's kinematics of a step, as applyTools corrects them
        struct step
        {
            const scalar t;             //!< new time [s]
            const scalar dt;            //!< position step [s]
            const scalar dtn;           //!< velocity step [s]
            const pointField& xOld;     //!< positions at t - dt [m]
            const scalarField& m;       //!< lumped masses [kg]
            pointField& x;              //!< positions at t [m]
            vectorField& v;             //!< half-step velocities [m/s]
            scalar& dissipated;         //!< the sheet's dissipation [J]
        };


    // Private Member Functions

        //- Nearest point xs and normal n of tool k (displaced by dk at
        //  time t) to the node at x (node i); false when not found or,
        //  from the cached distance, certainly farther than o plus the
        //  tolerance tol
        bool nearTool
        (
            const label i,
            const label k,
            const point& x,
            const scalar t,
            const vector& dk,
            const scalar o,
            const scalar tol,
            point& xs,
            vector& n
        );

        //- Node i, at its corrected position, touches tool k (normal n)
        //  with the corrected velocity vNew: the stick position, the
        //  work of the impulse, the impact dissipation (k0 < 0: a node
        //  arriving), the contact state
        void touch
        (
            const label i,
            const label k,
            const vector& n,
            const vector& vNew,
            const label k0,
            const step& s
        );

        //- Contact of node i with tool k (nearest point xs, normal n) at
        //  the offset o [m]: velocity corrected by the contact law, the
        //  position made consistent (x = xOld + dt v) and kept at o
        //  outside the surface; k0 the node's tool before the step
        void contact
        (
            const label i,
            const label k,
            const point& xs,
            const vector& n,
            const scalar o,
            const label k0,
            const step& s
        );

        //- Node i squeezed between tools kA and kB (nearest points xsA,
        //  xsB, normals nA, nB, facing each other): placed midway, with
        //  the tools' mean normal velocity and the tangential velocity of
        //  tool kA's contact law
        void squeeze
        (
            const label i,
            const label kA,
            const label kB,
            const point& xsA,
            const point& xsB,
            const vector& nA,
            const vector& nB,
            const label k0,
            const step& s
        );

        //- Velocity of tool k over the step dt ending at t [m/s]
        vector toolVelocity
        (
            const label k,
            const scalar t,
            const scalar dt
        ) const;


public:

    // Constructors

        //- Construct from the faMesh, membraneProperties, the time, the
        //  initial node positions x [m], the reference areas of the
        //  sheet's triangles A0 [m^2] (the contact tolerance) and the
        //  restart flag (a restarted sheet is not checked against the
        //  tools: it may be in contact); counted: the nodes whose work,
        //  dissipation and squeezes this processor counts (sheetNodes)
        toolContact
        (
            const faMesh& aMesh,
            const dictionary& dict,
            const Time& runTime,
            const pointField& x,
            const scalarField& A0,
            const bool restart,
            const boolList& counted
        );

        //- No copy construct
        toolContact(const toolContact&) = delete;

        //- No copy assignment
        void operator=(const toolContact&) = delete;


    //- Destructor
    ~toolContact() = default;


    // Member Functions

        // Access

            //- The tools
            const PtrList<rigidTool>& tools() const
            {
                return tools_;
            }

            //- The contact offset
            const contactOffset& offset() const
            {
                return *offset_;
            }

            //- Tool in contact with each node (-1: none)
            const labelList& nodeTool() const
            {
                return nodeTool_;
            }

            //- Time of first contact of each node (-1: never) [s]
            const scalarField& nodeContactTime() const
            {
                return nodeContactTime_;
            }

            //- Is node i stuck to a tool (a law that sticks)?
            bool stuck(const label i) const
            {
                return
                    nodeTool_[i] >= 0
                 && tools_[nodeTool_[i]].law().stick();
            }

            //- The position at time t of node i stuck to its tool [m]
            point stuckPosition(const label i, const scalar t) const
            {
                return
                    stickPosition_[i] + tools_[nodeTool_[i]].displacement(t);
            }

            //- Work of the contact forces [J] (all processors)
            scalar work() const
            {
                return returnReduce(work_, sumOp<scalar>());
            }

            //- Number of nodes squeezed between two tools in the last
            //  step
            label nSqueezed() const
            {
                return nSqueezed_;
            }


        // Evolution

            //- Apply the tools to the new positions x and half-step
            //  velocities v of the sheet (t the new time, dt the position
            //  step, dtn the velocity step, xOld the old positions, o the
            //  offset of every node, m the masses, clamped the clamped
            //  nodes; the impact dissipation is added to dissipated)
            void applyTools
            (
                const scalar t,
                const scalar dt,
                const scalar dtn,
                const pointField& xOld,
                const scalarField& o,
                const scalarField& m,
                const boolList& clamped,
                pointField& x,
                vectorField& v,
                scalar& dissipated
            );

            //- Penalty contact (implicit integration): the force of the
            //  tools on a node at x with velocity v at time t (step dt)
            //  and offset o [N]: kappa times the penetration of the offset
            //  surface along the tool's normal, and the regularised
            //  Coulomb friction -mu f_n vt/sqrt(|vt|^2 + eps^2) of the
            //  tool's law (vt relative to the tool)
            vector penaltyForce
            (
                const point& x,
                const vector& v,
                const scalar t,
                const scalar dt,
                const scalar o,
                const scalar kappa,
                const scalar eps
            ) const;

            //- Penalty contact: the contact state (tool, normal, time of
            //  first contact) of the nodes within tol of the offset
            //  surface of a tool (two tools: squeezed) at time t; returns
            //  the largest penetration of the offset surface [m]
            scalar setPenaltyContact
            (
                const scalar t,
                const pointField& x,
                const scalarField& o,
                const boolList& clamped,
                const scalar tol
            );

            //- Add the work of a tool's reaction on a stuck node [J] (of
            //  the counted nodes of this processor)
            void addWork(const scalar w)
            {
                work_ += w;
            }


        // Output

            //- Contact fraction of every face (nodes in contact/nodes)
            tmp<scalarField> faceContact() const;

            //- Fraction of the area in contact with a tool [-], A the
            //  current area of every face
            scalar contactFraction(const scalarField& A) const;

            //- Contact heat transfer of every face on its two sides, +n
            //  (the normal of the face at the node positions x) and -n:
            //  the fraction of the face's nodes touching a tool on that
            //  side [-], the heat-transfer coefficient times that
            //  fraction [W/(m^2 K)] and the (coefficient weighted) tool
            //  temperature [K]
            void faceContactHeat
            (
                const pointField& x,
                scalarField& fPlus,
                scalarField& hPlus,
                scalarField& TPlus,
                scalarField& fMinus,
                scalarField& hMinus,
                scalarField& TMinus
            ) const;


        // Restart

            //- Write the contact state as entries of the sheet state
            void writeState(Ostream& os) const;

            //- Continue from a state written by writeState
            void readState(const dictionary& state);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
