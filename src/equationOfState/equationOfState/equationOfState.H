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
    Foam::equationOfState

Description
    Abstract base class of the point-wise equations of state: density
    rho(p, T) [kg/m^3] and its isothermal pressure derivative
    psi = d(rho)/dp [s^2/m^2] from the absolute pressure p [Pa] and the
    temperature T [K].

    Selected from the equationOfState sub-dictionary of
    constant/materialProperties:
    \verbatim
    equationOfState
    {
        model       Tait;       // Tait | rhoConst | perfectGas
        TaitCoeffs
        {
            ...
        }
    }
    \endverbatim

    Models with a "molten form" (Tait) also give the pressure from the
    volume ratio J = v/v0(T), the form a solid mechanics solver uses.

    Conventions:
    - p is the ABSOLUTE pressure [Pa] everywhere.
    - An incompressible model has psi = 0 and returns GREAT (1e15 Pa) as
      its bulk modulus, never a division by zero.

SourceFiles
    equationOfState.C
    equationOfStateNew.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowEquationOfState_H
#define formFlowEquationOfState_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class equationOfState Declaration
\*---------------------------------------------------------------------------*/

class equationOfState
{
public:

    //- Runtime type information
    TypeName("equationOfState");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline), for the check of the card's entries
    virtual wordList coeffNames() const = 0;


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            equationOfState,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the equationOfState dictionary
        explicit equationOfState(const dictionary& dict);

        //- No copy construct
        equationOfState(const equationOfState&) = delete;

        //- No copy assignment
        void operator=(const equationOfState&) = delete;


    // Selectors

        //- Select the model named by the entry "model" of dict
        static autoPtr<equationOfState> New(const dictionary& dict);


    //- Destructor
    virtual ~equationOfState() = default;


    // Member Functions

        //- Density [kg/m^3] at absolute pressure p [Pa], temperature T [K]
        virtual scalar rho(const scalar p, const scalar T) const = 0;

        //- Isothermal compressibility psi = d(rho)/dp at constant T
        //  [s^2/m^2], analytic
        virtual scalar psi(const scalar p, const scalar T) const = 0;

        //- Isothermal bulk modulus rho/psi [Pa]; GREAT for an
        //  incompressible model
        virtual scalar bulkModulus(const scalar p, const scalar T) const;

        //- Is the density independent of pressure (psi = 0)?
        //  Default: false
        virtual bool incompressible() const;

        //- Does the model have a molten form pMolten(J, T)?
        //  Default: false
        virtual bool hasMoltenForm() const;

        //- Does (p [Pa], T [K]) lie on the melt branch, where the molten
        //  form is the exact inverse of rho(p, T)?  Default: false
        virtual bool isMelt(const scalar p, const scalar T) const;

        //- Molten form: the pressure [Pa] from the volume ratio
        //  J = v/v0(T) [-] (v0 the melt specific volume at p = 0) and T [K].
        //  Default: FatalError (the model has no molten form)
        virtual scalar pMolten(const scalar J, const scalar T) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
