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
    Foam::hyperelasticLaw

Description
    Abstract base class of the incompressible hyperelastic laws of a sheet
    (membrane) in plane stress, written in the principal stretches.

    With l1, l2 the in-plane principal stretches, incompressibility gives
    the thickness stretch l3 = 1/(l1 l2), and the plane-stress condition
    sigma3 = 0 fixes the pressure, so that the in-plane principal Cauchy
    stresses are

    \verbatim
        sigma_i = l_i dW/dl_i - l3 dW/dl3,    i = 1, 2
    \endverbatim

    with W(l1, l2, l3) the strain energy per unit reference volume.  The
    second Piola-Kirchhoff stress in the principal axes is
    S_i = sigma_i/l_i^2.

    Card block (constant/materialProperties):
    \verbatim
    hyperelastic
    {
        model       MooneyRivlin;
        MooneyRivlinCoeffs { C10 1e5; C01 2e4; }
    }
    \endverbatim

    Critical time step of an explicit membrane solver: the in-plane
    longitudinal wave speed is c = sqrt(M/rho) with the modulus

    \verbatim
        M = max(tangentModulus(l1, l2), 4 shearModulus())
    \endverbatim

    4 mu0 is the in-plane P-wave modulus of the unstretched incompressible
    membrane (plane-stress modulus E/(1 - nu^2) with E = 3 mu0, nu = 1/2),
    and equals tangentModulus(1, 1) for every law here; the floor keeps
    the time step safe where the tangent softens (compression, or
    softening Ogden terms).

    The laws are point-wise: scalars in, scalars out, no fields.

SourceFiles
    hyperelasticLaw.C
    hyperelasticLawNew.C

\*---------------------------------------------------------------------------*/

#ifndef hyperelasticLaw_H
#define hyperelasticLaw_H

#include "dictionary.H"
#include "wordList.H"
#include "symmTensor2D.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class hyperelasticLaw Declaration
\*---------------------------------------------------------------------------*/

class hyperelasticLaw
{
public:

    //- Runtime type information
    TypeName("hyperelasticLaw");

    //- The entries of the model's coefficients (<model>Coeffs or
    //  inline), for the check of the card's entries
    virtual wordList coeffNames() const = 0;


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            hyperelasticLaw,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Selectors

        //- Select the law named by "model" in dict, the hyperelastic
        //  sub-dictionary of constant/materialProperties
        static autoPtr<hyperelasticLaw> New(const dictionary& dict);


    // Constructors

        //- Construct null
        hyperelasticLaw() = default;

        //- No copy construct
        hyperelasticLaw(const hyperelasticLaw&) = delete;

        //- No copy assignment
        void operator=(const hyperelasticLaw&) = delete;


    //- Destructor
    virtual ~hyperelasticLaw() = default;


    // Member Functions

        //- Strain energy per unit reference volume [J/m^3] at the in-plane
        //  principal stretches l1, l2 [-] (l3 = 1/(l1 l2))
        virtual scalar W(const scalar l1, const scalar l2) const = 0;

        //- In-plane principal Cauchy stresses sigma1, sigma2 [Pa] at the
        //  principal stretches l1, l2 [-], in plane stress
        virtual void principalCauchy
        (
            const scalar l1,
            const scalar l2,
            scalar& sigma1,
            scalar& sigma2
        ) const = 0;

        //- Initial shear modulus mu0 [Pa]
        virtual scalar shearModulus() const = 0;

        //- In-plane second Piola-Kirchhoff stress [Pa] from the in-plane
        //  right Cauchy-Green tensor C [-], both in the same orthonormal
        //  basis of the reference mid-surface.  C must be positive
        //  definite.
        symmTensor2D secondPK(const symmTensor2D& C) const;

        //- Largest in-plane tangent modulus d sigma_i/d ln l_i [Pa]
        //  (i = 1, 2, the other in-plane stretch held, l3 = 1/(l1 l2)) at
        //  the principal stretches l1, l2 [-]; a central difference in
        //  ln l_i (relative error about 1e-11 (1 + alpha^2) for terms
        //  l^alpha).  See the class description for the modulus of the
        //  critical time step.
        scalar tangentModulus(const scalar l1, const scalar l2) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
