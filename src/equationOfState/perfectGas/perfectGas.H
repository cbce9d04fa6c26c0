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
    Foam::equationsOfState::perfectGas

Description
    Perfect gas (e.g. the air of a VoF squeeze-flow case or the forming
    pressure gas): rho = p/(R T), psi = 1/(R T), bulk modulus p.

    Dictionary (equationOfState, or its perfectGasCoeffs sub-dictionary):
    \verbatim
    R       287.0;  // specific gas constant [J/(kg K)] > 0, default 287.0
    \endverbatim

SourceFiles
    perfectGas.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowEquationsOfStatePerfectGas_H
#define formFlowEquationsOfStatePerfectGas_H

#include "equationOfState.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{

/*---------------------------------------------------------------------------*\
                         Class perfectGas Declaration
\*---------------------------------------------------------------------------*/

class perfectGas
:
    public equationOfState
{
    // Private Data

        //- Specific gas constant [J/(kg K)]
        const scalar R_;


public:

    //- Runtime type information
    TypeName("perfectGas");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"R"};
    }


    // Constructors

        //- Construct from the equationOfState dictionary
        explicit perfectGas(const dictionary& dict);


    //- Destructor
    virtual ~perfectGas() = default;


    // Member Functions

        //- Density p/(R T) [kg/m^3], p [Pa], T [K]
        virtual scalar rho(const scalar p, const scalar T) const;

        //- d(rho)/dp = 1/(R T) [s^2/m^2]
        virtual scalar psi(const scalar p, const scalar T) const;

        //- Isothermal bulk modulus rho/psi = p [Pa]
        virtual scalar bulkModulus(const scalar p, const scalar T) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace equationsOfState
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
