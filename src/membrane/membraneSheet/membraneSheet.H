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
    Foam::membraneSheet

Description
    Large-deformation hyperelastic membrane on the points of a finite-area
    mesh, integrated in time with the explicit central-difference scheme
    and a lumped (diagonal) mass.

    Nodes are the points of the faMesh patch (the mid-surface of the
    sheet); every face is cut into constant-strain triangles: a triangle is
    itself, a quad is cut along both diagonals (four triangles, weight 1/2
    each, so that the element has no preferred diagonal), a polygon is fanned
    from its first point.  Per triangle, with F the 3x2 deformation gradient
    of the mid-surface in an orthonormal basis of the reference triangle,

    \verbatim
        C   = F^T F                   in-plane right Cauchy-Green tensor
        S   = law.secondPK(C)         second Piola-Kirchhoff stress [Pa]
        f_a = h0 A0 F S grad N_a      internal nodal forces [N]
        h   = J h0/sqrt(det C)        thickness [m]
    \endverbatim

    with J = 1 (thickness incompressible, the default of the hyperelastic
    sheet) or J = rho0/rho(pRef, T) (thickness equationOfState, the
    default of the molten sheets viscous and blend: the card's equation
    of state at the face temperature, rho0 the density at the entry T).
    The mass per reference area rho0 h0 is constant.  The viscous (melt)
    stress acts on the current volume J h0 A0: its nodal forces carry
    the factor J; the hyperelastic stress is per reference volume, so
    that the printed Cauchy stresses are the eigenvalues of S C over J.

    The pressure p(t) acts on the deformed triangles along the faMesh face
    normal, f_a = p A_vec/3 (p > 0 pushes the sheet along the normal);
    gravity adds m_a g.  With wrinkling (default) the membrane carries no
    compression (tension-field theory): where the smaller principal
    stress would be negative, the stress is the uniaxial tension at the
    natural width l2* (sigma2(l1, l2*) = 0, by bisection), and zero when
    l1 <= 1 (slack); the relaxed energy W(l1, l2*) keeps the energy
    balance.  A fraction wrinklingResidual (default 0.05) of the full
    compressive state is kept, W = (1 - b) W_relaxed + b W, so that a
    wrinkled triangle (no bending stiffness) cannot collapse in its plane.
    Under volume control (entry volume instead of
    pressure) the pressure of each step is the one that brings the
    enclosed volume to its target V(t) at the end of the step, to first
    order in the step (dV = sum_a A_a . dx_a), so that an inflation can be
    followed past the pressure maximum.  Mass-proportional damping c [1/s]
    adds -c m v.  The central-difference update (half-step velocities) is

    \verbatim
        v^(n+1/2) = [(1 - c dt_n/2) v^(n-1/2) + dt_n f^n/m]/(1 + c dt_n/2)
        x^(n+1)   = x^n + dt^(n+1/2) v^(n+1/2)
        dt        = alpha min_e (L_e/c_e)
    \endverbatim

    with dt_n = (dt^(n-1/2) + dt^(n+1/2))/2, L_e = 2 A_e/(longest edge) the
    smallest height of the deformed triangle and c_e = sqrt(M_e/rho_e) the
    in-plane wave speed (M_e see hyperelasticLaw).  Optional mass scaling
    raises the density of the triangles whose initial stable step is below
    a target step, and reports the added mass: by (target/dt_e)^2 for the
    hyperelastic sheet (dt_e ~ sqrt(rho)); for the viscous and blend
    sheets the density that gives the target step with the melt's
    zero-shear viscosity at the initial temperature (the viscous limit
    dt_e ~ rho), by bisection.  The added mass is inertia only: gravity
    acts on the physical mass.

    Energies: internal U = sum h0 A0 W(l1, l2) (exact for the hyperelastic
    law), kinetic K, external work by the trapezoidal rule on the node
    displacements, damping dissipation, and the contact work of the tools
    (see rigidTool), so that W_ext = U + K + D + W_contact.

    The enclosed volume is the volume swept by the sheet from its
    reference position (exact for a sheet whose edge is clamped), positive
    along the face normal.

    Sheet models (entry sheetModel): hyperelastic (default), viscous (the
    card's generalised Newtonian melt: plane-stress incompressible
    sigma = 2 eta (d + tr(d) I), eta = eta(T, sqrt(2 D:D), pRef), S pulled
    back with C) and blend (S = X S_hyperelastic + (1 - X) S_viscous with
    the face's relative crystallinity X, the GMT form of Doerr et al.).  With
    solidLaw solidState the solid part of the blend is the card's
    solidState family instead (Doerr et al. eq. 9): E_solid = (C3 - Cm)/2
    with Cm = Fm^T Fm of the face at the onset of crystallisation (X above
    solidOnsetX; E_solid = 0 before), S = S(E_solid) under plane stress
    (E33 solved from S33 = 0; exact for the linear St. Venant-Kirchhoff
    law, one Newton step otherwise; E13 = E23 = 0), per reference volume;
    its energy S:E/2.  The
    viscous stress power is added to the dissipation; the stable step of a
    triangle includes the viscous and mass damping,
    dt = 2/(sqrt(omega^2 + (c_d/2)^2) + c_d/2), omega = 2 c/L,
    c_d = 16 eta/(rho L^2) + c.

    Rigid tools (entry tools, the contact offset contactOffset; see
    toolContact, which owns them and the contact state) are applied after
    every position update: a node that would end the step inside a tool
    is put back on its surface and its velocity is corrected by the
    tool's contact law.

    Plane strain (entry planeStrainDirection, a vector, default none):
    the component along that (unit) direction is removed from the
    velocity and the displacement of every node after every update, so
    that a strip one face wide along it is a plane-strain cross-section
    (lambda2 = 1 along it).

    Unclamped sheets: without a clamped node (clampedPatches and
    clampedPointZones empty or absent) the sheet may rest on or hang from
    its tools; without tools it is free (a warning).  The enclosed volume
    (defined by the clamped edge) is then undefined: volume control
    (entry volume) and clampedStretch stop with an error, the monitor
    writes 0 in the enclosedVolume column and enclosedVolume() stops.

SourceFiles
    membraneSheet.C
    membraneSheetImplicit.C
    membraneSheetTemplates.C
    membraneSheetIO.C
    membraneSheetCheck.C

\*---------------------------------------------------------------------------*/

#ifndef membraneSheet_H
#define membraneSheet_H

#include "fvMesh.H"
#include "faMesh.H"
#include "areaFields.H"
#include "Function1.H"
#include "FixedList.H"
#include "vector2D.H"
#include "symmTensor2D.H"
#include "membraneLaw.H"
#include "membraneElement.H"
#include "thicknessModel.H"
#include "sheetLoads.H"
#include "toolContact.H"
#include "scalarMatrices.H"
#include "sheetNodes.H"
#include <functional>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class polymerMaterial;
class sheetBending;

/*---------------------------------------------------------------------------*\
                        Class membraneSheet Declaration
\*---------------------------------------------------------------------------*/

class membraneSheet
:
    public regIOobject
{
    // Private Data

        //- The volume mesh of the sheet (one cell thick)
        fvMesh& mesh_;

        //- The finite-area mesh of the mid-surface
        const faMesh& aMesh_;

        //- The nodes across the processors (shared copies, counting)
        sheetNodes nodes_;

        //- The membraneProperties dictionary
        const dictionary& dict_;

        //- Constitutive law (entry sheetModel)
        autoPtr<membraneLaw> law_;

        //- Thickness model (entry thickness)
        autoPtr<thicknessModel> thickness_;

        //- Density of the sheet [kg/m^3]
        const scalar rho_;

        //- Time-step factor alpha [-]
        scalar alpha_;

        //- Largest time step [s]
        scalar maxDeltaT_;

        //- Mass-proportional damping coefficient c [1/s]
        scalar damping_;

        //- Pressure or volume control, gravity, clamped stretch
        sheetLoads loads_;

        //- The tools and the contact state of the nodes
        autoPtr<toolContact> contact_;

        //- Bending stiffness (entry bending, default none)
        autoPtr<sheetBending> bending_;

        //- Plane strain: remove the motion along planeStrainDir_
        bool planeStrain_;

        //- Unit direction of no motion (planeStrain_)
        vector planeStrainDir_;

        //- Is any node clamped?
        bool hasClamp_;


        // Nodes (local points of the faMesh patch)

            //- The mesh point across the sheet of each node
            labelList oppositePoint_;

            //- Reference positions [m]
            pointField X0_;

            //- Current positions [m]
            pointField x_;

            //- Half-step velocities [m/s]
            vectorField v_;

            //- Internal and external forces [N]
            vectorField fInt_;
            vectorField fExt_;

            //- Nodal area vectors (a third of the adjacent triangles'
            //  area vectors) [m^2]: the pressure load per unit pressure
            //  and the gradient of the enclosed volume
            vectorField nodeArea_;

            //- Lumped masses [kg] (with mass scaling: the scaled ones,
            //  the inertia)
            scalarField m_;

            //- Lumped physical masses [kg] (the weight)
            scalarField mPhys_;

            //- Clamped nodes
            boolList clamped_;


        // Triangles

            //- Local point labels of each triangle
            List<FixedList<label, 3>> triPoints_;

            //- Face of each triangle
            labelList triFace_;

            //- Weight of each triangle in its face
            scalarField triWeight_;

            //- Reference area [m^2] (unweighted)
            scalarField triA0_;

            //- Reference thickness [m]
            scalarField triH0_;

            //- Density after mass scaling [kg/m^3]
            scalarField triRho_;

            //- Shape-function gradients in the reference basis [1/m]
            List<FixedList<vector2D, 3>> triGrad_;

            //- Current right Cauchy-Green tensor
            List<symmTensor2D> triC_;

            //- Current second Piola-Kirchhoff stress [Pa]
            List<symmTensor2D> triS_;

            //- Current (weighted) melt viscosity [Pa s]
            scalarField triEta_;


        // Faces

            //- Temperature of every face [K] (viscosity)
            scalarField faceT_;

            //- Relative crystallinity of every face [-] (blend)
            scalarField faceX_;

            //- Reference in-plane basis and normal of every face
            vectorField faceE1_;
            vectorField faceE2_;
            vectorField faceN_;


        // Integrals

            // The accumulated energies (external work, kinetic energy,
            // dissipation) are this processor's part (its elements and
            // counted nodes): the access functions sum the processors

            //- External work [J]
            scalar externalWork_;

            //- Internal (strain) energy [J]
            scalar internalEnergy_;

            //- Kinetic energy [J]
            scalar kineticEnergy_;

            //- Damping dissipation up to the last half step [J]
            scalar dissipatedEnergy_;

            //- Damping dissipation of the last half of the step [J]
            scalar dissipationPending_;

            //- Dissipation of the implicit scheme itself [J]: the work of
            //  the inertia forces less the change of the kinetic energy
            //  (sheetIntegrators::newmark; nonzero where the scheme's
            //  kinematics are not Newmark's, e.g. a plastic landing on a
            //  tool); 0 under the explicit scheme
            scalar schemeDissipation_;

            //- Viscous stress power [W]
            scalar viscousPower_;

            //- Enclosed volume [m^3]
            scalar enclosedVolume_;

            //- Volume term of the reference position [m^3]
            scalar referenceVolume_;

            //- Last half step [s]
            scalar dtOld_;

            //- Number of steps taken
            label nSteps_;

            //- Largest penetration of the last implicit step [m]
            scalar maxPenetration_;


    // Private Member Functions

        //- Mark the clamped nodes (patches and point zones)
        void findClamped();

        //- Cut the faces into triangles, set the reference geometry
        void makeTriangles(const scalarField& h0);

        //- Lumped masses, with optional mass scaling
        void makeMasses();

        //- Continue from a state written by writeState
        void readState(const dictionary& state);

        //- What the law reads of face facei
        membraneLaw::facePoint lawPoint(const label facei) const;

        //- Internal and external forces, internal energy and enclosed
        //  volume at the current positions and time t
        void calcForces(const scalar t);

        //- The base vectors g1, g2, the metric C and the rate Edot
        //  (= dC/dt/2) of triangle ti at node positions x1..x3 and
        //  velocities v1..v3 (calcForces and triangleForce)
        void triangleStrain
        (
            const label ti,
            const point& x1,
            const point& x2,
            const point& x3,
            const vector& v1,
            const vector& v2,
            const vector& v3,
            vector& g1,
            vector& g2,
            symmTensor2D& C,
            symmTensor2D& Edot
        ) const;

        //- Add the external work of a step from xOld to the current
        //  positions, trapezoidal rule on the forces at both ends (evolve
        //  and finishImplicitStep)
        void addExternalWork
        (
            const pointField& xOld,
            const vectorField& fIntOld,
            const vectorField& fExtOld
        );

        //- Internal minus pressure force [N] of triangle ti at the node
        //  positions x and velocities v of its three nodes
        void triangleForce
        (
            const label ti,
            const FixedList<vector, 3>& x,
            const FixedList<vector, 3>& v,
            FixedList<vector, 3>& f
        ) const;

        //- Is node i stuck to a tool?
        bool stuck(const label i) const
        {
            return contact_->stuck(i);
        }

        //- Apply the tools to the new positions (t the new time, dt the
        //  position step, dtn the velocity step, xOld the old positions)
        void applyTools
        (
            const scalar t,
            const scalar dt,
            const scalar dtn,
            const pointField& xOld
        );

        //- Current unit normal of every node (area weighted)
        tmp<vectorField> nodeNormals() const;

        //- Remove the motion along the plane-strain direction
        void applyPlaneStrain();

    //- The bending model reads the triangles
    friend class sheetBending;

public:

    //- Runtime type information
    //- Registered under this name in the fvMesh, for the membrane
    //  monitor (functionObject membraneMonitor) to find
    TypeName("membraneSheet");


    // Constructors

        //- Construct from the meshes, the membraneProperties dictionary,
        //  the material card (the law and the thickness model take the
        //  families they need), the density [kg/m^3], the initial
        //  temperature [K] and the pressure of the viscosity and the
        //  equation of state [Pa], and the initial thickness [m].  With a
        //  state (restart, written by writeState) the mesh must be in the
        //  reference configuration and h0 the reference thickness; the
        //  sheet then continues from the stored state
        membraneSheet
        (
            fvMesh& mesh,
            const faMesh& aMesh,
            const dictionary& dict,
            const polymerMaterial& material,
            const scalar rho,
            const scalar T,
            const scalar pRef,
            const areaScalarField& h0,
            const dictionary* state = nullptr
        );

        //- No copy construct
        membraneSheet(const membraneSheet&) = delete;

        //- No copy assignment
        void operator=(const membraneSheet&) = delete;


    //- Destructor
    ~membraneSheet();


    // Member Functions

        //- The mesh point across the sheet of every node (the mesh points
        //  meshPoints of the faMesh patch) of a one-cell-thick volume mesh
        static labelList oppositePoints
        (
            const polyMesh& mesh,
            const labelList& meshPoints
        );


        // Access

            //- The nodes across the processors
            const sheetNodes& nodes() const
            {
                return nodes_;
            }

            //- Current node positions [m]
            const pointField& points() const
            {
                return x_;
            }

            //- Reference node positions [m]
            const pointField& referencePoints() const
            {
                return X0_;
            }

            //- The tools and the contact state
            const toolContact& contact() const
            {
                return *contact_;
            }

            //- Tool in contact with each node (-1: none)
            const labelList& nodeTool() const
            {
                return contact_->nodeTool();
            }

            //- The tools
            const PtrList<rigidTool>& tools() const
            {
                return contact_->tools();
            }

            //- Number of faces (membrane elements)
            label nElements() const
            {
                return aMesh_.nFaces();
            }

            //- Current pressure [Pa]
            scalar pressure() const
            {
                return loads_.pressure();
            }

            //- External work [J]
            scalar externalWork() const
            {
                return returnReduce(externalWork_, sumOp<scalar>());
            }

            //- Internal energy [J]
            scalar internalEnergy() const
            {
                return internalEnergy_;
            }

            //- Kinetic energy [J]
            scalar kineticEnergy() const
            {
                return returnReduce(kineticEnergy_, sumOp<scalar>());
            }

            //- Damping dissipation [J]
            scalar dissipatedEnergy() const
            {
                return returnReduce
                (
                    dissipatedEnergy_ + dissipationPending_, sumOp<scalar>()
                );
            }

            //- Dissipation of the implicit scheme [J]
            scalar schemeDissipation() const
            {
                return returnReduce(schemeDissipation_, sumOp<scalar>());
            }

            //- Add this processor's part (its counted nodes) to the
            //  dissipation of the implicit scheme [J]
            void addSchemeDissipation(const scalar D)
            {
                schemeDissipation_ += D;
            }

            //- Work of the contact forces [J]
            scalar contactWork() const
            {
                return contact_->work();
            }

            //- Enclosed volume [m^3] (the sheet must be clamped)
            scalar enclosedVolume() const;

            //- Is any node clamped?  (else: resting on or hanging from
            //  the tools; no enclosed volume)
            bool hasClamp() const
            {
                return hasClamp_;
            }

            //- Number of nodes squeezed between two tools in the last
            //  step (contactOffset halfThickness)
            label nSqueezed() const
            {
                return contact_->nSqueezed();
            }

            //- Largest displacement of a node [m]
            scalar maxDisplacement() const;

            //- Fraction of the sheet area in contact with a tool [-]
            scalar contactFraction() const;

            //- Contact fraction of every face (nodes in contact/nodes)
            tmp<scalarField> faceContact() const
            {
                return contact_->faceContact();
            }

            //- Current thickness of every face [m]
            tmp<scalarField> faceThickness() const;

            //- Current thickness of every node [m]: the average of the
            //  adjacent faces, weighted by their deformed area
            tmp<scalarField> nodeThickness() const;

            //- Check the state against the bounds of a time to keep
            //  (issue 17): finite positions and velocities, a positive
            //  finite thickness, finite energies, and the kinetic energy
            //  of the half-step velocities at most kineticBound times
            //  the work done on the sheet (|W_ext| + |W_contact|; a
            //  sound explicit step cannot make more) plus 1e-6 M
            //  A_min/dt^2 (round-off; A_min the smallest reference
            //  triangle).  Returns the first violation, empty when sound
            string checkState(const scalar kineticBound = 10) const;

            //- Constitutive law
            const membraneLaw& law() const
            {
                return law_();
            }

            //- Volume ratio J = rho0/rho(pRef, T) of every face [-]: the
            //  current over the reference volume of the material (1 for
            //  the incompressible thickness)
            const scalarField& faceVolumeRatio() const
            {
                return thickness_->J();
            }

            //- Has the molten-state deformation of each face been frozen
            //  (crystallinity above solidOnsetX)?
            const boolList& faceFrozen() const
            {
                return law_->faceFrozen();
            }

            //- Deformation gradient of every face at the onset of
            //  crystallisation [-] (global axes; the current one while
            //  the face is molten)
            tmp<tensorField> faceMoltenDeformationGradients() const;

            //- Molten-state Green-Lagrange strain of every face [-],
            //  E = (Fm^T Fm - I)/2 with Fm the 3D deformation gradient
            //  (thickness stretch included) at the onset of
            //  crystallisation, the current one while molten; in the
            //  global axes of the reference configuration
            tmp<symmTensorField> faceMoltenStrain() const;

            //- 3D deformation gradient of every face [-], reference to
            //  current, global axes: F = g1 E1 + g2 E2 + l3 n N, with
            //  g1, g2 the face averages of the deformed tangents, E1, E2,
            //  N the reference basis, n the current normal and
            //  l3 = J/|g1 x g2| (det F = J, the face's volume ratio; 1
            //  for the incompressible thickness)
            tmp<tensorField> faceDeformationGradients() const;

            //- Contact heat transfer of every face on its two sides, +n
            //  (the faMesh normal side) and -n: the fraction of the
            //  face's nodes touching a tool on that side [-], the
            //  heat-transfer coefficient times that fraction
            //  [W/(m^2 K)] and the (coefficient weighted) tool
            //  temperature [K]
            void faceContactHeat
            (
                scalarField& fPlus,
                scalarField& hPlus,
                scalarField& TPlus,
                scalarField& fMinus,
                scalarField& hMinus,
                scalarField& TMinus
            ) const;


        // Evolution

            //- Set the temperature of every face [K] (melt viscosity,
            //  volume ratio J)
            void setFaceTemperature(const scalarField& T);

            //- Set the relative crystallinity of every face [-] (blend);
            //  freezes the molten-state deformation of the faces whose
            //  crystallinity exceeds solidOnsetX for the first time
            void setFaceCrystallinity(const scalarField& X);

            //- Is a bending model on (entry bending not none)?
            bool bendingActive() const;

            //- The bending model (entry bending)
            const sheetBending& bending() const;

            //- The temperature [K] and crystallinity [-] of the layers
            //  through the thickness (face-major, nLayers a face; sheetHeat)
            //  for the bending stiffness
            void setLayerState
            (
                const scalarField& T,
                const scalarField& X,
                const label nLayers
            );

            //- Stable time step alpha min(L_e/c_e) [s]
            scalar stableDeltaT() const;

            //- Advance the sheet from t to t + dt (explicit central
            //  difference)
            void evolve(const scalar t, const scalar dt);


        // Implicit integration (the sheetIntegrator family): the sheet as
        // a nonlinear system in its node positions

            //- Lumped masses [kg] (the inertia, mass scaled)
            const scalarField& masses() const
            {
                return m_;
            }

            //- Mass-proportional damping c [1/s]
            scalar damping() const
            {
                return damping_;
            }

            //- Clamped nodes
            const boolList& clamped() const
            {
                return clamped_;
            }

            //- The loads
            const sheetLoads& loads() const
            {
                return loads_;
            }

            //- Plane strain and its unit direction
            bool planeStrain() const
            {
                return planeStrain_;
            }
            const vector& planeStrainDirection() const
            {
                return planeStrainDir_;
            }

            //- Is node i stuck to a tool?
            bool nodeStuck(const label i) const
            {
                return stuck(i);
            }

            //- Current velocities [m/s] (explicit: the half-step ones)
            const vectorField& velocities() const
            {
                return v_;
            }

            //- Internal and external forces at the current state [N]
            const vectorField& internalForces() const
            {
                return fInt_;
            }
            const vectorField& externalForces() const
            {
                return fExt_;
            }

            //- Position at time t of a node whose motion is prescribed
            //  in an implicit step (clamped: fixed or the clamped
            //  stretch; stuck: where it is, its tool moves it after the
            //  step)
            point prescribedPosition(const label i, const scalar t) const;

            //- Set trial positions and velocities and compute the forces,
            //  stresses and energy at them and at time t
            void setTrialState
            (
                const pointField& x,
                const vectorField& v,
                const scalar t
            );

            //- Volume control: set the trial pressure [Pa] of an implicit
            //  step (the loads own it), before setTrialState
            void setTrialPressure(const scalar p);

            //- The pressure load per unit pressure at the current state:
            //  the nodal area vectors [m^2], d f_ext/dp
            const vectorField& nodeAreas() const
            {
                return nodeArea_;
            }

            //- The gradient of the enclosed volume with respect to the
            //  node positions at the current state [m^2]: for each
            //  triangle of V = sum w x1.(x2 ^ x3)/6, dV/dx1 = w x2 ^ x3/6
            //  and cyclic
            tmp<vectorField> volumeGradient() const;

            //- The tangent of every triangle at the current trial state:
            //  d(f_int - f_pressure)/dx of its 9 nodal coordinates with
            //  the velocities v(x) of the scheme, dv/dx = dvdx [1/s].
            //  The analytic tangent of membraneElement (the law's dS/dC
            //  and dS/dEdot, the geometric term and the follower
            //  pressure) where the law's analyticTangents(), else the
            //  element's central difference.  Kt(nodes, Ke) is called with the element's
            //  point labels and its 3N x 3N block (rows and columns
            //  node-major, x y z): the 9x9 of every triangle, then the
            //  bending elements' (sheetBending::tangents)
            template<class BlockFunction>
            void triangleTangents(const scalar dvdx, BlockFunction Kt) const;

            //- The bending part of triangleTangents (none without
            //  bending)
            void bendingTangents
            (
                const scalar dvdx,
                const std::function
                <
                    void(const labelUList&, const scalarSquareMatrix&)
                >& Kt
            ) const;

            //- Local point labels of the triangles
            const List<FixedList<label, 3>>& triangles() const
            {
                return triPoints_;
            }

            //- The contact offset of every node [m] (contactOffset)
            tmp<scalarField> contactOffsets() const
            {
                return contact_->offset().offset(*this);
            }

            //- End an implicit step from t to t + dt: the tools and the
            //  plane strain on the converged positions, the forces there,
            //  the energies (external work, damping and viscous
            //  dissipation, kinetic energy of v) and the counters.  With
            //  penalty contact (penaltyTol >= 0) the tools are in the
            //  converged state already: only the contact state of the
            //  nodes within penaltyTol of a tool is set and the contact
            //  work added; else the tools act kinematically (applyTools)
            void finishImplicitStep
            (
                const scalar t,
                const scalar dt,
                const pointField& xOld,
                const vectorField& vOld,
                const vectorField& fIntOld,
                const vectorField& fExtOld,
                const scalar penaltyTol = -1,
                const scalar contactWork = 0
            );

            //- Penalty contact: the largest penetration of the last
            //  implicit step [m]
            scalar maxPenetration() const
            {
                return maxPenetration_;
            }


        // Output

            //- Set the area fields: thickness h [m], principal stretches
            //  lambda1 >= lambda2 [-], principal Cauchy stresses sigma1,
            //  sigma2 [Pa], first principal direction (unit, deformed),
            //  contact fraction [-] and time of first contact [s] (-1:
            //  never)
            void updateFields
            (
                areaScalarField& h,
                areaScalarField& lambda1,
                areaScalarField& lambda2,
                areaScalarField& sigma1,
                areaScalarField& sigma2,
                areaVectorField& direction1,
                areaScalarField& contact,
                areaScalarField& contactTime
            ) const;

            //- Move the volume mesh (mid-surface on the faMesh patch, the
            //  other side at x - n h) and the faMesh
            void moveMesh(faMesh& aMesh);

            //- Write the state that a restart needs (reference points and
            //  thickness, positions, half-step velocities, forces, contact
            //  state, stresses, energies, last step) as dictionary entries
            void writeState(Ostream& os) const;

            //- Not written through the registry: the solver writes the
            //  restart state (writeState) itself
            virtual bool writeData(Ostream&) const
            {
                return true;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "membraneSheetTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
