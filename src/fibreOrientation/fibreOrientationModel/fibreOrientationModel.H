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
    Foam::fibreOrientationModel

Description
    Abstract base class of the evolution laws of the second-order fibre
    orientation tensor A = <p p> (dimensionless, symmetric, positive
    semi-definite, tr(A) = 1) of a material point, family
    "fibreOrientation" of constant/materialProperties:
    \verbatim
    fibreOrientation
    {
        model       Jeffery;        // none | Jeffery
        JefferyCoeffs
        {
            lambda      1;          // or aspectRatio r
            CI          0;
            closure     IBOF;
        }
    }
    \endverbatim

    The models are point-wise (no fields, no mesh): a solver lifts them to
    fields and transports A with the material (DA/Dt is the material
    derivative).

    Conventions:
    - L is the velocity gradient with L_ij = du_i/dx_j (1/s).  OpenFOAM's
      fvc::grad(U) is its transpose, (grad U)_ij = du_j/dx_i: pass
      T(fvc::grad(U)) (or the cell value's .T()) as L.
    - D = (L + L^T)/2 is the rate of deformation, W = (L - L^T)/2 the
      vorticity tensor (both 1/s).
    - The scalar shear rate is gammaDot = sqrt(2 D:D) (1/s), equal to the
      shear rate in simple shear.  Some codes use sqrt(D:D), a factor
      sqrt(2) smaller: the Folgar-Tucker CI of such a code must be divided
      by sqrt(2) for use here.

    advance() integrates one time step with the classical fourth-order
    Runge-Kutta method at constant L and then realises A (realise()):
    the rate itself preserves tr(A) for consistent closures and the
    realisation removes round-off, truncation and closure errors.

SourceFiles
    fibreOrientationModel.C
    fibreOrientationModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef fibreOrientationModel_H
#define fibreOrientationModel_H

#include "orientationClosure.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class fibreOrientationModel Declaration
\*---------------------------------------------------------------------------*/

class fibreOrientationModel
{
public:

    //- Runtime type information
    TypeName("fibreOrientationModel");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline), for the check of the card's entries
    virtual wordList coeffNames() const = 0;


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            fibreOrientationModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Selectors

        //- Select the model named by the entry "model" of dict, the
        //  fibreOrientation sub-dictionary of constant/materialProperties
        static autoPtr<fibreOrientationModel> New(const dictionary& dict);


    // Constructors

        //- Construct from the fibreOrientation dictionary
        explicit fibreOrientationModel(const dictionary& dict);

        //- No copy construct
        fibreOrientationModel(const fibreOrientationModel&) = delete;

        //- No copy assignment
        void operator=(const fibreOrientationModel&) = delete;


    //- Destructor
    virtual ~fibreOrientationModel() = default;


    // Static Member Functions

        //- The realisable orientation tensor nearest to A: eigenvalues
        //  clipped at 0 and trace scaled to 1 (A is symmetric by storage).
        //  A realisable A (all principal minors >= 0) only has its trace
        //  scaled, without an eigen-decomposition; a degenerate A (no
        //  positive eigenvalue) gives the isotropic state I/3
        static symmTensor realise(const symmTensor& A);

        //- The eigenvalues of the symmetric tensor A in ascending order
        //  (cyclic Jacobi rotations, accurate for repeated eigenvalues)
        static vector principalValues(const symmTensor& A);

        //- Tolerance of orientationDefect: |tr(A) - 1| and the most
        //  negative eigenvalue [-]
        static const scalar orientationTolerance;

        //- Most RK4 sub-steps of one advance (|L| deltaT): beyond it the
        //  flow has diverged and the run stops
        static const scalar maxGradientSteps;

        //- Why A is not an orientation tensor (finite, tr(A) = 1 and no
        //  eigenvalue below 0, both within tol; symmetric by storage);
        //  empty if it is one.  The one check of an initial A of every
        //  application
        static string orientationDefect
        (
            const symmTensor& A,
            const scalar tol = orientationTolerance
        );

        //- The scalar shear rate gammaDot = sqrt(2 D:D) of the velocity
        //  gradient L (L_ij = du_i/dx_j), 1/s
        static scalar shearRate(const tensor& L);


    // Member Functions

        //- Does the model change A?  (false for none)
        virtual bool active() const;

        //- The rate DA/Dt (1/s) of the orientation tensor A (dimensionless)
        //  in the velocity gradient L (L_ij = du_i/dx_j, 1/s)
        virtual symmTensor DADt
        (
            const symmTensor& A,
            const tensor& L
        ) const = 0;

        //- A after a time step deltaT (s) of a material point in the
        //  constant velocity gradient L (L_ij = du_i/dx_j, 1/s): one
        //  classical Runge-Kutta step on DADt, then realise().  An inactive
        //  model returns A unchanged
        symmTensor advance
        (
            const symmTensor& A,
            const tensor& L,
            const scalar deltaT
        ) const;

        //- The closure of the fourth-order tensor used by the model
        //  (FatalError for a model that needs none, see active())
        virtual const orientationClosure& closure() const = 0;

        //- The shape factor lambda of Jeffery's equation (dimensionless)
        virtual scalar lambda() const = 0;

        //- The Folgar-Tucker interaction coefficient CI (dimensionless)
        virtual scalar CI() const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
