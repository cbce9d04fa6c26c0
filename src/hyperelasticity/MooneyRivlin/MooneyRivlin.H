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
    Foam::hyperelasticLaws::MooneyRivlin

Description
    Incompressible Mooney-Rivlin law

    \verbatim
        W       = C10 (I1 - 3) + C01 (I2 - 3),
        I1      = l1^2 + l2^2 + l3^2,
        I2      = l1^2 l2^2 + l2^2 l3^2 + l3^2 l1^2
        sigma_1 = 2 (l1^2 - l3^2)(C10 + C01 l2^2)
        sigma_2 = 2 (l2^2 - l3^2)(C10 + C01 l1^2)
        mu0     = 2 (C10 + C01)
    \endverbatim

    The initial shear modulus must be positive; C10 or C01 alone may be
    negative.

    \verbatim
    hyperelastic
    {
        model       MooneyRivlin;
        MooneyRivlinCoeffs
        {
            C10     1e5;    // [Pa]
            C01     2e4;    // [Pa]
        }
    }
    \endverbatim

SourceFiles
    MooneyRivlin.C

\*---------------------------------------------------------------------------*/

#ifndef hyperelasticLaws_MooneyRivlin_H
#define hyperelasticLaws_MooneyRivlin_H

#include "hyperelasticLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace hyperelasticLaws
{

/*---------------------------------------------------------------------------*\
                        Class MooneyRivlin Declaration
\*---------------------------------------------------------------------------*/

class MooneyRivlin
:
    public hyperelasticLaw
{
    // Private Data

        //- Coefficient of I1 - 3 [Pa]
        scalar C10_;

        //- Coefficient of I2 - 3 [Pa]
        scalar C01_;


public:

    //- Runtime type information
    TypeName("MooneyRivlin");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"C10", "C01"};
    }


    // Constructors

        //- Construct from the hyperelastic dictionary
        explicit MooneyRivlin(const dictionary& dict);


    //- Destructor
    virtual ~MooneyRivlin() = default;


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

        //- Initial shear modulus 2 (C10 + C01) [Pa]
        virtual scalar shearModulus() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace hyperelasticLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
