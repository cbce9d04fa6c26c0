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
    Foam::hyperelasticLaws::Ogden

Description
    Incompressible Ogden law of N terms

    \verbatim
        W       = sum_p mu_p/alpha_p (l1^alpha_p + l2^alpha_p + l3^alpha_p - 3)
        sigma_i = sum_p mu_p (l_i^alpha_p - l3^alpha_p)
        mu0     = sum_p mu_p alpha_p/2
    \endverbatim

    The lists mu and alpha must be non-empty and of equal length, every
    alpha_p non-zero and the initial shear modulus mu0 positive.

    PAM-FORM's two-term Ogden form is Mooney-Rivlin: alpha = (2 -2) and
    mu = (2 C10  -2 C01) give W = C10 (I1 - 3) + C01 (I2 - 3) exactly
    (with l1 l2 l3 = 1, I2 = l1^-2 + l2^-2 + l3^-2).  Other codes scale
    the terms differently (e.g. 2 mu_p/alpha_p^2, for which mu0 is
    sum_p mu_p): convert before copying coefficients.

    \verbatim
    hyperelastic
    {
        model       Ogden;
        OgdenCoeffs
        {
            mu      (2e5 -4e4);     // [Pa]
            alpha   (2 -2);         // [-], non-zero
        }
    }
    \endverbatim

SourceFiles
    Ogden.C

\*---------------------------------------------------------------------------*/

#ifndef hyperelasticLaws_Ogden_H
#define hyperelasticLaws_Ogden_H

#include "hyperelasticLaw.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace hyperelasticLaws
{

/*---------------------------------------------------------------------------*\
                            Class Ogden Declaration
\*---------------------------------------------------------------------------*/

class Ogden
:
    public hyperelasticLaw
{
    // Private Data

        //- Moduli of the terms [Pa]
        scalarList mu_;

        //- Exponents of the terms [-]
        scalarList alpha_;


public:

    //- Runtime type information
    TypeName("Ogden");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"mu", "alpha"};
    }


    // Constructors

        //- Construct from the hyperelastic dictionary
        explicit Ogden(const dictionary& dict);


    //- Destructor
    virtual ~Ogden() = default;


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

        //- Initial shear modulus sum_p mu_p alpha_p/2 [Pa]
        virtual scalar shearModulus() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace hyperelasticLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
