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
    Foam::crystallisationModels::none

Description
    No crystallisation: K = 0, so theta and X stay 0 and there is no latent
    heat (amorphous polymers such as PMMA, or a run that ignores the
    kinetics).

    \verbatim
    crystallisation
    {
        model       none;
    }
    \endverbatim

SourceFiles
    none.C

\*---------------------------------------------------------------------------*/

#ifndef crystallisationModels_none_H
#define crystallisationModels_none_H

#include "crystallisationModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace crystallisationModels
{

/*---------------------------------------------------------------------------*\
                            Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public crystallisationModel
{
public:

    //- Runtime type information
    TypeName("none");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return wordList();
    }


    // Constructors

        //- Construct from the crystallisation sub-dictionary
        explicit none(const dictionary& dict);


    //- Destructor
    virtual ~none() = default;


    // Member Functions

        //- False: the model does not crystallise
        virtual bool active() const;

        //- Rate constant [1/s]: 0
        virtual scalar K(const scalar T, const scalar coolingRate) const;

        //- Avrami index [-]: 1
        virtual scalar n() const;

        //- Crystallisation enthalpy [J/kg]: 0
        virtual scalar dH() const;

        //- Relative crystallinity [-]: 0
        virtual scalar X(const scalar theta) const;

        //- Crystallisation rate [1/s]: 0
        virtual scalar dXdt
        (
            const scalar theta,
            const scalar T,
            const scalar coolingRate
        ) const;

        //- Increment of theta [-]: 0
        virtual scalar thetaIncrement
        (
            const scalar T0,
            const scalar T1,
            const scalar deltaT,
            const scalar coolingRate
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace crystallisationModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
