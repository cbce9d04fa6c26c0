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
    Foam::sheetLoads

Description
    The loads of the membrane sheet (entries of membraneProperties): the
    differential pressure p along the face normal, either prescribed vs
    time (entry pressure, pressure control) or the pressure of each step
    that brings the enclosed volume to its target V(t) at the end of the
    step (entry volume, volume control: to first order in the step,
    dV = sum_a A_a . dx_a, so that an inflation can be followed past its
    pressure maximum); gravity (entry gravity, on the physical mass); and
    the optional stretch vs time of the clamped nodes about their centroid
    (entry clampedStretch).

    The implicit schemes solve the pressure with the positions (bordered
    Newton system, see sheetIntegrators::newmark) and set it through
    setPressure.

    State: the current pressure p (entry p of the restart state).

SourceFiles
    sheetLoads.C

\*---------------------------------------------------------------------------*/

#ifndef sheetLoads_H
#define sheetLoads_H

#include "dictionary.H"
#include "Function1.H"
#include "pointField.H"
#include "boolList.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class sheetLoads Declaration
\*---------------------------------------------------------------------------*/

class sheetLoads
{
    // Private Data

        //- Gravity [m/s^2]
        const vector g_;

        //- Differential pressure vs time [Pa] (pressure control)
        autoPtr<Function1<scalar>> pressure_;

        //- Enclosed volume vs time [m^3] (volume control)
        autoPtr<Function1<scalar>> volume_;

        //- Stretch vs time of the clamped nodes about their centroid [-]
        autoPtr<Function1<scalar>> clampedStretch_;

        //- Centroid of the clamped nodes in the reference state [m]
        point clampedCentre_;

        //- Current pressure [Pa]
        scalar p_;


public:

    // Constructors

        //- Construct from membraneProperties
        explicit sheetLoads(const dictionary& dict);

        //- No copy construct
        sheetLoads(const sheetLoads&) = delete;

        //- No copy assignment
        void operator=(const sheetLoads&) = delete;


    // Member Functions

        //- Check the loads against the clamp (the enclosed volume and
        //  the clamped stretch need clamped nodes) and set the centre of
        //  the clamped stretch from the reference positions X0
        void setClamp
        (
            const dictionary& dict,
            const pointField& X0,
            const boolList& clamped,
            const bool hasClamp
        );

        //- Gravity [m/s^2]
        const vector& gravity() const
        {
            return g_;
        }

        //- Current pressure [Pa]
        scalar pressure() const
        {
            return p_;
        }

        //- Volume control?
        bool volumeControl() const
        {
            return volume_.valid();
        }

        //- The pressure at time t (pressure control; volume control
        //  keeps the last step's, corrected by correctPressure)
        void update(const scalar t);

        //- External nodal forces [N]: the pressure on the nodal area
        //  vectors [m^2] and the weight of the physical masses [kg]
        void externalForces
        (
            const vectorField& nodeArea,
            const scalarField& mPhys,
            vectorField& fExt
        ) const;

        //- Volume control: the pressure of the step t -> t + dt
        //  (velocity step dtn, damping c [1/s]) that brings the enclosed
        //  volume V [m^3] to its target, and fExt corrected to it; the
        //  sums over the counted nodes of all processors (sheetNodes)
        void correctPressure
        (
            const scalar t,
            const scalar dt,
            const scalar dtn,
            const scalar c,
            const scalar V,
            const boolList& clamped,
            const boolList& counted,
            const vectorField& v,
            const scalarField& m,
            const vectorField& fInt,
            const vectorField& nodeArea,
            vectorField& fExt
        );

        //- Volume control: the target enclosed volume at time t [m^3]
        scalar targetVolume(const scalar t) const;

        //- Volume control: set the pressure [Pa], an unknown of the
        //  implicit step (the bordered Newton system of newmark)
        void setPressure(const scalar p);

        //- Is the clamped edge stretched?
        bool clampedStretch() const
        {
            return clampedStretch_.valid();
        }

        //- Position at time t of the clamped node of reference X0 [m]
        point clampedPosition(const point& X0, const scalar t) const
        {
            return
                clampedCentre_
              + clampedStretch_->value(t)*(X0 - clampedCentre_);
        }

        //- Write the restart entries (p)
        void writeState(Ostream& os) const;

        //- Read the restart entries
        void readState(const dictionary& state);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
