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
    Foam::viscosityLaw

Description
    Abstract base class of the point-wise generalised Newtonian viscosity
    laws of the melt: the dynamic viscosity eta(T, shearRate, p) [Pa s]
    from the temperature T [K], the equivalent shear rate
    shearRate = sqrt(2 D:D) [1/s] and the absolute pressure p [Pa].

    Selected from the viscosity sub-dictionary of
    constant/materialProperties:
    \verbatim
    viscosity
    {
        model       CrossWLF;   // Newtonian | powerLaw | Cross | CrossWLF
        CrossWLFCoeffs
        {
            ...
        }
    }
    \endverbatim

    (OpenFOAM's own incompressible viscosityModel family works on fields of
    kinematic viscosity; this family is point-wise and dynamic.)

SourceFiles
    viscosityLaw.C
    viscosityLawNew.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowViscosityLaw_H
#define formFlowViscosityLaw_H

#include "dictionary.H"
#include "wordList.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class viscosityLaw Declaration
\*---------------------------------------------------------------------------*/

class viscosityLaw
{
public:

    //- Runtime type information
    TypeName("viscosityLaw");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline), for the check of the card's entries
    virtual wordList coeffNames() const = 0;


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            viscosityLaw,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Construct from the viscosity dictionary
        explicit viscosityLaw(const dictionary& dict);

        //- No copy construct
        viscosityLaw(const viscosityLaw&) = delete;

        //- No copy assignment
        void operator=(const viscosityLaw&) = delete;


    // Selectors

        //- Select the model named by the entry "model" of dict
        static autoPtr<viscosityLaw> New(const dictionary& dict);


    //- Destructor
    virtual ~viscosityLaw() = default;


    // Member Functions

        //- Dynamic viscosity [Pa s] at temperature T [K], shear rate
        //  sqrt(2 D:D) [1/s] and absolute pressure p [Pa]
        virtual scalar eta
        (
            const scalar T,
            const scalar shearRate,
            const scalar p
        ) const = 0;

        //- Zero-shear viscosity [Pa s] at T [K] and absolute p [Pa]
        virtual scalar eta0(const scalar T, const scalar p) const = 0;

        //- The viscosity [Pa s] and its derivative dEta/dShearRate
        //  [Pa s^2] at T, shearRate and p (the rate tangent of an
        //  implicit membrane): by default a central difference of eta()
        //  with relative step 1e-6, one-sided near zero rate
        virtual scalar etaAndSlope
        (
            const scalar T,
            const scalar shearRate,
            const scalar p,
            scalar& dEtaDShearRate
        ) const;

        //- The logarithmic slope dln(eta)/dln(shearRate) [-] from
        //  etaAndSlope: the shear stress eta shearRate has the tangent
        //  eta (1 + slope) (the Newton linearisation of the momentum,
        //  squeezeFlowFoam PIMPLE viscosityLinearisation); 0 at rest
        scalar dlnEtaDlnShearRate
        (
            const scalar T,
            const scalar shearRate,
            const scalar p
        ) const
        {
            scalar dEta = 0;
            const scalar eta = etaAndSlope(T, shearRate, p, dEta);
            return eta > VSMALL ? shearRate*dEta/eta : 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
