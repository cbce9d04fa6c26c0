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
    Foam::solidStateModels::none

Description
    No solid state: zero solid-state stress, for a purely molten
    description.  The blend X sigma_solid + (1 - X) sigma_molten then
    reduces to (1 - X) sigma_molten, which is the molten stress itself
    where the material has not crystallised (X = 0).  No coefficients.

    \verbatim
    solidState
    {
        model       none;
    }
    \endverbatim

SourceFiles
    none.C

\*---------------------------------------------------------------------------*/

#ifndef solidStateModels_none_H
#define solidStateModels_none_H

#include "solidStateModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidStateModels
{

/*---------------------------------------------------------------------------*\
                            Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public solidStateModel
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

        //- Construct from the solidState dictionary
        explicit none(const dictionary& dict);


    //- Destructor
    virtual ~none() = default;


    // Member Functions

        //- Second Piola-Kirchhoff stress [Pa]: zero
        virtual symmTensor S(const symmTensor& E) const;

        //- Largest P-wave modulus [Pa]: zero
        virtual scalar maxWaveModulus() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidStateModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
