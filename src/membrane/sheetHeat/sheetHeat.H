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
    Foam::sheetHeat

Description
    Heat on the sheet: per face, N finite-volume layers across the current
    thickness h (1D conduction through the thickness, backward Euler,
    tridiagonal solve), with on each side a Robin condition

    \verbatim
        q = f h_c (T_tool - T) + (1 - f)[h_conv (T_air - T)
          + eps sigma (T_air^4 - T^4)]
    \endverbatim

    f the face's contact fraction on that side, h_c and T_tool those of
    the touching tool (rigidTool), eps the emissivity of the card's thermal
    block, radiation linearised about the surface temperature of the
    previous step.  Layer 0 lies on the +n side (the faMesh normal), layer
    N-1 on the -n side.  The surface temperatures follow from the flux
    through the half layer next to the surface.

    Optional, by operator splitting:
    - in-plane conduction of the mean temperature, explicit,
      div(k h grad T)/(rho Cp h) on the deformed faMesh (fac::laplacian),
      added to every layer;
    - crystallisation: the Nakamura integral theta per layer (the card's
      crystallisation model), X = X(theta), and the latent heat
      dT = dH dX/Cp.

    The mechanics does not depend on T (isothermal hyperelastic laws).

    \verbatim
    heat
    {
        nLayers             20;         // >= 1 [-]
        deltaT              1e-3;       // heat step [s], default: every step
        hConvection         10;         // [W/(m^2 K)]
        Tair                293.15;     // [K]
        radiation           true;       // emissivity of the card
        inPlaneConduction   true;
        crystallisation     false;      // needs the card's family
    }
    \endverbatim

SourceFiles
    sheetHeat.C

\*---------------------------------------------------------------------------*/

#ifndef sheetHeat_H
#define sheetHeat_H

#include "faMesh.H"
#include "areaFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class membraneSheet;
class thermalProperties;
class crystallisationModel;

/*---------------------------------------------------------------------------*\
                          Class sheetHeat Declaration
\*---------------------------------------------------------------------------*/

class sheetHeat
{
    // Private Data

        //- Thermal properties of the card
        const thermalProperties& thermal_;

        //- Crystallisation model (null: none)
        const crystallisationModel* crystallisation_;

        //- Density [kg/m^3]
        const scalar rho_;

        //- Number of layers [-]
        const label nLayers_;

        //- Heat step [s] (0: every call)
        const scalar deltaT_;

        //- Convection coefficient to air [W/(m^2 K)]
        const scalar hConvection_;

        //- Air temperature [K]
        const scalar Tair_;

        //- Radiation to air
        const bool radiation_;

        //- In-plane conduction
        const bool inPlane_;

        //- Time accumulated since the last heat step [s]
        scalar pending_;

        //- Layer temperatures [K], face-major: T_[facei*N + j]
        scalarField T_;

        //- Nakamura integral of each layer [-]
        scalarField theta_;

        //- Mean crystallinity of every face, cached between heat steps
        mutable scalarField meanX_;

        //- Is meanX_ that of the current theta_?
        mutable bool meanXValid_;

        //- Surface temperatures on the +n and -n sides [K]
        scalarField Tplus_;
        scalarField Tminus_;


    // Private Member Functions

        //- One heat step of length dt
        void step
        (
            const scalar dt,
            membraneSheet& sheet,
            faMesh& aMesh,
            areaScalarField& T
        );


public:

    // Constructors

        //- Construct from the heat dictionary, the card's laws, the
        //  density [kg/m^3] and the initial temperature field T [K]
        sheetHeat
        (
            const dictionary& dict,
            const thermalProperties& thermal,
            const crystallisationModel* crystallisation,
            const scalar rho,
            const areaScalarField& T
        );

        //- No copy construct
        sheetHeat(const sheetHeat&) = delete;

        //- No copy assignment
        void operator=(const sheetHeat&) = delete;


    // Member Functions

        //- Advance by dt [s] (heat steps of deltaT as the time
        //  accumulates); T is the solver's mean temperature field (its
        //  boundary conditions serve the in-plane conduction)
        void advance
        (
            const scalar dt,
            membraneSheet& sheet,
            faMesh& aMesh,
            areaScalarField& T
        );

        //- Mean temperature of every face [K]
        tmp<scalarField> meanT() const;

        //- Layer temperatures [K], face-major (facei*nLayers + j, layer
        //  0 on the +n side)
        const scalarField& layerT() const
        {
            return T_;
        }

        //- Relative crystallinity of every layer [-], face-major (0
        //  without crystallisation)
        tmp<scalarField> layerX() const;

        //- Mean relative crystallinity of every face [-] (0 without
        //  crystallisation)
        tmp<scalarField> meanX() const;

        //- Mean Nakamura integral of every face [-]
        tmp<scalarField> meanTheta() const;

        //- Temperatures [K] at nPoints equally spaced points across the
        //  thickness, from the -n surface to the +n surface, indexed
        //  [point][face]: the sheet file's Tlayers.  Piecewise linear
        //  through the layer centres and the two surface temperatures.
        List<scalarField> thicknessProfile(const label nPoints) const;

        //- Write the state that a restart needs (layer temperatures,
        //  Nakamura integrals, surface temperatures, pending time)
        void writeState(Ostream& os) const;

        //- Continue from a state written by writeState
        void readState(const dictionary& state);

        //- Number of layers [-]
        label nLayers() const
        {
            return nLayers_;
        }

        //- Set the fields: mean T, surface temperatures Tplus, Tminus [K],
        //  mean relative crystallinity X [-]
        void updateFields
        (
            areaScalarField& T,
            areaScalarField& Tplus,
            areaScalarField& Tminus,
            areaScalarField& X
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
