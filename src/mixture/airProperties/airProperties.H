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
    Foam::airProperties

Description
    The air of a squeeze-flow cavity: a perfect gas, rho = p/(R T), with a
    constant viscosity, heat capacity and conductivity, read from the
    sub-dictionary air of constant/squeezeFlowProperties.

    The viscosity the flow sees is raised to viscosityRatioMin times the
    melt's zero-shear viscosity: the segregated pressure-velocity coupling
    does not converge for a viscosity ratio of 1e-9 (real air against a
    1e4 Pa s melt); 1e-4 leaves the air's share of the force far below
    0.1 % while the iterations converge.

    Only one gas law exists, so this is a plain class; a second law would
    make it a run-time selectable family.

SourceFiles
    airProperties.C

\*---------------------------------------------------------------------------*/

#ifndef airProperties_H
#define airProperties_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class airProperties Declaration
\*---------------------------------------------------------------------------*/

class airProperties
{
    // Private Data

        //- Gas constant [J/(kg K)]
        scalar R_;

        //- Dynamic viscosity [Pa s]
        scalar mu_;

        //- Heat capacity [J/(kg K)]
        scalar Cp_;

        //- Conductivity [W/(m K)]
        scalar kappa_;

        //- Smallest ratio of the air viscosity to the melt's zero-shear
        //  viscosity [-]
        scalar viscosityRatioMin_;


public:

    // Constructors

        //- Read the air sub-dictionary (every entry optional)
        explicit airProperties(const dictionary& dict);


    // Member Functions

        scalar R() const
        {
            return R_;
        }

        scalar mu() const
        {
            return mu_;
        }

        scalar Cp() const
        {
            return Cp_;
        }

        scalar kappa() const
        {
            return kappa_;
        }

        scalar viscosityRatioMin() const
        {
            return viscosityRatioMin_;
        }

        //- Density at the pressure p, taken at no less than pMin (near a
        //  moving contact line the discrete pressure may dip below zero in
        //  a few cells), and the temperature T [kg/m3]
        scalar rho(const scalar p, const scalar T, const scalar pMin) const
        {
            return max(p, pMin)/(R_*T);
        }

        //- Compressibility d rho/dp [s2/m2]
        scalar psi(const scalar T) const
        {
            return 1.0/(R_*T);
        }

        //- The viscosity of the flow beside a melt of zero-shear viscosity
        //  eta0 [Pa s]
        scalar muEff(const scalar eta0) const
        {
            return max(mu_, viscosityRatioMin_*eta0);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
