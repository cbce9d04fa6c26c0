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

Class
    Foam::fibreOrientationModels::none

Description
    No fibre orientation evolution: DA/Dt = 0 and advance() returns A
    unchanged (an unfilled polymer, or orientation frozen by the user).

    \verbatim
    fibreOrientation
    {
        model       none;
    }
    \endverbatim

    No coefficients.  lambda() and CI() return 0; closure() is a
    FatalError, since the model needs no closure (test active() first).

SourceFiles
    none.C

\*---------------------------------------------------------------------------*/

#ifndef fibreOrientationModels_none_H
#define fibreOrientationModels_none_H

#include "fibreOrientationModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fibreOrientationModels
{

/*---------------------------------------------------------------------------*\
                            Class none Declaration
\*---------------------------------------------------------------------------*/

class none
:
    public fibreOrientationModel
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

        //- Construct from the fibreOrientation dictionary
        explicit none(const dictionary& dict);


    //- Destructor
    virtual ~none() = default;


    // Member Functions

        //- False: A does not change
        virtual bool active() const;

        //- Zero rate, 1/s
        virtual symmTensor DADt
        (
            const symmTensor& A,
            const tensor& L
        ) const;

        //- FatalError: the model has no closure
        virtual const orientationClosure& closure() const;

        //- Zero
        virtual scalar lambda() const;

        //- Zero
        virtual scalar CI() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fibreOrientationModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
