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
    Foam::viscosityLaws::Newtonian

Description
    Constant viscosity: eta(T, shearRate, p) = eta0(T, p) = eta.

    Dictionary (viscosity, or its NewtonianCoeffs sub-dictionary):
    \verbatim
    eta     1000;   // [Pa s] > 0
    \endverbatim

SourceFiles
    Newtonian.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowViscosityLawsNewtonian_H
#define formFlowViscosityLawsNewtonian_H

#include "viscosityLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityLaws
{

/*---------------------------------------------------------------------------*\
                          Class Newtonian Declaration
\*---------------------------------------------------------------------------*/

class Newtonian
:
    public viscosityLaw
{
    // Private Data

        //- Dynamic viscosity [Pa s]
        const scalar eta_;


public:

    //- Runtime type information
    TypeName("Newtonian");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"eta"};
    }


    // Constructors

        //- Construct from the viscosity dictionary
        explicit Newtonian(const dictionary& dict);


    //- Destructor
    virtual ~Newtonian() = default;


    // Member Functions

        //- Dynamic viscosity eta [Pa s]
        virtual scalar eta
        (
            const scalar T,
            const scalar shearRate,
            const scalar p
        ) const;

        //- Zero-shear viscosity eta [Pa s]
        virtual scalar eta0(const scalar T, const scalar p) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
