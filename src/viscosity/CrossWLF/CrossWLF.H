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
        D_1 \exp\left(-\frac{A_1 (T - T^*)}{A_2(p) + T - T^*}\right)\right),
        \qquad T^* = D_2 + D_3 p
    \f]

    with eta0 = etaMax where A2(p) + T - T* <= 0 (the WLF form diverges
    there; below T* it grows above D1 very fast).  Doerr et al. print the
    exponent without its minus sign; this is the standard form.

    The pressure shift (pressureShift) is either
    - TstarAndA2: A2(p) = A2 + D3 p, the card's A2 being A2~ of
      Moldflow's seven-coefficient form (D1, D2, D3, A1, A2~, n, tauStar),
      where most published Cross-WLF data come from: the WLF pole
      T* - A2 stays at D2 - A2~ at any pressure;
    - Tstar (default, the form of the cards before this option): A2
      constant, only T* moves with p.
    With D3 = 0 both are the same.  A card with D3 > 0 and no
    pressureShift entry is read as Tstar with a warning.

    Dictionary (viscosity, or its CrossWLFCoeffs sub-dictionary):
    \verbatim
    n       0.3;    // power-law index [-] in [0, 1]
    tauStar 1.5e5;  // transition shear stress [Pa] > 0
    D1      1.5e11; // viscosity at T* [Pa s] > 0
    D2      323.15; // T* at p = 0 [K] > 0
    D3      0;      // pressure shift of T* [K/Pa] >= 0, default 0
    A1      26.0;   // WLF constant [-] > 0
    A2      51.6;   // WLF constant [K] > 0 (A2~ with TstarAndA2)
    pressureShift TstarAndA2; // TstarAndA2 | Tstar, default Tstar
    etaInf  0;      // infinite-shear viscosity [Pa s] >= 0, default 0
    etaMax  1e12;   // cap of eta0 [Pa s] > 0, default 1e12
    \endverbatim

SourceFiles
    CrossWLF.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowViscosityLawsCrossWLF_H
#define formFlowViscosityLawsCrossWLF_H

#include "viscosityLaw.H"
#include "Enum.H"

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
public:

    //- What the pressure moves: T* alone, or T* and A2 (Moldflow)
    enum class pressureShiftType
    {
        Tstar,
        TstarAndA2
    };

    //- The names of pressureShiftType
    static const Enum<pressureShiftType> pressureShiftNames;


private:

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

        //- WLF constant [K] (A2~ of the seven-coefficient form)
        scalar A2_;

        //- What the pressure moves
        pressureShiftType pressureShift_;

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
            "etaMax", "pressureShift"};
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

        //- The WLF constant A2 [K] at p [Pa]: A2~ + D3 p (TstarAndA2) or
        //  A2 (Tstar)
        scalar A2(const scalar p) const
        {
            return
                pressureShift_ == pressureShiftType::TstarAndA2
              ? A2_ + D3_*p
              : A2_;
        }

        //- What the pressure moves
        pressureShiftType pressureShift() const
        {
            return pressureShift_;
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

        //- The viscosity and dEta/dShearRate [Pa s^2] (one pow)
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
