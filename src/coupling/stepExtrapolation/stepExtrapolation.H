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
    Foam::formFlow::stepExtrapolation

Description
    The initial guess of a step's outer iterations (PIMPLE initialGuess of
    squeezeFlowFoam):

        initialGuess    previous;       // default: the last step's solution
                        extrapolated;   // linear in time from the last two

    extrapolated: U, p and the flux phi of step n+1 start from
        x = x_n + (x_n - x_{n-1}) dt_{n+1}/dt_n,
    the converged solutions of the last two steps (cell and boundary
    values; U and p then take their boundary conditions).  The viscosity
    and densities of the first outer iteration follow from them.  The
    outer iterations contract the error by a constant factor (about 0.3 an
    iteration on the coarse hat flow), so a start whose error is the
    second-order remainder of the extrapolation instead of the first-order
    change of a step saves iterations; the converged answer is the same.

    The first two steps of a run start from the previous solution: the
    second one's would be extrapolated from the initial condition, which
    is not a solution of the flow (a film at rest jumps to its creeping
    flow in the first step; extrapolating that jump doubled stefanFilm's
    outer iterations of step 2).  This object keeps the copy of the last
    step's solution.

SourceFiles
    stepExtrapolation.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowStepExtrapolation_H
#define formFlowStepExtrapolation_H

#include "volFields.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

/*---------------------------------------------------------------------------*\
                      Class stepExtrapolation Declaration
\*---------------------------------------------------------------------------*/

class stepExtrapolation
{
    // Private data

        //- PIMPLE initialGuess extrapolated
        bool extrapolate_;

        //- The solution of the step before the current one: the cell
        //  (face) values, then those of each patch
        List<vectorField> U0_;
        List<scalarField> p0_;
        List<scalarField> phi0_;

        //- The time step that ended at that solution's successor [s]
        scalar deltaT0_;

        //- The current step started from the extrapolation
        bool extrapolated_;

        //- The steps started in this run
        label nSteps_;


    // Private Member Functions

        //- The values of x: internal, then each patch's
        template<class Type, template<class> class PatchField, class GeoMesh>
        static List<Field<Type>> values
        (
            const GeometricField<Type, PatchField, GeoMesh>& x
        );

        //- x + f (x - x0), boundary values included
        template<class Type, template<class> class PatchField, class GeoMesh>
        static void extrapolateField
        (
            GeometricField<Type, PatchField, GeoMesh>& x,
            const List<Field<Type>>& x0,
            const scalar f
        );


public:

    // Constructors

        //- From the PIMPLE dictionary; FatalIOError on an unknown
        //  initialGuess
        explicit stepExtrapolation(const dictionary& pimpleDict);

        //- No copy construct
        stepExtrapolation(const stepExtrapolation&) = delete;

        //- No copy assignment
        void operator=(const stepExtrapolation&) = delete;


    // Member Functions

        //- initialGuess extrapolated
        bool active() const
        {
            return extrapolate_;
        }

        //- The current step started from the extrapolation (not the
        //  first two steps of a run, nor initialGuess previous)
        bool extrapolated() const
        {
            return extrapolated_;
        }

        //- At the start of a step (time advanced, mesh moved, U's boundary
        //  conditions set), with U, p, phi the last step's solution: keep
        //  it and, from the third step on, replace it by the
        //  extrapolation to the new time
        void start
        (
            volVectorField& U,
            volScalarField& p,
            surfaceScalarField& phi
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
