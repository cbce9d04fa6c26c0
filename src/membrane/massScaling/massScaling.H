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
    Foam::massScaling

Description
    Optional mass scaling of the membrane sheet (sub-dictionary
    massScaling of constant/membraneProperties): the density of every
    triangle whose initial stable step is below the target deltaT is
    raised, by the sheet's law (membraneLaw::scaledDensity), to the one
    that gives the target step; the added mass is reported.  The added
    mass is inertia only: gravity acts on the physical mass.

    \verbatim
    massScaling
    {
        deltaT      2e-6;   // target stable step [s] > 0
    }
    \endverbatim

SourceFiles
    massScaling.C

\*---------------------------------------------------------------------------*/

#ifndef massScaling_H
#define massScaling_H

#include "membraneLaw.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class massScaling Declaration
\*---------------------------------------------------------------------------*/

class massScaling
{
    // Private Data

        //- Target stable step [s] (0: no mass scaling)
        scalar target_;


public:

    // Constructors

        //- Construct from membraneProperties (its massScaling
        //  sub-dictionary, if any)
        explicit massScaling(const dictionary& membraneProperties);


    // Member Functions

        //- Is the mass scaled?
        bool active() const
        {
            return target_ > 0;
        }

        //- Density [kg/m^3] of every triangle at rest: rho, raised where
        //  the step alpha law.deltaT is below the target.  Per triangle:
        //  its face point f, smallest height L [m] and mass m [kg]; c the
        //  mass damping [1/s].  Reports the scaled triangles and the
        //  added mass in the log
        tmp<scalarField> densities
        (
            const membraneLaw& law,
            const UList<membraneLaw::facePoint>& f,
            const scalarField& L,
            const scalarField& m,
            const scalar rho,
            const scalar alpha,
            const scalar c
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
