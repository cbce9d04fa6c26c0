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
    Foam::contactLaws::Coulomb

Description
    Coulomb friction: the normal velocity into the tool is removed and the
    tangential velocity relative to the tool reduced by mu |v_n| (the
    friction impulse bounded by mu times the normal contact impulse, Dong
    et al. eq. 19); the node sticks when |v_t| <= mu |v_n|.

    Entry of the tool's dictionary:
    \verbatim
    frictionCoeff   0.3;    // friction coefficient mu [-] >= 0
    \endverbatim

    (mu, the entry's former name, is still read; not both.)

SourceFiles
    Coulomb.C

\*---------------------------------------------------------------------------*/

#ifndef contactLawsCoulomb_H
#define contactLawsCoulomb_H

#include "contactLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace contactLaws
{

/*---------------------------------------------------------------------------*\
                          Class Coulomb Declaration
\*---------------------------------------------------------------------------*/

class Coulomb
:
    public contactLaw
{
    // Private Data

        //- Friction coefficient [-]
        const scalar mu_;


    // Private Member Functions

        //- Read frictionCoeff (or its former name mu) of the tool
        static scalar readFrictionCoeff(const dictionary& dict);


public:

    //- Runtime type information
    TypeName("Coulomb");


    // Constructors

        //- Construct from the tool's dictionary
        explicit Coulomb(const dictionary& dict);


    //- Destructor
    virtual ~Coulomb() = default;


    // Member Functions

        //- Friction coefficient [-]
        scalar mu() const
        {
            return mu_;
        }

        //- The friction coefficient of the penalty contact
        virtual scalar frictionCoeff() const
        {
            return mu_;
        }

        //- The tangential velocity reduced by mu dvn, the surface's
        //  velocity when that stops it
        virtual vector slide
        (
            const vector& vBase,
            const vector& vt,
            const scalar magVt,
            const scalar dvn
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace contactLaws
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
