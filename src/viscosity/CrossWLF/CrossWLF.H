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
    Foam::viscosityLaws::CrossWLF

Description
    Cross-WLF viscosity (the Moldflow form) with a capped zero-shear
    viscosity:

    \f[
        \eta = \eta_\infty + \frac{\eta_0 - \eta_\infty}
        {1 + (\eta_0 \dot\gamma / \tau^*)^{1 - n}}
    \f]
    \f[
        \eta_0 = \min\left(\eta_{max},
        D_1 \exp\left(-\frac{A_1 (T - T^*)}{A_2 + T - T^*}\right)\right),
        \qquad T^* = D_2 + D_3 p
    \f]

    with eta0 = etaMax where A2 + T - T* <= 0 (the WLF form diverges
    there; below T* it grows above D1 very fast).  Doerr et al. print the
    exponent without its minus sign; this is the standard form.

    Dictionary (viscosity, or its CrossWLFCoeffs sub-dictionary):
    \verbatim
    n       0.3;    // power-law index [-] in [0, 1]
    tauStar 1.5e5;  // transition shear stress [Pa] > 0
    D1      1.5e11; // viscosity at T* [Pa s] > 0
    D2      323.15; // T* at p = 0 [K] > 0
    D3      0;      // pressure shift of T* [K/Pa] >= 0, default 0
    A1      26.0;   // WLF constant [-] > 0
    A2      51.6;   // WLF constant [K] > 0
    etaInf  0;      // infinite-shear viscosity [Pa s] >= 0, default 0
    etaMax  1e12;   // cap of eta0 [Pa s] > 0, default 1e12
    \endverbatim

SourceFiles
    CrossWLF.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowViscosityLawsCrossWLF_H
#define formFlowViscosityLawsCrossWLF_H

#include "viscosityLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityLaws
{

/*---------------------------------------------------------------------------*\
                          Class CrossWLF Declaration
\*---------------------------------------------------------------------------*/

class CrossWLF
:
    public viscosityLaw
{
    // Private Data

        //- Power-law index [-]
        scalar n_;

        //- Transition shear stress [Pa]
        scalar tauStar_;

        //- Zero-shear viscosity at T = T* [Pa s]
        scalar D1_;

        //- T* at p = 0 [K]
        scalar D2_;

        //- Pressure sensitivity of T* [K/Pa]
        scalar D3_;

        //- WLF constant [-]
        scalar A1_;

        //- WLF constant [K]
        scalar A2_;

        //- Infinite-shear viscosity [Pa s]
        scalar etaInf_;

        //- Upper bound of the zero-shear viscosity [Pa s]
        scalar etaMax_;

        //- ln(etaMax/D1) [-]: the exponent at which eta0 reaches etaMax
        scalar lnEtaMaxByD1_;


public:

    //- Runtime type information
    TypeName("CrossWLF");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"n", "tauStar", "D1", "D2", "D3", "A1", "A2", "etaInf",
            "etaMax"};
    }


    // Constructors

        //- Construct from the viscosity dictionary
        explicit CrossWLF(const dictionary& dict);


    //- Destructor
    virtual ~CrossWLF() = default;


    // Member Functions

        //- The WLF reference temperature T* = D2 + D3 p [K], p [Pa]
        scalar Tstar(const scalar p) const
        {
            return D2_ + D3_*p;
        }

        //- Dynamic viscosity [Pa s] at T [K], shearRate [1/s], p [Pa]
        virtual scalar eta
        (
            const scalar T,
            const scalar shearRate,
            const scalar p
        ) const;

        //- Zero-shear viscosity [Pa s] at T [K], p [Pa], capped at etaMax
        virtual scalar eta0(const scalar T, const scalar p) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
