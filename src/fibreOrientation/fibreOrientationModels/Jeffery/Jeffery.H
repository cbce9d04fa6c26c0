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
    Foam::fibreOrientationModels::Jeffery

Description
    Jeffery's equation for the orientation tensor A in the tensorial form of
    Advani and Tucker (J. Rheol. 31 (1987) 751-784), with Folgar and
    Tucker's isotropic rotary diffusion:
    \f[
        \frac{DA}{Dt} = W.A - A.W
          + \lambda (D.A + A.D - 2 A4:D)
          + 2 C_I \dot\gamma (I - 3 A)
    \f]
    with L_ij = du_i/dx_j (OpenFOAM's fvc::grad(U) is L^T),
    W = (L - L^T)/2, D = (L + L^T)/2, gammaDot = sqrt(2 D:D) and A4 from
    the selected orientationClosure.  (Doerr et al.'s eq. 10 prints
    + 2 A4:D; the standard form, used here, has - 2 A4:D.)

    For lambda = 1 and CI = 0 a single fibre p follows the affine motion
    p = F p0/|F p0|; for a spheroid of aspect ratio r,
    lambda = (r^2 - 1)/(r^2 + 1) and in simple shear the fibre tumbles in a
    Jeffery orbit of period 2 pi (r + 1/r)/gammaDot.

    Dictionary (the JefferyCoeffs sub-dictionary, else the family
    dictionary itself):
    \verbatim
    fibreOrientation
    {
        model       Jeffery;
        JefferyCoeffs
        {
            lambda      1;      // shape factor [-1, 1], default 1
            // aspectRatio 20;  // or r > 0: lambda = (r^2 - 1)/(r^2 + 1)
            CI          0;      // Folgar-Tucker coefficient >= 0, default 0
            closure     IBOF;   // linear | quadratic | hybrid | IBOF
        }
    }
    \endverbatim
    Giving both lambda and aspectRatio is a FatalIOError.

SourceFiles
    Jeffery.C

\*---------------------------------------------------------------------------*/

#ifndef fibreOrientationModels_Jeffery_H
#define fibreOrientationModels_Jeffery_H

#include "fibreOrientationModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fibreOrientationModels
{

/*---------------------------------------------------------------------------*\
                           Class Jeffery Declaration
\*---------------------------------------------------------------------------*/

class Jeffery
:
    public fibreOrientationModel
{
    // Private Data

        //- Shape factor (dimensionless, [-1, 1])
        scalar lambda_;

        //- Folgar-Tucker interaction coefficient (dimensionless, >= 0)
        scalar CI_;

        //- Closure of the fourth-order orientation tensor
        autoPtr<orientationClosure> closure_;


    // Private Member Functions

        //- Read lambda, or aspectRatio converted to lambda
        static scalar readLambda(const dictionary& coeffs);


public:

    //- Runtime type information
    TypeName("Jeffery");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline): the card's entries are checked against them
    virtual wordList coeffNames() const
    {
        return {"lambda", "aspectRatio", "CI", "closure"};
    }


    // Constructors

        //- Construct from the fibreOrientation dictionary
        explicit Jeffery(const dictionary& dict);


    //- Destructor
    virtual ~Jeffery() = default;


    // Member Functions

        //- The rate DA/Dt (1/s) of A (dimensionless) in the velocity
        //  gradient L (L_ij = du_i/dx_j, 1/s)
        virtual symmTensor DADt
        (
            const symmTensor& A,
            const tensor& L
        ) const;

        //- The closure of the fourth-order tensor
        virtual const orientationClosure& closure() const;

        //- The shape factor lambda (dimensionless)
        virtual scalar lambda() const;

        //- The Folgar-Tucker interaction coefficient CI (dimensionless)
        virtual scalar CI() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fibreOrientationModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
