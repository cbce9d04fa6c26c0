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
    Foam::hyperelasticLaws::neoHookean

Description
    Incompressible neo-Hookean law

    \verbatim
        W       = C10 (I1 - 3),  I1 = l1^2 + l2^2 + l3^2
        sigma_i = 2 C10 (l_i^2 - l3^2)
        mu0     = 2 C10
    \endverbatim

    \verbatim
    hyperelastic
    {
        model       neoHookean;
        neoHookeanCoeffs
        {
            C10     1e5;    // [Pa], > 0
        }
    }
    \endverbatim

SourceFiles
    neoHookean.C

\*---------------------------------------------------------------------------*/

#ifndef hyperelasticLaws_neoHookean_H
#define hyperelasticLaws_neoHookean_H

#include "hyperelasticLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace hyperelasticLaws
{

/*---------------------------------------------------------------------------*\
                         Class neoHookean Declaration
\*---------------------------------------------------------------------------*/

class neoHookean
:
    public hyperelasticLaw
{
    // Private Data

        //- Coefficient of I1 - 3 [Pa]
        scalar C10_;


public:

    //- Runtime type information
    TypeName("neoHookean");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"C10"};
    }


    // Constructors

        //- Construct from the hyperelastic dictionary
        explicit neoHookean(const dictionary& dict);


    //- Destructor
    virtual ~neoHookean() = default;


    // Member Functions

        //- Strain energy per unit reference volume [J/m^3]
        virtual scalar W(const scalar l1, const scalar l2) const;

        //- In-plane principal Cauchy stresses [Pa]
        virtual void principalCauchy
        (
            const scalar l1,
            const scalar l2,
            scalar& sigma1,
            scalar& sigma2
        ) const;

        //- Initial shear modulus 2 C10 [Pa]
        virtual scalar shearModulus() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace hyperelasticLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
