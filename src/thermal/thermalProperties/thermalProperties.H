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
    Foam::thermalProperties

Description
    Thermal properties of the material, point-wise functions of the
    temperature T [K]: specific heat capacity Cp(T) [J/(kg K)], thermal
    conductivity kappa(T) [W/(m K)] (in-plane for a sheet), the
    through-thickness conductivity of a sheet kappaThickness(T) [W/(m K)]
    (kappa when not given) and the emissivity [-] for radiation to air.

    Cp, kappa and kappaThickness are OpenFOAM Function1s of T: a constant,
    a table (linear interpolation, held constant outside unless
    outOfBounds says otherwise), a polynomial, ...  On construction each
    is sampled at 200, 210, ..., 800 K and must be > 0 there.

    \verbatim
    thermal
    {
        Cp              constant 1200;              // [J/(kg K)]
        kappa           table ((300 0.30) (600 0.40)); // [W/(m K)]
        kappaThickness  constant 0.35;  // optional [W/(m K)], default kappa
        emissivity      0.9;            // optional [-] in [0, 1], def. 0.9
    }
    \endverbatim

SourceFiles
    thermalProperties.C

\*---------------------------------------------------------------------------*/

#ifndef thermalProperties_H
#define thermalProperties_H

#include "dictionary.H"
#include "autoPtr.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class thermalProperties Declaration
\*---------------------------------------------------------------------------*/

class thermalProperties
{
    // Private Data

        //- Specific heat capacity Cp(T) [J/(kg K)]
        autoPtr<Function1<scalar>> Cp_;

        //- Thermal conductivity kappa(T) [W/(m K)]
        autoPtr<Function1<scalar>> kappa_;

        //- Through-thickness conductivity [W/(m K)]; null: kappa_
        autoPtr<Function1<scalar>> kappaThickness_;

        //- Emissivity [-]
        scalar emissivity_;


    // Private Member Functions

        //- Read the Function1 of T named key from dict, echo it and check
        //  that it is > 0 over the sampling range
        static autoPtr<Function1<scalar>> readPositiveFunction
        (
            const dictionary& dict,
            const word& key
        );


public:

    //- Runtime type information
    ClassName("thermalProperties");


    // Static Data

        //- Lowest temperature [K] at which the properties are checked
        static const scalar TcheckMin;

        //- Highest temperature [K] at which the properties are checked
        static const scalar TcheckMax;


    // Constructors

        //- Construct from the thermal sub-dictionary of the material card
        explicit thermalProperties(const dictionary& dict);

        //- No copy construct
        thermalProperties(const thermalProperties&) = delete;

        //- No copy assignment
        void operator=(const thermalProperties&) = delete;


    //- Destructor
    ~thermalProperties() = default;


    // Member Functions

        //- Specific heat capacity [J/(kg K)] at T [K]
        scalar Cp(const scalar T) const
        {
            return Cp_->value(T);
        }

        //- Thermal conductivity [W/(m K)] at T [K] (in-plane for a sheet)
        scalar kappa(const scalar T) const
        {
            return kappa_->value(T);
        }

        //- Through-thickness conductivity of a sheet [W/(m K)] at T [K]
        scalar kappaThickness(const scalar T) const
        {
            return
                kappaThickness_.valid()
              ? kappaThickness_->value(T)
              : kappa_->value(T);
        }

        //- Emissivity [-] for radiation to the surroundings
        scalar emissivity() const
        {
            return emissivity_;
        }

        //- Thermal diffusivity kappa/(rho Cp) [m^2/s] at density rho
        //  [kg/m^3] and T [K]
        scalar diffusivity(const scalar rho, const scalar T) const
        {
            return kappa(T)/(rho*Cp(T));
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
