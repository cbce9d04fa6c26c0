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
    Foam::sheetIntegrators::quasiStatic

Description
    Quasi-static integration of the membrane sheet (integration
    quasiStatic): the implicit step of newmark without inertia and without
    damping, R(x1) = f_int(x1, v1) - f_ext(x1) = 0 with the backward-Euler
    velocity v1 = (x1 - x0)/dt (the rate of the viscous law).  Coefficients
    in quasiStaticCoeffs (those of newmark but beta, gamma).  A flat sheet
    has no stiffness across its plane: the diagonal shift of newmark's
    Newton iteration lets it leave the plane.

SourceFiles
    quasiStatic.C

\*---------------------------------------------------------------------------*/

#ifndef sheetIntegrators_quasiStatic_H
#define sheetIntegrators_quasiStatic_H

#include "newmark.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace sheetIntegrators
{

/*---------------------------------------------------------------------------*                         Class quasiStatic Declaration
\*---------------------------------------------------------------------------*/

class quasiStatic
:
    public newmark
{
public:

    //- Runtime type information
    TypeName("quasiStatic");


    // Constructors

        //- Construct from membraneProperties
        explicit quasiStatic(const dictionary& dict);


    //- Destructor
    virtual ~quasiStatic() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace sheetIntegrators
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
