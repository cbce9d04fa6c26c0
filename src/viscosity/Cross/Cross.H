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
    Foam::viscosityLaws::Cross

Description
    Cross law with a temperature-independent zero-shear viscosity:

    \f[
        \eta = \eta_\infty + \frac{\eta_0 - \eta_\infty}
        {1 + (\eta_0 \dot\gamma / \tau^*)^{1 - n}}
    \f]

    (n = 1 gives the constant (eta0 + etaInf)/2.)

    Dictionary (viscosity, or its CrossCoeffs sub-dictionary):
    \verbatim
    eta0    1000;   // zero-shear viscosity [Pa s] > 0
    tauStar 1e5;    // transition shear stress [Pa] > 0
    n       0.3;    // power-law index [-] in [0, 1]
    etaInf  0;      // infinite-shear viscosity [Pa s], [0, eta0),
                    // default 0
    \endverbatim

SourceFiles
    Cross.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowViscosityLawsCross_H
#define formFlowViscosityLawsCross_H

#include "viscosityLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityLaws
{

/*---------------------------------------------------------------------------*\
                            Class Cross Declaration
\*---------------------------------------------------------------------------*/

class Cross
:
    public viscosityLaw
{
    // Private Data

        //- Zero-shear viscosity [Pa s]
        scalar eta0_;

        //- Transition shear stress [Pa]
        scalar tauStar_;

        //- Power-law index [-]
        scalar n_;

        //- Infinite-shear viscosity [Pa s]
        scalar etaInf_;


public:

    //- Runtime type information
    TypeName("Cross");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"n", "tauStar", "eta0", "etaInf"};
    }


    // Constructors

        //- Construct from the viscosity dictionary
        explicit Cross(const dictionary& dict);


    //- Destructor
    virtual ~Cross() = default;


    // Member Functions

        //- Dynamic viscosity [Pa s], shearRate [1/s]; T and p unused
        virtual scalar eta
        (
            const scalar T,
            const scalar shearRate,
            const scalar p
        ) const;

        //- Zero-shear viscosity eta0 [Pa s]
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
