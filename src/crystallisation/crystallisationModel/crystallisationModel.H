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

Namespace
    Foam::crystallisationModels

Description
    A namespace for the crystallisation kinetics models.

Class
    Foam::crystallisationModel

Description
    Abstract base class of the crystallisation kinetics of a semi-crystalline
    matrix, point-wise (scalar in, scalar out).

    The state variable a solver carries is the Nakamura integral

        theta(t) = int_0^t K(T(s)) ds                        [-]

    from which the relative crystallinity follows as

        X = 1 - exp(-theta^n)                                [-]

    This integral form is exact for any temperature history and avoids the
    differential form dX/dt = n K (1 - X) [-ln(1 - X)]^((n - 1)/n), whose
    rate vanishes at X = 0 for n > 1.  A solver advances theta by
    thetaIncrement() over each time step.

    The card block is the family's sub-dictionary of
    constant/materialProperties:

    \verbatim
    crystallisation
    {
        model       Nakamura;
        NakamuraCoeffs { ... }
    }
    \endverbatim

SourceFiles
    crystallisationModel.C
    crystallisationModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef crystallisationModel_H
#define crystallisationModel_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class crystallisationModel Declaration
\*---------------------------------------------------------------------------*/

class crystallisationModel
{
protected:

    // Protected Member Functions

        //- Temperature width over which K(T) changes appreciably [K]
        //  (the Ziabicki full width at half maximum D for Nakamura).
        //  thetaIncrement() splits a step into pieces of at most a quarter
        //  of it.  The default, VGREAT, integrates a step as one piece.
        virtual scalar temperatureWidth(const scalar coolingRate) const;


public:

    //- Runtime type information
    TypeName("crystallisationModel");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline), for the check of the card's entries
    virtual wordList coeffNames() const = 0;


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            crystallisationModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Selectors

        //- Select the model named by the entry "model" of dict, the
        //  crystallisation sub-dictionary of the material card
        static autoPtr<crystallisationModel> New(const dictionary& dict);


    // Constructors

        //- Construct from the crystallisation sub-dictionary
        explicit crystallisationModel(const dictionary& dict);

        //- No copy construct
        crystallisationModel(const crystallisationModel&) = delete;

        //- No copy assignment
        void operator=(const crystallisationModel&) = delete;


    //- Destructor
    virtual ~crystallisationModel() = default;


    // Member Functions

        //- Does the model crystallise at all?  (none: false)
        virtual bool active() const;

        //- Nakamura rate constant K(T) [1/s] at temperature T [K].
        //  coolingRate = -dT/dt [K/s], positive when cooling, is used
        //  only by models whose parameters depend on the cooling rate.
        virtual scalar K
        (
            const scalar T,
            const scalar coolingRate
        ) const = 0;

        //- Avrami index n [-]
        virtual scalar n() const = 0;

        //- Specific crystallisation enthalpy of the material as carded
        //  [J/kg] (composite: matrix mass fraction x enthalpy of the
        //  matrix)
        virtual scalar dH() const = 0;

        //- Relative crystallinity X = 1 - exp(-theta^n) [0..1] of the
        //  Nakamura integral theta [-]
        virtual scalar X(const scalar theta) const;

        //- Crystallisation rate dX/dt = n theta^(n-1) K exp(-theta^n)
        //  [1/s] at theta [-], T [K] and coolingRate [K/s].  At theta = 0
        //  the rate is 0 for n > 1, K for n = 1; for n < 1 it is singular
        //  (integrable) and is evaluated at theta = SMALL to stay finite.
        virtual scalar dXdt
        (
            const scalar theta,
            const scalar T,
            const scalar coolingRate
        ) const;

        //- Increment of theta [-] over a step of length deltaT [s] in
        //  which T varies linearly from T0 to T1 [K] at coolingRate
        //  [K/s]: int K ds by 8-point Gauss-Legendre quadrature on pieces
        //  spanning at most a quarter of temperatureWidth()
        virtual scalar thetaIncrement
        (
            const scalar T0,
            const scalar T1,
            const scalar deltaT,
            const scalar coolingRate
        ) const;

        //- Latent heat source r = rho dH dX/dt [W/m^3] of density rho
        //  [kg/m^3] and crystallisation rate dXdt [1/s]
        scalar latentHeatSource(const scalar rho, const scalar dXdt) const
        {
            return rho*dH()*dXdt;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
