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
    Foam::crystallisationModels::Nakamura

Description
    Nakamura kinetics with Ziabicki's rate constant.

    The relative crystallinity is X = 1 - exp(-theta^n) with the Nakamura
    integral theta = int K(T(s)) ds and

        K(T) = Kmax exp(-4 ln2 (T - Tmax)^2 / D^2)           [1/s]

    D being the full width at half maximum of K(T), so K(Tmax +- D/2) =
    Kmax/2.  (Doerr et al., eq. 3, as printed lacks the square.)

    Kmax, Tmax and D are fitted per DSC cooling rate.  With the optional
    coolingRateTable they are interpolated linearly in log(coolingRate)
    between the rows and held at the first or last row outside the table;
    an isothermal hold or heating (coolingRate <= 0) uses the first row.
    With the table, the scalar Kmax, Tmax and D are not needed.

    \verbatim
    crystallisation
    {
        model       Nakamura;
        NakamuraCoeffs
        {
            n       2.5;        // Avrami index [-], > 0
            dH      36000;      // enthalpy of the material [J/kg], >= 0
            Kmax    0.5;        // peak rate constant [1/s], > 0
            Tmax    460;        // temperature of the peak [K], > 0
            D       30;         // full width at half maximum [K], > 0

            // optional, replaces Kmax, Tmax, D; rows sorted by rate
            // (coolingRate [K/s]  Kmax [1/s]  Tmax [K]  D [K])
            coolingRateTable
            (
                (0.1   0.2  470  25)
                (1     0.5  460  30)
            );
        }
    }
    \endverbatim

SourceFiles
    Nakamura.C

\*---------------------------------------------------------------------------*/

#ifndef crystallisationModels_Nakamura_H
#define crystallisationModels_Nakamura_H

#include "crystallisationModel.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace crystallisationModels
{

/*---------------------------------------------------------------------------*\
                          Class Nakamura Declaration
\*---------------------------------------------------------------------------*/

class Nakamura
:
    public crystallisationModel
{
    // Private Data

        //- Avrami index [-]
        scalar n_;

        //- Specific crystallisation enthalpy of the material [J/kg]
        scalar dH_;

        //- Peak rate constant [1/s] (without a coolingRateTable)
        scalar Kmax_;

        //- Temperature of the peak rate [K] (without a coolingRateTable)
        scalar Tmax_;

        //- Full width at half maximum of K(T) [K] (without a table)
        scalar D_;

        //- Natural logarithm of the cooling rates of the table [ln(K/s)]
        scalarList logRate_;

        //- Kmax of the table rows [1/s]
        scalarList KmaxTable_;

        //- Tmax of the table rows [K]
        scalarList TmaxTable_;

        //- D of the table rows [K]
        scalarList DTable_;


    // Private Member Functions

        //- Read and check the coolingRateTable of coeffs
        void readCoolingRateTable(const dictionary& coeffs);

        //- Kmax [1/s], Tmax [K] and D [K] at coolingRate [K/s]
        void parameters
        (
            const scalar coolingRate,
            scalar& peakK,
            scalar& peakT,
            scalar& width
        ) const;


protected:

    // Protected Member Functions

        //- The width D [K] of K(T) at coolingRate [K/s]
        virtual scalar temperatureWidth(const scalar coolingRate) const;


public:

    //- Runtime type information
    TypeName("Nakamura");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"n", "dH", "Kmax", "Tmax", "D", "coolingRateTable"};
    }


    // Constructors

        //- Construct from the crystallisation sub-dictionary
        explicit Nakamura(const dictionary& dict);


    //- Destructor
    virtual ~Nakamura() = default;


    // Member Functions

        //- Are the parameters tabulated against the cooling rate?
        bool hasCoolingRateTable() const
        {
            return !logRate_.empty();
        }

        //- Peak rate constant Kmax [1/s] at coolingRate [K/s]
        scalar Kmax(const scalar coolingRate) const;

        //- Temperature of the peak rate Tmax [K] at coolingRate [K/s]
        scalar Tmax(const scalar coolingRate) const;

        //- Full width at half maximum D [K] at coolingRate [K/s]
        scalar D(const scalar coolingRate) const;

        //- Ziabicki rate constant K [1/s] at T [K], coolingRate [K/s]
        virtual scalar K(const scalar T, const scalar coolingRate) const;

        //- Avrami index n [-]
        virtual scalar n() const
        {
            return n_;
        }

        //- Specific crystallisation enthalpy [J/kg]
        virtual scalar dH() const
        {
            return dH_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace crystallisationModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
