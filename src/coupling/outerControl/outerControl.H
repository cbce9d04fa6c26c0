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
    Foam::formFlow::outerControl

Description
    The outer-iteration control of squeezeFlowFoam: pimpleControl with
    the choice of where a converged step ends.

    pimpleControl ends a step one iteration after the one whose residuals
    met residualControl (that one is run as the "final" iteration, with the
    Final solver and relaxation settings).  In the block-coupled solve the
    final iteration uses neither, and the iteration that met the tolerance
    already left max|dp| below it: the extra one only shrinks a change that
    is within the tolerance.  PIMPLE entry:

        extraFinalIteration  yes;   // default: pimpleControl's loop
                                    // no: end at the iteration that met
                                    // residualControl

    The cap (nOuterCorrectors) and its last iteration are pimpleControl's
    in both.

SourceFiles
    outerControl.C

\*---------------------------------------------------------------------------*/

#ifndef formFlowOuterControl_H
#define formFlowOuterControl_H

#include "pimpleControl.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace formFlow
{

/*---------------------------------------------------------------------------*\
                        Class outerControl Declaration
\*---------------------------------------------------------------------------*/

class outerControl
:
    public pimpleControl
{
    // Private data

        //- PIMPLE extraFinalIteration
        bool extraFinalIteration_;


protected:

    // Protected Member Functions

        //- Read the controls (pimpleControl's and extraFinalIteration)
        virtual bool read();


public:

    // Constructors

        //- For the mesh, PIMPLE dictionary of system/fvSolution
        explicit outerControl(fvMesh& mesh);

        //- No copy construct
        outerControl(const outerControl&) = delete;

        //- No copy assignment
        void operator=(const outerControl&) = delete;


    //- Destructor
    virtual ~outerControl() = default;


    // Member Functions

        //- PIMPLE extraFinalIteration
        bool extraFinalIteration() const
        {
            return extraFinalIteration_;
        }

        //- The next outer iteration: pimpleControl::loop, or with
        //  extraFinalIteration no false once the last iteration met
        //  residualControl
        virtual bool loop();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace formFlow
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
