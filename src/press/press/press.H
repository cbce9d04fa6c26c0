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
    Foam::press

Description
    The closing press of a squeeze-flow case, constant/pressProperties.

    The lower tool is fixed, the upper tool translates rigidly along the
    gap direction.  Its motion follows a displacement- or velocity-vs-time
    profile (any Function1, e.g. a table) until the press force reaches
    maxForce; from then on the press is force controlled and holds maxForce
    (the closing speed is adjusted each step, never faster than the
    profile).  The motion stops at finalGap (the part thickness).

    The press state (gap, closing speed, force, control mode) is written
    with the fields at every write time to <time>/uniform/pressState and
    read back when a run starts from a time that holds it (restart), so
    that force control survives a restart.

    The mesh between the tools is compressed with the gap: every point
    moves along the gap direction by the upper-tool displacement times its
    relative height s = dL/(dL + dU), dL and dU its distances to the
    nearest point of the lower and upper tool patches.  Lower-tool points
    (s = 0) stay, upper-tool points (s = 1) translate rigidly, so curved
    tools (a height field between two tool surfaces) are compressed
    without folding as long as the tool surfaces do not cross.

    \verbatim
    gapDirection    (0 1 0);       // from the lower to the upper tool
    lowerTool       lowerWall;     // patch of the fixed tool
    upperTool       upperWall;     // patch of the moving tool
    vents           (outlet);      // patches where air leaves
    profile         displacement;  // displacement | velocity
    displacement    table ((0 0) (1 1e-3));  // [m] vs time [s]
    // velocity     constant 1e-3;           // [m/s] vs time [s]
    finalGap        1e-3;          // part thickness [m]
    maxForce        1e6;           // [N] (default: none)
    forceRelaxation 0.5;           // exponent of the speed update [-]
    pRef            1e5;           // ambient pressure [Pa]
    \endverbatim

SourceFiles
    press.C

\*---------------------------------------------------------------------------*/

#ifndef press_H
#define press_H

#include "IOdictionary.H"
#include "fvMesh.H"
#include "Function1.H"
#include "volFields.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                           Class press Declaration
\*---------------------------------------------------------------------------*/

class press
:
    public IOdictionary
{
public:

    //- How the press is driven at the moment
    enum class controlMode
    {
        profile = 0,    //!< displacement or velocity profile
        force = 1       //!< holding maxForce
    };


private:

    // Private Data

        //- The mesh the press moves
        fvMesh& mesh_;

        //- Unit vector from the lower to the upper tool [-]
        vector gapDir_;

        //- Patch index of the fixed lower tool
        label lowerPatch_;

        //- Patch index of the moving upper tool
        label upperPatch_;

        //- Patch indices of the vents
        labelList ventPatches_;

        //- Is the profile a displacement (else a velocity)?
        bool displacementProfile_;

        //- Displacement [m] or velocity [m/s] vs time [s]
        autoPtr<Function1<scalar>> profile_;

        //- The part thickness at which the motion stops [m]
        scalar finalGap_;

        //- Force at which the press switches to force control [N]
        scalar maxForce_;

        //- Exponent of the speed update under force control [-]
        scalar forceRelaxation_;

        //- Ambient pressure subtracted from p in the force [Pa]
        scalar pRef_;

        //- Mesh points at the start of the run [m]
        pointField points0_;

        //- Relative height s of every point [-]
        scalarField s_;

        //- Factor from the force on the mesh's upper-tool patch to the
        //  press force (depth of a 2D slab, 2 pi/angle of a wedge) [-]
        scalar forceScale_;

        //- Gap at the start of the run [m]
        scalar gap0_;

        //- Current gap [m]
        scalar gap_;

        //- Current closing speed -dgap/dt [m/s]
        scalar velocity_;

        //- Last press force on the upper tool [N]
        scalar force_;

        //- Upper-tool displacement of the profile at the start [m]
        scalar displacement0_;

        //- Control mode
        controlMode mode_;

        //- Output file postProcessing/pressForce/<startTime>/pressForce.dat
        autoPtr<OFstream> file_;

        //- Time the run started from [s]
        scalar tStart_;

        //- The state written at every write time, <time>/uniform/pressState
        IOdictionary state_;

        //- State before the last move(), for revert() [m, m/s, N]
        scalar gapOld_;
        scalar velocityOld_;
        scalar forceOld_;
        controlMode modeOld_;


    // Private Member Functions

        //- Patch index of the patch named by entry key; FatalIOError if
        //  absent
        label patchIndex(const word& key) const;

        //- Gather the points of a patch on all processors
        pointField allPatchPoints(const label patchi) const;

        //- Height of the points of a patch along the gap direction:
        //  (min, max) over all processors [m]
        Pair<scalar> patchHeights(const label patchi) const;

        //- Check the profile over [startTime, endTime]; FatalIOError if
        //  it opens the tools or drives them through each other
        void checkProfile() const;

        //- Profile displacement at time t [m]
        scalar profileDisplacement(const scalar t) const;

        //- Profile closing speed over the step (t0, t1) [m/s]
        scalar profileVelocity(const scalar t0, const scalar t1) const;

        //- Read the state of a restart from <startTime>/uniform/pressState
        //  if present; true if read
        bool readState();

        //- Copy the state into state_ (written with the fields)
        void storeState();


public:

    //- Runtime type information
    TypeName("press");


    // Static Data

        //- The name of the dictionary: pressProperties
        static const word dictName;


    // Constructors

        //- Read constant/pressProperties for the mesh
        explicit press(fvMesh& mesh);

        //- No copy construct
        press(const press&) = delete;

        //- No copy assignment
        void operator=(const press&) = delete;


    //- Destructor
    virtual ~press() = default;


    // Member Functions

        //- Unit vector from the lower to the upper tool [-]
        const vector& gapDirection() const
        {
            return gapDir_;
        }

        //- Patch index of the lower tool
        label lowerPatch() const
        {
            return lowerPatch_;
        }

        //- Patch index of the upper tool
        label upperPatch() const
        {
            return upperPatch_;
        }

        //- Patch indices of the vents
        const labelList& ventPatches() const
        {
            return ventPatches_;
        }

        //- Current gap [m]
        scalar gap() const
        {
            return gap_;
        }

        //- Current closing speed [m/s]
        scalar velocity() const
        {
            return velocity_;
        }

        //- Last press force [N]
        scalar force() const
        {
            return force_;
        }

        //- Current control mode
        controlMode mode() const
        {
            return mode_;
        }

        //- Largest time step [s] that keeps the upper tool from moving
        //  more than maxGapFraction of the gap in one step
        scalar maxDeltaT(const scalar maxGapFraction) const;

        //- Advance the press over the current time step of the mesh's
        //  time and move the mesh points (fvMesh::movePoints, so that
        //  mesh.phi() holds the mesh fluxes of the step)
        void move();

        //- Undo the last move(): the state of the previous time step (the
        //  solver puts the mesh points back itself)
        void revert();

        //- Stop unless the pressure p holds the ambient pressure at every
        //  vent (a fixed-value type): a closed cavity cannot be filled
        void checkVents(const volScalarField& p) const;

        //- Compute the press force [N] on the upper tool from the absolute
        //  pressure p [Pa], the dynamic viscosity mu [Pa s] and U [m/s]:
        //  the gap-direction component of the integral of
        //  (p - pRef) n - mu (grad U + grad U^T) . n
        scalar updateForce
        (
            const volScalarField& p,
            const volScalarField& mu,
            const volVectorField& U
        );

        //- Write a line of pressForce.dat (master only)
        void writeData();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
