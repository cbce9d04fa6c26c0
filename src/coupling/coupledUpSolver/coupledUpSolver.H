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
    Foam::coupledUpSolver

Description
    One block-coupled solve of velocity and pressure (PIMPLE coupling
    coupled of squeezeFlowFoam): the momentum matrix of UEqn.H with its
    pressure force and the compressible continuity of pEqn.H assembled
    into one sparse system and solved by a direct sparse LU (Eigen).

    The discrete equations are those the segregated loop converges to:
    - momentum, component k of cell P:
          (M U)_P^k + D_P Gp_P^k = b_P^k,
          Gp = reconstruct(snGrad(p) |Sf| / A_f),
      M, b the momentum matrix with its boundary coefficients, D its
      diagonal (A V), A_f the linear interpolate of A;
    - continuity of cell P:
          sum_f phi_f + (compressibility) = 0,
          phi_f = (U + Gp)_f . Sf - snGrad(p)_f |Sf| / A_f,
      the face value of U + Gp (= H/A of the converged momentum) linearly
      interpolated; on a patch where U is fixed (walls) U_b . Sf, where it
      is assignable (vents) the cell value; the compressibilities of the
      two phases are the pressure matrices of meltAirMixture (their Newton
      linearisation in p).
    The stencils of Gp and of its face interpolate are assembled exactly
    (neighbours of neighbours); only the non-orthogonal part of snGrad
    is taken from the current p.  The flux is then the momentum-weighted
    interpolation (Rhie-Chow) of the segregated scheme without its
    under-relaxation, so the outer iterations are left with the
    non-linearities (viscosity, density, the explicit transpose part of
    the stress, the vent's inflow/outflow switch) only.

    Serial only: a decomposed run stops with a message naming the entry
    (the parallel path is the segregated loop).  Coupled patches
    (cyclic, processor) are refused.

SourceFiles
    coupledUpSolver.C

\*---------------------------------------------------------------------------*/

#ifndef coupledUpSolver_H
#define coupledUpSolver_H

#include "fvMatrices.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "Tuple2.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class coupledUpSolver Declaration
\*---------------------------------------------------------------------------*/

class coupledUpSolver
{
    // Private data

        const fvMesh& mesh_;

        //- The solved velocity components (mesh.solutionD)
        labelList cmpts_;

        //- PIMPLE nonOrthogonalCorrection: of snGrad(p) in the block
        //  matrix, explicit (lagged), flux (linearised in the Rhie-Chow
        //  term of the face flux) or implicit (also in the reconstructed
        //  pressure gradient, and that of the momentum Laplacian)
        word nonOrth_;

        //- The factorisation's state (Eigen, kept out of the header)
        class impl;
        autoPtr<impl> impl_;


public:

    //- A compressible phase of the continuity equation: alpha_i/rho_i,
    //  rho_i, psi_i = d rho_i/dp
    struct phase
    {
        const volScalarField* beta;
        const volScalarField* rho;
        const volScalarField* psi;
    };


    //- Runtime type information
    ClassName("coupledUpSolver");


    // Constructors

        //- For the mesh; stops (FatalIOError on dict) in a parallel run
        //  or on a mesh with coupled patches
        coupledUpSolver(const fvMesh& mesh, const dictionary& dict);


    //- Destructor
    ~coupledUpSolver();


    // Member Functions

        //- Solve the block system for U and p (cell values, boundary
        //  conditions corrected) and return the face flux phi of the
        //  continuity equation (absolute).  With the face viscosity muf
        //  the explicit transpose part of the stress of UEqn is
        //  linearised in the block matrix (its Jacobian on both sides);
        //  phases (beta_i = alpha_i/rho_i, rho_i, psi_i) and the lagged relative
        //  flux phiRel linearise the convective part of the
        //  compressibilities the same way.  Without refactorise the LU
        //  factors of the last factorised system precondition this one.
        //  With dmudD, the derivative G of the cell viscosity with respect
        //  to its cell's strain rate (meltAirMixture::viscosityDerivative,
        //  muf its linear interpolate), the viscosity's dependence on U is
        //  linearised as well (Newton), on both sides
        tmp<surfaceScalarField> solve
        (
            const fvVectorMatrix& UEqn,
            const fvScalarMatrix& compressibility,
            const List<phase>& phases,
            const surfaceScalarField& phiRel,
            const tmp<surfaceScalarField>& muf,
            volVectorField& U,
            volScalarField& p,
            const bool refactorise = true,
            const volSymmTensorField* dmudD = nullptr
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
