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
    Foam::viscosityLaws::powerLaw

Description
    Ostwald-de Waele power law, clipped:

    \f[
        \eta = \min(\eta_{max}, \max(\eta_{min}, K \dot\gamma^{n - 1}))
    \f]

    The zero-shear viscosity is the limit shearRate -> 0: etaMax for
    n < 1, K for n = 1, etaMin for n > 1.  Shear rates below 1e-150 1/s
    are raised to 1e-150 1/s (no division by zero).

    Dictionary (viscosity, or its powerLawCoeffs sub-dictionary):
    \verbatim
    K       1e4;    // consistency [Pa s^n] > 0
    n       0.4;    // power-law index [-] > 0
    etaMin  0;      // [Pa s] >= 0, default 0
    etaMax  1e12;   // [Pa s] > etaMin, default 1e12
    \endverbatim

SourceFiles
    powerLaw.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowViscosityLawsPowerLaw_H
#define formFlowViscosityLawsPowerLaw_H

#include "viscosityLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityLaws
{

/*---------------------------------------------------------------------------*\
                          Class powerLaw Declaration
\*---------------------------------------------------------------------------*/

class powerLaw
:
    public viscosityLaw
{
    // Private Data

        //- Consistency [Pa s^n]
        scalar K_;

        //- Power-law index [-]
        scalar n_;

        //- Lower viscosity bound [Pa s]
        scalar etaMin_;

        //- Upper viscosity bound [Pa s]
        scalar etaMax_;


public:

    //- Runtime type information
    TypeName("powerLaw");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"K", "n", "etaMin", "etaMax"};
    }


    // Constructors

        //- Construct from the viscosity dictionary
        explicit powerLaw(const dictionary& dict);


    //- Destructor
    virtual ~powerLaw() = default;


    // Member Functions

        //- Dynamic viscosity [Pa s], shearRate [1/s]; T and p unused
        virtual scalar eta
        (
            const scalar T,
            const scalar shearRate,
            const scalar p
        ) const;

        //- Zero-shear limit [Pa s]: etaMax (n < 1), K (n = 1),
        //  etaMin (n > 1)
        virtual scalar eta0(const scalar T, const scalar p) const;

        //- The viscosity and dEta/dShearRate [Pa s^2], analytic
        virtual scalar etaAndSlope
        (
            const scalar T,
            const scalar shearRate,
            const scalar p,
            scalar& dEtaDShearRate
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
