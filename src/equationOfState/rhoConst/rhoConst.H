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
    Foam::equationsOfState::rhoConst

Description
    Incompressible equation of state of constant density:
    rho = rho, psi = 0, bulk modulus GREAT (1e15 Pa, the library's
    convention for "infinite").

    Dictionary (equationOfState, or its rhoConstCoeffs sub-dictionary):
    \verbatim
    rho     1000;   // [kg/m^3] > 0
    \endverbatim

SourceFiles
    rhoConst.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowEquationsOfStateRhoConst_H
#define formFlowEquationsOfStateRhoConst_H

#include "equationOfState.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace equationsOfState
{

/*---------------------------------------------------------------------------*\
                          Class rhoConst Declaration
\*---------------------------------------------------------------------------*/

class rhoConst
:
    public equationOfState
{
    // Private Data

        //- Density [kg/m^3]
        const scalar rho_;


public:

    //- Runtime type information
    TypeName("rhoConst");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"rho"};
    }


    // Constructors

        //- Construct from the equationOfState dictionary
        explicit rhoConst(const dictionary& dict);


    //- Destructor
    virtual ~rhoConst() = default;


    // Member Functions

        //- Density [kg/m^3]
        virtual scalar rho(const scalar p, const scalar T) const;

        //- d(rho)/dp = 0 [s^2/m^2]
        virtual scalar psi(const scalar p, const scalar T) const;

        //- GREAT (1e15 Pa): incompressible
        virtual scalar bulkModulus(const scalar p, const scalar T) const;

        //- True
        virtual bool incompressible() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace equationsOfState
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
